// The toe biped's first steps (docs/toe_walking.md, "One step"): a footstep plan, its ZMP by preview control, the
// swing foot's trajectory and the legs by the closed-form IK, tracked on the contacts with a load weight per foot;
// the swing foot's lift and landing happen through the simulator's witnesses.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/control/footstep_tracking.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/planning/toe_biped_walk.hpp"
#include "toe_biped_test_model.hpp"

using namespace heeltoe;
using test::hernandez;
using test::event_log;

namespace {

constexpr double kGravity = 9.81;

// The rear soles' frame origins (x, y) at q (right, left).
std::array<Eigen::Vector2d, 2> ankles_of(const Model& model, const ToeBipedFeet& feet, const VectorX& q) {
  Data data(model);
  forward_kinematics(model, data, q);
  std::array<Eigen::Vector2d, 2> a;
  for (int side = 0; side < 2; ++side) {
    const Contact& c = feet.set[feet.rear[side]];
    a[side] = data.body_placement[c.body].act_point(c.placement.translation).head<2>();
  }
  return a;
}

// One run of a footstep plan from the standing posture: what the test checks.
struct StepRun {
  SimulationResult result;
  std::string log;
  std::vector<FootEvent> foot_events;
  std::vector<ContactSample> samples;
  ContactModes final_modes;
  double com_error = 0.0;      // largest |c_xy − c_plan| over the run (m)
  double wall_time = 0.0;      // s, simulation only
  std::array<Eigen::Vector2d, 2> final_ankles;
};

StepRun run_plan(const Model& model, const ToeBipedFeet& feet, const Ground& ground, const VectorX& q0,
                 const FootstepPlan& plan, double end = -1.0) {
  ZmpPreviewParameters preview;
  preview.time_step = 0.005;
  const ToeBipedWalkReference walk = plan_toe_biped_walk(model, q0, plan, preview);
  const MotionReference motion(model, 0.0, walk.time_step, walk.configurations);
  // Computed torque at 20 rad/s, critically damped (as the weight shift of test_contact_tracking.cpp).
  const PdGains gains{VectorX::Constant(model.nv(), 400.0), VectorX::Constant(model.nv(), 40.0)};
  const DriftControl drift = DriftControl::critically_damped(20.0);
  FootstepTrackingController controller(model, feet, ground, motion, plan, gains, drift);
  Data data(model);
  VectorX q = q0, v = VectorX::Zero(model.nv());
  ContactModes stand = feet.set.all_off();
  for (int c : {feet.rear[0], feet.rear[1]}) stand[c] = ContactState::sticking_at(Vector3::Zero());
  anchor_sticking_contacts(model, data, feet.set, stand, q, ground);
  project_to_constraints(model, data, feet.set, stand, ground, q, v);
  IntegratorOptions io;
  io.kind = IntegratorKind::FixedStep;
  io.sample_interval = walk.time_step;
  ContactSimulator sim(model, feet.set, ground, {}, controller, ContactSimulatorOptions::from(io, drift, false));
  StepRun run;
  io.on_sample = [&](double t, const double* x, SampleKind) { run.samples.push_back(sim.sample(t, x)); };
  // HEELTOE_DEBUG_STEPS=1 traces each event as it happens, with the witnesses that fired.
  if (std::getenv("HEELTOE_DEBUG_STEPS"))
    io.on_event = [&](const Event& e) {
      std::fprintf(stderr, "event %.6f [%s] -> %s\n", e.time, e.condition.c_str(), sim.mode_name().c_str());
    };
  const auto wall = std::chrono::steady_clock::now();
  const std::vector<double> x0 = sim.start(0.0, q, v, stand);
  run.result = simulate(sim, 0.0, x0, end > 0.0 ? end : motion.end(), io);
  run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  run.log = event_log(sim);
  run.foot_events = controller.foot_events();
  run.final_modes = sim.modes();
  for (const ContactSample& s : run.samples) {
    const int k = std::min<int>(static_cast<int>(std::lround(s.time / walk.time_step)),
                                static_cast<int>(walk.configurations.size()) - 1);
    const Eigen::Vector2d plan_com(walk.x.com[k].x(), walk.y.com[k].x());
    run.com_error = std::max(run.com_error, (s.com.head<2>() - plan_com).norm());
  }
  if (!run.samples.empty()) run.final_ankles = ankles_of(model, feet, run.samples.back().q);
  return run;
}

}  // namespace

// The one-step plan: 6 cm forward with the right foot, the hips 0.5 m above the ankles (2 cm lower than the
// standing posture's: with the waist over the stance foot, the swing ankle 6 cm ahead at the landing is out of the
// leg's reach at 0.52 m), the CoM over the ankles.
struct OneStep {
  Model model = hernandez();
  ToeBipedFeet feet = toe_biped_feet(model);
  Ground ground{0.0, 0.6};
  VectorX q0;
  std::array<Eigen::Vector2d, 2> start;
  OneStep() {
    ToeBipedStance stance;
    stance.hip_height = 0.50;
    q0 = toe_biped_centred(model, toe_biped_standing(model, stance));
    start = ankles_of(model, feet, q0);
  }
  FootstepPlan plan() const { return FootstepPlan(start, {{0, start[0] + Eigen::Vector2d(0.06, 0.0)}}); }
};

TEST_CASE("the toe biped unloads its right foot before a step, without an event",
          "[hybrid][spatial][simulator][footsteps][toe_biped]") {
  const OneStep one;
  const FootstepPlan plan = one.plan();
  const double end = plan.lift_time(0) - 0.01;
  const StepRun run = run_plan(one.model, one.feet, one.ground, one.q0, plan, end);
  INFO(run.result.message);
  INFO(run.log);
  REQUIRE(run.result.completed());
  CHECK(run.foot_events.empty());
  CHECK(run.log.empty());
  // During the shift the right sole carries w N / 2 (N the total normal force), no friction and no moment.
  const double weight = one.model.total_mass() * kGravity;
  double load_error = 0.0, moment = 0.0, tangential = 0.0;
  for (const ContactSample& s : run.samples) {
    if (s.time < plan.shift_time(0) + 0.01) continue;
    const ContactForce& right = s.forces[one.feet.rear[0]];
    const double total = right.normal + s.forces[one.feet.rear[1]].normal;
    load_error = std::max(load_error, std::abs(right.normal - plan.load_weight(0, s.time) * 0.5 * total));
    moment = std::max(moment, right.torque.norm());
    tangential = std::max(tangential, (right.force - right.force.dot(Vector3::UnitZ()) * Vector3::UnitZ()).norm());
  }
  WARN("right load error " << load_error << " N, moment " << moment << " N m, tangential " << tangential
                           << " N, CoM error " << run.com_error << " m");
  CHECK(load_error < 1e-6 * weight);
  CHECK(moment < 1e-6 * weight);
  CHECK(tangential < 1e-6 * weight);
  CHECK(run.com_error < 1e-2);
  // The right foot's last sample carries about 1 % of the weight (w = 0.0125 at 10 ms before the lift).
  CHECK(run.samples.back().forces[one.feet.rear[0]].normal < 0.02 * weight);
}

TEST_CASE("the toe biped lifts its right foot at the planned lift and swings it along the plan",
          "[hybrid][spatial][simulator][footsteps][toe_biped]") {
  const OneStep one;
  const FootstepPlan plan = one.plan();
  const double end = plan.landing_time(0) - 0.1;
  const StepRun run = run_plan(one.model, one.feet, one.ground, one.q0, plan, end);
  INFO(run.result.message);
  INFO(run.log);
  REQUIRE(run.result.completed());
  // One foot event: the right foot's lift, at the instant its load weight crosses zero (the whole wrench of its sole
  // reaches zero there and every margin with it; the foot's edges carry its weight too, so none of them takes its
  // load instead: before that, the sole tipped onto its right edge, that edge took the full load and the foot chattered
  // between its toe edge and a corner).
  REQUIRE(run.foot_events.size() == 1);
  CHECK(run.foot_events[0].foot == 0);
  CHECK(run.foot_events[0].lifted);
  CHECK(std::abs(run.foot_events[0].time - plan.lift_time(0)) < 1e-3);
  // In the air at the end: none of the right foot's contacts (soles, edges, corners) is active; the left sole sticks.
  for (int sole : {one.feet.rear[0], one.feet.toe[0]})
    for (int i : one.feet.set.with_alternatives(sole)) CHECK_FALSE(run.final_modes[i].active());
  CHECK(run.final_modes[one.feet.rear[1]].mode == ContactMode::Sticking);
  // The swing ankle (the rear sole's origin) follows the plan's bump, 2 cm high.
  Data data(one.model);
  const Contact& right = one.feet.set[one.feet.rear[0]];
  double swing_error = 0.0, height = 0.0;
  for (const ContactSample& s : run.samples) {
    if (s.time < plan.lift_time(0) + 0.02) continue;
    forward_kinematics(one.model, data, s.q);
    const Vector3 ankle = data.body_placement[right.body].act_point(right.placement.translation);
    swing_error = std::max(swing_error, (ankle - plan.ankle(0, s.time)).norm());
    height = std::max(height, ankle.z());
  }
  WARN("swing: ankle error " << swing_error << " m, height " << height << " m, CoM error " << run.com_error << " m");
  CHECK(swing_error < 5e-3);
  CHECK(height > 0.015);
  CHECK(run.com_error < 1e-2);
}

// The whole step (docs/toe_walking.md "One step"), with the plan's soft touchdown (the ankle's end 0.5 mm below the
// ground; at 1 mm or 2 mm the landing's impact releases the stance foot: the docs' "landing").
TEST_CASE("the toe biped takes one step forward: the right foot lifts and lands through the simulator's witnesses "
          "and the robot stands after it", "[hybrid][spatial][simulator][footsteps][toe_biped]") {
  const OneStep one;
  const Model& model = one.model;
  const ToeBipedFeet& feet = one.feet;
  const std::array<Eigen::Vector2d, 2>& start = one.start;
  const FootstepPlan plan = one.plan();
  const StepRun run = run_plan(model, feet, one.ground, one.q0, plan);
  INFO(run.result.message);
  INFO(run.log);
  REQUIRE(run.result.completed());
  // The right foot lifted once, near the planned lift, and landed once, near the planned landing; the left foot
  // never moved.
  REQUIRE(run.foot_events.size() == 2);
  CHECK(run.foot_events[0].foot == 0);
  CHECK(run.foot_events[0].lifted);
  CHECK(std::abs(run.foot_events[0].time - plan.lift_time(0)) < 0.05);
  CHECK(run.foot_events[1].foot == 0);
  CHECK_FALSE(run.foot_events[1].lifted);
  CHECK(std::abs(run.foot_events[1].time - plan.landing_time(0)) < 0.1);
  // Standing after it: both rear soles down, the right one where it was planned to land, at rest, level.
  CHECK(run.final_modes[feet.rear[0]].active());
  CHECK(run.final_modes[feet.rear[1]].active());
  CHECK((run.final_ankles[0] - plan.step(0).target).norm() < 5e-3);
  CHECK((run.final_ankles[1] - start[1]).norm() < 1e-3);
  const ContactSample& last = run.samples.back();
  CHECK(last.v.norm() < 1e-2);
  const Eigen::Quaterniond base(last.q[6], last.q[3], last.q[4], last.q[5]);
  CHECK(Eigen::AngleAxisd(base).angle() < 0.02);
  INFO("CoM error " << run.com_error << " m, wall time " << run.wall_time << " s");
  CHECK(run.com_error < 1e-2);
  WARN("one step: CoM error " << run.com_error << " m; events " << run.log << "; wall " << run.wall_time << " s");
}

TEST_CASE("a footstep plan: its ZMP goes to the stance ankle before each lift, the swing ankle lands on its "
          "footstep, the lifting foot's weight crosses zero at the lift, bad input is named", "[planning][footsteps]") {
  const std::array<Eigen::Vector2d, 2> start{{Eigen::Vector2d(0.0, -0.075), Eigen::Vector2d(0.0, 0.075)}};
  const FootstepTiming timing;
  const FootstepPlan plan(start, {{0, Eigen::Vector2d(0.06, -0.075)}, {1, Eigen::Vector2d(0.12, 0.075)}});
  REQUIRE(plan.steps() == 2);
  CHECK(plan.lift_time(0) == Approx(timing.lead_in + timing.double_support));
  CHECK(plan.landing_time(1) == Approx(timing.lead_in + 2.0 * (timing.double_support + timing.single_support)));
  // The ZMP: midpoint in the lead-in, the left ankle through the first swing, the right (landed) ankle through the
  // second, the new midpoint at the end.
  CHECK((plan.zmp(1.0) - Eigen::Vector2d(0.0, 0.0)).norm() < 1e-12);
  CHECK((plan.zmp(plan.lift_time(0) + 0.1) - start[1]).norm() < 1e-12);
  CHECK((plan.zmp(plan.lift_time(1) + 0.1) - plan.step(0).target).norm() < 1e-12);
  CHECK((plan.zmp(plan.end()) - Eigen::Vector2d(0.09, 0.0)).norm() < 1e-12);
  // The swing ankle: on the ground at the lift, up in mid-swing, on its footstep landing_depth down at the landing,
  // back on the ground after the next double support; the stance ankle does not move.
  CHECK((plan.ankle(0, plan.lift_time(0)) - Eigen::Vector3d(0.0, -0.075, 0.0)).norm() < 1e-12);
  const Eigen::Vector3d mid = plan.ankle(0, plan.lift_time(0) + 0.5 * timing.single_support);
  CHECK(mid.z() == Approx(timing.lift_height - 0.5 * timing.landing_depth));
  CHECK(mid.x() == Approx(0.03));
  CHECK((plan.ankle(0, plan.landing_time(0)) - Eigen::Vector3d(0.06, -0.075, -timing.landing_depth)).norm() < 1e-12);
  CHECK((plan.ankle(0, plan.end()) - Eigen::Vector3d(0.06, -0.075, 0.0)).norm() < 1e-12);
  CHECK((plan.ankle(1, plan.lift_time(1)) - Eigen::Vector3d(0.0, 0.075, 0.0)).norm() < 1e-12);
  // Weights: 1 standing, 0 at the lift, −weight_floor beyond, 1 from landing − landing_lead.
  CHECK(plan.load_weight(0, 1.0) == 1.0);
  CHECK(plan.load_weight(0, plan.lift_time(0)) == Approx(0.0).margin(1e-12));
  CHECK(plan.load_weight(0, plan.lift_time(0) + 0.3) == Approx(-timing.weight_floor));
  CHECK(plan.load_weight(0, plan.landing_time(0) - 0.5 * timing.landing_lead) == 1.0);
  CHECK(plan.load_weight(1, plan.lift_time(0)) == 1.0);
  // Bad input.
  CHECK_THROWS_WITH(FootstepPlan(start, {{2, Eigen::Vector2d::Zero()}}), Catch::Contains("step 0 moves foot 2"));
  FootstepTiming bad;
  bad.single_support = -1.0;
  CHECK_THROWS_WITH(FootstepPlan(start, {}, bad), Catch::Contains("timing.single_support"));
  CHECK_THROWS_WITH(plan.ankle(3, 0.0), Catch::Contains("foot 3"));
}
