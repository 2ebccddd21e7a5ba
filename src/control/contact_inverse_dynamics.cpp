// Contact-consistent inverse dynamics on a floating base (control/contact_inverse_dynamics.hpp).
#include "heeltoe/control/contact_inverse_dynamics.hpp"

#include <cmath>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

ContactInverseDynamics::ContactInverseDynamics(const Model& model, const ContactSet& contacts,
                                               const DriftControl& drift, double moment_length)
    : model_(model),
      drift_(drift),
      moment_length_(moment_length),
      rows_solver_(model, contacts),
      zero_torque_(VectorX::Zero(model.nv())),
      acceleration_(VectorX::Zero(model.nv())),
      torque_(VectorX::Zero(model.nv())),
      scratch_(VectorX::Zero(model.nv())),
      base_force_(VectorX::Zero(model.nv())) {
  if (!(moment_length > 0.0) || !std::isfinite(moment_length))
    throw ArgumentError("ContactInverseDynamics: moment_length must be positive and finite (m)");
  if (model.njoints() < 1 || model.joint_type(1) != JointType::Floating || model.v_index(1) != 0)
    throw ArgumentError("ContactInverseDynamics: model '" + model.name() +
                        "' has no 3-D floating base as its first joint");
}

const VectorX& ContactInverseDynamics::torque(Data& data, ConstVectorRef q, ConstVectorRef v,
                                              ConstVectorRef desired, const ContactModes& modes,
                                              const Ground& ground) {
  check_vector(desired, model_.nv(), "desired_acceleration", "ContactInverseDynamics::torque");
  // The rows J, γ and the joint-space terms M, h at (q, v): one KKT solve at τ = 0 (its q̈ is not used).
  rows_solver_.solve(data, q, v, zero_torque_, modes, ground);
  const int m = rows_ = rows_solver_.rows();
  const auto jacobian = rows_solver_.row_jacobian();
  // The nearest q̈ that keeps the contacts: q̈_d − Jᵀ (J Jᵀ)⁻¹ (J q̈_d + γ + k_v J v).
  acceleration_ = desired;
  if (m > 0) {
    residual_.resize(m);
    scratch_ = desired + drift_.velocity_gain * v;
    residual_.noalias() = jacobian * scratch_;
    residual_ += rows_solver_.row_bias();
    gram_.resize(m, m);
    gram_.noalias() = jacobian * jacobian.transpose();
    gram_factor_.compute(gram_);
    gram_factor_.solveInPlace(residual_);
    acceleration_.noalias() -= jacobian.transpose() * residual_;
  }
  // The generalised force the motion needs, M q̈ + h + D q̇.
  base_force_.noalias() = data.mass_matrix * acceleration_;
  base_force_ += data.nonlinear + rows_solver_.damping_torque();
  // The wrenches that carry the base at the least weighted norm Σ f² + Σ (n / ρ)²: λ = D J_b (J_bᵀ D J_b + μ I)⁻¹ f_b,
  // D = diag(1 on force rows, ρ² on moment rows).
  multipliers_.setZero(m);
  if (m > 0) {
    row_weight_.resize(m);
    for (int r = 0; r < m; ++r) {
      const RowKind kind = rows_solver_.row_kind(r);
      const bool force = kind == RowKind::Normal || kind == RowKind::Tangential || kind == RowKind::Tangential2;
      row_weight_[r] = force ? 1.0 : moment_length_ * moment_length_;
    }
    weighted_base_.resize(m, 6);
    weighted_base_.noalias() = row_weight_.asDiagonal() * jacobian.leftCols<6>();
    Matrix6 base_gram = jacobian.leftCols<6>().transpose() * weighted_base_;
    base_gram.diagonal().array() += 1e-15 * base_gram.trace() / 6.0;
    base_factor_.compute(base_gram);
    const Vector6 weights = base_factor_.solve(Vector6(base_force_.head<6>()));
    multipliers_.noalias() = weighted_base_ * weights;
    base_force_.noalias() -= jacobian.transpose() * multipliers_;
  }
  // The joints carry the rest; the base gets nothing.
  torque_ = base_force_;
  torque_.head<6>().setZero();
  return torque_;
}

}  // namespace heeltoe
