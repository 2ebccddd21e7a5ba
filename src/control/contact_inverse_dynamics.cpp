// Contact-consistent inverse dynamics on a floating base (control/contact_inverse_dynamics.hpp).
#include "heeltoe/control/contact_inverse_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

ContactInverseDynamics::ContactInverseDynamics(const Model& model, const ContactSet& contacts,
                                               const DriftControl& drift, double moment_length)
    : model_(model),
      drift_(drift),
      moment_length_(moment_length),
      rows_solver_(model, contacts),
      load_weight_(static_cast<std::size_t>(contacts.size()), 1.0),
      zero_torque_(VectorX::Zero(model.nv())),
      acceleration_(VectorX::Zero(model.nv())),
      torque_(VectorX::Zero(model.nv())),
      scratch_(VectorX::Zero(model.nv())),
      base_force_(VectorX::Zero(model.nv())) {
  stack_ = MatrixX::Zero(contacts.max_rows() + 6, model.nv());
  correction_ = VectorX::Zero(model.nv());
  on_path_.assign(static_cast<std::size_t>(model.nv()), 0);
  if (!(moment_length > 0.0) || !std::isfinite(moment_length))
    throw ArgumentError("ContactInverseDynamics: moment_length must be positive and finite (m)");
  if (model.njoints() < 1 || model.joint_type(1) != JointType::Floating || model.v_index(1) != 0)
    throw ArgumentError("ContactInverseDynamics: model '" + model.name() +
                        "' has no 3-D floating base as its first joint");
}

void ContactInverseDynamics::set_load_weight(int contact, double weight) {
  if (contact < 0 || contact >= static_cast<int>(load_weight_.size()))
    throw ArgumentError("ContactInverseDynamics::set_load_weight: contact index " + std::to_string(contact) +
                        " is not in the contact set (" + std::to_string(load_weight_.size()) + " contacts)");
  if (!std::isfinite(weight))
    throw ArgumentError("ContactInverseDynamics::set_load_weight: the weight of contact " + std::to_string(contact) +
                        " is not finite");
  load_weight_[static_cast<std::size_t>(contact)] = weight;
}

void ContactInverseDynamics::set_wrench_limits(const SoleWrenchLimits& limits) {
  if (!(limits.cop_margin >= 0.0) || !std::isfinite(limits.cop_margin))
    throw ArgumentError("ContactInverseDynamics::set_wrench_limits: cop_margin must be non-negative and finite (m)");
  if (!(limits.friction_scale > 0.0 && limits.friction_scale <= 1.0))
    throw ArgumentError("ContactInverseDynamics::set_wrench_limits: friction_scale must be in (0, 1]");
  if (!(limits.min_load_share >= 0.0 && limits.min_load_share < 1.0))
    throw ArgumentError("ContactInverseDynamics::set_wrench_limits: min_load_share must be in [0, 1)");
  limits_ = limits;
}

bool ContactInverseDynamics::limit_wrenches(const Data& data, const Ground& ground, double mean_normal) {
  const ContactSet& contacts = rows_solver_.contacts();
  bool moved = false;
  // A fully loaded sole presses with at least its share of the active contacts' mean normal force.
  const double floor = limits_.min_load_share * std::max(mean_normal, 0.0);
  for (int r0 = 0, r1 = 0; r0 < rows_; r0 = r1) {
    const int index = rows_solver_.row_contact(r0);
    for (r1 = r0; r1 < rows_ && rows_solver_.row_contact(r1) == index; ++r1) {
    }
    const Contact& c = contacts[index];
    if (c.kind != ContactKind::Sole || !c.spatial() || r1 - r0 != 6) continue;   // sticking spatial soles only
    // The sole's wrench at its origin from its rows' multipliers (the rows' directions: spatial_rows.cpp).
    const Transform& body = data.body_placement[c.body];
    const Vector3 origin = body.act_point(c.placement.translation);
    const GroundPlane& plane = ground.plane_under(origin);
    const Vector3 n = plane.normal(), t1 = plane.tangent1(), t2 = plane.tangent2();
    const auto direction = [&](RowKind kind) {
      switch (kind) {
        case RowKind::Normal: case RowKind::Yaw: return n;
        case RowKind::Tangential: case RowKind::Roll: return t1;
        default: return t2;
      }
    };
    const auto is_force = [](RowKind kind) {
      return kind == RowKind::Normal || kind == RowKind::Tangential || kind == RowKind::Tangential2;
    };
    Vector3 force = Vector3::Zero(), torque = Vector3::Zero();
    for (int r = r0; r < r1; ++r)
      (is_force(rows_solver_.row_kind(r)) ? force : torque) += multipliers_[r] * direction(rows_solver_.row_kind(r));
    const double min_normal = load_weight_[static_cast<std::size_t>(index)] == 1.0 ? floor : -INFINITY;
    if (!clamp_sole_wrench(c, body.rotation * c.placement.rotation, ground.friction(origin.x()), limits_, min_normal,
                           force, torque))
      continue;
    for (int r = r0; r < r1; ++r)
      multipliers_[r] = (is_force(rows_solver_.row_kind(r)) ? force : torque).dot(direction(rows_solver_.row_kind(r)));
    moved = true;
  }
  return moved;
}

void ContactInverseDynamics::balance_base(const Data& data) {
  // δ = Sᵀ (S Sᵀ)⁻¹ [0; e], S = [J; M_b], e = J_bᵀ λ − (M_b q̈ + h_b + D_b q̇): the least-norm change of q̈ that
  // keeps J q̈ and makes the base's rows balance λ.
  const int m = rows_, k = m + 6;
  const auto jacobian = rows_solver_.row_jacobian();
  stack_.topRows(m) = jacobian;
  stack_.middleRows(m, 6) = data.mass_matrix.topRows<6>();
  // Only the base and the joints that support an active contact move: a limb off the ground (a toe in the air, the
  // torso, the swing leg) keeps its asked acceleration.
  std::fill(on_path_.begin(), on_path_.end(), 0);
  for (int r = 0; r < m; ++r) {
    if (r > 0 && rows_solver_.row_contact(r) == rows_solver_.row_contact(r - 1)) continue;   // one walk per contact
    for (int j = rows_solver_.contacts()[rows_solver_.row_contact(r)].body; j > 0; j = model_.parent(j))
      for (int col = model_.v_index(j); col < model_.v_index(j) + model_.joint_nv(j); ++col) on_path_[col] = 1;
  }
  for (int col = 0; col < model_.nv(); ++col)
    if (!on_path_[col]) stack_.col(col).head(k).setZero();
  stack_gram_.resize(k, k);
  stack_gram_.noalias() = stack_.topRows(k) * stack_.topRows(k).transpose();
  stack_gram_.diagonal().array() += 1e-15 * stack_gram_.trace() / k;
  stack_rhs_.setZero(k);
  stack_rhs_.tail<6>().noalias() = jacobian.leftCols<6>().transpose() * multipliers_.head(m);
  stack_rhs_.tail<6>() -= base_force_.head<6>();
  stack_factor_.compute(stack_gram_);
  stack_factor_.solveInPlace(stack_rhs_);
  correction_.noalias() = stack_.topRows(k).transpose() * stack_rhs_;
  acceleration_ += correction_;
  base_force_.noalias() += data.mass_matrix * correction_;
}

void ContactInverseDynamics::least_norm_split(bool loaded_only, const Vector6& base_need) {
  // λ = D J_b (J_bᵀ D J_b + μ I)⁻¹ f_b, D = diag(1 on force rows, ρ² on moment rows), zero on the rows of unloading
  // contacts when only the loaded ones carry the base (the other rows' λ are then zero).
  const int m = rows_;
  const auto jacobian = rows_solver_.row_jacobian();
  row_weight_.resize(m);
  for (int r = 0; r < m; ++r) {
    const RowKind kind = rows_solver_.row_kind(r);
    const bool force = kind == RowKind::Normal || kind == RowKind::Tangential || kind == RowKind::Tangential2;
    const bool unloading = load_weight_[static_cast<std::size_t>(rows_solver_.row_contact(r))] != 1.0;
    row_weight_[r] = loaded_only && unloading ? 0.0 : (force ? 1.0 : moment_length_ * moment_length_);
  }
  weighted_base_.resize(m, 6);
  weighted_base_.noalias() = row_weight_.asDiagonal() * jacobian.leftCols<6>();
  Matrix6 base_gram = jacobian.leftCols<6>().transpose() * weighted_base_;
  base_gram.diagonal().array() += 1e-15 * base_gram.trace() / 6.0;
  base_factor_.compute(base_gram);
  const Vector6 weights = base_factor_.solve(base_need);
  multipliers_.head(m).noalias() = weighted_base_ * weights;
}

const VectorX& ContactInverseDynamics::torque(Data& data, ConstVectorRef q, ConstVectorRef v,
                                              ConstVectorRef desired, const ContactModes& modes,
                                              const Ground& ground) {
  check_vector(desired, model_.nv(), "desired_acceleration", "ContactInverseDynamics::torque");
  // The rows J, γ and the joint-space terms M, h at (q, v): one KKT solve at τ = 0 (its q̈ is not used).
  rows_solver_.solve(data, q, v, zero_torque_, modes, ground);
  const int m = rows_ = rows_solver_.rows();
  const auto jacobian = rows_solver_.row_jacobian();
  // Unloading contacts (load weight ≠ 1) beside fully loaded ones: w is their smallest weight.
  double unloading = 1.0;
  bool loaded = false;
  for (int r = 0; r < m; ++r) {
    const double w = load_weight_[static_cast<std::size_t>(rows_solver_.row_contact(r))];
    if (w != 1.0) unloading = std::min(unloading, w);
    loaded = loaded || w == 1.0;
  }
  const bool blending = unloading != 1.0 && loaded;
  const auto unloading_row = [&](int r) {
    return blending && load_weight_[static_cast<std::size_t>(rows_solver_.row_contact(r))] != 1.0;
  };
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
  // The wrenches that carry the base: the least weighted norm split over all active contacts; when some contacts
  // are unloading (load weight w ≠ 1), each of them carries a normal force w N / n at its frame origin (N: the
  // split's total normal force, n: the active contacts) and the fully loaded contacts the rest, by the same split.
  multipliers_.setZero(m);
  clamped_ = false;
  if (m > 0) {
    const Vector6 base_need = base_force_.head<6>();
    least_norm_split(false, base_need);
    double total_normal = 0.0;
    int contacts = 0;
    for (int r = 0; r < m; ++r) {
      if (rows_solver_.row_kind(r) == RowKind::Normal) total_normal += multipliers_[r];
      if (r == 0 || rows_solver_.row_contact(r - 1) != rows_solver_.row_contact(r)) ++contacts;
    }
    if (blending) {
      unloading_multipliers_.setZero(m);
      for (int r = 0; r < m; ++r)
        if (rows_solver_.row_kind(r) == RowKind::Normal && unloading_row(r))
          unloading_multipliers_[r] = unloading * total_normal / contacts;
      least_norm_split(true, base_need - jacobian.leftCols<6>().transpose() * unloading_multipliers_.head(m));
      multipliers_.head(m) += unloading_multipliers_.head(m);
    }
    // Each sole's wrench into its admissible set; the base then balances the clamped wrenches.
    clamped_ = limits_.active && limit_wrenches(data, ground, total_normal / contacts);
    if (clamped_) balance_base(data);
    base_force_.noalias() -= jacobian.transpose() * multipliers_;
  }
  // The joints carry the rest; the base gets nothing.
  torque_ = base_force_;
  torque_.head<6>().setZero();
  return torque_;
}

}  // namespace heeltoe
