// The impulse-level Coulomb problem of an impact on the candidates' touching points, by projected block
// Gauss–Seidel on the Delassus operator, and the post-impact modes read from its solution.
#include "impact_fallback.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "heeltoe/algorithms/jacobian.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe::detail {

namespace {

// The staggered projection P of one point's impulse (n, t₁, t₂): Λ_n onto [0, ∞), then Λ_t onto the disk K Λ_n.
Vector3 project_impulse(const Vector3& impulse, double friction) {
  Vector3 p = impulse;
  p[0] = std::max(0.0, p[0]);
  const double radius = friction * p[0], size = p.tail<2>().norm();
  if (size > radius) p.tail<2>() *= size > 0.0 ? radius / size : 0.0;
  return p;
}

}  // namespace

CoulombImpact::CoulombImpact(const Model& model, const ContactSet& contacts) : contacts_(contacts) {
  int capacity = 0;
  for (int i = 0; i < contacts.size(); ++i)
    if (contacts[i].spatial() && contacts[i].kind == ContactKind::Point) ++capacity;
  const int nv = model.nv(), rows = 3 * std::max(capacity, 1);
  point_contact_.assign(capacity, -1);
  point_group_.assign(capacity, -1);
  point_friction_.assign(capacity, 0.0);
  point_basis_.assign(capacity, Matrix3::Identity());
  pushing_.reserve(capacity);
  step_.assign(capacity, 0.0);
  taken_.assign(contacts.size(), 0);
  jacobian_.setZero(rows, nv);
  minv_jacobian_t_.setZero(nv, rows);
  delassus_.setZero(rows, rows);
  free_velocity_.setZero(rows);
  impulse_.setZero(rows);
  velocity_.setZero(rows);
  point_jacobian_.setZero(3, nv);
}

bool CoulombImpact::collect_points(const Model& model, const Data& data, const std::vector<CandidateGroup>& groups,
                                   const Ground& ground, double gap) {
  std::fill(taken_.begin(), taken_.end(), 0);
  points_ = 0;
  // A point member is itself; an edge or a sole brings its corners. Each touching point once, with its group.
  const auto add = [&](int i, int group) {
    if (taken_[i]) return;
    taken_[i] = 1;
    const Contact& c = contacts_[i];
    const Vector3 p = data.body_placement[c.body].act_point(c.placement.translation);
    const GroundPlane& plane = ground.plane_under(p);
    if (plane.distance(p) > gap) return;
    const int k = points_++;
    point_contact_[k] = i;
    point_group_[k] = group;
    point_friction_[k] = ground.friction(p.x());
    point_basis_[k] = plane.basis;
    point_jacobian_from_kinematics(model, data, c.body, c.placement.translation, point_jacobian_);
    jacobian_.row(3 * k).noalias() = plane.normal().transpose() * point_jacobian_;
    jacobian_.row(3 * k + 1).noalias() = plane.tangent1().transpose() * point_jacobian_;
    jacobian_.row(3 * k + 2).noalias() = plane.tangent2().transpose() * point_jacobian_;
  };
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int member : groups[g].members) {
      const Contact& c = contacts_[member];
      if (!c.spatial()) return false;
      if (c.kind == ContactKind::Point) add(member, static_cast<int>(g));
      else
        for (int corner : c.corner_contacts) add(corner, static_cast<int>(g));
    }
  return true;
}

void CoulombImpact::iterate(const CoulombImpactOptions& options) {
  const int m = 3 * points_;
  auto w = delassus_.topLeftCorner(m, m);
  auto lambda = impulse_.head(m), u = velocity_.head(m);
  // Each block's step ρ_k = 1 / λ_max(W_kk): a contraction of the block's own projected iteration.
  for (int k = 0; k < points_; ++k) {
    const Matrix3 block = w.block<3, 3>(3 * k, 3 * k);
    const double largest = Eigen::SelfAdjointEigenSolver<Matrix3>(block, Eigen::EigenvaluesOnly).eigenvalues()[2];
    step_[k] = largest > 0.0 ? 1.0 / largest : 0.0;
  }
  lambda.setZero();
  const auto block_velocity = [&](int k) -> Vector3 {
    return free_velocity_.segment<3>(3 * k) + w.middleRows<3>(3 * k) * lambda;
  };
  // Sweeps: each block iterated to its own fixed point with the others held, then the residual of the whole.
  for (sweeps_ = 1; sweeps_ <= options.max_sweeps; ++sweeps_) {
    for (int k = 0; k < points_; ++k) {
      if (step_[k] == 0.0) continue;
      for (int inner = 0; inner < 50; ++inner) {
        const Vector3 old = lambda.segment<3>(3 * k);
        const Vector3 next = project_impulse(old - step_[k] * block_velocity(k), point_friction_[k]);
        lambda.segment<3>(3 * k) = next;
        if ((next - old).norm() <= 1e-3 * options.tolerance * step_[k]) break;
      }
    }
    u.noalias() = w * lambda;
    u += free_velocity_.head(m);
    residual_ = 0.0;
    for (int k = 0; k < points_; ++k) {
      if (step_[k] == 0.0) continue;
      const Vector3 lk = lambda.segment<3>(3 * k);
      const Vector3 fixed = project_impulse(lk - step_[k] * u.segment<3>(3 * k), point_friction_[k]);
      residual_ = std::max(residual_, (lk - fixed).norm() / step_[k]);
    }
    if (residual_ <= options.tolerance) return;
  }
  throw SolverError("ImpactMap::apply: the impulse-level Coulomb solve of " + std::to_string(points_) +
                    " contact points did not converge in " + std::to_string(options.max_sweeps) +
                    " sweeps (fixed-point residual " + std::to_string(residual_) + " m/s, tolerance " +
                    std::to_string(options.tolerance) + " m/s)");
}

bool CoulombImpact::solve(const Model& model, const Data& data, const Eigen::LLT<MatrixX>& mass_factor,
                          const VectorX& v_minus, const std::vector<CandidateGroup>& groups,
                          const std::vector<ContactState>& sticking_states, const Ground& ground,
                          const CoulombImpactOptions& options, VectorX& v_plus, ContactModes& modes) {
  if (!collect_points(model, data, groups, ground, options.gap)) return false;
  const int m = 3 * points_;
  // W = J M⁻¹ Jᵀ and the free velocities J v⁻.
  auto j = jacobian_.topRows(m);
  auto y = minv_jacobian_t_.leftCols(m);
  y = j.transpose();
  mass_factor.solveInPlace(y);
  delassus_.topLeftCorner(m, m).noalias() = j * y;
  free_velocity_.head(m).noalias() = j * v_minus;
  iterate(options);
  // v⁺ = v⁻ + M⁻¹ Jᵀ Λ, and the modes it shows.
  v_plus = v_minus;
  v_plus.noalias() += y * impulse_.head(m);
  read_modes(groups, sticking_states, options.slip, modes);
  return true;
}

void CoulombImpact::read_modes(const std::vector<CandidateGroup>& groups,
                               const std::vector<ContactState>& sticking_states, double slip, ContactModes& modes) {
  // A point pushes when its normal impulse is above 1e-9 of the largest (the rest is the iteration's round-off).
  double largest = 0.0;
  for (int k = 0; k < points_; ++k) largest = std::max(largest, impulse_[3 * k]);
  const double pushes = 1e-9 * largest;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (int member : groups[g].members) modes[member] = ContactState::off();
    pushing_.clear();
    for (int k = 0; k < points_; ++k)
      if (point_group_[k] == static_cast<int>(g) && impulse_[3 * k] > pushes) pushing_.push_back(k);
    if (pushing_.empty()) continue;
    // Which contact carries the pushing points: the point, the edge between two corners, or the sole.
    const int first = point_contact_[pushing_[0]], sole = contacts_[first].sole;
    int chosen = sole >= 0 && pushing_.size() > 1 ? sole : first;
    if (sole >= 0 && pushing_.size() == 2) {
      const int a = first, b = point_contact_[pushing_[1]];
      for (int e : contacts_[sole].edge_contacts) {
        const std::vector<int>& ends = contacts_[e].corner_contacts;
        if ((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)) chosen = e;
      }
    }
    // Sticking if no pushing point slips; else sliding along their mean slip velocity (one point's, an edge's
    // midpoint's; against the group's friction impulse where that mean vanishes).
    double fastest = 0.0;
    Vector3 friction = Vector3::Zero(), mean_slip = Vector3::Zero();
    for (int k : pushing_) {
      const Matrix3& basis = point_basis_[k];
      const Vector3 u = basis.col(0) * velocity_[3 * k + 1] + basis.col(1) * velocity_[3 * k + 2];
      fastest = std::max(fastest, u.norm());
      mean_slip += u / static_cast<double>(pushing_.size());
      friction += basis.col(0) * impulse_[3 * k + 1] + basis.col(1) * impulse_[3 * k + 2];
    }
    if (fastest <= slip) {
      modes[chosen] = sticking_states[chosen];
      continue;
    }
    const Vector3 direction = mean_slip.norm() > slip ? Vector3(mean_slip.normalized()) : Vector3(-friction.normalized());
    modes[chosen] = ContactState::sliding_along(direction);
  }
}

}  // namespace heeltoe::detail

namespace heeltoe::detail {

void CoulombImpact::fill_result(const Data& data, const ContactModes& modes, ImpactResult& result) const {
  result = ImpactResult();
  result.modes = modes;
  result.impulses.assign(contacts_.size(), ContactImpulse());
  result.velocity_residual = 0.0;
  // Each pushing point's impulse, in world axes, onto the contact that carries it: force, and moment about its origin.
  for (int k = 0; k < points_; ++k) {
    const int i = point_contact_[k], sole = contacts_[i].sole;
    int carrier = modes[i].active() ? i : -1;
    if (carrier < 0 && sole >= 0) {
      if (modes[sole].active()) carrier = sole;
      for (int e : contacts_[sole].edge_contacts)
        if (modes[e].active() && (contacts_[e].corner_contacts[0] == i || contacts_[e].corner_contacts[1] == i))
          carrier = e;
    }
    if (carrier < 0) continue;
    const Matrix3& basis = point_basis_[k];
    const Vector3 force = basis.col(2) * impulse_[3 * k] + basis.col(0) * impulse_[3 * k + 1] +
                          basis.col(1) * impulse_[3 * k + 2];
    const Contact& c = contacts_[i];
    const Contact& carrying = contacts_[carrier];
    const Vector3 point = data.body_placement[c.body].act_point(c.placement.translation);
    const Vector3 origin = data.body_placement[carrying.body].act_point(carrying.placement.translation);
    ContactImpulse& p = result.impulses[carrier];
    p.force += force;
    p.torque += (point - origin).cross(force);
    p.normal += impulse_[3 * k];
    p.tangential += force.x();
    // The kept rows' velocity: each carried point's normal velocity, and its slip where the carrier sticks.
    result.velocity_residual = std::max(result.velocity_residual, std::abs(velocity_[3 * k]));
    if (modes[carrier].mode == ContactMode::Sticking)
      result.velocity_residual = std::max(result.velocity_residual, velocity_.segment<2>(3 * k + 1).norm());
  }
}

}  // namespace heeltoe::detail
