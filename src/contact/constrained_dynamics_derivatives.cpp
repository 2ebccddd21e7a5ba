// Derivatives of the KKT dynamics of one contact mode (K1): the forward solve, RNEA's derivatives at a = q̈, the
// rows' kinematic derivatives, and the bordered matrix applied to 2 nv + nv right-hand sides.
#include "heeltoe/contact/constrained_dynamics_derivatives.hpp"

#include "bordered_solve.hpp"
#include "row_storage.hpp"
#include "contact_row_derivatives.hpp"
#include "heeltoe/algorithms/dynamics_derivatives.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

ConstrainedDynamicsDerivatives::ConstrainedDynamicsDerivatives(const Model& model, const ContactSet& contacts)
    : model_(model), contacts_(contacts), solver_(model, contacts) {
  const int nv = model.nv();
  const int capacity = detail::RowStorage::capacity_for(contacts);
  kinematics_ = std::make_unique<detail::ContactRowDerivatives>(model, capacity);
  bordered_ = std::make_unique<detail::BorderedSolve>(model, capacity);
  rows_storage_ = std::make_unique<detail::RowStorage>(model, contacts);
  multipliers_.setZero(capacity);
  for (MatrixX* x : {&acceleration_dq_, &acceleration_dv_, &acceleration_dtau_}) x->setZero(nv, nv);
  for (MatrixX* x : {&multipliers_dq_, &multipliers_dv_, &multipliers_dtau_}) x->setZero(capacity, nv);
}

ConstrainedDynamicsDerivatives::~ConstrainedDynamicsDerivatives() = default;

void ConstrainedDynamicsDerivatives::compute(Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                                             const ContactModes& modes, const Ground& ground,
                                             const DriftControl& drift) {
  // The forward solution (q̈, λ) and the rows J, Ĵ at q (the solver's row builder, its order).
  const VectorX& ddq = solver_.solve(data, q, v, tau, modes, ground, drift);
  detail::RowStorage& rows = *rows_storage_;
  const int m = rows.assemble(model_, data, contacts_, modes, ground);
  multipliers_.head(m) = solver_.row_multipliers();
  // ∂rnea/∂q, ∂rnea/∂v and M at a = q̈, then the rows' kinematic derivatives at (q, v, q̈) and the forces' torque.
  rnea_derivatives(model_, data, q, v, ddq);
  kinematics_->compute_motion(data, v, ddq);
  kinematics_->row_derivatives(data, contacts_, modes, ground, m, rows.contact.data(), rows.kind.data());
  kinematics_->torque_derivative(data, contacts_, modes, ground, solver_.forces(), m, rows.contact.data(),
                                 rows.kind.data(), multipliers_.data());
  assemble_right_hand_sides(data, drift);

  // The bordered matrix once (as in the forward solve), then its three right-hand sides.
  if (!bordered_->factor(data.rnea_partials.d_du, rows.jacobian, rows.force_jacobian, m, solver_.singular_tolerance()))
    throw SolverError("ConstrainedDynamicsDerivatives::compute: the bordered matrix of model '" + model_.name() +
                      "' is singular in the set [" + contacts_.describe(modes) + "]");
  bordered_->solve(acceleration_dq_, multipliers_dq_);
  bordered_->solve(acceleration_dv_, multipliers_dv_);
  bordered_->solve(acceleration_dtau_, multipliers_dtau_);
}

void ConstrainedDynamicsDerivatives::assemble_right_hand_sides(const Data& data, const DriftControl& drift) {
  // (K1), x = q: −∂rnea/∂q + ∂(Ĵᵀλ)/∂q over −∂(J q̈ + γ)/∂q − k_v ∂(J v)/∂q − k_p ∂C/∂q.
  const int m = solver_.rows();
  const DynamicsDerivatives& id = data.rnea_partials;
  const detail::ContactRowDerivatives& k = *kinematics_;
  acceleration_dq_ = k.torque_dq - id.d_dq;
  multipliers_dq_.topRows(m) = -k.acceleration_dq.topRows(m) - drift.velocity_gain * k.velocity_dq.topRows(m) -
                               drift.position_gain * k.position_dq.topRows(m);
  // x = v: −∂rnea/∂v − D over −∂(J q̈ + γ)/∂v − k_v J.
  acceleration_dv_ = -id.d_dv;
  acceleration_dv_.diagonal() -= model_.damping();
  multipliers_dv_.topRows(m) = -k.acceleration_dv.topRows(m) - drift.velocity_gain * rows_storage_->jacobian.topRows(m);
  // x = τ: I over 0.
  acceleration_dtau_.setIdentity();
  multipliers_dtau_.topRows(m).setZero();
}

}  // namespace heeltoe
