#include "heeltoe/scenarios/walker.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/io/urdf.hpp"
#include "heeltoe/model/builder.hpp"
#include "heeltoe/scenarios/scenario_contacts.hpp"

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

// The planar base's coordinates, or the floating base's joint (URDF loading names it root_joint).
bool is_base_joint(const std::string& name) {
  return name == "base_x" || name == "base_z" || name == "base_pitch" || name == "root_joint";
}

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

}  // namespace

Walker::Walker(const WalkScenario& scenario, Controller* controller) : scenario_(scenario) {
  // The model on a planar (or floating) base, with the scenario's gravity and damping.
  Model loaded = load_urdf(scenario.urdf, scenario.base);
  if (scenario.override_damping) loaded = with_joint_damping(loaded, scenario.damping);
  // Gravity along −z, or tilted toward +x by the slope (flat ground as an incline whose fall line is +x).
  loaded.set_gravity(scenario.gravity * Vector3(std::sin(scenario.slope), 0.0, -std::cos(scenario.slope)));
  model_ = std::make_unique<Model>(std::move(loaded));
  data_ = std::make_unique<Data>(*model_);

  // Contacts: the biped's soles (each with its heel and toe points), then the listed ones; the turnover points.
  contacts_ = scenario_contacts(scenario, *model_);
  for (int leg = 0; leg < (scenario.biped ? 2 : 0); ++leg) {
    feet_.sole[leg] = contacts_.index(scenario.layout.legs[leg].contact);
    feet_.heel[leg] = contacts_[feet_.sole[leg]].heel_contact;
    feet_.toe[leg] = contacts_[feet_.sole[leg]].toe_contact;
  }
  std::vector<TurnoverPoint> turnover;
  for (const std::string& name : scenario.turnover_frames) {
    if (!model_->has_frame(name))
      throw ScenarioError(scenario.source + ": [robot] turnover: no frame '" + name + "' in model '" +
                          model_->name() + "'");
    const Frame& f = model_->frame(model_->frame_index(name));
    turnover.push_back({name, f.body, f.placement.translation});
  }

  // The controller: a user's, or the scenario's (τ = 0, or the biped's gait controllers).
  if (controller) {
    controller_ = controller;
  } else if (scenario.controller == ControllerKind::Zero) {
    controller_ = &zero_;
  } else {
    if (!scenario.biped)
      throw ScenarioError(scenario.source + ": [controller] type: the puppet and feedback controllers drive the "
                          "biped's legs ([robot] biped = yes)");
    gait_ = std::make_unique<BipedGaitController>(*model_, contacts_, scenario.layout, scenario.puppet,
                                                  scenario.controller == ControllerKind::Feedback, scenario.feedback,
                                                  scenario.stance_leg);
    controller_ = gait_.get();
  }
  const ContactSimulatorOptions options = ContactSimulatorOptions::from(
      scenario.integrator, DriftControl::critically_damped(scenario.drift_rate), scenario.frictionless_impact);
  simulator_ = std::make_unique<ContactSimulator>(*model_, contacts_, Ground(scenario.ground), std::move(turnover),
                                                  *controller_, options);
}

Walker::~Walker() = default;

std::vector<double> Walker::initial_state() {
  const WalkScenario& s = scenario_;
  // Joint angles and rates by name.
  VectorX q = VectorX::Zero(model_->nq()), v = VectorX::Zero(model_->nv());
  for (const auto& [joint, angle] : s.joint_angles) {
    if (is_base_joint(joint))
      throw ScenarioError(s.source + ": [initial] q." + joint + ": the base is placed by [initial] base (" +
                          (s.base == Base::Floating ? "x y z roll pitch yaw" : "x z pitch") +
                          ") or from the stance foot");
    if (!model_->has_frame(joint) || model_->frame(model_->frame_index(joint)).kind != FrameKind::Joint)
      throw ScenarioError(s.source + ": [initial] q." + joint + ": no joint '" + joint + "' in model '" +
                          model_->name() + "'");
    q[model_->q_index(joint)] = angle;
  }
  for (const auto& [joint, rate] : s.joint_rates) {
    if (is_base_joint(joint))
      throw ScenarioError(s.source + ": [initial] v." + joint + ": the base's rates are [initial] base_rate");
    if (!model_->has_frame(joint) || model_->frame(model_->frame_index(joint)).kind != FrameKind::Joint)
      throw ScenarioError(s.source + ": [initial] v." + joint + ": no joint '" + joint + "' in model '" +
                          model_->name() + "'");
    v[model_->v_index(joint)] = rate;
  }

  // The base as given (every contact touching the ground a candidate), or from the stance foot.
  ContactModes proposed = contacts_.all_off();
  if (s.base == Base::Floating) {
    set_floating_base(q, v);
  } else if (s.base_given) {
    q[model_->q_index("base_x")] = s.base_pose[0];
    q[model_->q_index("base_z")] = s.base_pose[1];
    q[model_->q_index("base_pitch")] = s.base_pose[2];
    v[model_->v_index("base_x")] = s.base_rate[0];
    v[model_->v_index("base_z")] = s.base_rate[1];
    v[model_->v_index("base_pitch")] = s.base_rate[2];
  } else {
    place_on_stance_foot(q, proposed);
  }
  std::vector<double> x;
  try {
    x = simulator_->start(s.start_time, q, v, proposed);
  } catch (const SolverError& e) {
    throw SolverError(s.source + ": " + e.what());
  }
  rear_ = biped() ? rear_after(feet_, modes(), s.stance_leg) : 0;
  events_.clear();
  return x;
}

void Walker::set_floating_base(VectorX& q, VectorX& v) const {
  // q: position and unit quaternion (x y z w) of R = Rz(yaw) Ry(pitch) Rx(roll); v = (ω, v) in the root link's
  // frame from the world rates: ω_b = Rᵀ ω, v_b = Rᵀ ṗ.
  const WalkScenario& s = scenario_;
  const int base = model_->joint_index("root_joint");
  if (model_->joint_type(base) != JointType::Floating)
    throw ScenarioError(s.source + ": [robot] base = floating: the model's root_joint is not a floating joint");
  const Matrix3 r = (Eigen::AngleAxisd(s.base_rpy.z(), Vector3::UnitZ()) *
                     Eigen::AngleAxisd(s.base_rpy.y(), Vector3::UnitY()) *
                     Eigen::AngleAxisd(s.base_rpy.x(), Vector3::UnitX())).toRotationMatrix();
  const int iq = model_->q_index(base), iv = model_->v_index(base);
  q.segment<3>(iq) = s.base_position;
  q.segment<4>(iq + 3) = Quaternion(r).coeffs();
  v.segment<3>(iv) = r.transpose() * s.base_angular_rate;
  v.segment<3>(iv + 3) = r.transpose() * s.base_linear_rate;
}

void Walker::place_on_stance_foot(VectorX& q, ContactModes& proposed) const {
  // The base so that the stance sole has the wanted pose: T_base = T_sole_wanted · T_sole(base at 0)⁻¹.
  const WalkScenario& s = scenario_;
  const int stance = s.stance_leg;
  const Contact& sole = contacts_[feet_.sole[stance]];
  forward_kinematics(*model_, *data_, q);
  const Transform sole_from_base = data_->body_placement[sole.body] * sole.placement;   // base at the origin
  const double pitch = s.stance_contact == StanceContact::Flat ? 0.0 : s.stance_pitch;
  Transform wanted(pitch_rotation(pitch), Vector3(s.stance_x, 0.0, 0.0));
  const double along = s.stance_contact == StanceContact::Toe    ? s.sole_toe
                       : s.stance_contact == StanceContact::Heel ? s.sole_heel
                                                                 : 0.0;
  const Vector3 touching = wanted.act_point(Vector3(along, 0.0, 0.0));
  const Ground& ground = simulator_->ground();
  wanted.translation.z() = ground.height(touching.x()) - (touching.z() - wanted.translation.z());
  const Transform base = wanted * sole_from_base.inverse();
  q[model_->q_index("base_x")] = base.translation.x();
  q[model_->q_index("base_z")] = base.translation.z();
  q[model_->q_index("base_pitch")] = pitch_angle(base.rotation);
  // The stance contact sticks (held where it is); every contact touching the ground is a candidate of the choice.
  const int stance_contact = s.stance_contact == StanceContact::Flat  ? feet_.sole[stance]
                             : s.stance_contact == StanceContact::Toe ? feet_.toe[stance]
                                                                      : feet_.heel[stance];
  proposed[stance_contact] = ContactState::sticking(0.0);
}

std::string Walker::guard_name(int guard) const {
  const std::string typed = simulator_->guard_name(guard);
  if (!biped()) return typed;
  return paper_label(simulator_->witness(guard), typed, feet_, modes(), rear_);
}

ResetOutcome Walker::reset(double t, double* x, const std::vector<int>& fired) {
  // The paper's names of what fired, in the modes and roles before the reset.
  WalkEvent event;
  event.time = t;
  event.from = phase();
  int leg = -1;
  for (int i : fired) {
    event.condition += (event.condition.empty() ? "" : " & ") + guard_name(i);
    const Witness& w = simulator_->witness(i);
    if (!biped()) continue;
    if (leg < 0 && w.kind != WitnessKind::Turnover) leg = feet_.leg_of(w.index);
    if (is_heel_strike(w, feet_, modes(), rear_)) event.heel_strike = true;
  }
  ResetOutcome outcome = simulator_->reset(t, x, fired);
  const ContactEvent& done = simulator_->events().back();
  if (done.passage_steps > 0) {
    std::ostringstream passage;
    passage << " (no consistent modes: " << done.passage_steps << " time-stepping steps through "
            << done.time_advanced << " s)";
    event.condition += passage.str();
  }
  outcome.condition = event.condition;
  log_event(event, leg, x);
  return outcome;
}

ResetOutcome Walker::pass_accumulation(double t, double* x) {
  WalkEvent event;
  event.time = t;
  event.from = phase();
  ResetOutcome outcome = simulator_->pass_accumulation(t, x);
  if (!(outcome.time_advanced > 0.0)) return outcome;
  event.condition = outcome.condition;
  log_event(event, -1, x);
  return outcome;
}

void Walker::log_event(WalkEvent& event, int leg, const double* x) {
  const ContactEvent& done = simulator_->events().back();
  event.energy_before = done.energy_before;
  event.energy_after = done.energy_after;
  // The roles after the event (IV → I swaps them); a turnover keeps them.
  if (biped() && !done.turnover) rear_ = rear_after(feet_, modes(), rear_);
  event.to = done.turnover ? "turnover" : phase();
  event.heel_x = heel_x(done.turnover || leg < 0 ? 1 - rear_ : leg, x);
  event.rear_leg = rear_leg_name();
  events_.push_back(event);
}

double Walker::heel_x(int leg, const double* x) const {
  if (!biped() || leg < 0 || leg > 1) return 0.0;
  const int n = model_->nq();
  forward_kinematics(*model_, *data_, Eigen::Map<const VectorX>(x, n));
  const Contact& heel = contacts_[feet_.heel[leg]];
  return data_->body_placement[heel.body].act_point(heel.placement.translation).x();
}

std::string Walker::phase() const {
  // The paper's phase table for the biped; the active contacts for any other robot.
  if (!biped()) return contacts_.describe(modes());
  return phase_name(feet_.foot(modes(), rear_), feet_.foot(modes(), 1 - rear_));
}

std::string Walker::rear_leg_name() const {
  if (!biped()) return "none";
  return rear_ == 0 ? "right" : "left";
}

WalkSample Walker::sample(double t, const double* x) {
  WalkSample s;
  static_cast<ContactSample&>(s) = simulator_->sample(t, x);
  s.phase = phase();
  s.stance = rear_leg_name();
  // Spatial soles' centres of pressure from their wrenches (sole_polygon.hpp).
  s.center_of_pressure.assign(static_cast<std::size_t>(contacts_.size()), Vector2::Zero());
  bool placed = false;
  for (int c = 0; c < contacts_.size(); ++c) {
    const Contact& contact = contacts_[c];
    if (!contact.spatial() || contact.kind == ContactKind::Point || !s.forces[c].active) continue;
    if (!placed) forward_kinematics(*model_, *data_, s.q);
    placed = true;
    const Matrix3 rotation = contact_frame_rotation(contact, data_->body_placement[contact.body], simulator_->ground());
    s.center_of_pressure[c] = sole_wrench_margins(contact, rotation, s.forces[c]).center_of_pressure;
  }
  return s;
}

}  // namespace heeltoe
