// Acceleration-level mode selection by enumeration over the candidates' assignments.
#include "heeltoe/contact/mode_selection.hpp"

#include <cmath>

#include "constraint_rows.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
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
  std::vector<double> anchors = detail::contact_positions_x(contacts, data);
  for (int i = 0; i < n; ++i)
    if (proposed[i].mode == ContactMode::Sticking) anchors[i] = proposed[i].anchor_x;
  const std::vector<detail::CandidateGroup> groups = detail::candidate_groups(contacts, mask, true, true, anchors);
  std::vector<char> member(n, 0);
  for (const detail::CandidateGroup& g : groups)
    for (int i : g.members) member[i] = 1;
  // Kinematics at (q, v): velocities and gaps of the members (fixed over the enumeration).
  std::vector<ContactKinematics> k(n);
  for (int i = 0; i < n; ++i)
    if (member[i]) k[i] = contact_kinematics(model, data, contacts[i], ground);

  const double ftol = options.force_tolerance, vtol = options.velocity_tolerance, atol = options.acceleration_tolerance;
  ModeSelection best;
  best.modes = proposed;
  int best_rows = -1, best_sticking = -1, best_agreement = -1;
  const double mass = model.total_mass(), weight = mass * model.gravity().norm();
  bool have_fallback = false;
  double fallback_violation = 0.0;
  ContactModes fallback;
  std::vector<int> choice(groups.size(), 0);
  // The next assignment in the enumeration (odometer order); false after the last.
  auto next_assignment = [&]() {
    size_t g = 0;
    while (g < groups.size() && ++choice[g] == static_cast<int>(groups[g].options.size())) choice[g++] = 0;
    return g < groups.size();
  };
  for (;;) {
    ++best.assignments_tried;
    ContactModes modes = proposed;
    for (int i = 0; i < n; ++i)
      if (member[i]) modes[i] = ContactState::off();
    for (size_t g = 0; g < groups.size(); ++g)
      for (const auto& [contact, state] : groups[g].options[choice[g]].active) modes[contact] = state;
    // The caller's rule first: an assignment it rules out is neither solved nor a fallback.
    if (options.allowed && !options.allowed(modes)) {
      if (!next_assignment()) break;
      continue;
    }
    bool admissible = true, singular = false;
    VectorX ddq, tau = VectorX::Zero(model.nv());
    try {
      torque(modes, tau);
      ddq = solver.solve(data, q, v, tau, modes, ground, options.drift);
    } catch (const SolverError&) {
      admissible = false;
      singular = true;
    }
    int rows = 0, sticking = 0, agreement = 0;
    double violation = 0.0;   // summed in newtons (see ModeSelectionOptions::best_effort)
    auto violate = [&](double amount) {
      admissible = false;
      violation += std::max(amount, 0.0);
    };
    if (admissible) {
      rows = solver.rows();
      // Accelerations of the members' points at (q, v, q̈).
      forward_kinematics(model, data, q, v, ddq);
      for (int i = 0; i < n && admissible; ++i) {
        if (!member[i]) continue;
        const Contact& c = contacts[i];
        const ContactState& st = modes[i];
        const ContactForce& f = solver.force(i);
        const Vector3 a = detail::point_acceleration(data, c.body, c.placement.translation);
        if (st.active()) {
          if (f.normal < -ftol) violate(-f.normal);
          if (c.kind == ContactKind::Sole && f.heel < -ftol) violate(-f.heel);
          if (c.kind == ContactKind::Sole && f.toe < -ftol) violate(-f.toe);
          if (st.mode == ContactMode::Sticking) {
            ++sticking;
            if (std::abs(k[i].slip_velocity) > vtol) violate(std::abs(k[i].slip_velocity) * weight);
            if (f.friction_margin() < -ftol) violate(-f.friction_margin());
          } else {
            const double s = st.slip_direction * k[i].slip_velocity;
            if (s < -vtol) violate(-s * weight);
            if (std::abs(k[i].slip_velocity) <= vtol && st.slip_direction * a.x() < -atol)
              violate(-st.slip_direction * a.x() * mass);
          }
        } else {
          // A released member touching the ground must not approach it or accelerate into it.
          // How hard a released point at the ground would go into it (N; 0 if it does not).
          auto into_ground = [&](double gap, double vz, const Vector3& point) {
            if (gap > options.gap_tolerance) return 0.0;
            if (vz < -vtol) return -vz * weight;
            if (vz > vtol) return 0.0;
            const double az = detail::point_acceleration(data, c.body, point).z();
            return az < -atol ? -az * mass : 0.0;
          };
          // A heel or toe held by its active sole, or a sole end held by its active point, needs no check.
          if (c.sole >= 0 && modes[c.sole].active()) continue;
          if (c.kind == ContactKind::Sole) {
            const bool heel_held = modes[c.heel_contact].active(), toe_held = modes[c.toe_contact].active();
            const double sink = (heel_held ? 0.0 : into_ground(k[i].heel_gap, k[i].heel_normal_velocity, c.heel_point())) +
                                (toe_held ? 0.0 : into_ground(k[i].toe_gap, k[i].toe_normal_velocity, c.toe_point()));
            if (sink > 0.0) violate(sink);
          } else {
            const double sink = into_ground(k[i].gap, k[i].normal_velocity, c.placement.translation);
            if (sink > 0.0) violate(sink);
          }
        }
      }
      for (int i = 0; i < n; ++i)
        if (member[i] && modes[i].same_mode(proposed[i]))
          ++agreement;
    }
    // The least-violating solvable assignment, for best_effort.
    if (!singular && !admissible && (!have_fallback || violation < fallback_violation)) {
      have_fallback = true;
      fallback_violation = violation;
      fallback = modes;
    }
    // Most rows, then most sticking contacts, then closest to the proposal.
    if (admissible && (rows > best_rows || (rows == best_rows && (sticking > best_sticking ||
                                                                   (sticking == best_sticking &&
                                                                    agreement > best_agreement))))) {
      best.modes = modes;
      best.found = true;
      best_rows = rows;
      best_sticking = sticking;
      best_agreement = agreement;
    }
    if (!next_assignment()) break;
  }
  if (!best.found && options.best_effort && have_fallback) {
    best.modes = fallback;
    best.found = true;
    best.relaxed = true;
    best.violation = fallback_violation;
  }
  return best;
}

}  // namespace heeltoe
