// The contact simulator on Talos (example-robot-data, a 3-D floating base): standing 10 s on both flat feet under PD
// with contact-consistent gravity compensation; pushed on a floor of K = 0.05, both feet slide and stop; free fall
// and a frictionless slide keep their momentum invariants. Built only where the Pinocchio environment gives the URDF
// (HEELTOE_TALOS_URDF, tests/CMakeLists.txt).
#ifdef HEELTOE_TALOS_URDF

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/control/stance_pd.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"

using namespace heeltoe;

namespace {

constexpr double kGravity = 9.81;

// Talos as Pinocchio loads it (grippers' mimic joints independent); `damped` false drops the joints' damping.
Model talos(bool damped = true) {
  std::ifstream in(HEELTOE_TALOS_URDF);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  if (!damped) xml = std::regex_replace(xml, std::regex("<dynamics[^>]*/>"), "");
  UrdfOptions options;
  options.mimic_as_independent = true;
  Model m = load_urdf_string(xml, Base::Floating, HEELTOE_TALOS_URDF, options);
  m.set_gravity(Vector3(0.0, 0.0, -kGravity));
  return m;
}

struct Feet {
  ContactSet set;
  int left = -1, right = -1;
};

Feet talos_feet(const Model& model) {
  Feet f;
  f.left = f.set.add_sole_rectangle(model, "left_sole", "left_sole_link", -0.1, 0.1, -0.065, 0.065);
  f.right = f.set.add_sole_rectangle(model, "right_sole", "right_sole_link", -0.1, 0.1, -0.065, 0.065);
  return f;
}

// Knees bent, feet flat, both soles at height `height`: q (nq).
VectorX standing(const Model& model, double height = 0.0) {
  VectorX q = model.neutral_configuration();
  for (const char* side : {"left", "right"}) {
    const std::string leg = std::string("leg_") + side + "_";
    q[model.q_index(leg + "3_joint")] = -0.4;
    q[model.q_index(leg + "4_joint")] = 0.8;
    q[model.q_index(leg + "5_joint")] = -0.4;
  }
  Data data(model);
  forward_kinematics(model, data, q);
  const Frame& sole = model.frame(model.frame_index("left_sole_link"));
  const Vector3 p = data.body_placement[sole.body].act_point(sole.placement.translation);
  q[2] += height - p.z();
  return q;
}

struct Run {
  SimulationResult result;
  std::vector<ContactSample> samples;
};

// The run's event log, for the messages of failed checks.
std::string event_log(const ContactSimulator& sim) {
  std::ostringstream out;
  for (const ContactEvent& e : sim.events()) {
    out << e.time << ":";
    for (const Witness& w : e.fired) out << " [" << sim.describe(w) << "]";
    out << " -> " << sim.contacts().describe(e.after) << "; ";
  }
  return out.str();
}

Run simulate_run(ContactSimulator& sim, const std::vector<double>& x0, double t_end, IntegratorOptions options) {
  Run run;
  options.on_sample = [&](double t, const double* x, SampleKind) { run.samples.push_back(sim.sample(t, x)); };
  run.result = simulate(sim, 0.0, x0, t_end, options);
  return run;
}

ContactSimulatorOptions simulator_options(const IntegratorOptions& integrator) {
  return ContactSimulatorOptions::from(integrator, DriftControl::critically_damped(20.0), false);
}

// Sole positions (world) at q.
std::vector<Vector3> sole_positions(const Model& model, const Feet& f, const VectorX& q) {
  Data data(model);
  forward_kinematics(model, data, q);
  std::vector<Vector3> out;
  for (int c : {f.left, f.right})
    out.push_back(data.body_placement[f.set[c].body].act_point(f.set[c].placement.translation));
  return out;
}

// Gains that hold Talos up on its feet: critically damped about each joint's own inertia in the tree (ω = 20 rad/s),
// but the legs' joints stiffer than the robot's tipping over them (m g h ≈ 840 N m/rad about the ankles, while an
// ankle's own inertia in the tree, its foot, would give it 4 N m/rad): 3000 N m/rad, 300 N m s/rad.
PdGains standing_gains(const Model& model, const VectorX& q) {
  PdGains gains = critically_damped_gains(model, q, 20.0);
  for (const std::string& joint : model.joint_names())
    if (joint.rfind("leg_", 0) == 0) {
      gains.kp[model.v_index(joint)] = 3000.0;
      gains.kv[model.v_index(joint)] = 300.0;
    }
  return gains;
}

// Both feet flat and sticking where they stand, q projected onto those constraints.
ContactModes both_sticking(const Model& model, const Feet& f, const Ground& ground, VectorX& q, VectorX& v) {
  Data data(model);
  ContactModes modes = f.set.all_off();
  modes[f.left] = modes[f.right] = ContactState::sticking_at(Vector3::Zero());
  anchor_sticking_contacts(model, data, f.set, modes, q, ground);
  project_to_constraints(model, data, f.set, modes, ground, q, v);
  return modes;
}

}  // namespace

TEST_CASE("Talos stands 10 s on both flat feet under PD and gravity compensation: no motion, its weight on its "
          "feet, each centre of pressure inside its sole", "[hybrid][spatial][simulator][talos]") {
  const Model model = talos();
  Feet f = talos_feet(model);
  const Ground ground(0.0, 0.8);
  VectorX q = standing(model), v = VectorX::Zero(model.nv());
  const ContactModes stand = both_sticking(model, f, ground, q, v);
  StancePdController controller(model, f.set, {f.left, f.right}, standing_gains(model, q), q);
  // The fixed step (2 ms, projected onto the constraints after every step) for the 10 s; CVODE for 1 s, whose error
  // control at rest is limited by the rounding of the light joints' accelerations (docs/hybrid.md, known limits):
  // its state wanders by ~1e-12, which the stiff legs turn into ~2e-9 of the weight in the normal forces.
  IntegratorOptions io;
  io.kind = GENERATE(IntegratorKind::FixedStep, IntegratorKind::Cvode);
  io.sample_interval = 0.05;
  const bool fixed = io.kind == IntegratorKind::FixedStep;
  const double duration = fixed ? 10.0 : 1.0, force_tolerance = fixed ? 1e-9 : 1e-8;
  INFO(to_string(io.kind));
  ContactSimulator sim(model, f.set, ground, {}, controller, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, stand);
  REQUIRE(sim.modes()[f.left].mode == ContactMode::Sticking);
  REQUIRE(sim.modes()[f.right].mode == ContactMode::Sticking);
  const Run run = simulate_run(sim, x0, duration, io);
  INFO(run.result.message);
  INFO(event_log(sim));
  REQUIRE(run.result.completed());
  CHECK(sim.events().empty());
  REQUIRE(run.samples.back().time == Approx(duration));
  const double weight = model.total_mass() * kGravity;
  const std::vector<Vector3> feet0 = sole_positions(model, f, q);
  Data data(model);
  for (const ContactSample& s : run.samples) {
    // No motion: the base, the centre of mass and both soles where they started (1e-9 m).
    CHECK((s.q.head<3>() - q.head<3>()).norm() < 1e-9);
    CHECK((s.com - run.samples.front().com).norm() < 1e-9);
    const std::vector<Vector3> feet = sole_positions(model, f, s.q);
    for (int k = 0; k < 2; ++k) CHECK((feet[k] - feet0[k]).norm() < 1e-9);
    // The weight on the feet, each centre of pressure strictly inside its sole.
    CHECK(std::abs(s.forces[f.left].normal + s.forces[f.right].normal - weight) < force_tolerance * weight);
    forward_kinematics(model, data, s.q);
    for (int c : {f.left, f.right}) {
      const Matrix3 rotation = contact_frame_rotation(f.set[c], data.body_placement[f.set[c].body], ground);
      const SoleWrenchMargins m = sole_wrench_margins(f.set[c], rotation, s.forces[c]);
      CHECK(m.lift > 0.0);
      for (int e = 0; e < m.edges; ++e) CHECK(m.edge[e] > 0.0);
      CHECK(m.slip > 0.0);
      CHECK(m.spin > 0.0);
    }
  }
}

TEST_CASE("Talos pushed on a floor of K = 0.05: both feet slide, the slip stops, kinetic energy never rises across "
          "events", "[hybrid][spatial][simulator][talos]") {
  const Model model = talos();
  Feet f = talos_feet(model);
  const Ground ground(0.0, 0.05);
  VectorX q = standing(model), v = VectorX::Zero(model.nv());
  both_sticking(model, f, ground, q, v);
  StancePdController controller(model, f.set, {f.left, f.right}, standing_gains(model, q), q);
  // The whole robot moving at 0.25 m/s, both feet sliding with it.
  const Vector3 push(0.2, 0.15, 0.0);
  v.segment<3>(3) = push;   // the base frame is the world's (identity orientation)
  ContactModes proposed = f.set.all_off();
  proposed[f.left] = proposed[f.right] = ContactState::sliding_along(push.normalized());
  IntegratorOptions io;
  io.sample_interval = 0.02;
  ContactSimulator sim(model, f.set, ground, {}, controller, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, proposed);
  REQUIRE(sim.modes()[f.left].mode == ContactMode::Sliding);
  REQUIRE(sim.modes()[f.right].mode == ContactMode::Sliding);
  const Run run = simulate_run(sim, x0, 1.5, io);
  INFO(run.result.message);
  INFO(event_log(sim));
  REQUIRE(run.result.completed());
  bool stopped[2] = {false, false};
  double first_stop = 1e9;
  for (const ContactEvent& e : sim.events()) {
    CHECK(e.energy_after <= e.energy_before * (1.0 + 1e-12) + 1e-12);
    for (const Witness& w : e.fired)
      if (w.kind == WitnessKind::Slip) {
        stopped[w.index == f.left ? 0 : 1] = true;
        first_stop = std::min(first_stop, e.time);
      }
  }
  CHECK(stopped[0]);
  CHECK(stopped[1]);
  // While both slide, friction −K f_n û on each foot decelerates the centre of mass at K g (the normal forces carry
  // the weight, up to the sway of its body: 3 %): the slip stops near |v₀| / (K g).
  const double k = 0.05, speed = push.norm();
  CHECK(first_stop == Approx(speed / (k * kGravity)).epsilon(0.02));
  for (const ContactSample& s : run.samples) {
    if (s.time >= first_stop) break;
    const Vector2 expected = (speed - k * kGravity * s.time) * push.head<2>().normalized();
    CHECK((s.com_velocity.head<2>() - expected).norm() < 0.03 * speed);
  }
  // At the end both feet stick and the robot has come (nearly) to rest.
  CHECK(sim.modes()[f.left].mode == ContactMode::Sticking);
  CHECK(sim.modes()[f.right].mode == ContactMode::Sticking);
  CHECK(run.samples.back().kinetic < 1e-3 * run.samples.front().kinetic);
}

TEST_CASE("Talos in free fall keeps its angular momentum about the centre of mass and its energy, its linear "
          "momentum grows by m g t", "[hybrid][spatial][simulator][talos]") {
  const Model model = talos(false);
  Feet f = talos_feet(model);
  const Ground ground(0.0, 0.8);
  VectorX q = standing(model, 2.0), v = VectorX::Zero(model.nv());
  v.head<3>() = Vector3(0.3, -0.2, 0.5);
  v.segment<3>(3) = Vector3(0.1, 0.0, 0.2);
  for (int i = 6; i < model.nv(); ++i) v[i] = 0.4 * std::sin(1.7 * i);
  IntegratorOptions io;
  io.rtol = 1e-11;
  io.atol = 1e-12;
  io.sample_interval = 0.02;
  ZeroController zero;
  ContactSimulator sim(model, f.set, ground, {}, zero, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, f.set.all_off());
  const Run run = simulate_run(sim, x0, 0.3, io);
  REQUIRE(run.result.completed());
  Data data(model);
  const ContactSample& first = run.samples.front();
  const Vector6 h0 = total_momentum(model, data, first.q, first.v);
  const Vector3 l0 = h0.head<3>() - first.com.cross(Vector3(h0.tail<3>()));
  const double e0 = first.kinetic + first.potential, mass = model.total_mass();
  for (const ContactSample& s : run.samples) {
    const Vector6 h = total_momentum(model, data, s.q, s.v);
    const Vector3 l = h.head<3>() - s.com.cross(Vector3(h.tail<3>()));
    CHECK((l - l0).norm() < 1e-8 * (1.0 + l0.norm()));
    CHECK(std::abs(s.kinetic + s.potential - e0) < 1e-8 * first.kinetic);
    CHECK((h.tail<3>() - h0.tail<3>() - mass * model.gravity() * s.time).norm() < 1e-8 * mass);
  }
}

TEST_CASE("Talos sliding and turning on a frictionless floor keeps its horizontal momentum and its vertical angular "
          "momentum about the centre of mass", "[hybrid][spatial][simulator][talos]") {
  const Model model = talos();
  Feet f = talos_feet(model);
  const Ground ground(0.0, 0.0);
  VectorX q = standing(model), v = VectorX::Zero(model.nv());
  both_sticking(model, f, ground, q, v);
  StancePdController controller(model, f.set, {f.left, f.right}, standing_gains(model, q), q);
  v.head<3>() = Vector3(0.0, 0.0, 0.4);
  v.segment<3>(3) = Vector3(0.3, -0.1, 0.0);
  // Each foot moves with the turning base: propose sliding along its own velocity.
  Data data(model);
  forward_kinematics(model, data, q, v);
  ContactModes proposed = f.set.all_off();
  for (int c : {f.left, f.right}) {
    const ContactKinematics k = contact_kinematics(model, data, f.set[c], ground);
    proposed[c] = ContactState::sliding_along(k.tangential_velocity.normalized());
  }
  IntegratorOptions io;
  io.rtol = 1e-10;
  io.atol = 1e-12;
  io.sample_interval = 0.02;
  ContactSimulator sim(model, f.set, ground, {}, controller, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, proposed);
  REQUIRE(sim.modes()[f.left].mode == ContactMode::Sliding);
  const Run run = simulate_run(sim, x0, 1.0, io);
  INFO(run.result.message);
  INFO(event_log(sim));
  REQUIRE(run.result.completed());
  const ContactSample& first = run.samples.front();
  const Vector6 h0 = total_momentum(model, data, first.q, first.v);
  const double lz0 = (h0.head<3>() - first.com.cross(Vector3(h0.tail<3>()))).z();
  for (const ContactSample& s : run.samples) {
    const Vector6 h = total_momentum(model, data, s.q, s.v);
    CHECK((h.segment<2>(3) - h0.segment<2>(3)).norm() < 1e-8 * model.total_mass());
    CHECK(std::abs((h.head<3>() - s.com.cross(Vector3(h.tail<3>()))).z() - lz0) < 1e-8 * (1.0 + std::abs(lz0)));
  }
}

#endif  // HEELTOE_TALOS_URDF
