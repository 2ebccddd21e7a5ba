// Acceleration-level mode selection by enumeration over the candidates' assignments.
#include "heeltoe/contact/mode_selection.hpp"

#include <cmath>

#include "complementarity.hpp"
#include "constraint_rows.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

ModeSelection select_consistent_modes(ConstrainedDynamics& solver, Data& data, ConstVectorRef q, ConstVectorRef v,
                                      ConstVectorRef tau, const ContactModes& proposed,
                                      const std::vector<int>& candidates, const Ground& ground,
                                      const ModeSelectionOptions& options) {
  const VectorX fixed = tau;
  return select_consistent_modes_with_torque(
      solver, data, q, v, [&](const ContactModes&, Eigen::Ref<VectorX> out) { out = fixed; }, proposed, candidates,
      ground, options);
}

ModeSelection select_consistent_modes_with_torque(ConstrainedDynamics& solver, Data& data, ConstVectorRef q,
                                                  ConstVectorRef v, const ModeTorque& torque,
                                                  const ContactModes& proposed, const std::vector<int>& candidates,
                                                  const Ground& ground, const ModeSelectionOptions& options) {
  const Model& model = solver.model();
  const ContactSet& contacts = solver.contacts();
  contacts.check(proposed, "select_consistent_modes");
  const int n = contacts.size();
  std::vector<char> mask(n, 0);
  for (int i : candidates) {
    if (i < 0 || i >= n)
      throw ArgumentError("select_consistent_modes: candidate index " + std::to_string(i) + " is out of range");
    mask[i] = 1;
  }
  forward_kinematics(model, data, q, v);
  const std::vector<detail::CandidateGroup> groups =
      detail::candidate_groups(contacts, mask, true, true, detail::sticking_states(contacts, data, ground, proposed));
  std::vector<char> member(n, 0);
  for (const detail::CandidateGroup& g : groups)
    for (int i : g.members) member[i] = 1;
  const std::vector<Matrix3> bases = detail::tangent_bases(contacts, data, ground);
  // Kinematics at (q, v): gaps and velocities of the members (fixed over the enumeration).
  std::vector<ContactKinematics> k(n);
  for (int i = 0; i < n; ++i)
    if (member[i]) k[i] = contact_kinematics(model, data, contacts[i], ground);

  detail::ComplementarityTolerances tol;
  tol.force = options.force_tolerance;
  tol.velocity = options.velocity_tolerance;
  tol.acceleration = options.acceleration_tolerance;
  tol.gap = options.gap_tolerance;
  const double mass = model.total_mass(), weight = mass * model.gravity().norm();
  VectorX tau = VectorX::Zero(model.nv());
  // One KKT solve of an assignment, leaving forward_kinematics(q, v, q̈) in data.
  const auto solve = [&](const ContactModes& modes) {
    try {
      torque(modes, tau);
      const VectorX& ddq = solver.solve(data, q, v, tau, modes, ground, options.drift);
      forward_kinematics(model, data, q, v, ddq);
    } catch (const SolverError&) {
      return false;
    }
    return true;
  };
  // The slip of the open spatial directions: the velocity where it slips, else the acceleration (tangential parts).
  const auto slip_motion = [&](const ContactModes& modes, std::vector<Vector3>& w) {
    if (!solve(modes)) return false;
    for (int i = 0; i < n; ++i) {
      if (!member[i] || !contacts[i].spatial()) continue;
      const detail::ContactMotion m = detail::spatial_motion(data, contacts[i], ground, true);
      w[i] = m.slip_vector.norm() > tol.velocity ? m.slip_vector : m.slip_vector_rate;
    }
    return true;
  };
  // One assignment: its KKT solve (its open slip directions chosen first), then the complementarity conditions of
  // every member at acceleration level.
  const auto evaluate = [&](detail::RankedAssignment& trial) {
    if (!detail::resolve_slip_directions(trial.modes, contacts, bases, slip_motion)) return false;
    const ContactModes& modes = trial.modes;
    if (!solve(modes)) return false;
    trial.rows = solver.rows();
    int agreement = 0;
    for (int i = 0; i < n; ++i) {
      if (!member[i]) continue;
      const Contact& c = contacts[i];
      if (c.spatial()) {
        const detail::ContactMotion m = detail::spatial_motion(data, c, ground, true);
        const Matrix3 rotation = contact_frame_rotation(c, data.body_placement[c.body], ground);
        if (detail::spatial_complementarity_violation(c, modes[i], solver.force(i), m, rotation,
                                                      detail::held_partners(contacts, i, modes), tol, weight,
                                                      mass) > 0.0)
          return false;
      } else {
        detail::ContactMotion m;
        m.gap = k[i].gap;
        m.heel_gap = k[i].heel_gap;
        m.toe_gap = k[i].toe_gap;
        m.slip = k[i].slip_velocity;
        m.normal = k[i].normal_velocity;
        m.heel_normal = k[i].heel_normal_velocity;
        m.toe_normal = k[i].toe_normal_velocity;
        const Vector3 a = detail::point_acceleration(data, c.body, c.placement.translation);
        m.slip_rate = a.x();
        m.normal_rate = a.z();
        if (c.kind == ContactKind::Sole) {
          m.heel_normal_rate = detail::point_acceleration(data, c.body, c.heel_point()).z();
          m.toe_normal_rate = detail::point_acceleration(data, c.body, c.toe_point()).z();
        }
        const bool heel_held = c.kind == ContactKind::Sole ? modes[c.heel_contact].active()
                                                           : c.sole >= 0 && modes[c.sole].active();
        const bool toe_held = c.kind == ContactKind::Sole && modes[c.toe_contact].active();
        if (detail::complementarity_violation(c, modes[i], solver.force(i), m, heel_held, toe_held, tol, weight,
                                              mass) > 0.0)
          return false;
      }
      if (modes[i].mode == ContactMode::Sticking) ++trial.sticking;
      if (modes[i].same_mode(proposed[i])) ++agreement;
    }
    trial.cost = -agreement;   // closest to the proposal first
    return true;
  };
  ModeSelection selection;
  std::vector<detail::RankedAssignment> ranked =
      detail::enumerate_assignments(proposed, groups, evaluate, selection.assignments_tried);
  selection.found = !ranked.empty();
  selection.modes = selection.found ? ranked.front().modes : proposed;
  for (detail::RankedAssignment& r : ranked) selection.admissible.push_back(std::move(r.modes));
  return selection;
}

}  // namespace heeltoe
