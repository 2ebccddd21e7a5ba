// Plastic impact with release: enumerate the post-impact active sets, keep the admissible one (Eq. 20–24).
#include "heeltoe/contact/impact.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "complementarity.hpp"
#include "constraint_rows.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/algorithms/mass_matrix.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// A trial assignment's outcome.
struct Trial {
  ContactModes modes;
  VectorX v_plus;
  VectorX multipliers;
  detail::ConstraintRows rows;
  double kinetic_energy = 0.0;
  int rows_count = 0, sticking = 0;
};

}  // namespace

ImpactMap::ImpactMap(const Model& model, const ContactSet& contacts) : model_(model), contacts_(contacts) {}

const ImpactResult& ImpactMap::apply(Data& data, ConstVectorRef q, Eigen::Ref<VectorX> v, const ContactModes& before,
                                     const std::vector<int>& closing, const Ground& ground,
                                     const ImpactOptions& options) {
  const char* function = "ImpactMap::apply";
  check_vector(q, model_.nq(), "q", function);
  check_vector(v, model_.nv(), "v", function);
  contacts_.check(before, function);
  const int n = contacts_.size();
  std::vector<char> candidate(n, 0);
  for (int i = 0; i < n; ++i) candidate[i] = before[i].active();
  for (int i : closing) {
    if (i < 0 || i >= n) throw ArgumentError(std::string(function) + ": closing contact index " + std::to_string(i) +
                                             " is out of range (" + std::to_string(n) + " contacts)");
    candidate[i] = 1;
  }
  // A frictionless impact sees the same ground with K = 0 everywhere.
  std::vector<GroundRegion> regions = ground.regions();
  if (!options.friction)
    for (GroundRegion& r : regions) r.friction = 0.0;
  const Ground impact_ground(regions);

  // Joint-space terms at q: M, its factor, T(v⁻).
  const MatrixX mass = crba(model_, data, q);
  const Eigen::LLT<MatrixX> llt(mass);
  if (llt.info() != Eigen::Success) throw SolverError(std::string(function) + ": the mass matrix is not positive definite");
  const VectorX v_minus = v;
  const double energy_before = 0.5 * v_minus.dot(mass * v_minus);
  forward_kinematics(model_, data, q);
  const std::vector<detail::CandidateGroup> groups = detail::candidate_groups(
      contacts_, candidate, options.friction, true, detail::sticking_states(contacts_, data, ground, before));
  const std::vector<Matrix3> bases = detail::tangent_bases(contacts_, data, ground);

  // The candidates with their groups' members (a candidate sole brings its heel and toe), and the velocities of
  // every member after the jump, from the twists of forward_kinematics(q, v⁺).
  std::vector<char> members = candidate;
  for (const detail::CandidateGroup& g : groups)
    for (int member : g.members) members[member] = 1;
  auto kinematics_after = [&](const VectorX& vp) {
    forward_kinematics(model_, data, q, vp);
    std::vector<ContactKinematics> k(n);
    for (int i = 0; i < n; ++i)
      if (members[i]) k[i] = contact_kinematics(model_, data, contacts_[i], impact_ground);
    return k;
  };

  const double mass_total = model_.total_mass(), weight = mass_total * model_.gravity().norm();
  detail::ComplementarityTolerances tol;
  tol.force = tol.velocity = tol.acceleration = options.tolerance;
  tol.gap = std::numeric_limits<double>::infinity();   // every candidate touches the ground
  // One assignment: Eq. 23/24 by elimination, (J M⁻¹ Ĵᵀ) Λ = −J v⁻, v⁺ = v⁻ + M⁻¹ Ĵᵀ Λ; then the complementarity
  // conditions at impulse level on every member (forces in N s, motions after the jump) and T(v⁺) ≤ T(v⁻).
  std::vector<Trial> solved;   // per admissible assignment, in the enumeration's order
  // Eq. 23/24 for one assignment into t (false: its rows are singular).
  const auto solve = [&](Trial& t) {
    forward_kinematics(model_, data, q);
    t.rows = detail::constraint_rows(model_, data, contacts_, t.modes, impact_ground);
    const int m = t.rows.size();
    if (m > 0) {
      const MatrixX y = llt.solve(t.rows.force_jacobian.transpose());
      Eigen::FullPivLU<MatrixX> lu(t.rows.jacobian * y);
      lu.setThreshold(1e-10);
      if (lu.rank() < m) return false;
      t.multipliers = lu.solve(-(t.rows.jacobian * v_minus));
      t.v_plus = v_minus + y * t.multipliers;
    } else {
      t.multipliers.resize(0);
      t.v_plus = v_minus;
    }
    return true;
  };
  // The slip after the jump of the open spatial directions (resolve_slip_directions).
  const auto slip_after = [&](const ContactModes& modes, std::vector<Vector3>& w) {
    Trial t;
    t.modes = modes;
    if (!solve(t)) return false;
    forward_kinematics(model_, data, q, t.v_plus);
    for (int i = 0; i < n; ++i)
      if (members[i] && contacts_[i].spatial()) w[i] = detail::spatial_motion(data, contacts_[i], impact_ground, false).slip_vector;
    return true;
  };
  const auto evaluate = [&](detail::RankedAssignment& ranked) {
    if (options.friction && !detail::resolve_slip_directions(ranked.modes, contacts_, bases, slip_after)) return false;
    Trial t;
    t.modes = ranked.modes;
    if (!solve(t)) return false;
    t.kinetic_energy = 0.5 * t.v_plus.dot(mass * t.v_plus);
    if (t.kinetic_energy > energy_before + tol.force * std::max(1.0, energy_before)) return false;
    const std::vector<ContactForce> impulses = detail::contact_forces(contacts_, t.modes, t.rows, t.multipliers);
    const std::vector<ContactKinematics> k = kinematics_after(t.v_plus);
    for (int i = 0; i < n; ++i) {
      if (!members[i]) continue;
      const Contact& c = contacts_[i];
      if (c.spatial()) {
        detail::ContactMotion motion = detail::spatial_motion(data, c, impact_ground, false);
        if (!options.friction) motion.slip_vector.setZero();
        const Matrix3 rotation = contact_frame_rotation(c, data.body_placement[c.body], impact_ground);
        if (detail::spatial_complementarity_violation(c, t.modes[i], impulses[i], motion, rotation,
                                                      detail::held_partners(contacts_, i, t.modes), tol, weight,
                                                      mass_total) > 0.0)
          return false;
        if (t.modes[i].mode == ContactMode::Sticking) ++ranked.sticking;
        continue;
      }
      detail::ContactMotion motion;   // after the jump; rates zero at impulse level
      motion.slip = options.friction ? k[i].slip_velocity : 0.0;
      motion.normal = k[i].normal_velocity;
      motion.heel_normal = k[i].heel_normal_velocity;
      motion.toe_normal = k[i].toe_normal_velocity;
      const bool heel_held = c.kind == ContactKind::Sole ? t.modes[c.heel_contact].active()
                                                         : c.sole >= 0 && t.modes[c.sole].active();
      const bool toe_held = c.kind == ContactKind::Sole && t.modes[c.toe_contact].active();
      if (detail::complementarity_violation(c, t.modes[i], impulses[i], motion, heel_held, toe_held, tol, weight,
                                            mass_total) > 0.0)
        return false;
      if (t.modes[i].mode == ContactMode::Sticking) ++ranked.sticking;
    }
    t.rows_count = ranked.rows = t.rows.size();
    ranked.cost = t.kinetic_energy;   // the least kinetic energy after
    ranked.solution = static_cast<int>(solved.size());
    solved.push_back(std::move(t));
    return true;
  };
  int tried = 0;
  const std::vector<detail::RankedAssignment> ranked =
      detail::enumerate_assignments(contacts_.all_off(), groups, evaluate, tried);
  if (ranked.empty()) {
    std::string names;
    for (int i = 0; i < n; ++i)
      if (members[i]) names += (names.empty() ? "'" : ", '") + contacts_[i].name + "'";
    throw SolverError(std::string(function) + ": no admissible post-impact contact set among " +
                      std::to_string(tried) + " assignments of the candidates " + names + " (before: [" +
                      contacts_.describe(before) + "])");
  }
  Trial best = std::move(solved[ranked.front().solution]);

  // Frictionless: a kept contact slides the way it moves after the jump.
  if (!options.friction) {
    forward_kinematics(model_, data, q, best.v_plus);
    for (int i = 0; i < n; ++i) {
      if (best.modes[i].mode != ContactMode::Sliding) continue;
      if (contacts_[i].spatial()) {
        const Vector3 w = detail::spatial_motion(data, contacts_[i], ground, false).slip_vector;
        best.modes[i].slip = w.norm() > options.tolerance ? Vector3(w.normalized())
                             : before[i].mode == ContactMode::Sliding ? before[i].slip : Vector3::Zero();
        continue;
      }
      const double slip = contact_kinematics(model_, data, contacts_[i], ground).slip_velocity;
      int direction = before[i].mode == ContactMode::Sliding ? before[i].slip_direction : 1;
      if (std::abs(slip) > options.tolerance) direction = slip > 0.0 ? 1 : -1;
      best.modes[i].slip_direction = direction;
    }
  }

  // The result.
  v = best.v_plus;
  result_ = ImpactResult();
  result_.modes = best.modes;
  const std::vector<ContactForce> impulses = detail::contact_forces(contacts_, best.modes, best.rows,
                                                                    best.multipliers);
  result_.impulses.resize(n);
  for (int i = 0; i < n; ++i) {
    ContactImpulse& p = result_.impulses[i];
    p.normal = impulses[i].normal;
    p.tangential = impulses[i].tangential;
    p.moment = impulses[i].moment;
    p.heel = impulses[i].heel;
    p.toe = impulses[i].toe;
    p.force = impulses[i].force;
    p.torque = impulses[i].torque;
    if ((before[i].active() || candidate[i]) && !best.modes[i].active()) result_.released.push_back(i);
  }
  result_.kinetic_energy_before = energy_before;
  result_.kinetic_energy_after = best.kinetic_energy;
  result_.velocity_residual = best.rows.size() ? (best.rows.jacobian * best.v_plus).cwiseAbs().maxCoeff() : 0.0;
  result_.assignments_tried = tried;
  return result_;
}

}  // namespace heeltoe
