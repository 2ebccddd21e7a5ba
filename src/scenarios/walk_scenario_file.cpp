#include "heeltoe/scenarios/walk_scenario_file.hpp"

#include <cmath>
#include <sstream>

namespace heeltoe {

namespace {

constexpr double kDegree = M_PI / 180.0;

// The value of a key that must be one of `choices`.
std::string choice(const KeyValueFile& f, const std::string& section, const std::string& key,
                   const std::string& fallback, const std::vector<std::string>& choices) {
  const std::string value = f.text(section, key, fallback);
  for (const std::string& c : choices)
    if (value == c) return value;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  f.fail(section, key, "expected one of " + list + ", got '" + value + "'");
}

// A number that must satisfy `ok`, with `what` in the message.
double checked(const KeyValueFile& f, const std::string& section, const std::string& key, double fallback,
               bool (*ok)(double), const char* what) {
  const double v = f.number(section, key, fallback);
  if (!ok(v)) f.fail(section, key, std::string("must be ") + what);
  return v;
}

bool positive(double v) { return v > 0.0; }
bool non_negative(double v) { return v >= 0.0; }
bool any(double) { return true; }

std::vector<int> integers(const KeyValueFile& f, const std::string& section, const std::string& key,
                          const std::vector<int>& fallback) {
  if (!f.has(section, key)) return fallback;
  const auto values = f.numbers(section, key);
  std::vector<int> out;
  for (double v : values) {
    if (v != std::floor(v)) f.fail(section, key, "expected integers");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

Vector3 vector3(const KeyValueFile& f, const std::string& section, const std::string& key, const Vector3& fallback) {
  if (!f.has(section, key)) return fallback;
  const auto v = f.numbers(section, key, 3);
  return Vector3(v[0], v[1], v[2]);
}

}  // namespace

WalkScenario load_walk_scenario(const std::string& path) { return read_walk_scenario(KeyValueFile::load(path)); }

// [contacts]: `sole = NAME FRAME HEEL TOE` and `point = NAME FRAME`, in order.
static void read_contacts(const KeyValueFile& f, WalkScenario& s) {
  for (const auto& e : f.entries("contacts", "")) {
    std::istringstream in(e.value);
    std::vector<std::string> tokens;
    std::string token;
    while (in >> token) tokens.push_back(token);
    WalkScenario::ContactSpec c;
    if (e.key == "sole") {
      if (tokens.size() != 4) f.fail(e, "expected 'NAME FRAME HEEL TOE'");
      KeyValueFile::Entry numbers = e;
      numbers.value = tokens[2] + " " + tokens[3];
      const auto v = f.numbers_of(numbers, 2);
      if (!(v[0] < v[1])) f.fail(e, "the heel must be behind the toe (HEEL < TOE)");
      c.kind = ContactKind::Sole;
      c.heel = v[0];
      c.toe = v[1];
    } else if (e.key == "point") {
      if (tokens.size() != 2) f.fail(e, "expected 'NAME FRAME'");
    } else {
      f.fail(e, "unknown key (expected 'sole' or 'point')");
    }
    c.name = tokens[0];
    c.frame = tokens[1];
    s.contacts.push_back(c);
  }
  if (!s.biped && s.contacts.empty()) f.fail("contacts", "sole", "missing: a robot other than the biped lists its contacts");
}

namespace {

// [ground]: the first region, then its further regions.
void read_ground(const KeyValueFile& f, WalkScenario& s) {
  // [ground]: the first region, then `region = x_begin height friction [name]` in increasing x.
  GroundRegion first;
  first.height = f.number("ground", "height", 0.0);
  first.friction = checked(f, "ground", "friction", 0.5, non_negative, "non-negative");
  first.name = f.text("ground", "name", "");
  s.ground = {first};
  for (const auto& e : f.entries("ground", "region")) {
    if (e.key != "region") f.fail(e, "unknown key (misspelt, or not meaningful here)");
    std::istringstream in(e.value);
    std::vector<std::string> tokens;
    std::string token;
    while (in >> token) tokens.push_back(token);
    if (tokens.size() < 3 || tokens.size() > 4) f.fail(e, "expected 'x_begin height friction [name]'");
    KeyValueFile::Entry numbers = e;
    numbers.value = tokens[0] + " " + tokens[1] + " " + tokens[2];
    const auto v = f.numbers_of(numbers, 3);
    GroundRegion r;
    r.x_begin = v[0];
    r.height = v[1];
    r.friction = v[2];
    if (tokens.size() == 4) r.name = tokens[3];
    if (r.friction < 0.0) f.fail(e, "friction must be non-negative");
    if (s.ground.size() > 1 && !(r.x_begin > s.ground.back().x_begin)) f.fail(e, "x_begin must increase");
    s.ground.push_back(r);
  }

}

// [initial]: the stance foot or the base, the joints' angles and rates.
void read_initial(const KeyValueFile& f, WalkScenario& s) {
  // [initial]
  const std::string stance = choice(f, "initial", "stance", "right", {"right", "left"});
  s.stance_leg = stance == "right" ? 0 : 1;
  const std::string contact = choice(f, "initial", "contact", "flat", {"flat", "toe", "heel"});
  s.stance_contact = contact == "flat"  ? StanceContact::Flat
                     : contact == "toe" ? StanceContact::Toe
                                        : StanceContact::Heel;
  const std::string unit = choice(f, "initial", "angle_unit", "deg", {"deg", "rad"});
  const double angle_scale = unit == "deg" ? kDegree : 1.0;
  s.stance_x = f.number("initial", "x", 0.0);
  s.stance_pitch = f.number("initial", "pitch", 0.0) * angle_scale;
  if (f.has("initial", "base")) {
    s.base_given = true;
    s.base_pose = vector3(f, "initial", "base", s.base_pose);
    s.base_pose[2] *= angle_scale;
    s.base_rate = vector3(f, "initial", "base_rate", s.base_rate);
    s.base_rate[2] *= angle_scale;
  } else if (!s.biped) {
    f.fail("initial", "base", "missing: a robot other than the biped is placed by 'base = x z pitch'");
  }
  for (const auto& e : f.entries("initial", "q.")) s.joint_angles[e.key.substr(2)] = f.number_of(e) * angle_scale;
  for (const auto& e : f.entries("initial", "v.")) s.joint_rates[e.key.substr(2)] = f.number_of(e) * angle_scale;

}

// [controller] and [feedback].
void read_controller(const KeyValueFile& f, WalkScenario& s) {
  // [controller]
  const std::string controller = choice(f, "controller", "type", "puppet", {"puppet", "zero", "feedback"});
  s.controller = controller == "puppet"     ? ControllerKind::Puppet
                 : controller == "feedback" ? ControllerKind::Feedback
                                            : ControllerKind::Zero;
  if (s.controller != ControllerKind::Zero) {
    s.puppet.period = checked(f, "controller", "period", s.puppet.period, positive, "positive (s)");
    s.puppet.knee_force_amplitude = vector3(f, "controller", "knee_force", s.puppet.knee_force_amplitude);
    s.puppet.head_force = vector3(f, "controller", "head_force", s.puppet.head_force);
    s.puppet.knee_force_joints = integers(f, "controller", "knee_force_joints", s.puppet.knee_force_joints);
    s.puppet.head_force_joints = integers(f, "controller", "head_force_joints", s.puppet.head_force_joints);
    s.puppet.knee_force_until_contact =
        choice(f, "controller", "knee_force_acts", "always", {"always", "until_contact"}) == "until_contact";
    if (s.puppet.knee_force_until_contact && s.controller == ControllerKind::Feedback)
      f.fail("controller", "knee_force_acts", "'until_contact' is a reading of the puppet input (type = puppet)");
  }

  // [feedback]: every gain and target of WalkingFeedbackParameters, by its field name.
  if (s.controller == ControllerKind::Feedback) {
    WalkingFeedbackParameters& p = s.feedback;
    const std::pair<const char*, double*> fields[] = {
        {"hip_height", &p.hip_height}, {"hip_start", &p.hip_start}, {"walking_speed", &p.walking_speed},
        {"hip_ahead_max", &p.hip_ahead_max}, {"hip_ahead_blend", &p.hip_ahead_blend}, {"hip_stiffness_x", &p.hip_stiffness_x},
        {"hip_damping_x", &p.hip_damping_x}, {"hip_stiffness_z", &p.hip_stiffness_z},
        {"hip_damping_z", &p.hip_damping_z}, {"cop_margin", &p.cop_margin},
        {"waist_stiffness", &p.waist_stiffness}, {"waist_damping", &p.waist_damping},
        {"torso_stiffness", &p.torso_stiffness}, {"torso_damping", &p.torso_damping},
        {"head_stiffness", &p.head_stiffness}, {"head_damping", &p.head_damping},
        {"step_length", &p.step_length}, {"swing_delay", &p.swing_delay}, {"swing_duration", &p.swing_duration},
        {"start_lift", &p.start_lift}, {"swing_clearance", &p.swing_clearance},
        {"landing_depth", &p.landing_depth}, {"swing_stiffness", &p.swing_stiffness},
        {"swing_damping", &p.swing_damping}, {"leg_segment", &p.leg_segment},
        {"swing_hip_stiffness", &p.swing_hip_stiffness}, {"swing_hip_damping", &p.swing_hip_damping},
        {"swing_knee_stiffness", &p.swing_knee_stiffness}, {"swing_knee_damping", &p.swing_knee_damping},
        {"landing_speed", &p.landing_speed}, {"landing_press", &p.landing_press},
        {"flatten_torque", &p.flatten_torque}, {"toe_lift", &p.toe_lift}, {"start_pitch", &p.start_pitch},
        {"landing_pitch", &p.landing_pitch}, {"foot_stiffness", &p.foot_stiffness},
        {"foot_damping", &p.foot_damping}, {"push_off_torque", &p.push_off_torque},
        {"toe_push_torque", &p.toe_push_torque}, {"puppet_gain", &p.puppet_gain}};
    for (const auto& [key, value] : fields) *value = f.number("feedback", key, *value);
    if (!(p.swing_duration > 0.0)) f.fail("feedback", "swing_duration", "must be positive (s)");
    if (!(p.hip_ahead_blend > 0.0)) f.fail("feedback", "hip_ahead_blend", "must be positive (m)");
    if (!(p.leg_segment > 0.0)) f.fail("feedback", "leg_segment", "must be positive (m)");
    if (!(p.cop_margin > 0.0 && p.cop_margin <= 1.0)) f.fail("feedback", "cop_margin", "must be in (0, 1]");
  }

}

// [run] and [output].
void read_run(const KeyValueFile& f, WalkScenario& s) {
  // [run]
  s.start_time = f.number("run", "start", 0.0);
  s.end_time = f.number("run", "end", s.end_time);
  if (!(s.end_time >= s.start_time)) f.fail("run", "end", "must not be before start");
  IntegratorOptions& o = s.integrator;
  const std::string integrator = choice(f, "run", "integrator", "cvode", {"cvode", "fixed"});
  o.kind = parse_integrator_kind(integrator, f.source());
  o.rtol = checked(f, "run", "rtol", o.rtol, positive, "positive");
  o.atol = checked(f, "run", "atol", o.atol, positive, "positive");
  o.max_step = f.number("run", "max_step", o.max_step);
  o.fixed_step = checked(f, "run", "fixed_step", o.fixed_step, positive, "positive (s)");
  o.jacobian_refresh = f.integer("run", "jacobian_refresh", o.jacobian_refresh);
  if (o.jacobian_refresh < 1) f.fail("run", "jacobian_refresh", "must be at least 1");
  o.sample_interval = checked(f, "run", "sample_interval", o.sample_interval, any, "a number");
  o.project_every_step = f.boolean("run", "project_every_step", o.project_every_step);
  o.event_time_tolerance = checked(f, "run", "event_time_tolerance", o.event_time_tolerance, positive, "positive (s)");
  o.zeno_event_count = f.integer("run", "zeno_events", o.zeno_event_count);
  if (o.zeno_event_count < 2) f.fail("run", "zeno_events", "must be at least 2");
  o.zeno_window = checked(f, "run", "zeno_window", o.zeno_window, positive, "positive (s)");
  o.max_events = f.integer("run", "max_events", static_cast<int>(o.max_events));

  // [output]: paths relative to the working folder.
  s.state_csv = f.text("output", "state_csv", s.state_csv);
  s.events_csv = f.text("output", "events_csv", s.events_csv);
}

}  // namespace

WalkScenario read_walk_scenario(const KeyValueFile& f) {
  WalkScenario s;
  s.source = f.source();
  s.name = f.text("", "name", "walk");
  s.description = f.text("", "description", "");

  // [robot]
  s.urdf = f.path("robot", "urdf", "");
  if (s.urdf.empty()) throw ScenarioError(f.source() + ": [robot] urdf: missing (a required key)");
  s.sole_heel = f.number("robot", "sole_heel", s.sole_heel);
  s.sole_toe = f.number("robot", "sole_toe", s.sole_toe);
  if (!(s.sole_heel < s.sole_toe)) f.fail("robot", "sole_toe", "must be greater than sole_heel");
  s.biped = f.boolean("robot", "biped", true);
  read_contacts(f, s);
  if (f.has("robot", "turnover")) {
    std::istringstream in(f.text("robot", "turnover"));
    std::string frame;
    while (in >> frame) s.turnover_frames.push_back(frame);
  }

  // [physics]
  s.gravity = checked(f, "physics", "gravity", s.gravity, positive, "positive (m/s²)");
  s.slope = f.number("physics", "slope", 0.0) * kDegree;
  if (!(std::abs(s.slope) < 0.5 * M_PI)) f.fail("physics", "slope", "must be between -90 and 90 (degrees)");
  s.override_damping = f.has("physics", "damping");
  s.damping = checked(f, "physics", "damping", s.damping, non_negative, "non-negative (N m s/rad)");
  s.drift_rate = checked(f, "physics", "drift_rate", s.drift_rate, non_negative, "non-negative (1/s)");
  s.frictionless_impact = choice(f, "physics", "impact", "coulomb", {"coulomb", "frictionless"}) == "frictionless";

  read_ground(f, s);
  read_initial(f, s);
  read_controller(f, s);
  read_run(f, s);
  f.check_all_used();
  return s;
}

}  // namespace heeltoe
