// PD control with gravity compensation at the desired posture for a robot standing on its contacts (any base), as a
// hybrid Controller (hybrid/controller.hpp):
//
//   τ = Sᵀ [K_p (q_d − q) − K_v v] + τ_g,      τ_g = g(q_d) − J(q_d)ᵀ λ_g
//
// S selects the actuated coordinates (every joint but a floating base, whose six coordinates get no torque). The
// gravity term is Kelly's "desired gravity compensation" (R. Kelly, "PD control with desired gravity compensation of
// robotic manipulators: a review", IJRR 16(5), 1997) made contact-consistent for an unactuated base: λ_g are the
// contact wrenches of the stance contacts that carry the robot's weight at q_d — the least-norm solution of the base
// rows of g(q_d) = J(q_d)ᵀ λ_g (Newton–Euler of the whole robot: the wrenches sum to the weight, their moments
// balance its centre of mass), J the world-aligned rows of the stance contacts (a sole: its frame's 6 rows [ω; ṗ] at
// the sole origin, λ = [moment; force]; a point: its 3 velocity rows, λ = force), as in Hyon, Hale and Cheng's
// passivity-based contact-force distribution (IEEE T-RO 23(5), 2007) with the least-norm choice. The base rows of
// τ_g are then zero, and at (q_d, 0) with the stance contacts sticking the contact dynamics has q̈ = 0 and the
// contact forces λ_g exactly (the KKT solution is unique): the robot stands still. Away from q_d the PD term acts,
// as in Eq. 35 of Hernández-Santos et al. (control/pd_gravity.hpp).
//
// The law is smooth and allocation-free (τ_g is computed once, in the constructor); the controller has no discrete
// state. The least-norm λ_g mixes moments (N m) and forces (N): it is one admissible distribution, not an optimal one
// (no friction or centre-of-pressure bound is imposed; a test checks the centres of pressure it gives Talos).
#pragma once

#include <vector>

#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/hybrid/controller.hpp"

namespace heeltoe {

class StancePdController final : public Controller {
 public:
  // `stance`: indices in `contacts` of the contacts that carry the weight at q_desired (nq). Gains nv each (the
  // floating base's entries are not used). Throws ArgumentError for wrong sizes, negative or non-finite gains, an
  // unknown contact, or stance contacts that cannot carry the weight (their base rows have rank < 6 on a floating
  // base).
  StancePdController(const Model& model, const ContactSet& contacts, const std::vector<int>& stance,
                     const PdGains& gains, const VectorX& q_desired);

  void torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors, Data& workspace,
              Eigen::Ref<VectorX> tau) override;

  const VectorX& gravity_torque() const { return gravity_torque_; }          // τ_g (nv)
  const VectorX& stance_wrenches() const { return stance_wrenches_; }        // λ_g (6 per sole, 3 per point)
  const VectorX& desired() const { return q_desired_; }

 private:
  const Model& model_;
  PdGains gains_;
  VectorX q_desired_;        // (nq)
  VectorX gravity_torque_;   // τ_g (nv)
  VectorX stance_wrenches_;
  std::vector<char> actuated_;   // per velocity coordinate
};

}  // namespace heeltoe
