// Tracking a whole-body reference on the contacts: the desired acceleration of computed-torque control, made
// contact-consistent by inverse dynamics (contact_inverse_dynamics.hpp), as a hybrid Controller (docs/toe_walking.md).
//
//   q̈_d = q̈_ref + K_d (q̇_ref − q̇) + K_p (q_ref ⊖ q),     τ = ContactInverseDynamics(q̈_d; committed contacts)
//
// q_ref ⊖ q is the joints' difference and, for the floating base, (log(Rᵀ R_ref), Rᵀ (p_ref − p)) in the base frame
// (the frame of v). The base's rows of q̈_d are fed back as well: the base is unactuated, but its desired
// acceleration is what the projection onto the contacts trades against the joints' (the base's error returns
// through the legs). The contacts are those committed at the last event (the sensors); the law is smooth in
// (t, q, v) between events and does not allocate.
#pragma once

#include "heeltoe/control/contact_inverse_dynamics.hpp"
#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/hybrid/controller.hpp"
#include "heeltoe/planning/motion_reference.hpp"

namespace heeltoe {

class ContactTrackingController final : public Controller {
 public:
  // Gains per velocity coordinate (nv each, ≥ 0; K_p in 1/s², K_d in 1/s: an acceleration per error). The model,
  // contacts, ground and reference must outlive the controller. Throws ArgumentError for wrong sizes or negative or
  // non-finite gains, or a model without a floating base.
  ContactTrackingController(const Model& model, const ContactSet& contacts, const Ground& ground,
                            const MotionReference& reference, const PdGains& gains, const DriftControl& drift = {});

  void torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors, Data& workspace,
              Eigen::Ref<VectorX> tau) override;

  const ContactInverseDynamics& inverse_dynamics() const { return dynamics_; }
  // The load weight of one contact in the wrench split (ContactInverseDynamics::set_load_weight).
  void set_load_weight(int contact, double weight) { dynamics_.set_load_weight(contact, weight); }
  // The limits of the split's sole wrenches (ContactInverseDynamics::set_wrench_limits).
  void set_wrench_limits(const SoleWrenchLimits& limits) { dynamics_.set_wrench_limits(limits); }

 private:
  const Model& model_;
  const Ground& ground_;
  const MotionReference& reference_;
  PdGains gains_;
  ContactInverseDynamics dynamics_;
  VectorX q_ref_, v_ref_, a_ref_;   // nq, nv, nv
  VectorX desired_;                 // q̈_d (nv)
};

}  // namespace heeltoe
