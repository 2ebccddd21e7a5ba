// The walking simulator on the paper's robot: the free-fall checks of seed 001 Fig. 8 and 9 (energy, momentum),
// constraint drift and impacts over the whole walking run, every phase change logged, the fixed-step twin, and an
// allocation-free right-hand side.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "allocation_counter.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "shipped_scenario.hpp"

namespace {

using heeltoe::WalkSample;

using test::scenario_path;
using test::quiet_scenario;

// A shipped free-fall scenario with D = 0 and tight tolerances, sampled every 5 ms: the conservation tests' set-up.
heeltoe::WalkScenario undamped_scenario(const std::string& name) {
  heeltoe::WalkScenario s = quiet_scenario(name);
  s.override_damping = true;
  s.damping = 0.0;
  s.integrator.rtol = 1e-10;
  s.integrator.atol = 1e-12;
  s.integrator.sample_interval = 0.005;
  return s;
}

// Samples of a run up to (and including the state just before) its first event.
struct FirstFlight {
  std::vector<WalkSample> samples;
  heeltoe::WalkRunResult run;
};

FirstFlight until_first_event(const heeltoe::WalkScenario& scenario, heeltoe::Walker* probe = nullptr) {
  FirstFlight out;
  bool event_seen = false;
  heeltoe::WalkRunOptions options;
  options.on_sample = [&](const WalkSample& s) {
    if (!event_seen) out.samples.push_back(s);
  };
  heeltoe::WalkScenario sc = scenario;
  sc.integrator.on_event = nullptr;
  // The walker's event log tells when the first event happened; samples after it are dropped below.
  out.run = heeltoe::run_walk(sc, options);
  (void)probe;
  if (!out.run.events.empty()) {
    const double t_event = out.run.events.front().time;
    std::vector<WalkSample> kept;
    for (const WalkSample& s : out.samples)
      if (s.time <= t_event && s.phase == out.run.phases.front()) kept.push_back(s);
    out.samples = kept;
  }
  return out;
}

double total_energy(const WalkSample& s) { return s.kinetic + s.potential; }

}  // namespace

TEST_CASE("free fall of phase I' (Fig. 8), tau = 0, D = 0: energy conserved until the first event", "[walker]") {
  heeltoe::WalkScenario s = undamped_scenario("maeba_free_fall_toe.scn");
  const FirstFlight f = until_first_event(s);
  INFO(f.run.simulation.message);
  REQUIRE(f.run.phases.front() == "I'");
  REQUIRE(f.samples.size() > 20);
  const double e0 = total_energy(f.samples.front());
  double worst = 0.0, kinetic_max = 0.0;
  for (const WalkSample& w : f.samples) {
    worst = std::max(worst, std::abs(total_energy(w) - e0) / std::abs(e0));
    kinetic_max = std::max(kinetic_max, w.kinetic);
  }
  INFO("first event at t = " << (f.run.events.empty() ? -1.0 : f.run.events.front().time) << " s, kinetic max "
                             << kinetic_max << " J, relative energy error " << worst);
  CHECK(worst < 1e-6);
  CHECK(kinetic_max > 1.0);   // it really falls
}

TEST_CASE("free fall of phase III (Fig. 9) with f_t = 0: energy and horizontal momentum conserved", "[walker]") {
  SECTION("frictionless ground everywhere: both soles slide, horizontal momentum and energy conserved") {
    heeltoe::WalkScenario s = undamped_scenario("maeba_free_fall_slide.scn");
    s.ground = {heeltoe::GroundRegion{0.0, 0.0, 0.0, "frictionless"}};
    const FirstFlight f = until_first_event(s);
    INFO(f.run.simulation.message);
    REQUIRE(f.samples.size() > 20);
    // The legs spread: the rear foot slides back, the front one forward (no phase of the paper: nothing sticks).
    CHECK(f.run.phases.front() == "rear flat sliding back + front flat sliding forward");
    heeltoe::Walker walker(s);
    heeltoe::Data data(walker.model());
    const double mass = walker.model().total_mass();
    double momentum_scale = 0.0, momentum_drift = 0.0, energy_drift = 0.0;
    const double e0 = total_energy(f.samples.front());
    const double p0 = heeltoe::total_momentum(walker.model(), data, f.samples.front().q, f.samples.front().v)[3];
    for (const WalkSample& w : f.samples) {
      const heeltoe::Vector6 p = heeltoe::total_momentum(walker.model(), data, w.q, w.v);
      momentum_scale = std::max(momentum_scale, mass * w.com_velocity.norm());
      momentum_drift = std::max(momentum_drift, std::abs(p[3] - p0));
      energy_drift = std::max(energy_drift, std::abs(total_energy(w) - e0) / std::abs(e0));
      // Nothing pushes sideways: every tangential force is zero.
      for (const heeltoe::ContactForce& c : w.forces) CHECK(c.tangential == 0.0);
    }
    INFO("momentum scale " << momentum_scale << " kg m/s, drift " << momentum_drift << ", energy drift "
                           << energy_drift);
    CHECK(momentum_scale > 1.0);
    CHECK(momentum_drift < 1e-6 * momentum_scale);
    CHECK(energy_drift < 1e-6);
  }
  SECTION("the paper's reading: rear foot sticks, front foot slides without friction (phase III)") {
    heeltoe::WalkScenario s = undamped_scenario("maeba_free_fall_slide.scn");
    const FirstFlight f = until_first_event(s);
    INFO(f.run.simulation.message);
    REQUIRE(f.run.phases.front() == "III");
    REQUIRE(f.samples.size() > 20);
    const double e0 = total_energy(f.samples.front());
    double energy_drift = 0.0;
    for (const WalkSample& w : f.samples)
      energy_drift = std::max(energy_drift, std::abs(total_energy(w) - e0) / std::abs(e0));
    CHECK(energy_drift < 1e-6);
  }
}

TEST_CASE("the paper's walking run: drift, impacts and every phase change logged", "[walker]") {
  for (heeltoe::IntegratorKind kind : {heeltoe::IntegratorKind::Cvode, heeltoe::IntegratorKind::FixedStep}) {
    heeltoe::WalkScenario s = quiet_scenario("maeba_walk.scn");
    s.integrator.kind = kind;
    std::vector<WalkSample> samples;
    heeltoe::WalkRunOptions options;
    options.on_sample = [&](const WalkSample& w) { samples.push_back(w); };
    const heeltoe::WalkRunResult run = heeltoe::run_walk(s, options);
    INFO(heeltoe::to_string(kind) << ": " << run.simulation.message);
    REQUIRE(run.succeeded);
    CHECK((run.turned_over || run.simulation.time == s.end_time));
    REQUIRE(!run.events.empty());
    // |C(q)| over the whole run.
    CHECK(run.max_position_residual < 1e-8);
    // Every phase change in the sample stream happens at an event, and every event is in the log.
    for (std::size_t k = 1; k < samples.size(); ++k) {
      if (samples[k].phase == samples[k - 1].phase) continue;
      const double t = samples[k].time;
      CHECK(samples[k - 1].time == t);
      bool logged = false;
      for (const heeltoe::WalkEvent& e : run.events)
        if (e.time == t && e.to == samples[k].phase) logged = true;
      CHECK(logged);
    }
    // The log is a chain: each event starts where the previous one ended.
    for (std::size_t k = 1; k < run.events.size(); ++k) CHECK(run.events[k].from == run.events[k - 1].to);
    // Resets never add kinetic energy (impacts are plastic, projections remove velocity).
    for (const heeltoe::WalkEvent& e : run.events) CHECK(e.energy_after <= e.energy_before * (1.0 + 1e-12) + 1e-12);
  }
}

TEST_CASE("after every impact the contact velocities vanish", "[walker]") {
  heeltoe::WalkScenario s = quiet_scenario("maeba_walk.scn");
  heeltoe::Walker walker(s);
  std::vector<double> x = walker.initial_state();
  heeltoe::IntegratorOptions o = s.integrator;
  int after_events = 0;
  double worst = 0.0;
  o.on_sample = [&](double t, const double* state, heeltoe::SampleKind kind) {
    if (kind != heeltoe::SampleKind::AfterEvent || walker.phase().empty()) return;
    const heeltoe::WalkSample w = walker.sample(t, state);
    worst = std::max(worst, w.residual.velocity);
    ++after_events;
  };
  const heeltoe::SimulationResult r = heeltoe::simulate(walker, s.start_time, x, s.end_time, o);
  INFO(r.message);
  CHECK(after_events >= 2);
  CHECK(worst < 1e-10);
}

TEST_CASE("the walker's right-hand side does not allocate", "[walker]") {
  using heeltoe::test::AllocationCounter;
  if (!AllocationCounter::available()) return;
  // The puppet and the feedback controller; a new point, then the same point again (the solve is skipped).
  for (const char* file : {"maeba_walk.scn", "maeba_walk_feedback.scn"}) {
    INFO(file);
    heeltoe::WalkScenario s = quiet_scenario(file);
    heeltoe::Walker walker(s);
    const std::vector<double> x = walker.initial_state();
    std::vector<double> xdot(x.size()), g(walker.guard_count());
    walker.derivative(0.1, x.data(), xdot.data());
    AllocationCounter::start();
    walker.derivative(0.2, x.data(), xdot.data());
    walker.guards(0.2, x.data(), g.data());
    walker.guards(0.3, x.data(), g.data());
    walker.derivative(0.3, x.data(), xdot.data());
    CHECK(AllocationCounter::stop() == 0);
    // The counter sees the allocations it should.
    AllocationCounter::start();
    std::vector<double> v(walker.state_size());
    CHECK(AllocationCounter::stop() > 0);
    CHECK(v.size() == x.size());
  }
}

TEST_CASE("the walker solves again only at a new point, and gives what a fresh walker gives", "[walker]") {
  heeltoe::WalkScenario s = quiet_scenario("maeba_walk_feedback.scn");
  heeltoe::Walker walker(s), fresh(s);
  std::vector<double> x = walker.initial_state();
  fresh.initial_state();
  const int n = walker.guard_count();
  std::vector<double> xdot(x.size()), xdot_fresh(x.size()), g(n), g_fresh(n);
  const long start = walker.solves();
  walker.derivative(0.5, x.data(), xdot.data());
  walker.guards(0.5, x.data(), g.data());            // the same point: no new solve
  CHECK(walker.solves() == start + 1);
  fresh.guards(0.5, x.data(), g_fresh.data());
  CHECK(g == g_fresh);
  walker.derivative(0.5, x.data(), xdot.data());
  CHECK(walker.solves() == start + 1);
  // One ulp in one coordinate, or another time, is a new point.
  x[4] = std::nextafter(x[4], 1.0);
  walker.guards(0.5, x.data(), g.data());
  CHECK(walker.solves() == start + 2);
  walker.derivative(0.6, x.data(), xdot.data());
  CHECK(walker.solves() == start + 3);
  fresh.derivative(0.6, x.data(), xdot_fresh.data());
  CHECK(xdot == xdot_fresh);
  // A projection may change the state and the workspaces: the next call solves again.
  walker.project(0.6, x.data());
  walker.derivative(0.6, x.data(), xdot.data());
  CHECK(walker.solves() == start + 4);
  fresh.derivative(0.6, x.data(), xdot_fresh.data());
  CHECK(xdot == xdot_fresh);
  // A sample reads the solve, then leaves other kinematics in the workspace: guards after it solve again.
  const long before = walker.solves();
  walker.sample(0.6, x.data());
  CHECK(walker.solves() == before);
  walker.guards(0.6, x.data(), g.data());
  CHECK(walker.solves() == before + 1);
  fresh.guards(0.6, x.data(), g_fresh.data());
  CHECK(g == g_fresh);
}

// Quick timings (hidden: run with `heeltoe_tests "[.benchmark]"`); the measured tables of docs/benchmarks.md and
// docs/results_maeba.md come from bench/walk (heeltoe_walk_timing).
TEST_CASE("walker timings: one right-hand side (puppet torque + KKT solve), one guard evaluation, whole runs",
          "[.benchmark]") {
  using Clock = std::chrono::steady_clock;
  heeltoe::WalkScenario s = quiet_scenario("maeba_walk.scn");
  heeltoe::Walker walker(s);
  const std::vector<double> x = walker.initial_state();
  std::vector<double> xdot(x.size()), g(walker.guard_count());
  // Two states in turn, so that no call repeats the previous q (the solver would keep M and its factor).
  std::vector<double> x2 = x;
  x2[0] += 1e-6;
  const int n = 20000;
  auto start = Clock::now();
  for (int i = 0; i < n; ++i) walker.derivative(1e-6 * i, (i % 2 ? x2 : x).data(), xdot.data());
  const double rhs = std::chrono::duration<double>(Clock::now() - start).count() / n;
  start = Clock::now();
  for (int i = 0; i < n; ++i) walker.guards(1e-6 * i, (i % 2 ? x2 : x).data(), g.data());
  const double guards = std::chrono::duration<double>(Clock::now() - start).count() / n;
  WARN("phase " << walker.phase() << ": one right-hand side " << rhs * 1e6 << " us, one guard evaluation ("
                << walker.guard_count() << " guards) " << guards * 1e6 << " us");
  for (heeltoe::IntegratorKind kind : {heeltoe::IntegratorKind::Cvode, heeltoe::IntegratorKind::FixedStep}) {
    heeltoe::WalkScenario run_scenario = heeltoe::load_walk_scenario(scenario_path("maeba_walk.scn"));
    run_scenario.integrator.kind = kind;
    run_scenario.state_csv = std::string(HEELTOE_TEST_OUTPUT_DIR) + "/bench_state.csv";
    run_scenario.events_csv = std::string(HEELTOE_TEST_OUTPUT_DIR) + "/bench_events.csv";
    double best = 1e9;
    heeltoe::WalkRunResult r;
    for (int k = 0; k < 5; ++k) {
      r = heeltoe::run_walk(run_scenario);
      best = std::min(best, r.wall_seconds);
    }
    WARN(heeltoe::to_string(kind) << ": " << r.simulation.message << "; best of 5: " << best << " s wall, "
                                  << r.simulation.stats.steps << " steps, " << r.solves << " KKT solves, "
                                  << r.simulation.stats.rhs_evaluations << " right-hand sides, " << r.state_rows
                                  << " CSV rows");
  }
}

TEST_CASE("the walker names what is wrong in a scenario", "[walker]") {
  heeltoe::WalkScenario s = quiet_scenario("maeba_walk.scn");
  s.joint_angles["left_elbow"] = 0.1;
  heeltoe::Walker walker(s);
  CHECK_THROWS_WITH(walker.initial_state(), Catch::Contains("q.left_elbow: no joint 'left_elbow'"));
  heeltoe::WalkScenario t = quiet_scenario("maeba_walk.scn");
  t.turnover_frames.push_back("tail");
  CHECK_THROWS_WITH(heeltoe::Walker(t), Catch::Contains("turnover: no frame 'tail'"));
}

TEST_CASE("CVODE with a projection after every step: same run, smaller drift", "[walker]") {
  heeltoe::WalkScenario plain = quiet_scenario("maeba_walk.scn");
  heeltoe::WalkScenario projected = plain;
  projected.integrator.project_every_step = true;
  const heeltoe::WalkRunResult a = heeltoe::run_walk(plain), b = heeltoe::run_walk(projected);
  REQUIRE(a.succeeded);
  REQUIRE(b.succeeded);
  CHECK(b.max_position_residual < 1e-9);
  CHECK(b.max_position_residual < a.max_position_residual);
  REQUIRE(a.events.size() == b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    CHECK(a.events[k].to == b.events[k].to);
    CHECK(std::abs(a.events[k].time - b.events[k].time) < 1e-6);
  }
}

TEST_CASE("the puppet's support passes only to a foot that has just come down flat", "[walker][controller]") {
  // Two flat feet unloading in turn (the rear heel lifts, then the front one) must not swap the support back and
  // forth: the front foot was already flat and sticking, so the rear heel's lifting (→ IV) does not hand it the
  // support. This posture of the posture sweep cascaded eight times at 3.45 s while they did.
  heeltoe::WalkScenario s = test::quiet_scenario("maeba_walk.scn");
  s.joint_angles["left_hip"] = -10.0 * M_PI / 180.0;
  s.joint_angles["left_knee"] = 40.0 * M_PI / 180.0;
  s.joint_angles["left_ankle"] = (-10.0 + 10.0 - 40.0) * M_PI / 180.0;
  s.joint_angles["right_ankle"] = 0.0;
  s.joint_angles["right_hip"] = 0.0;
  const heeltoe::WalkRunResult run = heeltoe::run_walk(s);
  INFO(run.simulation.message);
  CHECK(run.succeeded);
  CHECK(run.turned_over);
}
