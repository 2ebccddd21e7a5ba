#include "heeltoe/scenarios/walker.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/mode_selection.hpp"
#include "heeltoe/io/key_value_file.hpp"
#include "heeltoe/io/urdf.hpp"
#include "heeltoe/model/builder.hpp"

namespace heeltoe {

const char* to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::Zero: return "zero";
    case ControllerKind::Puppet: return "puppet";
    case ControllerKind::Feedback: return "feedback";
  }
  return "?";
}

namespace {

// Contact points closer to the ground than this (m), and moving along its normal slower than this (m/s), touch it
// (a point that separates is leaving; one that approaches is an impact, handled by its gap guard).
constexpr double kTouchGap = 1e-8;
constexpr double kTouchVelocity = 1e-5;

bool is_base_joint(const std::string& name) { return name == "base_x" || name == "base_z" || name == "base_pitch"; }

// The same tree with every joint's damping set to `damping` (the planar base's three coordinates keep theirs).
Model with_joint_damping(const Model& m, double damping) {
  ModelBuilder b(m.name(), m.body_name(0));
  for (int body = 1; body < m.nbodies(); ++body) {
    JointSpec j;
    j.name = m.joint_name(body);
    j.type = m.joint_type(body);
    j.axis = m.joint_axis(body);
    j.placement = m.joint_placement(body);
    const int iq = m.q_index(body), iv = m.v_index(body);
    j.lower = m.lower_limit()[iq];
    j.upper = m.upper_limit()[iq];
    j.velocity_limit = m.velocity_limit()[iv];
    j.effort_limit = m.effort_limit()[iv];
    j.damping = is_base_joint(j.name) ? m.damping()[iv] : damping;
    b.add_joint(m.parent(body), j, m.body_name(body), m.body_inertia(body));
  }
  for (int f = 0; f < m.nframes(); ++f) {
    const Frame& frame = m.frame(f);
    if (frame.kind == FrameKind::Fixed || frame.kind == FrameKind::Point)
      b.add_frame(frame.body, frame.name, frame.placement);
  }
  b.set_gravity(m.gravity());
  return b.build();
}

// Rotation about +y by `pitch` (x axis → (cos, 0, −sin): toe down for pitch > 0).
Matrix3 pitch_rotation(double pitch) {
  return Eigen::AngleAxisd(pitch, Vector3::UnitY()).toRotationMatrix();
}

// Same modes and slip directions (sticking anchors aside).
bool same_modes(const ContactModes& a, const ContactModes& b) {
  for (std::size_t c = 0; c < a.size(); ++c)
    if (!a[c].same_mode(b[c])) return false;
  return true;
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

}  // namespace

Walker::Walker(const WalkScenario& scenario) : scenario_(scenario) {
  // The model on a planar base, with the scenario's gravity and damping.
  Model loaded = load_urdf(scenario.urdf, Base::Planar);
  if (scenario.override_damping) loaded = with_joint_damping(loaded, scenario.damping);
  loaded.set_gravity(Vector3(0.0, 0.0, -scenario.gravity));
  model_ = std::make_unique<Model>(std::move(loaded));
  data_ = std::make_unique<Data>(*model_);
  nq_ = model_->nq();
  nv_ = model_->nv();
  if (nq_ != nv_) throw ModelError(scenario.source + ": the walker needs a planar base (nq = nv)");

  // Contacts: each sole with its heel and toe points; the turnover points.
  for (int leg = 0; leg < 2; ++leg) {
    const BipedLeg& l = scenario.layout.legs[leg];
    sole_[leg] = contacts_.add_sole(*model_, l.contact, l.sole, scenario.sole_heel, scenario.sole_toe);
    heel_[leg] = contacts_[sole_[leg]].heel_contact;
    toe_[leg] = contacts_[sole_[leg]].toe_contact;
  }
  for (const std::string& name : scenario.turnover_frames) {
    if (!model_->has_frame(name))
      throw ScenarioError(scenario.source + ": [robot] turnover: no frame '" + name + "' in model '" +
                          model_->name() + "'");
    const Frame& f = model_->frame(model_->frame_index(name));
    turnover_.push_back({name, f.body, f.placement.translation});
  }
  ground_ = Ground(scenario.ground);
  drift_ = DriftControl::critically_damped(scenario.drift_rate);
  dynamics_ = std::make_unique<ConstrainedDynamics>(*model_, contacts_);
  impact_ = std::make_unique<ImpactMap>(*model_, contacts_);
  if (scenario.controller == ControllerKind::Puppet)
    puppet_ = std::make_unique<PuppetController>(*model_, scenario.puppet, scenario.layout);
  if (scenario.controller == ControllerKind::Feedback)
    feedback_ = std::make_unique<WalkingFeedbackController>(*model_, contacts_, scenario.feedback, scenario.puppet,
                                                             scenario.layout);
  q_ = VectorX::Zero(nq_);
  v_ = VectorX::Zero(nv_);
  tau_ = VectorX::Zero(nv_);
  solved_x_.assign(2 * nv_, 0.0);
  force_scale_ = 1e3 * model_->total_mass() * scenario.gravity;   // 1e-6 W per 1e-9
  modes_ = contacts_.all_off();
  sensed_ = modes_;
}

Walker::~Walker() = default;

std::vector<double> Walker::initial_state() {
  const WalkScenario& s = scenario_;
  solved_ = solved_kinematics_ = false;
  // Joint angles and rates by name.
  q_.setZero();
  v_.setZero();
  for (const auto& [joint, angle] : s.joint_angles) {
    if (is_base_joint(joint))
      throw ScenarioError(s.source + ": [initial] q." + joint + ": the base is placed from the stance foot");
    if (!model_->has_frame(joint) || model_->frame(model_->frame_index(joint)).kind != FrameKind::Joint)
      throw ScenarioError(s.source + ": [initial] q." + joint + ": no joint '" + joint + "' in model '" +
                          model_->name() + "'");
    q_[model_->q_index(joint)] = angle;
  }
  for (const auto& [joint, rate] : s.joint_rates) {
    if (!model_->has_frame(joint) || model_->frame(model_->frame_index(joint)).kind != FrameKind::Joint)
      throw ScenarioError(s.source + ": [initial] v." + joint + ": no joint '" + joint + "' in model '" +
                          model_->name() + "'");
    v_[model_->v_index(joint)] = rate;
  }

  // Place the base so that the stance sole has the wanted pose: T_base = T_sole_wanted · T_sole(base at 0)⁻¹.
  const int stance = s.stance_leg;
  const Contact& sole = contacts_[sole_[stance]];
  forward_kinematics(*model_, *data_, q_);
  const Transform sole_from_base = data_->body_placement[sole.body] * sole.placement;   // base at the origin
  const double pitch = s.stance_contact == StanceContact::Flat ? 0.0 : s.stance_pitch;
  Transform wanted(pitch_rotation(pitch), Vector3(s.stance_x, 0.0, 0.0));
  const double along = s.stance_contact == StanceContact::Toe    ? s.sole_toe
                       : s.stance_contact == StanceContact::Heel ? s.sole_heel
                                                                 : 0.0;
  const Vector3 touching = wanted.act_point(Vector3(along, 0.0, 0.0));
  wanted.translation.z() = ground_.height(touching.x()) - (touching.z() - wanted.translation.z());
  const Transform base = wanted * sole_from_base.inverse();
  q_[model_->q_index("base_x")] = base.translation.x();
  q_[model_->q_index("base_z")] = base.translation.z();
  q_[model_->q_index("base_pitch")] = pitch_angle(base.rotation);

  // Modes: the stance contact sticks; every contact touching the ground is a candidate for a consistent choice.
  ContactModes proposed = contacts_.all_off();
  const int stance_contact = s.stance_contact == StanceContact::Flat ? sole_[stance]
                             : s.stance_contact == StanceContact::Toe ? toe_[stance] : heel_[stance];
  proposed[stance_contact] = ContactState::sticking(0.0);
  anchor_sticking_contacts(*model_, *data_, contacts_, proposed, q_);
  modes_ = sensed_ = proposed;
  sense_at_ = std::numeric_limits<double>::infinity();
  project_to_constraints(*model_, *data_, contacts_, modes_, ground_, q_, v_);
  rear_ = support_ = stance;
  phase_origin_ = s.start_time;
  std::vector<double> x(2 * nv_);
  store_state(x.data());
  solve(s.start_time, x.data());
  const ModeSelection selection = select_modes(s.start_time, proposed, touching_contacts());
  if (!selection.found)
    throw SolverError(s.source + ": no consistent contact modes at the initial state: " +
                      diagnose(s.start_time, proposed, touching_contacts()));
  modes_ = sensed_ = selection.modes;
  project_to_constraints(*model_, *data_, contacts_, modes_, ground_, q_, v_);
  store_state(x.data());
  update_roles(s.start_time);
  build_guards();
  return x;
}

void Walker::load_state(const double* x) {
  for (int i = 0; i < nv_; ++i) {
    q_[i] = x[i];
    v_[i] = x[nv_ + i];
  }
}

void Walker::store_state(double* x) const {
  for (int i = 0; i < nv_; ++i) {
    x[i] = q_[i];
    x[nv_ + i] = v_[i];
  }
}

void Walker::solve(double t, const double* x) {
  load_state(x);
  // τ from the controller (Eq. 25–27, with or without feedback), then q̈ and the contact forces (Eq. 13/17).
  controller_torque(t, sensed_, tau_);
  dynamics_->solve(*data_, q_, v_, tau_, modes_, ground_, drift_);
  ++solves_;
}

void Walker::solve_once(double t, const double* x, bool kinematics) {
  if (solved_ && (solved_kinematics_ || !kinematics) && std::memcmp(&t, &solved_t_, sizeof t) == 0 &&
      std::memcmp(x, solved_x_.data(), sizeof(double) * solved_x_.size()) == 0)
    return;
  solved_ = solved_kinematics_ = false;
  solve(t, x);
  solved_t_ = t;
  std::memcpy(solved_x_.data(), x, sizeof(double) * solved_x_.size());
  solved_ = solved_kinematics_ = true;
}

void Walker::controller_torque(double t, const ContactModes& modes, Eigen::Ref<VectorX> tau) {
  if (feedback_) {
    GaitContext context;
    context.time = t;
    context.phase_origin = phase_origin_;
    context.support = support_;
    context.modes = &modes;
    feedback_->torque(*data_, q_, v_, context, tau);
  } else if (puppet_) {
    puppet_->torque(*data_, q_, t, phase_origin_, support_, tau);
  } else {
    tau.setZero();
  }
}

ModeSelection Walker::select_modes(double t, const ContactModes& proposed, const std::vector<int>& candidates,
                                   bool best_effort, ControllerView view, const ModeRule& allowed) {
  // The controller's torque for each trial assignment (a feedback controller switches with the modes), or for the
  // modes it has sensed.
  ModeSelectionOptions options;
  options.drift = drift_;
  options.best_effort = best_effort;
  // At an event root, forces, slip velocities and accelerations are off by the root's time tolerance (1e-9 s) times
  // their rates (~1e5 N/s, ~10 m/s², ~1e3 m/s³): slacks of that size, far below anything physical. The force slack
  // equals the force guards' dead band (guard_scale), so that a contact admitted here does not fire at once.
  options.force_tolerance = 1e-9 * force_scale_;
  options.velocity_tolerance = 1e-8;
  options.acceleration_tolerance = 1e-6;
  options.allowed = allowed;
  const VectorX q = q_, v = v_;
  const ModeTorque torque = [&](const ContactModes& modes, Eigen::Ref<VectorX> tau) {
    controller_torque(t, view == ControllerView::Reacting ? modes : sensed_, tau);
  };
  return select_consistent_modes_with_torque(*dynamics_, *data_, q, v, torque, proposed, candidates, ground_, options);
}

void Walker::derivative(double t, const double* x, double* xdot) {
  solve_once(t, x, false);
  const VectorX& a = dynamics_->acceleration();
  for (int i = 0; i < nv_; ++i) {
    xdot[i] = x[nv_ + i];   // q̇ = v (planar base: nq = nv)
    xdot[nv_ + i] = a[i];
  }
}

int Walker::leg_of_contact(int contact) const {
  for (int leg = 0; leg < 2; ++leg)
    if (contact == sole_[leg] || contact == heel_[leg] || contact == toe_[leg]) return leg;
  return -1;
}

void Walker::build_guards() {
  guards_.clear();
  const int front = 1 - rear_;
  const FootState front_foot = foot(front);
  forward_kinematics(*model_, *data_, q_, v_);
  for (int leg = 0; leg < 2; ++leg) {
    const FootState f = foot(leg);
    const bool is_rear = leg == rear_;
    // Points in the air: their height. A foot in the air watches heel and toe; a foot on one end, the other end.
    for (int point : {heel_[leg], toe_[leg]}) {
      if (modes_[point].active() || modes_[sole_[leg]].active()) continue;
      const bool heel = point == heel_[leg];
      std::string name = contacts_[point].name + " gap <= 0";
      if (!is_rear && heel && f.support == FootSupport::Air) name = "z6 <= 0";
      if (!is_rear && !heel && f.support == FootSupport::Heel) name = "q_e <= 0";
      guards_.push_back({GuardKind::Gap, point, leg, 0.0, name});
    }
    // Active contacts: forces, friction, slip.
    for (int c : {sole_[leg], heel_[leg], toe_[leg]}) {
      const ContactState& state = modes_[c];
      if (!state.active()) continue;
      const std::string& n = contacts_[c].name;
      if (contacts_[c].kind == ContactKind::Sole) {
        guards_.push_back({GuardKind::HeelForce, c, leg, 0.0, is_rear ? "F_R < 0" : n + " F_R < 0"});
        guards_.push_back({GuardKind::ToeForce, c, leg, 0.0, n + " F_F < 0"});
      } else {
        const bool rear_toe = is_rear && c == toe_[leg] && front_foot.support != FootSupport::Air;
        guards_.push_back({GuardKind::NormalForce, c, leg, 0.0, rear_toe ? "f_n < 0" : n + " f_n < 0"});
      }
      if (state.mode == ContactMode::Sticking) {
        guards_.push_back({GuardKind::FrictionMargin, c, leg, 0.0, n + " starts slipping"});
      } else {
        const bool front_sole = !is_rear && c == sole_[leg];
        guards_.push_back({GuardKind::Slip, c, leg, 0.0, front_sole ? "slip stops" : n + " slip stops"});
        // The next ground region in the slip direction: friction (and height) change there. A sliding sole lies
        // flat, so its heel and toe are at fixed offsets along x from its origin; each has its own edge.
        const ContactKinematics k = contact_kinematics(*model_, *data_, contacts_[c], ground_);
        const bool sole = contacts_[c].kind == ContactKind::Sole;
        const double ends[2] = {contacts_[c].heel, contacts_[c].toe};
        for (int e = 0; e < (sole ? 2 : 1); ++e) {
          const double offset = sole ? ends[e] : 0.0;
          // (Looked up a micrometre ahead: a point that has just reached an edge belongs to the region beyond it.)
          const double x_end = k.position.x() + offset;
          const int region = ground_.region_index(x_end + 1e-6 * state.slip_direction);
          const int next = region + state.slip_direction;
          if (next < 0 || next >= ground_.nregions()) continue;
          const double edge = ground_.region(state.slip_direction > 0 ? next : region).x_begin;
          const std::string who = !sole ? n : n + (e == 0 ? " heel" : " toe");
          guards_.push_back({GuardKind::RegionEdge, c, leg, edge,
                             who + " reaches the ground region at x = " + std::to_string(edge), offset});
        }
      }
    }
  }
  for (int i = 0; i < static_cast<int>(turnover_.size()); ++i)
    guards_.push_back({GuardKind::Turnover, i, -1, 0.0, "turnover: " + turnover_[i].frame});
  if (sensing()) guards_.push_back({GuardKind::Sensing, -1, -1, 0.0, "the controller sees the contacts"});
}

double Walker::guard_scale(int guard) const {
  switch (guards_.at(guard).kind) {
    case GuardKind::HeelForce:
    case GuardKind::ToeForce:
    case GuardKind::NormalForce:
    case GuardKind::FrictionMargin: return force_scale_;
    default: return 1.0;
  }
}

void Walker::guards(double t, const double* x, double* g) {
  solve_once(t, x, true);
  for (std::size_t i = 0; i < guards_.size(); ++i) {
    const Guard& guard = guards_[i];
    switch (guard.kind) {
      case GuardKind::Gap:
        g[i] = contact_kinematics(*model_, *data_, contacts_[guard.index], ground_).gap;
        break;
      case GuardKind::HeelForce: g[i] = dynamics_->force(guard.index).heel; break;
      case GuardKind::ToeForce: g[i] = dynamics_->force(guard.index).toe; break;
      case GuardKind::NormalForce: g[i] = dynamics_->force(guard.index).normal; break;
      case GuardKind::FrictionMargin: g[i] = dynamics_->force(guard.index).friction_margin(); break;
      case GuardKind::Slip:
        g[i] = modes_[guard.index].slip_direction *
               contact_kinematics(*model_, *data_, contacts_[guard.index], ground_).slip_velocity;
        break;
      case GuardKind::RegionEdge:
        g[i] = modes_[guard.index].slip_direction *
               (guard.edge - guard.offset -
                contact_kinematics(*model_, *data_, contacts_[guard.index], ground_).position.x());
        break;
      case GuardKind::Turnover: {
        const TurnoverPoint& p = turnover_[guard.index];
        g[i] = point_gap(*data_, p.body, p.point, ground_);
        break;
      }
      case GuardKind::Sensing: g[i] = sense_at_ - t; break;
    }
  }
}

std::vector<int> Walker::touching_contacts(const std::vector<int>& closing) const {
  std::vector<int> touching;
  for (int leg = 0; leg < 2; ++leg) {
    bool ends[2];
    int i = 0;
    for (int point : {heel_[leg], toe_[leg]}) {
      // A point whose gap guard has just fired touches whatever its normal velocity after the impact: the
      // integrator saw it head into the ground (a separation of rounding size after the impact map's release must
      // not let it sink unguarded).
      const ContactKinematics k = contact_kinematics(*model_, *data_, contacts_[point], ground_);
      const bool closed = std::find(closing.begin(), closing.end(), point) != closing.end();
      ends[i++] = k.gap <= kTouchGap && (closed || std::abs(k.normal_velocity) <= kTouchVelocity);
    }
    if (modes_[sole_[leg]].active() || (ends[0] && ends[1])) {
      touching.insert(touching.end(), {sole_[leg], heel_[leg], toe_[leg]});
    } else {
      if (ends[0] || modes_[heel_[leg]].active()) touching.push_back(heel_[leg]);
      if (ends[1] || modes_[toe_[leg]].active()) touching.push_back(toe_[leg]);
    }
  }
  return touching;
}

void Walker::update_roles(double t) {
  // IV → I: the rear foot has left the ground while the front one touches it; the roles swap.
  if (foot(rear_).support == FootSupport::Air && foot(1 - rear_).support != FootSupport::Air) rear_ = 1 - rear_;
  // The controller's support leg: the foot that it sees become flat and sticking while the other is not (entry
  // into IV).
  auto seen = [&](int leg) { return foot_state(sensed_, sole_[leg], heel_[leg], toe_[leg]); };
  for (int leg = 0; leg < 2; ++leg) {
    const FootState mine = seen(leg), other = seen(1 - leg);
    const bool flat_sticking = mine.support == FootSupport::Flat && mine.mode == ContactMode::Sticking;
    const bool other_flat_sticking = other.support == FootSupport::Flat && other.mode == ContactMode::Sticking;
    if (flat_sticking && !other_flat_sticking && support_ != leg) {
      support_ = leg;
      phase_origin_ = t;
    }
  }
}

std::string Walker::diagnose(double t, const ContactModes& proposed, const std::vector<int>& candidates) {
  // The proposed assignment's forces, and the candidates' motion, for the message of a failed selection.
  std::ostringstream out;
  out << "proposed " << contacts_.describe(proposed) << "; candidates";
  for (int c : candidates) out << " " << contacts_[c].name;
  const ContactModes kept = modes_, kept_sensed = sensed_;
  modes_ = sensed_ = proposed;
  std::vector<double> x(2 * nv_);
  store_state(x.data());
  try {
    solve(t, x.data());
    out << "; with the proposal:";
    for (int c = 0; c < contacts_.size(); ++c) {
      const ContactKinematics k = contact_kinematics(*model_, *data_, contacts_[c], ground_);
      const ContactForce& f = dynamics_->force(c);
      if (f.active) {
        out << " " << contacts_[c].name << " f_n = " << f.normal << " N, f_t = " << f.tangential << " N";
        if (contacts_[c].kind == ContactKind::Sole) out << ", F_R = " << f.heel << " N, F_F = " << f.toe << " N";
        out << ", slip " << k.slip_velocity << " m/s;";
      } else if (std::find(candidates.begin(), candidates.end(), c) != candidates.end()) {
        out << " " << contacts_[c].name << " gap " << k.gap << " m, ż = " << k.normal_velocity << " m/s;";
      }
    }
  } catch (const Error& e) {
    out << "; the proposal's own solve fails: " << e.what();
  }
  modes_ = kept;
  sensed_ = kept_sensed;
  return out.str();
}

double Walker::heel_x(int leg) const {
  return contact_kinematics(*model_, *data_, contacts_[heel_[leg]], ground_).position.x();
}

std::string Walker::phase() const { return phase_name(foot(rear_), foot(1 - rear_)); }

std::string Walker::rear_leg_name() const { return rear_ == 0 ? "right" : "left"; }

ResetOutcome Walker::reset(double t, double* x, const std::vector<int>& fired) {
  solved_ = solved_kinematics_ = false;
  ResetOutcome outcome;
  std::vector<std::string> names;
  std::vector<int> closing;
  bool only_region_edges = true;
  int leg = -1;
  for (int i : fired) {
    const Guard& g = guards_.at(i);
    names.push_back(g.name);
    if (leg < 0) leg = g.leg;
    if (g.kind == GuardKind::Gap) closing.push_back(g.index);
    if (g.kind != GuardKind::RegionEdge) only_region_edges = false;
    // The controller now sees the contacts as they are; the modes are chosen again below.
    if (g.kind == GuardKind::Sensing) {
      sensed_ = modes_;
      sense_at_ = std::numeric_limits<double>::infinity();
    }
  }
  outcome.condition = join(names, " & ");
  load_state(x);
  WalkEvent event;
  event.time = t;
  event.from = phase();
  event.condition = outcome.condition;
  event.energy_before = kinetic_energy(*model_, *data_, q_, v_);

  // The interpolated root state back onto the old mode's constraints.
  project_to_constraints(*model_, *data_, contacts_, modes_, ground_, q_, v_);
  store_state(x);

  // A turnover ends the run.
  for (int i : fired) {
    const Guard& g = guards_.at(i);
    if (g.kind != GuardKind::Turnover) continue;
    forward_kinematics(*model_, *data_, q_);
    const Transform at = data_->body_placement[turnover_[g.index].body] *
                         Transform::from_translation(turnover_[g.index].point);
    std::ostringstream why;
    why << "turnover: " << turnover_[g.index].frame << " reached the ground at x = " << at.translation.x() << " m";
    outcome.stop = true;
    outcome.stop_reason = why.str();
    event.to = "turnover";
    event.heel_x = heel_x(1 - rear_);
    event.rear_leg = rear_leg_name();
    event.energy_after = event.energy_before;
    events_.push_back(event);
    return outcome;
  }

  if (!only_region_edges) {
    // Closing contacts: the impact map, releasing contacts that would pull (Eq. 20–24).
    // A closing point that arrives slower than kTouchVelocity (the root of a gap that closes at second order, or a
    // separation of rounding size after an earlier release) lands at rest: its normal velocity is projected to
    // zero and the selection below decides at acceleration level whether it pushes or leaves. An impact map there
    // would release it at its own tiny separating velocity and the gap would close again at once.
    ContactModes proposed = modes_;
    bool approaching = false;
    forward_kinematics(*model_, *data_, q_, v_);
    for (int c : closing)
      if (contact_kinematics(*model_, *data_, contacts_[c], ground_).normal_velocity < -kTouchVelocity)
        approaching = true;
    if (approaching) {
      proposed = impact_->apply(*data_, q_, v_, modes_, closing, ground_).modes;
    } else if (!closing.empty()) {
      ContactModes resting = modes_;
      for (int c : closing) resting[c] = ContactState::sliding(1);   // its normal row only
      project_to_constraints(*model_, *data_, contacts_, resting, ground_, q_, v_);
    }
    // A fired force guard proposes its contact's next mode (at the crossing the old mode is admissible only up to
    // the selection's slack, and would be chosen again): a point whose normal force ran out leaves the ground; a
    // sole whose heel (toe) force ran out stands on its toe (heel); a sticking contact whose friction margin ran
    // out slides opposite to its sticking force; a contact whose slip stopped is offered sticking. One proposal per
    // foot, in that order of precedence, and none for a foot that an impact has just decided.
    std::vector<int> forced;                                // contacts of the proposed feet (all but a stopped slip)
    std::vector<int> started_slipping;                      // … of which these start to slide (either way)
    std::vector<std::pair<int, ContactState>> crossed;      // the modes whose guard fired: never chosen again now
    store_state(x);
    solve(t, x);   // forces of the old mode at the (projected) root state
    for (int leg = 0; leg < 2; ++leg) {
      const int family[3] = {sole_[leg], heel_[leg], toe_[leg]};
      bool lifts = false, heel_lifts = false, toe_lifts = false, slips = false, stops = false, impact = false;
      int slipping = -1;
      for (int i : fired) {
        const Guard& g = guards_.at(i);
        if (g.leg != leg) continue;
        switch (g.kind) {
          case GuardKind::Gap: impact = true; break;
          case GuardKind::NormalForce: lifts = true; break;
          case GuardKind::HeelForce: heel_lifts = true; break;
          case GuardKind::ToeForce: toe_lifts = true; break;
          case GuardKind::FrictionMargin: slips = true; slipping = g.index; break;
          case GuardKind::Slip: stops = true; break;
          default: break;
        }
      }
      // A foot the impact map has decided (one of its contacts closed, or changed mode in the impact) keeps that.
      for (int c : family)
        if (!proposed[c].same_mode(modes_[c]))
          impact = true;
      if (impact) continue;
      int active = -1;
      for (int c : family)
        if (modes_[c].active()) active = c;
      if (active < 0) continue;
      const ContactState old = modes_[active];
      if (lifts || heel_lifts || toe_lifts || slips || stops) crossed.push_back({active, old});
      if (lifts || (heel_lifts && toe_lifts)) {
        // The foot leaves the ground.
        for (int c : family) proposed[c] = ContactState::off();
        forced.insert(forced.end(), family, family + 3);
      } else if (heel_lifts || toe_lifts) {
        // The sole tips onto one end, which keeps the sole's mode (sticking, sliding, or offered sticking if its
        // slip has just stopped; sliding opposite to the sticking force if its friction ran out).
        const int stays = heel_lifts ? toe_[leg] : heel_[leg];
        for (int c : family) proposed[c] = ContactState::off();
        proposed[stays] = stops ? ContactState::sticking(0.0) : old;
        if (slips) {
          proposed[stays] = ContactState::sliding(dynamics_->force(active).tangential > 0.0 ? -1 : 1);
          started_slipping.push_back(stays);
        }
        forced.insert(forced.end(), {sole_[leg], heel_lifts ? heel_[leg] : toe_[leg]});
        if (!stops) forced.push_back(stays);
      } else if (slips) {
        proposed[slipping] = ContactState::sliding(dynamics_->force(slipping).tangential > 0.0 ? -1 : 1);
        forced.insert(forced.end(), family, family + 3);
        started_slipping.push_back(slipping);
      } else if (stops) {
        // The slip has stopped: its velocity is zero up to the root's tolerance. Make it exactly zero (the
        // velocity projection of a sticking row), so that the selection may choose sticking or sliding back.
        proposed[active] = ContactState::sticking(0.0);
      }
    }
    anchor_sticking_contacts(*model_, *data_, contacts_, proposed, q_);
    // Onto the proposal's constraints (a closed contact's residual of the root's tolerance, ~1e-12 m, would
    // otherwise read as an acceleration into the ground through the Baumgarte terms); for a stopped slip this also
    // makes its velocity exactly zero.
    project_to_constraints(*model_, *data_, contacts_, proposed, ground_, q_, v_);
    const std::vector<int> candidates = touching_contacts(closing);
    // Two rules for the choice: the proposal (the proposed feet as proposed, a contact that starts to slide either
    // way), then anything; never a mode whose guard has just fired (a slip that has stopped does not go on).
    const ModeRule not_crossed = [&](const ContactModes& m) {
      for (const auto& [c, state] : crossed)
        if (m[c].same_mode(state)) return false;
      return true;
    };
    const ModeRule as_proposed = [&](const ContactModes& m) {
      for (int c : forced) {
        const bool either_way = std::find(started_slipping.begin(), started_slipping.end(), c) !=
                                started_slipping.end();
        if (either_way ? m[c].mode != ContactMode::Sliding : !m[c].same_mode(proposed[c])) return false;
      }
      return not_crossed(m);
    };
    // Modes consistent at acceleration level with a controller that sees them at once; failing that, with the
    // torque of the modes the controller has seen.
    ModeSelection selection;
    bool latched = false;
    for (const ControllerView view : {ControllerView::Reacting, ControllerView::Sensed}) {
      for (const ModeRule* rule : {&as_proposed, &not_crossed}) {
        selection = select_modes(t, proposed, candidates, false, view, *rule);
        if (selection.found) break;
      }
      if (selection.found) {
        latched = view == ControllerView::Sensed;
        break;
      }
    }
    if (!selection.found && !candidates.empty()) {
      // No assignment is consistent at acceleration level: with sliding friction a contact can need a negative
      // normal force while its release would sink it (Painlevé's paradox), and a controller whose torque changes
      // with the modes can make every assignment contradict itself. First an impact on the touching contacts
      // (Eq. 20–24: the slip stops or the contact leaves the ground at once), then a new selection; failing that,
      // the least-violating assignment. The event's condition says which.
      const std::string before = diagnose(t, proposed, candidates);
      const ImpactResult& impact = impact_->apply(*data_, q_, v_, proposed, candidates, ground_);
      proposed = impact.modes;
      anchor_sticking_contacts(*model_, *data_, contacts_, proposed, q_);
      project_to_constraints(*model_, *data_, contacts_, proposed, ground_, q_, v_);
      selection = select_modes(t, proposed, candidates, false, ControllerView::Reacting, not_crossed);
      std::ostringstream note;
      if (selection.found) {
        note << outcome.condition << " (no consistent modes: resolved by an impact)";
      } else {
        selection = select_modes(t, proposed, candidates, true, ControllerView::Reacting, not_crossed);
        if (!selection.found)
          throw SolverError("walker: no consistent contact modes at t = " + std::to_string(t) + " s after '" +
                            outcome.condition + "', neither before nor after an impact on the touching contacts: " +
                            before);
        note << outcome.condition << " (no consistent modes: least-violating by " << selection.violation << " N)";
      }
      outcome.condition = note.str();
      event.condition = outcome.condition;
    }
    if (!selection.found)
      throw SolverError("walker: no consistent contact modes at t = " + std::to_string(t) + " s after '" +
                        outcome.condition + "': " + diagnose(t, proposed, candidates));
    modes_ = selection.modes;
    project_to_constraints(*model_, *data_, contacts_, modes_, ground_, q_, v_);
    if (!latched) {
      // The controller sees the modes at once.
      sensed_ = modes_;
      sense_at_ = std::numeric_limits<double>::infinity();
    } else if (!same_modes(sensed_, modes_)) {
      // It sees them sensing_delay later (or at the time already set, if its view was already stale).
      if (!sensing()) sense_at_ = t + scenario_.sensing_delay;
      std::ostringstream note;
      note << outcome.condition << " (the controller sees it at t = " << sense_at_ << " s)";
      outcome.condition = note.str();
      event.condition = outcome.condition;
    }
    update_roles(t);
  }
  store_state(x);
  build_guards();
  forward_kinematics(*model_, *data_, q_, v_);
  event.to = phase();
  event.heel_x = heel_x(leg >= 0 ? leg : 1 - rear_);
  event.rear_leg = rear_leg_name();
  event.energy_after = kinetic_energy(*model_, *data_, q_, v_);
  events_.push_back(event);
  return outcome;
}

bool Walker::project(double, double* x) {
  solved_ = solved_kinematics_ = false;
  load_state(x);
  project_to_constraints(*model_, *data_, contacts_, modes_, ground_, q_, v_);
  store_state(x);
  return true;
}

WalkSample Walker::sample(double t, const double* x) {
  solve_once(t, x, true);
  WalkSample s;
  s.time = t;
  s.phase = phase();
  s.stance = rear_leg_name();
  s.q = q_;
  s.v = v_;
  s.forces = dynamics_->forces();
  center_of_mass_velocity(*model_, *data_, q_, v_);
  s.com = data_->com;
  s.com_velocity = data_->com_velocity;
  s.kinetic = kinetic_energy(*model_, *data_, q_, v_);
  s.potential = potential_energy(*model_, *data_, q_);
  s.residual = constraint_residual(*model_, *data_, contacts_, modes_, ground_, q_, v_);
  // The kinematics in data_ are now those of the calls above, no longer those of the solve.
  solved_kinematics_ = false;
  return s;
}

}  // namespace heeltoe
