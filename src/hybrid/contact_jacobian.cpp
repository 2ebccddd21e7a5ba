// The Jacobian of the contact simulator's right-hand side in one mode, for CVODE's Newton iteration
// (IntegratorOptions::analytic_jacobian). With x = (q, v) and q̇ = v (fixed and planar bases),
//
//   ∂ẋ/∂x = [ 0                              I                              ]
//           [ ∂q̈/∂q + ∂q̈/∂τ ∂τ/∂q           ∂q̈/∂v + ∂q̈/∂τ ∂τ/∂v           ]
//
// ∂q̈/∂(q, v, τ) from the KKT derivatives of the mode (ConstrainedDynamicsDerivatives, joint damping and drift
// control included), ∂τ/∂(q, v) of the controller by central differences (the controllers give no derivatives: that
// part alone is differenced, 4 nv torque calls, step 1e-6), at the sensors committed at the last event.
#include <cmath>

#include "heeltoe/hybrid/contact_simulator.hpp"

namespace heeltoe {

void ContactSimulator::jacobian(double t, const double* x, double* out) {
  const int n = state_size();
  for (int i = 0; i < nv_; ++i) jacobian_q_[i] = x[i], jacobian_v_[i] = x[nv_ + i];
  Data& work = *jacobian_data_;
  // The controller's ∂τ/∂q and ∂τ/∂v by central differences, one coordinate at a time.
  constexpr double kStep = 1e-6;
  for (int j = 0; j < nv_; ++j)
    for (int which = 0; which < 2; ++which) {
      VectorX& x_j = which == 0 ? jacobian_q_ : jacobian_v_;
      const double saved = x_j[j];
      x_j[j] = saved + kStep;
      controller_.torque(t, jacobian_q_, jacobian_v_, sensors(), work, torque_step_);
      x_j[j] = saved - kStep;
      controller_.torque(t, jacobian_q_, jacobian_v_, sensors(), work, jacobian_tau_);
      x_j[j] = saved;
      (which == 0 ? torque_dq_ : torque_dv_).col(j) = (torque_step_ - jacobian_tau_) / (2.0 * kStep);
    }
  // The mode's KKT derivatives at τ = the controller's torque (the right-hand side's own solve).
  controller_.torque(t, jacobian_q_, jacobian_v_, sensors(), work, jacobian_tau_);
  derivatives_->compute(work, jacobian_q_, jacobian_v_, jacobian_tau_, modes_, ground_, options_.drift);
  // Column-major n × n: the q̇ rows (0 | I), then the q̈ rows.
  for (int k = 0; k < n * n; ++k) out[k] = 0.0;
  for (int j = 0; j < nv_; ++j) out[(nv_ + j) * n + j] = 1.0;
  for (int block = 0; block < 2; ++block) {
    acceleration_dx_.noalias() = derivatives_->acceleration_dtau() * (block == 0 ? torque_dq_ : torque_dv_);
    acceleration_dx_ += block == 0 ? derivatives_->acceleration_dq() : derivatives_->acceleration_dv();
    for (int j = 0; j < nv_; ++j)
      for (int i = 0; i < nv_; ++i) out[(block * nv_ + j) * n + nv_ + i] = acceleration_dx_(i, j);
  }
}

}  // namespace heeltoe
