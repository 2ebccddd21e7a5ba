// Contact-consistent inverse dynamics for a robot on an unactuated (floating) base: the joint torques that give a
// desired acceleration with the active contacts held (docs/toe_walking.md, "Tracking").
//
// Given q̈_d (nv, the base's six coordinates included), the contacts' rows J (m × nv) and biases γ = J̇ q̇ at (q, v):
//
//   q̈ = q̈_d − Jᵀ (J Jᵀ)⁻¹ (J q̈_d + γ + k_v J v)        the nearest q̈ that keeps the contacts (J q̈ = −γ − k_v J v)
//   λ = W J_b (J_bᵀ W J_b + μ I)⁻¹ (M_b q̈ + h_b + D_b q̇)  the contact wrenches of least weighted norm that carry
//                                                        the base: min Σ f² + Σ (n / ρ)² over the rows
//   τ = Sᵀ [M q̈ + h + D q̇ − Jᵀ λ]                         the joints' rows (the base's entries zero)
//
// with J_b the rows' base columns (m × 6), W = diag(1 on the force rows, ρ² on the moment rows) and
// μ = 1e-15 tr(J_bᵀ W J_b) / 6 (so that lines and points, whose rows cannot carry every base wrench, get the
// least-squares λ). The length ρ (moment_length, 1 cm by default) prices a sole's moment as the force that would
// make it 1 cm away: the base's moments are then carried by the feet's force differences, each sole's centre of
// pressure stays near its frame's origin (under the ankle), and the CoP bounds hold while the plan's ZMP is inside
// the support. (Plain least norm, ρ = 1 m, would put a lateral moment into the soles' roll moments — a robot
// whose feet are 0.15 m apart tips both feet onto an edge at once.) The rows are those of ConstrainedDynamics (the same J,
// γ and drift gain k_v as the simulator's KKT solve), so with λ in the range of the rows the forward dynamics of τ
// returns q̈ and λ (the KKT solution is unique): the projection of Righetti et al., "Optimal distribution of contact
// forces with inverse-dynamics control", IJRR 32(3), 2013, with the least-norm distribution in place of their
// weighting. Consistent for sticking contacts (a sliding contact's friction is not in J).
//
// Wrench limits (no QP): a sticking sole's wrench of the split whose centre of pressure, friction or yaw moment
// leaves the sole's admissible set shrunk by the limits (sole_wrench_limits.hpp) is clamped back into it, and q̈ then
// moves by the least-norm δ with J δ = 0 and M_b δ = J_bᵀ λ − (M_b q̈ + h_b + D_b q̇) (δ nonzero on the base and the
// joints of the contacts' support paths only: a limb in the air keeps its asked acceleration), so that the base's equation
// holds with the clamped wrenches and the simulator's KKT solve still returns them: the base then accelerates
// otherwise than asked (the feedback of the next instants corrects it) instead of a foot tipping or slipping. While
// the plan keeps the ZMP inside the support (planning/zmp_preview.hpp) no wrench is clamped.
//
// A load weight per contact (set_load_weight, 1 by default) unloads contacts smoothly: with w the smallest weight of
// the active contacts whose weight is not 1 (the unloading ones, e.g. both soles of a foot about to lift), each of
// them carries a pure normal force w N / n at its frame origin (N: the total normal force of the split above, n: the
// number of active contacts; no tangential force, no moment), and the fully loaded (weight 1) contacts carry the
// rest of the base's wrench by the split above over their rows alone (q̈ is still projected onto every active
// contact's rows, so the simulator's KKT solve of τ returns these wrenches). At w = 1 with the ZMP midway between two feet
// this is the split above; as w falls the unloading foot's centre of pressure stays at its origin and it asks no
// friction (the split above gives every sole a share of the lateral force and of the pitch moment whatever its
// load: measured, an unloading foot slipped at 1 % of its load, or tipped onto its toe edge at 13 %); at w = 0 it
// carries nothing, and for a small negative w it pulls a little, so that its lift witness crosses zero and the
// simulator releases it at the planned lift (docs/toe_walking.md, "One step"). Without a loaded contact the
// weights are ignored.
//
// Workspaces are sized at construction; torque() does not allocate. Floating base only (the base's six velocity
// coordinates first).
#pragma once

#include <vector>

#include <Eigen/Cholesky>

#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/control/sole_wrench_limits.hpp"

namespace heeltoe {

class ContactInverseDynamics {
 public:
  // Throws ArgumentError unless the model's first joint is a 3-D floating base.
  // moment_length ρ (m, > 0).
  ContactInverseDynamics(const Model& model, const ContactSet& contacts, const DriftControl& drift = {},
                         double moment_length = 0.01);

  // The limits the split's sole wrenches are clamped to (default: 1 cm inside every edge, 0.8 of the friction
  // cone and of the yaw bound). Throws ArgumentError for a negative or non-finite margin or a scale outside (0, 1].
  void set_wrench_limits(const SoleWrenchLimits& limits);
  const SoleWrenchLimits& wrench_limits() const { return limits_; }
  // Whether the last torque() clamped a wrench.
  bool clamped() const { return clamped_; }

  // τ (nv; zero on the base) for the desired acceleration at (q, v) with the active contacts of `modes`. Leaves the
  // kinematics at (q, v) in `data`. Throws SolverError when the active rows are redundant (ConstrainedDynamics).
  const VectorX& torque(Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef desired_acceleration,
                        const ContactModes& modes, const Ground& ground);

  // The load weight of `contact` (an index of the contact set; finite, may be negative: see above). Throws
  // ArgumentError naming the contact index or the weight.
  void set_load_weight(int contact, double weight);
  double load_weight(int contact) const { return load_weight_.at(static_cast<std::size_t>(contact)); }

  const VectorX& acceleration() const { return acceleration_; }   // the projected q̈ of the last call (nv)
  // The wrenches of the last call (first rows() entries), in ConstrainedDynamics' row order.
  Eigen::VectorBlock<const ConstrainedDynamics::RowVector> multipliers() const {
    return multipliers_.head(rows_);
  }
  int rows() const { return rows_; }

 private:
  const Model& model_;
  DriftControl drift_;
  double moment_length_;
  ConstrainedDynamics rows_solver_;
  // One weighted least-norm split of a base wrench (6, base coordinates) over the active rows (all, or the loaded
  // contacts') into multipliers_.
  void least_norm_split(bool loaded_only, const Vector6& base_need);
  // The split's sticking sole wrenches clamped to the limits (data: kinematics at q; mean_normal: the active
  // contacts' mean normal force, N); whether any moved.
  bool limit_wrenches(const Data& data, const Ground& ground, double mean_normal);
  // q̈ and M q̈ + h + D q̇ moved so that the base's rows balance the clamped wrenches, the contacts still held.
  void balance_base(const Data& data);

  using StackMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                    ConstrainedDynamics::kMaxActiveRows + 6, ConstrainedDynamics::kMaxActiveRows + 6>;
  using StackVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, ConstrainedDynamics::kMaxActiveRows + 6, 1>;
  SoleWrenchLimits limits_;
  bool clamped_ = false;
  MatrixX stack_;                         // [J; M_b] ((m + 6) × nv)
  StackMatrix stack_gram_;                // [J; M_b] [J; M_b]ᵀ
  StackVector stack_rhs_;                 // [0; J_bᵀ λ − (M_b q̈ + h_b + D_b q̇)]
  Eigen::LDLT<StackMatrix> stack_factor_;
  VectorX correction_;                    // δ (nv)
  std::vector<char> on_path_;             // per velocity coordinate: on an active contact's support path
  int rows_ = 0;
  std::vector<double> load_weight_;   // per contact of the set (1 by default)
  VectorX zero_torque_;     // (nv)
  VectorX acceleration_;    // (nv)
  VectorX torque_;          // (nv)
  VectorX scratch_;         // q̈_d + k_v v (nv)
  VectorX base_force_;      // M q̈ + h + D q̇ (nv)
  ConstrainedDynamics::RowMatrix gram_;           // J Jᵀ (m × m)
  ConstrainedDynamics::RowVector residual_;       // J q̈_d + γ + k_v J v (m)
  ConstrainedDynamics::RowVector multipliers_;    // λ (m)
  ConstrainedDynamics::RowVector unloading_multipliers_;   // the unloading contacts' normal forces (m)
  ConstrainedDynamics::RowVector row_weight_;     // W's diagonal (m)
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, ConstrainedDynamics::kMaxActiveRows, 6> weighted_base_;   // W J_b
  Eigen::LDLT<ConstrainedDynamics::RowMatrix> gram_factor_;
  Eigen::LDLT<Matrix6> base_factor_;
};

}  // namespace heeltoe
