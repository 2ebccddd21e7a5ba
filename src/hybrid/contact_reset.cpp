// The contact simulator's resets: the impact map or a resting landing, the mode choice (the first admissible
// assignment whose witnesses hold), and Painlevé's rule (Moreau time-steps through an instant with no consistent
// mode).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "heeltoe/algorithms/configuration.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"

namespace heeltoe {

ModeSelection ContactSimulator::select_modes(double t, const ContactModes& proposed,
                                             const std::vector<int>& candidates) {
  ModeSelectionOptions options;
  options.drift = options_.drift;
  // At an event root, forces, slip velocities and accelerations are off by the root's time tolerance times their
  // rates: the policy's slacks (event_tolerances.hpp), far below anything physical. The force slack equals the force
  // witnesses' dead band (guard_scale) with the default tolerances, so that a contact admitted here does not fire at
  // once.
  options.force_tolerance = tolerances_.force;
  options.velocity_tolerance = tolerances_.velocity;
  options.acceleration_tolerance = tolerances_.acceleration;
  const VectorX q = q_, v = v_;
  // The controller's torque is the same for every trial: it sees the contacts committed at the last event.
  const ModeTorque torque = [&](const ContactModes&, Eigen::Ref<VectorX> tau) {
    controller_.torque(t, q, v, sensors(), *data_, tau);
  };
  return select_consistent_modes_with_torque(*dynamics_, *data_, q, v, torque, proposed, candidates, ground_, options);
}

bool ContactSimulator::holds(double t, const ContactModes& trial) {
  // The trial's state: the current one projected onto its constraints (as a commit would), kept in q_, v_ after.
  const VectorX q = q_, v = v_;
  VectorX q_trial = q_, v_trial = v_;
  try {
    project_to_constraints(model_, *data_, contacts_, trial, ground_, q_trial, v_trial);
    settle_slip_onsets(trial, q_trial, v_trial);
  } catch (const SolverError&) {
    return false;
  }
  q_ = q_trial;
  v_ = v_trial;
  std::vector<double> x(state_size());
  store_state(x.data());
  forward_kinematics(model_, *data_, q_, v_);
  const std::vector<Witness> witnesses = make_witnesses(trial);
  std::vector<Crossing> crossing(witnesses.size(), Crossing::Falling);
  std::vector<double> band(witnesses.size());
  for (std::size_t i = 0; i < witnesses.size(); ++i) band[i] = options_.guard_zero_tolerance * scale_of(witnesses[i]);
  // Its witnesses along its own dynamics, two RK4 steps ahead.
  bool ok = true;
  try {
    const std::vector<WitnessVerdict>& verdicts = probe_.judge(
        [&](double s, const double* y, double* ydot) {
          solve(s, y, trial);
          write_derivative(y, ydot);
        },
        [&](double s, const double* y, double* g) {
          solve(s, y, trial);
          witness_values(witnesses, trial, g);
        },
        crossing, band, t, x.data(), options_.guard_probe_time);
    for (WitnessVerdict verdict : verdicts)
      if (verdict == WitnessVerdict::Fires) ok = false;
  } catch (const SolverError&) {
    ok = false;
  }
  q_ = q;
  v_ = v;
  solved_ = solved_kinematics_ = false;
  return ok;
}

bool ContactSimulator::choose_modes(double t, const ContactModes& proposed, const std::vector<int>& candidates,
                                    ContactModes& chosen) {
  // The admissible assignments of the complementarity core, best first; the first whose witnesses all hold along
  // its own dynamics (the look-ahead of witness_probe.hpp: a margin that has just run out, a slip that would
  // reverse at once, a force heading below zero rule a mode out).
  const ModeSelection selection = select_modes(t, proposed, candidates);
  for (const ContactModes& trial : selection.admissible) {
    if (holds(t, trial)) {
      chosen = trial;
      return true;
    }
  }
  return false;
}

ResetOutcome ContactSimulator::reset(double t, double* x, const std::vector<int>& fired) {
  solved_ = solved_kinematics_ = false;
  ResetOutcome outcome;
  ContactEvent event;
  event.time = t;
  event.before = modes_;
  std::vector<int> closing;
  bool only_region_edges = true;
  for (int i : fired) {
    const Witness& w = witnesses_.at(i);
    event.fired.push_back(w);
    outcome.condition += (outcome.condition.empty() ? "" : " & ") + describe(w);
    if (w.kind == WitnessKind::Gap) closing.push_back(w.index);
    if (w.kind != WitnessKind::RegionEdge && w.kind != WitnessKind::SlipTurn) only_region_edges = false;
  }
  load_state(x);
  event.energy_before = kinetic_energy(model_, *data_, q_, v_);

  // The interpolated root state back onto the unit quaternion and the old mode's constraints.
  if (floating_) normalize(model_, q_);
  project_to_constraints(model_, *data_, contacts_, modes_, ground_, q_, v_);
  store_state(x);

  // A turnover ends the run.
  for (const Witness& w : event.fired) {
    if (w.kind != WitnessKind::Turnover) continue;
    forward_kinematics(model_, *data_, q_);
    const TurnoverPoint& p = turnover_[w.index];
    const Transform at = data_->body_placement[p.body] * Transform::from_translation(p.point);
    std::ostringstream why;
    why << "turnover: " << p.frame << " reached the ground at x = " << at.translation.x() << " m";
    outcome.stop = true;
    outcome.stop_reason = why.str();
    event.turnover = true;
    event.after = modes_;
    event.energy_after = event.energy_before;
    events_.push_back(event);
    return outcome;
  }

  // A region edge alone changes no mode: the new witnesses read the new region's friction bound. A slip that has
  // turned (spatial) slides on along its new direction, committed for the controller. Any other event ends in the
  // mode choice, then the controller's event hook.
  bool turned = false;
  for (const Witness& w : event.fired)
    if (only_region_edges && w.kind == WitnessKind::SlipTurn) {
      reanchor_slip(w.index);
      turned = true;
    }
  if (turned) {
    sensed_ = modes_;
    controller_.on_event(t, q_, v_, sensors());
  }
  if (!only_region_edges) {
    double t_after = t;
    event.passage_steps = choose_after_event(t_after, closing);
    event.time_advanced = outcome.time_advanced = t_after - t;
    sensed_ = modes_;
    controller_.on_event(t_after, q_, v_, sensors());
  }
  store_state(x);
  rebuild_witnesses();
  event.after = modes_;
  event.energy_after = kinetic_energy(model_, *data_, q_, v_);
  events_.push_back(event);
  return outcome;
}

int ContactSimulator::pass_through(double& t, const ContactModes& proposed, ContactModes& chosen) {
  // Moreau's time-stepping (J. J. Moreau, "Unilateral contact and dry friction in finite freedom dynamics", 1988;
  // M. Jean, "The non-smooth contact dynamics method", 1999), first order: over a step h the velocity-level
  // complementarity problem
  //   M (v⁺ − v) = h (τ − h(q, v) − D v) + Ĵᵀ Λ,   J v⁺ = 0 on the kept contacts, released ones separating,
  // with every contact at the ground a candidate, solved by the impact map (the contact layer's one core at
  // impulse level: Λ in the cone, sliding the way it moves); then q ← q + h v⁺, onto the kept constraints. After
  // each step the acceleration-level choice is tried again; the first mode that holds ends the passage. (On a
  // floating base q ← q ⊕ h v⁺, by integrate.)
  const double h = options_.passage_step;
  const int max_steps = std::max(1, static_cast<int>(options_.max_passage_time / h));
  ContactModes modes = proposed;
  const ContactModes none = contacts_.all_off();
  for (int step = 1; step <= max_steps; ++step) {
    // The free velocity v + h M⁻¹ (τ − h − D v), the controller seeing the committed contacts.
    controller_.torque(t, q_, v_, sensors(), *data_, tau_);
    dynamics_->solve(*data_, q_, v_, tau_, none, ground_);
    v_ += h * dynamics_->acceleration();
    // The contacts of the step (Jean's index set): every point whose gap, predicted over the step at its velocity
    // now, closes — so that an impact within the step is taken at its start, never after a penetration.
    forward_kinematics(model_, *data_, q_, v_);
    std::vector<int> closing;
    for (int c = 0; c < contacts_.size(); ++c) {
      if (contacts_[c].kind != ContactKind::Point) continue;
      const ContactKinematics k = contact_kinematics(model_, *data_, contacts_[c], ground_);
      if (k.gap + h * std::min(k.normal_velocity, 0.0) <= tolerances_.touch_gap) closing.push_back(c);
    }
    modes = impact_->apply(*data_, q_, v_, modes, closing, ground_).modes;
    advance_configuration(h);
    t += h;
    anchor_sticking_contacts(model_, *data_, contacts_, modes, q_, ground_);
    project_to_constraints(model_, *data_, contacts_, modes, ground_, q_, v_);
    // A turnover during the passage ends it (its witness fires at the restart).
    forward_kinematics(model_, *data_, q_);
    for (const TurnoverPoint& p : turnover_)
      if (point_gap(*data_, p.body, p.point, ground_) <= 0.0) {
        chosen = modes;
        return step;
      }
    if (choose_modes(t, modes, touching_contacts(modes), chosen)) return step;
  }
  throw SolverError("contact simulator: no consistent contact modes after " + std::to_string(max_steps) +
                    " time-stepping steps (" + std::to_string(max_steps * h) + " s) from t = " +
                    std::to_string(t - max_steps * h) + " s; last contacts [" + contacts_.describe(modes) + "]");
}

ResetOutcome ContactSimulator::pass_accumulation(double t, double* x) {
  // Impacts accumulating (a foot rocking heel–toe ever faster, two feet see-sawing): the same Moreau time-stepping
  // as Painlevé's rule, whose steps take every impact within a step at once, until a mode holds; then the
  // controller's hook. Nothing changes when the time-stepping itself fails.
  ResetOutcome outcome;
  solved_ = solved_kinematics_ = false;
  load_state(x);
  if (floating_) normalize(model_, q_);
  ContactEvent event;
  event.time = t;
  event.before = modes_;
  event.energy_before = kinetic_energy(model_, *data_, q_, v_);
  const VectorX q = q_, v = v_;
  double t_after = t;
  ContactModes chosen;
  try {
    event.passage_steps = pass_through(t_after, modes_, chosen);
  } catch (const SolverError&) {
    q_ = q;
    v_ = v;
    return outcome;
  }
  ++passages_;
  modes_ = sensed_ = chosen;
  project_to_constraints(model_, *data_, contacts_, modes_, ground_, q_, v_);
  settle_slip_onsets(modes_, q_, v_);
  controller_.on_event(t_after, q_, v_, sensors());
  store_state(x);
  rebuild_witnesses();
  event.time_advanced = outcome.time_advanced = t_after - t;
  event.after = modes_;
  event.energy_after = kinetic_energy(model_, *data_, q_, v_);
  events_.push_back(event);
  std::ostringstream why;
  why << "impacts accumulate: " << event.passage_steps << " time-stepping steps through " << event.time_advanced
      << " s";
  outcome.condition = why.str();
  return outcome;
}

ContactModes ContactSimulator::resting_landing(const ContactModes& modes, const std::vector<int>& closing) const {
  ContactModes resting = modes;
  for (int c : closing) {
    const Contact& contact = contacts_[c];
    if (!contact.spatial() || contact.sole < 0) {
      resting[c] = ContactState::sliding(1);   // its normal row only
      continue;
    }
    // A spatial sole's corner: the corners down, of the sole's active member and of the closing ones.
    const Contact& sole = contacts_[contact.sole];
    std::vector<int> down;
    auto put_down = [&](int corner) {
      if (std::find(down.begin(), down.end(), corner) == down.end()) down.push_back(corner);
    };
    for (int k : sole.corner_contacts)
      if (resting[k].active() || std::find(closing.begin(), closing.end(), k) != closing.end()) put_down(k);
    for (int e : sole.edge_contacts)
      if (resting[e].active()) put_down(contacts_[e].corner_contacts[0]), put_down(contacts_[e].corner_contacts[1]);
    if (resting[contact.sole].active()) continue;   // the sole is flat already: the corner adds nothing
    // One member of the group: the sole (three corners or more), the edge of two adjacent corners, or the corner.
    int member = c;
    if (down.size() >= 3) member = contact.sole;
    for (int e : sole.edge_contacts) {
      const std::vector<int>& ends = contacts_[e].corner_contacts;
      if (down.size() == 2 && std::find(down.begin(), down.end(), ends[0]) != down.end() &&
          std::find(down.begin(), down.end(), ends[1]) != down.end())
        member = e;
    }
    for (const std::vector<int>* part : {&sole.corner_contacts, &sole.edge_contacts})
      for (int k : *part) resting[k] = ContactState::off();
    resting[member] = ContactState::sliding_along(Vector3::Zero());   // its normal (and angle) rows only
  }
  return resting;
}

int ContactSimulator::choose_after_event(double& t, const std::vector<int>& closing) {
  // Closing contacts: the impact map, releasing contacts that would pull (Eq. 20–24). A closing point that arrives
  // slower than the touch velocity (the root of a gap that closes at second order, or a separation of rounding size
  // after an earlier release) lands at rest: its normal velocity is projected to zero and the mode choice decides at
  // acceleration level whether it pushes or leaves. An impact map there would release it at its own tiny
  // separating velocity and the gap would close again at once.
  ContactModes proposed = modes_;
  bool approaching = false;
  forward_kinematics(model_, *data_, q_, v_);
  for (int c : closing)
    if (contact_kinematics(model_, *data_, contacts_[c], ground_).normal_velocity < -tolerances_.touch_velocity)
      approaching = true;
  if (approaching) {
    // The landing's impact: plastic with Coulomb friction, or seed 001's Eq. 23 read literally (frictionless,
    // normal and angle rows only: every kept contact slides without a friction impulse).
    ImpactOptions landing;
    landing.friction = !options_.frictionless_impact;
    proposed = impact_->apply(*data_, q_, v_, modes_, closing, ground_, landing).modes;
  } else if (!closing.empty()) {
    project_to_constraints(model_, *data_, contacts_, resting_landing(modes_, closing), ground_, q_, v_);
  }
  anchor_sticking_contacts(model_, *data_, contacts_, proposed, q_, ground_);
  project_to_constraints(model_, *data_, contacts_, proposed, ground_, q_, v_);

  // The modes: the best admissible assignment of the touching contacts whose witnesses hold (choose_modes). Where
  // none holds — rigid contact with Coulomb friction can have no consistent mode (Painlevé's paradox: sticking needs
  // a force outside the cone, sliding a pulling normal force, and the released contact would sink) — the rule:
  // step through the instant by Moreau's time-stepping until a mode holds (pass_through), counted in the report.
  const std::vector<int> candidates = touching_contacts(proposed, closing);
  ContactModes chosen;
  int steps = 0;
  if (!choose_modes(t, proposed, candidates, chosen)) {
    steps = pass_through(t, proposed, chosen);
    ++passages_;
  }
  modes_ = chosen;
  project_to_constraints(model_, *data_, contacts_, modes_, ground_, q_, v_);
  settle_slip_onsets(modes_, q_, v_);
  return steps;
}

}  // namespace heeltoe
