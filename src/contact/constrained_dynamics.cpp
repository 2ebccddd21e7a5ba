// The bordered KKT system of seed 001 Eq. 13 / 17, solved by eliminating q̈ with the Cholesky factor of M.
#include "heeltoe/contact/constrained_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "heeltoe/algorithms/inverse_dynamics.hpp"
#include "heeltoe/algorithms/jacobian.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/algorithms/mass_matrix.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/core/error.hpp"
#include "constraint_rows.hpp"

namespace heeltoe {

HeelToeForces heel_toe_split(double normal, double moment, double heel, double toe) {
  // F_R + F_F = f_n, −(x_h F_R + x_t F_F) = n_y (Eq. 19 for x_h = −L/2, x_t = L/2).
  const double length = toe - heel;
  HeelToeForces f;
  f.toe = (-moment - heel * normal) / length;
  f.heel = (moment + toe * normal) / length;
  return f;
}

SoleFriction sole_friction(double heel_friction, double toe_friction, double heel, double toe) {
  // K_h F_R + K_t F_F with F_R = (n_y + x_t f_n) / L, F_F = −(n_y + x_h f_n) / L (Eq. 19 split).
  if (heel_friction == toe_friction) return {heel_friction, 0.0};
  const double length = toe - heel;
  return {(heel_friction * toe - toe_friction * heel) / length, (heel_friction - toe_friction) / length};
}

void apply_friction_bound(ContactForce& f, const ContactState& state, double a, double b) {
  // One ground: K and −s K λ_n as in Eq. 10–11; across grounds, the ends' bounds summed.
  const double bound = b == 0.0 ? a * f.normal : a * f.normal + b * f.moment;
  f.friction = b == 0.0 || f.normal == 0.0 ? a : bound / f.normal;   // so that friction_margin() = bound − |λ_t|
  if (state.mode == ContactMode::Sliding) f.tangential = -state.slip_direction * bound;
}

ConstrainedDynamics::ConstrainedDynamics(const Model& model, const ContactSet& contacts)
    : model_(model), contacts_(contacts), mass_factor_(model) {
  const int nv = model.nv();
  const int capacity = std::max(1, std::min<int>(kMaxActiveRows, contacts.max_rows()));
  for (int i = 0; i < contacts.size(); ++i)
    if (contacts[i].body < 1 || contacts[i].body >= model.nbodies())
      throw ArgumentError("ConstrainedDynamics: contact '" + contacts[i].name + "' is on body " +
                          std::to_string(contacts[i].body) + ", which model '" + model.name() + "' does not have");
  jacobian_.setZero(capacity, nv);
  force_jacobian_.setZero(capacity, nv);
  bias_.setZero(capacity);
  rhs_.setZero(capacity);
  position_.setZero(capacity);
  row_contact_.assign(capacity, -1);
  row_kind_.assign(capacity, RowKind::Normal);
  row_friction_.assign(capacity, 0.0);
  row_force_.assign(capacity, Vector3::Zero());
  row_torque_.assign(capacity, Vector3::Zero());
  factored_q_.setZero(model.nq());
  factored_mass_.setZero(nv, nv);
  minv_force_jacobian_.setZero(nv, capacity);
  free_acceleration_.setZero(nv);
  acceleration_.setZero(nv);
  contact_torque_.setZero(nv);
  damping_torque_.setZero(nv);
  generalized_force_.setZero(nv);
  point_jacobian_.setZero(3, nv);
  frame_jacobian_.setZero(6, nv);
  forces_.assign(contacts.size(), ContactForce());
  moment_friction_.assign(contacts.size(), 0.0);
  contact_last_coordinate_.resize(contacts.size());
  for (int i = 0; i < contacts.size(); ++i)
    contact_last_coordinate_[i] = model.v_index(contacts[i].body) + model.joint_nv(contacts[i].body) - 1;
  support_jacobian_.setZero(nv, capacity);
  support_force_jacobian_.setZero(nv, capacity);
  support_jacobian_transposed_.setZero(capacity, nv);
  column_path_.assign(capacity, -1);
  half_solved_force_.setZero(nv);
}

void ConstrainedDynamics::assemble_rows(const Data& data, ConstVectorRef v, const ContactModes& modes,
                                        const Ground& ground, const DriftControl& drift) {
  // The rows (the one row builder, constraint_rows.hpp), then c = −γ − k_v J q̇ − k_p C(q) (Baumgarte).
  rows_ = detail::assemble_constraint_rows(model_, data, v, true, contacts_, modes, ground,
                                           {jacobian_, force_jacobian_, bias_, position_, row_contact_.data(),
                                            row_kind_.data(), row_friction_.data(), row_force_.data(),
                                            row_torque_.data(), point_jacobian_, frame_jacobian_});
  for (int r = 0; r < rows_; ++r)
    rhs_[r] = -bias_[r] - drift.velocity_gain * jacobian_.row(r).dot(v) - drift.position_gain * position_[r];
}

const VectorX& ConstrainedDynamics::solve(Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                                          const ContactModes& modes, const Ground& ground,
                                          const DriftControl& drift) {
  return solve_with(false, data, q, v, tau, modes, ground, drift);
}

const VectorX& ConstrainedDynamics::solve_from_kinematics(Data& data, ConstVectorRef q, ConstVectorRef v,
                                                          ConstVectorRef tau, const ContactModes& modes,
                                                          const Ground& ground, const DriftControl& drift) {
  return solve_with(true, data, q, v, tau, modes, ground, drift);
}

const VectorX& ConstrainedDynamics::solve_with(bool placements_given, Data& data, ConstVectorRef q, ConstVectorRef v,
                                               ConstVectorRef tau, const ContactModes& modes, const Ground& ground,
                                               const DriftControl& drift) {
  const int nv = model_.nv();
  check_vector(q, model_.nq(), "q", "ConstrainedDynamics::solve");
  check_vector(v, nv, "v", "ConstrainedDynamics::solve");
  check_vector(tau, nv, "tau", "ConstrainedDynamics::solve");
  contacts_.check(modes, "ConstrainedDynamics::solve");

  // Joint-space terms: M (CRBA) and its Cholesky factor, h = C q̇ + g (RNEA at q̈ = 0 on the placements; it leaves
  // the twists), D q̇. M depends on q alone: at the q of the last factor, bit for bit (a difference Jacobian's
  // velocity columns, trial modes at one state), only the placements are computed again (unless given).
  if (factored_ && std::memcmp(q.data(), factored_q_.data(), sizeof(double) * factored_q_.size()) == 0) {
    if (!placements_given) forward_kinematics(model_, data, q);
    data.mass_matrix = factored_mass_;
  } else {
    factored_ = false;
    if (placements_given) crba_from_kinematics(model_, data);
    else crba(model_, data, q);
    if (!mass_factor_.compute(data.mass_matrix))
      throw SolverError("ConstrainedDynamics::solve: the mass matrix of model '" + model_.name() +
                        "' is not positive definite (a body without inertia on a free coordinate?)");
    factored_q_ = q;
    factored_mass_ = data.mass_matrix;
    factored_ = true;
  }
  nonlinear_effects_from_kinematics(model_, data, v);
  damping_torque_ = model_.damping().cwiseProduct(v);
  generalized_force_ = tau - data.nonlinear - damping_torque_;

  // Constraint rows of the active contacts, then q̈ and λ: unconstrained, or by the Schur complement of M in Eq. 17.
  assemble_rows(data, v, modes, ground, drift);
  const int m = rows_;
  bool spatial = false;
  for (int r = 0; r < m; ++r) spatial = spatial || contacts_[row_contact_[r]].spatial();
  if (m == 0) {
    acceleration_ = generalized_force_;
    mass_factor_.solve_in_place(acceleration_);
    contact_torque_.setZero();
    pivot_ratio_ = 1.0;
  } else {
    if (spatial) eliminate_on_support_paths(modes);
    else eliminate_dense(modes);
    contact_torque_.noalias() = force_jacobian_.topRows(m).transpose() * multipliers_;
  }

  // Per-contact forces from the multipliers.
  detail::fill_contact_forces(contacts_, modes, m, row_contact_.data(), row_kind_.data(), row_friction_.data(),
                              row_force_.data(), row_torque_.data(), multipliers_.data(), forces_, moment_friction_);
  return acceleration_;
}

void ConstrainedDynamics::eliminate_dense(const ContactModes& modes) {
  // A λ = c − J M⁻¹ f with A = J M⁻¹ Ĵᵀ, then q̈ = M⁻¹ f + M⁻¹ Ĵᵀ λ, with the dense columns Y = M⁻¹ Ĵᵀ.
  const int m = rows_;
  free_acceleration_ = generalized_force_;
  mass_factor_.solve_in_place(free_acceleration_);
  auto y = minv_force_jacobian_.leftCols(m);
  y = force_jacobian_.topRows(m).transpose();
  mass_factor_.solve_in_place(y);
  operator_.resize(m, m);
  operator_.noalias() = jacobian_.topRows(m).lazyProduct(y);
  reduced_rhs_.resize(m);
  reduced_rhs_.noalias() = jacobian_.topRows(m) * free_acceleration_;
  reduced_rhs_ = rhs_.head(m) - reduced_rhs_;
  solve_multipliers(modes);
  acceleration_ = free_acceleration_;
  acceleration_.noalias() += y * multipliers_;
}

void ConstrainedDynamics::eliminate_on_support_paths(const ContactModes& modes) {
  // M = Lᵀ L: A = Uᵀ W and J M⁻¹ f = Uᵀ z with U = L⁻ᵀ Jᵀ, W = L⁻ᵀ Ĵᵀ, z = L⁻ᵀ f (RBDA §6.5, Table 6.4).
  const std::vector<int>& parent = mass_factor_.parents();
  const RowMatrixX& factor = mass_factor_.factor();
  const int m = rows_;
  half_solved_force_ = generalized_force_;
  solve_with_factor_transpose(parent, factor, half_solved_force_.data());
  // U, W and Uᵀ hold nonzeros on the paths they were last filled on only: those entries are cleared first.
  for (int r = 0; r < static_cast<int>(column_path_.size()); ++r) {
    for (int i = column_path_[r]; i >= 0; i = parent[i])
      support_jacobian_(i, r) = support_force_jacobian_(i, r) = support_jacobian_transposed_(r, i) = 0.0;
    column_path_[r] = -1;
  }
  // U and W column by column on each row's path (W_r = U_r where Ĵ_r = J_r: every row but a sliding normal or
  // moment), and Uᵀ's row r, whose columns are then contiguous over the rows.
  for (int r = 0; r < m; ++r) {
    const int last = contact_last_coordinate_[row_contact_[r]];
    column_path_[r] = last;
    bool same = true;
    for (int i = last; i >= 0; i = parent[i]) {
      support_jacobian_(i, r) = jacobian_(r, i);
      support_force_jacobian_(i, r) = force_jacobian_(r, i);
      same = same && jacobian_(r, i) == force_jacobian_(r, i);
    }
    solve_with_factor_transpose_on_path(parent, factor, last, support_jacobian_.col(r).data());
    if (same) {
      for (int i = last; i >= 0; i = parent[i]) support_force_jacobian_(i, r) = support_jacobian_(i, r);
    } else {
      solve_with_factor_transpose_on_path(parent, factor, last, support_force_jacobian_.col(r).data());
    }
    for (int i = last; i >= 0; i = parent[i]) support_jacobian_transposed_(r, i) = support_jacobian_(i, r);
  }
  // c_r − U_rᵀ z, and A's columns A_c = Σ_i W_ic (U_i·)ᵀ, both summed over a row's path (U_r, W_c are zero
  // elsewhere).
  reduced_rhs_.resize(m);
  for (int r = 0; r < m; ++r) {
    double reduced = rhs_[r];
    for (int i = contact_last_coordinate_[row_contact_[r]]; i >= 0; i = parent[i])
      reduced -= support_jacobian_(i, r) * half_solved_force_[i];
    reduced_rhs_[r] = reduced;
  }
  const auto ut = support_jacobian_transposed_.topRows(m);
  operator_.setZero(m, m);
  for (int c = 0; c < m; ++c)
    for (int i = contact_last_coordinate_[row_contact_[c]]; i >= 0; i = parent[i])
      operator_.col(c) += support_force_jacobian_(i, c) * ut.col(i);
  solve_multipliers(modes);
  // q̈ = L⁻¹ (z + W λ), W λ on the rows' paths.
  acceleration_ = half_solved_force_;
  for (int c = 0; c < m; ++c)
    for (int i = contact_last_coordinate_[row_contact_[c]]; i >= 0; i = parent[i])
      acceleration_[i] += support_force_jacobian_(i, c) * multipliers_[c];
  solve_with_factor(parent, factor, acceleration_.data());
}

void ConstrainedDynamics::solve_multipliers(const ContactModes& modes) {
  // Full-pivoting LU of A; a pivot below the tolerance (or a non-finite λ) means the rows are singular.
  const int m = rows_;
  lu_.setThreshold(singular_tolerance_);
  lu_.compute(operator_);
  const double largest = lu_.maxPivot();
  double smallest = largest;
  for (int k = 0; k < m; ++k) smallest = std::min(smallest, std::abs(lu_.matrixLU()(k, k)));
  pivot_ratio_ = largest > 0.0 ? smallest / largest : 0.0;
  if (lu_.rank() < m || !(largest > 0.0)) throw_singular(modes);
  multipliers_.resize(m);
  multipliers_ = lu_.solve(reduced_rhs_);
  if (!multipliers_.allFinite()) throw_singular(modes);
}

void ConstrainedDynamics::throw_singular(const ContactModes& modes) const {
  // Rows that take part in a dependency: the support of the left null space of A (error path: may allocate).
  const int m = rows_;
  const std::string names =
      detail::dependent_contacts(operator_.topLeftCorner(m, m), row_contact_, contacts_, singular_tolerance_);
  throw SolverError("ConstrainedDynamics::solve: the " + std::to_string(m) +
                    " active constraint rows are singular (rank " + std::to_string(lu_.rank()) +
                    "): redundant or conflicting contacts " + names + " in the set [" + contacts_.describe(modes) +
                    "]");
}

}  // namespace heeltoe
