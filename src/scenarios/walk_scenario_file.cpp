#include "heeltoe/scenarios/walk_scenario_file.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "heeltoe/scenarios/walk_scenario_limits.hpp"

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

// "must be in [lo, hi] (why), got x".
std::string out_of(const WalkLimit& limit, double x) {
  std::ostringstream m;
  m << "must be in [" << limit.lo << ", " << limit.hi << "] (" << limit.why << "), got " << x;
  return m.str();
}

// An entry's number (times `scale`, e.g. degrees to radians) within `limit`.
double bounded_of(const KeyValueFile& f, const KeyValueFile::Entry& e, const WalkLimit& limit, double scale = 1.0) {
  const double v = f.number_of(e) * scale;
  if (!(v >= limit.lo && v <= limit.hi)) f.fail(e, out_of(limit, v));
  return v;
}

// A key's number within `limit`, or `fallback` when the key is absent.
double bounded(const KeyValueFile& f, const std::string& section, const std::string& key, double fallback,
               const WalkLimit& limit) {
  const double v = f.number(section, key, fallback);
  if (!(v >= limit.lo && v <= limit.hi)) f.fail(section, key, out_of(limit, v));
  return v;
}

// A whole number within `limit`, or `fallback`.
long bounded_whole(const KeyValueFile& f, const std::string& section, const std::string& key, long fallback,
                   const WalkLimit& limit) {
  const long v = f.integer(section, key, static_cast<int>(fallback));
  if (!(v >= limit.lo && v <= limit.hi)) f.fail(section, key, out_of(limit, static_cast<double>(v)));
  return v;
}

// Each of `values` within `limit` (a list key: knee_force, base …).
void check_each(const KeyValueFile& f, const std::string& section, const std::string& key, const Vector3& values,
                const WalkLimit& limit) {
  for (int i = 0; i < 3; ++i)
    if (!(values[i] >= limit.lo && values[i] <= limit.hi)) f.fail(section, key, out_of(limit, values[i]));
}

// The paper's joint numbers of a force (seed 001 Fig. 4: 0 … 8, as BipedLayout::paper_joint numbers them).
std::vector<int> joint_numbers(const KeyValueFile& f, const std::string& section, const std::string& key,
                               const std::vector<int>& fallback, const BipedLayout& layout) {
  if (!f.has(section, key)) return fallback;
  const auto values = f.numbers(section, key);
  std::vector<int> out;
  for (double v : values) {
    if (v != std::floor(v) || std::abs(v) > 1e9) f.fail(section, key, "expected integers");
    out.push_back(static_cast<int>(v));
    try {
      layout.paper_joint(out.back(), 0);
    } catch (const ArgumentError&) {
      std::ostringstream m;
      m << "joint number " << out.back() << " is not one of the paper's 0 ... 8";
      f.fail(section, key, m.str());
    }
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

// The numbers of a contact entry's tokens from `first` on, each a position within the scenario limits.
static std::vector<double> contact_numbers(const KeyValueFile& f, const KeyValueFile::Entry& e,
                                           const std::vector<std::string>& tokens, std::size_t first) {
  KeyValueFile::Entry numbers = e;
  numbers.value.clear();
  for (std::size_t i = first; i < tokens.size(); ++i) numbers.value += tokens[i] + " ";
  const auto v = f.numbers_of(numbers, static_cast<int>(tokens.size() - first));
  for (double x : v)
    if (!(x >= walk_limits::kPosition.lo && x <= walk_limits::kPosition.hi)) f.fail(e, out_of(walk_limits::kPosition, x));
  return v;
}

// One `sole = …` entry: NAME FRAME HEEL TOE on a planar base, NAME FRAME HEEL TOE RIGHT LEFT (a rectangle) on a
// floating one.
static void read_sole(const KeyValueFile& f, const KeyValueFile::Entry& e, const std::vector<std::string>& tokens,
                      bool spatial, WalkScenario::ContactSpec& c) {
  if (!spatial && tokens.size() != 4) f.fail(e, "expected 'NAME FRAME HEEL TOE'");
  if (spatial && tokens.size() != 6)
    f.fail(e, "expected 'NAME FRAME HEEL TOE RIGHT LEFT' (a sole on a floating base is a rectangle: its sides "
              "along the sole frame's y axis too)");
  const auto v = contact_numbers(f, e, tokens, 2);
  if (!(v[0] < v[1])) f.fail(e, "the heel must be behind the toe (HEEL < TOE)");
  c.kind = ContactKind::Sole;
  c.heel = v[0];
  c.toe = v[1];
  if (!spatial) return;
  if (!(v[2] < v[3])) f.fail(e, "the right side must be right of the left one (RIGHT < LEFT)");
  c.right = v[2];
  c.left = v[3];
}

// [contacts]: `sole = …`, `sole_polygon = NAME FRAME x1 y1 x2 y2 …` (floating base) and `point = NAME FRAME`, in order.
static void read_contacts(const KeyValueFile& f, WalkScenario& s) {
  const bool spatial = s.base == Base::Floating;
  for (const auto& e : f.entries("contacts", "")) {
    std::istringstream in(e.value);
    std::vector<std::string> tokens;
    std::string token;
    while (in >> token) tokens.push_back(token);
    WalkScenario::ContactSpec c;
    if (e.key == "sole") {
      read_sole(f, e, tokens, spatial, c);
    } else if (e.key == "sole_polygon") {
      if (!spatial) f.fail(e, "a polygon sole needs a floating base ([robot] base = floating)");
      if (tokens.size() < 8 || tokens.size() % 2 != 0)
        f.fail(e, "expected 'NAME FRAME x1 y1 x2 y2 x3 y3 …' (at least three vertices, counter-clockwise)");
      const auto v = contact_numbers(f, e, tokens, 2);
      c.kind = ContactKind::Sole;
      for (std::size_t k = 0; k + 1 < v.size(); k += 2) c.polygon.emplace_back(v[k], v[k + 1]);
    } else if (e.key == "point") {
      if (tokens.size() != 2) f.fail(e, "expected 'NAME FRAME'");
    } else {
      f.fail(e, "unknown key (expected 'sole', 'sole_polygon' or 'point')");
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
  first.height = bounded(f, "ground", "height", 0.0, walk_limits::kPosition);
  first.friction = bounded(f, "ground", "friction", 0.5, walk_limits::kFriction);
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
    const std::pair<double, const WalkLimit*> checks[] = {
        {r.x_begin, &walk_limits::kPosition}, {r.height, &walk_limits::kPosition}, {r.friction, &walk_limits::kFriction}};
    for (const auto& [x, limit] : checks)
      if (!(x >= limit->lo && x <= limit->hi)) f.fail(e, out_of(*limit, x));
    if (s.ground.size() > 1 && !(r.x_begin > s.ground.back().x_begin)) f.fail(e, "x_begin must increase");
    s.ground.push_back(r);
  }
  // `incline = SLOPE HEADING` (degrees): the first region's plane rises at SLOPE toward the world heading HEADING
  // (a floating base's ground; one region).
  if (f.has("ground", "incline")) {
    if (s.base != Base::Floating)
      f.fail("ground", "incline", "an inclined ground is for a floating base; a planar robot tilts gravity "
                                  "([physics] slope)");
    if (s.ground.size() > 1) f.fail("ground", "incline", "an inclined ground is one plane: no 'region' with it");
    const std::vector<double> v = f.numbers("ground", "incline", 2);
    if (!(v[0] >= 0.0 && v[0] < 90.0)) f.fail("ground", "incline", "the slope must be in [0, 90) degrees");
    if (!(std::abs(v[1]) <= 360.0)) f.fail("ground", "incline", "the heading must be within ±360 degrees");
    GroundRegion plane = Ground::inclined(v[0] * kDegree, v[1] * kDegree, first.friction, first.height).region(0);
    plane.name = first.name.empty() ? plane.name : first.name;
    s.ground = {plane};
  }
}

// [initial] of a floating base: base = x y z roll pitch yaw, base_rate = ẋ ẏ ż ω_x ω_y ω_z (world axes).
void read_floating_base(const KeyValueFile& f, WalkScenario& s, double angle_scale) {
  if (!f.has("initial", "base"))
    f.fail("initial", "base", "missing: a floating base is placed by 'base = x y z roll pitch yaw'");
  s.base_given = true;
  const std::vector<double> pose = f.numbers("initial", "base", 6);
  s.base_position = Vector3(pose[0], pose[1], pose[2]);
  s.base_rpy = angle_scale * Vector3(pose[3], pose[4], pose[5]);
  check_each(f, "initial", "base", s.base_position, walk_limits::kPosition);
  check_each(f, "initial", "base", s.base_rpy, walk_limits::kAngle);
  if (f.has("initial", "base_rate")) {
    const std::vector<double> rate = f.numbers("initial", "base_rate", 6);
    s.base_linear_rate = Vector3(rate[0], rate[1], rate[2]);
    s.base_angular_rate = angle_scale * Vector3(rate[3], rate[4], rate[5]);
    check_each(f, "initial", "base_rate", s.base_linear_rate, walk_limits::kRate);
    check_each(f, "initial", "base_rate", s.base_angular_rate, walk_limits::kRate);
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
  s.stance_x = bounded(f, "initial", "x", 0.0, walk_limits::kPosition);
  s.stance_pitch = f.number("initial", "pitch", 0.0) * angle_scale;
  if (!(std::abs(s.stance_pitch) <= walk_limits::kAngle.hi))
    f.fail("initial", "pitch", out_of(walk_limits::kAngle, s.stance_pitch));
  if (s.base == Base::Floating) {
    read_floating_base(f, s, angle_scale);
  } else if (f.has("initial", "base")) {
    s.base_given = true;
    s.base_pose = vector3(f, "initial", "base", s.base_pose);
    s.base_pose[2] *= angle_scale;
    check_each(f, "initial", "base", Vector3(s.base_pose[0], s.base_pose[1], 0.0), walk_limits::kPosition);
    check_each(f, "initial", "base", Vector3(0.0, 0.0, s.base_pose[2]), walk_limits::kAngle);
    s.base_rate = vector3(f, "initial", "base_rate", s.base_rate);
    s.base_rate[2] *= angle_scale;
    check_each(f, "initial", "base_rate", s.base_rate, walk_limits::kRate);
  } else if (!s.biped) {
    f.fail("initial", "base", "missing: a robot other than the biped is placed by 'base = x z pitch'");
  }
  // q.<joint> and v.<joint>: once each (the key-value file allows repeated keys only where a reader asks).
  const std::pair<const char*, std::map<std::string, double>*> joints[] = {{"q.", &s.joint_angles},
                                                                          {"v.", &s.joint_rates}};
  for (const auto& [prefix, values] : joints) {
    const WalkLimit& limit = values == &s.joint_angles ? walk_limits::kAngle : walk_limits::kRate;
    for (const auto& e : f.entries("initial", prefix)) {
      const std::string joint = e.key.substr(2);
      if (values->count(joint)) f.fail(e, "given twice");
      (*values)[joint] = bounded_of(f, e, limit, angle_scale);
    }
  }

}

// [controller] and [feedback].
void read_controller(const KeyValueFile& f, WalkScenario& s) {
  // [controller]
  const std::string controller = choice(f, "controller", "type", "puppet", {"puppet", "zero", "feedback"});
  s.controller = controller == "puppet"     ? ControllerKind::Puppet
                 : controller == "feedback" ? ControllerKind::Feedback
                                            : ControllerKind::Zero;
  if (s.controller != ControllerKind::Zero) {
    s.puppet.period = bounded(f, "controller", "period", s.puppet.period, walk_limits::kPuppetPeriod);
    s.puppet.knee_force_amplitude = vector3(f, "controller", "knee_force", s.puppet.knee_force_amplitude);
    check_each(f, "controller", "knee_force", s.puppet.knee_force_amplitude, walk_limits::kForce);
    s.puppet.head_force = vector3(f, "controller", "head_force", s.puppet.head_force);
    check_each(f, "controller", "head_force", s.puppet.head_force, walk_limits::kForce);
    s.puppet.knee_force_joints =
        joint_numbers(f, "controller", "knee_force_joints", s.puppet.knee_force_joints, s.layout);
    s.puppet.head_force_joints =
        joint_numbers(f, "controller", "head_force_joints", s.puppet.head_force_joints, s.layout);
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
    for (const auto& [key, value] : fields) *value = bounded(f, "feedback", key, *value, walk_limits::kFeedbackValue);
    if (!(p.swing_duration > 0.0)) f.fail("feedback", "swing_duration", "must be positive (s)");
    if (!(p.hip_ahead_blend > 0.0)) f.fail("feedback", "hip_ahead_blend", "must be positive (m)");
    if (!(p.leg_segment > 0.0)) f.fail("feedback", "leg_segment", "must be positive (m)");
    if (!(p.cop_margin > 0.0 && p.cop_margin <= 1.0)) f.fail("feedback", "cop_margin", "must be in (0, 1]");
  }

}

// [run] and [output].
void read_run(const KeyValueFile& f, WalkScenario& s) {
  // [run]
  s.start_time = bounded(f, "run", "start", 0.0, walk_limits::kTime);
  s.end_time = bounded(f, "run", "end", s.end_time, walk_limits::kTime);
  if (!(s.end_time >= s.start_time)) f.fail("run", "end", "must not be before start");
  IntegratorOptions& o = s.integrator;
  const std::string integrator = choice(f, "run", "integrator", "cvode", {"cvode", "fixed"});
  o.kind = parse_integrator_kind(integrator, f.source());
  o.rtol = bounded(f, "run", "rtol", o.rtol, walk_limits::kRelativeTolerance);
  o.atol = bounded(f, "run", "atol", o.atol, walk_limits::kAbsoluteTolerance);
  // max_step and sample_interval: 0 (or, as before, a negative max_step) for none.
  o.max_step = f.number("run", "max_step", o.max_step);
  if (o.max_step > 0.0) o.max_step = bounded(f, "run", "max_step", o.max_step, walk_limits::kMaxStep);
  o.fixed_step = bounded(f, "run", "fixed_step", o.fixed_step, walk_limits::kFixedStep);
  o.jacobian_refresh =
      static_cast<int>(bounded_whole(f, "run", "jacobian_refresh", o.jacobian_refresh, walk_limits::kJacobianRefresh));
  o.sample_interval = f.number("run", "sample_interval", o.sample_interval);
  if (o.sample_interval != 0.0)
    o.sample_interval = bounded(f, "run", "sample_interval", o.sample_interval, walk_limits::kSampleInterval);
  o.project_every_step = f.boolean("run", "project_every_step", o.project_every_step);
  o.event_time_tolerance =
      bounded(f, "run", "event_time_tolerance", o.event_time_tolerance, walk_limits::kEventTimeTolerance);
  o.zeno_event_count =
      static_cast<int>(bounded_whole(f, "run", "zeno_events", o.zeno_event_count, walk_limits::kZenoEvents));
  o.zeno_window = bounded(f, "run", "zeno_window", o.zeno_window, walk_limits::kZenoWindow);
  o.max_events = bounded_whole(f, "run", "max_events", o.max_events, walk_limits::kMaxEvents);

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
  s.sole_heel = bounded(f, "robot", "sole_heel", s.sole_heel, walk_limits::kPosition);
  s.sole_toe = bounded(f, "robot", "sole_toe", s.sole_toe, walk_limits::kPosition);
  if (!(s.sole_heel < s.sole_toe)) f.fail("robot", "sole_toe", "must be greater than sole_heel");
  s.biped = f.boolean("robot", "biped", true);
  s.base = choice(f, "robot", "base", "planar", {"planar", "floating"}) == "floating" ? Base::Floating : Base::Planar;
  if (s.base == Base::Floating && s.biped)
    f.fail("robot", "base", "a floating base is for robots other than the biped (biped = no): the biped's gait "
                            "controllers are sagittal");
  read_contacts(f, s);
  if (f.has("robot", "turnover")) {
    std::istringstream in(f.text("robot", "turnover"));
    std::string frame;
    while (in >> frame) s.turnover_frames.push_back(frame);
  }

  // [physics]
  s.gravity = bounded(f, "physics", "gravity", s.gravity, walk_limits::kGravity);
  s.slope = f.number("physics", "slope", 0.0) * kDegree;
  if (!(std::abs(s.slope) < 0.5 * M_PI)) f.fail("physics", "slope", "must be between -90 and 90 (degrees)");
  if (s.base == Base::Floating && s.slope != 0.0)
    f.fail("physics", "slope", "tilts gravity for a planar robot; on a floating base the ground itself is inclined "
                               "([ground] incline = SLOPE HEADING)");
  s.override_damping = f.has("physics", "damping");
  s.damping = bounded(f, "physics", "damping", s.damping, walk_limits::kDamping);
  s.drift_rate = bounded(f, "physics", "drift_rate", s.drift_rate, walk_limits::kDriftRate);
  s.frictionless_impact = choice(f, "physics", "impact", "coulomb", {"coulomb", "frictionless"}) == "frictionless";

  read_ground(f, s);
  read_initial(f, s);
  read_controller(f, s);
  read_run(f, s);
  f.check_all_used();
  return s;
}

}  // namespace heeltoe
