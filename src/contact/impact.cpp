// Plastic impact with release: enumerate the post-impact active sets, keep the admissible one (Eq. 20–24).
#include "heeltoe/contact/impact.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "complementarity.hpp"
#include "constraint_rows.hpp"
#include "impact_fallback.hpp"
#include "row_storage.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/algorithms/mass_matrix.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace detail {

// The workspaces of one impact, sized once (no allocation per trial assignment): M and its factor, one trial's rows
// and Schur system (Eq. 23/24 by elimination), v⁺, the impulses and the members' kinematics after the jump, and the
// admissible solutions kept for the ranking (grown only past the most ever needed).
class ImpactWorkspace {
 public:
  ImpactWorkspace(const Model& model, const ContactSet& contacts)
      : rows(model, contacts),
        llt(model.nv()),
        minv_force_jacobian(model.nv(), RowStorage::capacity_for(contacts)),
        fallback(model, contacts) {
    const int nv = model.nv(), n = contacts.size();
    mass.setZero(nv, nv);
    v_minus.setZero(nv);
    v_plus.setZero(nv);
    v_fallback.setZero(nv);
    mass_times_v.setZero(nv);
    impulses.assign(n, ContactForce());
    moment_friction.assign(n, 0.0);
    kinematics.assign(n, ContactKinematics());
  }

  // Eq. 23/24 for `modes` at the placements of q in data: (J M⁻¹ Ĵᵀ) Λ = −J v⁻, v⁺ = v⁻ + M⁻¹ Ĵᵀ Λ into v_plus and
  // multipliers (false: the rows are singular).
  bool solve(const Model& model, const Data& data, const ContactSet& contacts, const ContactModes& modes,
             const Ground& ground) {
    m = rows.assemble(model, data, contacts, modes, ground);
    if (m == 0) {
      multipliers.resize(0);
      v_plus = v_minus;
      return true;
    }
    auto y = minv_force_jacobian.leftCols(m);
    y = llt.solve(rows.force_jacobian.topRows(m).transpose());
    schur.resize(m, m);
    schur.noalias() = rows.jacobian.topRows(m) * y;
    lu.compute(schur);
    lu.setThreshold(1e-10);
    if (lu.rank() < m) return false;
    rhs.resize(m);
    rhs.noalias() = rows.jacobian.topRows(m) * v_minus;
    rhs = -rhs;
    multipliers = lu.solve(rhs);
    v_plus.noalias() = y * multipliers;
    v_plus += v_minus;
    return true;
  }

  double kinetic_energy(const VectorX& v) {
    mass_times_v.noalias() = mass * v;
    return 0.5 * v.dot(mass_times_v);
  }

  // Keeps the current solution (v⁺, Λ, T) as admissible solution `index`.
  void keep(int index, double energy) {
    if (index == static_cast<int>(kept_velocity.size())) {
      kept_velocity.emplace_back(v_plus.size());
      kept_multipliers.emplace_back();
      kept_energy.push_back(0.0);
    }
    kept_velocity[index] = v_plus;
    kept_multipliers[index] = multipliers;
    kept_energy[index] = energy;
  }

  RowStorage rows;
  int m = 0;
  MatrixX mass;                                        // M(q) (nv × nv)
  Eigen::LLT<MatrixX> llt;                             // its factor
  MatrixX minv_force_jacobian;                         // M⁻¹ Ĵᵀ (nv × capacity)
  ConstrainedDynamics::RowMatrix schur;                // J M⁻¹ Ĵᵀ (m × m)
  Eigen::FullPivLU<ConstrainedDynamics::RowMatrix> lu;
  ConstrainedDynamics::RowVector rhs, multipliers;     // −J v⁻, Λ (m)
  VectorX v_minus, v_plus, mass_times_v;               // (nv)
  std::vector<ContactForce> impulses;                  // per contact
  std::vector<double> moment_friction;                 // per contact (scratch)
  std::vector<ContactKinematics> kinematics;           // per contact, after the jump
  std::vector<VectorX> kept_velocity;                  // per admissible solution: v⁺ (nv)
  std::vector<ConstrainedDynamics::RowVector> kept_multipliers;   // … its Λ
  std::vector<double> kept_energy;                     // … its T(v⁺)
  ContactMotion motion;                                // one member's motion after the jump (scratch)
  std::vector<char> held;                              // its held partners (scratch)
  SlipScratch slip;                                    // resolve_slip_directions' scratch
  CoulombImpact fallback;                              // the direct Coulomb solve where no assignment is admissible
  VectorX v_fallback;                                  // its v⁺ (nv)
};

}  // namespace detail

ImpactMap::ImpactMap(const Model& model, const ContactSet& contacts)
    : model_(model), contacts_(contacts), workspace_(std::make_unique<detail::ImpactWorkspace>(model, contacts)) {}

ImpactMap::~ImpactMap() = default;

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
  detail::ImpactWorkspace& w = *workspace_;
  w.mass = crba(model_, data, q);
  w.llt.compute(w.mass);
  if (w.llt.info() != Eigen::Success)
    throw SolverError(std::string(function) + ": the mass matrix is not positive definite");
  w.v_minus = v;
  const VectorX& v_minus = w.v_minus;
  const double energy_before = w.kinetic_energy(v_minus);
  forward_kinematics(model_, data, q);
  const std::vector<ContactState> sticking = detail::sticking_states(contacts_, data, ground, before);
  const std::vector<detail::CandidateGroup> groups =
      detail::candidate_groups(contacts_, candidate, options.friction, true, sticking);
  const std::vector<Matrix3> bases = detail::tangent_bases(contacts_, data, ground);

  // The candidates with their groups' members (a candidate sole brings its heel and toe), and the velocities of
  // every member after the jump, from the twists of forward_kinematics(q, v⁺).
  std::vector<char> members = candidate;
  for (const detail::CandidateGroup& g : groups)
    for (int member : g.members) members[member] = 1;
  auto kinematics_after = [&](const VectorX& vp) {
    forward_kinematics(model_, data, q, vp);
    for (int i = 0; i < n; ++i)
      if (members[i]) w.kinematics[i] = contact_kinematics(model_, data, contacts_[i], impact_ground);
  };

  const double mass_total = model_.total_mass(), weight = mass_total * model_.gravity().norm();
  detail::ComplementarityTolerances tol;
  tol.force = tol.velocity = tol.acceleration = options.tolerance;
  tol.gap = std::numeric_limits<double>::infinity();   // every candidate touches the ground
  // One assignment: Eq. 23/24 by elimination, (J M⁻¹ Ĵᵀ) Λ = −J v⁻, v⁺ = v⁻ + M⁻¹ Ĵᵀ Λ; then the complementarity
  // conditions at impulse level on every member (forces in N s, motions after the jump) and T(v⁺) ≤ T(v⁻).
  int solved = 0;   // admissible assignments kept in the workspace, in the enumeration's order
  // Eq. 23/24 for one assignment into the workspace (false: its rows are singular).
  const auto solve = [&](const ContactModes& modes) {
    forward_kinematics(model_, data, q);
    return w.solve(model_, data, contacts_, modes, impact_ground);
  };
  // The slip after the jump of the open spatial directions (resolve_slip_directions); one std::function for all
  // trials.
  const detail::SlipMotion slip_after = [&](const ContactModes& modes, std::vector<Vector3>& slip) {
    if (!solve(modes)) return false;
    forward_kinematics(model_, data, q, w.v_plus);
    for (int i = 0; i < n; ++i)
      if (members[i] && contacts_[i].spatial()) {
        detail::spatial_motion(data, contacts_[i], impact_ground, false, w.motion);
        slip[i] = w.motion.slip_vector;
      }
    return true;
  };
  const auto evaluate = [&](detail::RankedAssignment& ranked) {
    if (options.friction && !detail::resolve_slip_directions(ranked.modes, contacts_, bases, slip_after, 100, &w.slip))
      return false;
    if (!solve(ranked.modes)) return false;
    const double energy_after = w.kinetic_energy(w.v_plus);
    if (energy_after > energy_before + tol.force * std::max(1.0, energy_before)) return false;
    detail::RowStorage& r = w.rows;
    detail::fill_contact_forces(contacts_, ranked.modes, w.m, r.contact.data(), r.kind.data(), r.friction.data(),
                                r.force.data(), r.torque.data(), w.multipliers.data(), w.impulses, w.moment_friction);
    const std::vector<ContactForce>& impulses = w.impulses;
    kinematics_after(w.v_plus);
    const std::vector<ContactKinematics>& k = w.kinematics;
    for (int i = 0; i < n; ++i) {
      if (!members[i]) continue;
      const Contact& c = contacts_[i];
      if (c.spatial()) {
        detail::ContactMotion& motion = w.motion;
        detail::spatial_motion(data, c, impact_ground, false, motion);
        if (!options.friction) motion.slip_vector.setZero();
        const Matrix3 rotation = contact_frame_rotation(c, data.body_placement[c.body], impact_ground);
        detail::held_partners(contacts_, i, ranked.modes, w.held);
        if (detail::spatial_complementarity_violation(c, ranked.modes[i], impulses[i], motion, rotation, w.held, tol,
                                                      weight, mass_total) > 0.0)
          return false;
        if (ranked.modes[i].mode == ContactMode::Sticking) ++ranked.sticking;
        continue;
      }
      detail::ContactMotion motion;   // after the jump; rates zero at impulse level
      motion.slip = options.friction ? k[i].slip_velocity : 0.0;
      motion.normal = k[i].normal_velocity;
      motion.heel_normal = k[i].heel_normal_velocity;
      motion.toe_normal = k[i].toe_normal_velocity;
      const bool heel_held = c.kind == ContactKind::Sole ? ranked.modes[c.heel_contact].active()
                                                         : c.sole >= 0 && ranked.modes[c.sole].active();
      const bool toe_held = c.kind == ContactKind::Sole && ranked.modes[c.toe_contact].active();
      if (detail::complementarity_violation(c, ranked.modes[i], impulses[i], motion, heel_held, toe_held, tol, weight,
                                            mass_total) > 0.0)
        return false;
      if (ranked.modes[i].mode == ContactMode::Sticking) ++ranked.sticking;
    }
    ranked.rows = w.m;
    ranked.cost = energy_after;   // the least kinetic energy after
    ranked.solution = solved;
    w.keep(solved++, energy_after);
    return true;
  };
  int tried = 0;
  std::vector<detail::RankedAssignment> ranked =
      detail::enumerate_assignments(contacts_.all_off(), groups, evaluate, tried);
  // None admissible: the impulse-level Coulomb problem of the candidates solved directly (impact_fallback.hpp). The
  // modes its solution shows are solved and judged as any assignment; where they fail (a sole or an edge sliding
  // while it spins), the direct solution itself is the result.
  if (ranked.empty()) {
    detail::RankedAssignment direct;
    direct.modes = contacts_.all_off();
    forward_kinematics(model_, data, q);
    if (w.fallback.solve(model_, data, w.llt, v_minus, groups, sticking, impact_ground, detail::CoulombImpactOptions(),
                         w.v_fallback, direct.modes)) {
      ++tried;
      if (evaluate(direct)) ranked.push_back(direct);
      else {
        w.fallback.fill_result(data, direct.modes, result_);
        for (int i = 0; i < n; ++i)
          if (candidate[i] && !direct.modes[i].active()) result_.released.push_back(i);
        result_.kinetic_energy_before = energy_before;
        result_.kinetic_energy_after = w.kinetic_energy(w.v_fallback);
        result_.assignments_tried = tried;
        v = w.v_fallback;
        return result_;
      }
    }
  }
  if (ranked.empty()) {
    std::string names;
    for (int i = 0; i < n; ++i)
      if (members[i]) names += (names.empty() ? "'" : ", '") + contacts_[i].name + "'";
    throw SolverError(std::string(function) + ": no admissible post-impact contact set among " +
                      std::to_string(tried) + " assignments of the candidates " + names + " (before: [" +
                      contacts_.describe(before) + "])");
  }
  // The best: its modes, v⁺, Λ, and its rows again (at q, before a frictionless impact sets its slip directions).
  ContactModes best_modes = ranked.front().modes;
  const int best = ranked.front().solution;
  const VectorX& best_v = w.kept_velocity[best];
  forward_kinematics(model_, data, q);
  const int best_rows = w.rows.assemble(model_, data, contacts_, best_modes, impact_ground);

  // Frictionless: a kept contact slides the way it moves after the jump.
  if (!options.friction) {
    forward_kinematics(model_, data, q, best_v);
    for (int i = 0; i < n; ++i) {
      if (best_modes[i].mode != ContactMode::Sliding) continue;
      if (contacts_[i].spatial()) {
        const Vector3 w = detail::spatial_motion(data, contacts_[i], ground, false).slip_vector;
        best_modes[i].slip = w.norm() > options.tolerance ? Vector3(w.normalized())
                             : before[i].mode == ContactMode::Sliding ? before[i].slip : Vector3::Zero();
        continue;
      }
      const double slip = contact_kinematics(model_, data, contacts_[i], ground).slip_velocity;
      int direction = before[i].mode == ContactMode::Sliding ? before[i].slip_direction : 1;
      if (std::abs(slip) > options.tolerance) direction = slip > 0.0 ? 1 : -1;
      best_modes[i].slip_direction = direction;
    }
  }

  // The result.
  v = best_v;
  result_ = ImpactResult();
  result_.modes = best_modes;
  detail::RowStorage& r = w.rows;
  detail::fill_contact_forces(contacts_, best_modes, best_rows, r.contact.data(), r.kind.data(), r.friction.data(),
                              r.force.data(), r.torque.data(), w.kept_multipliers[best].data(), w.impulses,
                              w.moment_friction);
  const std::vector<ContactForce>& impulses = w.impulses;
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
    if ((before[i].active() || candidate[i]) && !best_modes[i].active()) result_.released.push_back(i);
  }
  result_.kinetic_energy_before = energy_before;
  result_.kinetic_energy_after = w.kept_energy[best];
  result_.velocity_residual = best_rows ? (r.jacobian.topRows(best_rows) * best_v).cwiseAbs().maxCoeff() : 0.0;
  result_.assignments_tried = tried;
  return result_;
}

}  // namespace heeltoe
