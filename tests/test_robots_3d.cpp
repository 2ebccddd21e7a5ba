// Robots in 3-D from their scenario files alone (a floating base, spatial contacts): a box sliding down an incline
// of heading 30° (the closed form of Coulomb friction) and a tilted box dropped on flat ground (impacts, edges,
// corners, the flat sole, rest).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "shipped_scenario.hpp"

using test::samples_of;

TEST_CASE("a box on a 3-D incline slides straight down the fall line at g (sin θ − K cos θ), or stays", "[walker][robots]") {
  const double ratio = GENERATE(0.824, 1.5);   // K / tan θ: the shipped K = 0.3 slides; 1.5 tan θ stays
  heeltoe::WalkScenario s = test::quiet_scenario("box_incline_3d.scn");
  const double theta = 20.0 * M_PI / 180.0;
  s.ground[0].friction = ratio < 1.0 ? 0.3 : ratio * std::tan(theta);
  const double g = s.gravity, k = s.ground[0].friction;
  const double a = ratio < 1.0 ? g * (std::sin(theta) - k * std::cos(theta)) : 0.0;
  const heeltoe::Vector3 n = s.ground[0].normal.normalized();
  const heeltoe::Vector3 fall = (heeltoe::Vector3(0, 0, -1) + n.z() * n).normalized();
  heeltoe::WalkRunResult run;
  const std::vector<heeltoe::WalkSample> samples = samples_of(s, run);
  INFO("K = " << k << ": " << run.simulation.message);
  REQUIRE(run.succeeded);
  REQUIRE(samples.size() > 100);
  const heeltoe::Vector3 p0 = samples.front().q.head<3>();
  const heeltoe::VectorX quat0 = samples.front().q.segment<4>(3);
  double worst = 0.0, worst_turn = 0.0;
  for (const heeltoe::WalkSample& sample : samples) {
    const double t = sample.time;
    const heeltoe::Vector3 p = sample.q.head<3>();
    worst = std::max(worst, (p - p0 - 0.5 * a * t * t * fall).norm());
    worst_turn = std::max(worst_turn, (sample.q.segment<4>(3) - quat0).norm());
  }
  // Measured 6.6e-12 m and 1e-16 with the shipped tolerances (rtol 1e-10, atol 1e-14; docs/results_robots.md has
  // the error against both tolerances).
  CHECK(worst < 1e-10);
  CHECK(worst_turn < 1e-12);
  CHECK(run.events.empty());
  CHECK(run.phases.front() == (ratio < 1.0 ? "bottom:sliding~" : "bottom:sticking"));
}

TEST_CASE("a tilted box dropped on flat ground lands, tips over and rests flat, its energy never rising",
          "[walker][robots]") {
  const heeltoe::IntegratorKind kind = GENERATE(heeltoe::IntegratorKind::Cvode, heeltoe::IntegratorKind::FixedStep);
  const heeltoe::WalkScenario s = test::quiet_scenario("box_tumble.scn");
  heeltoe::WalkRunResult run;
  const std::vector<heeltoe::WalkSample> samples = samples_of(s, run, kind);
  INFO(heeltoe::to_string(kind) << ": " << run.simulation.message);
  REQUIRE(run.succeeded);
  REQUIRE(!run.events.empty());
  // Kinetic plus potential energy never rises from one sample to the next: samples bracket every event, so this
  // holds across the plastic impacts, the slips and the time-stepped passages (whose gravity work a kinetic-energy
  // comparison alone would miss), up to the integrator's error.
  const double e0 = samples.front().kinetic + samples.front().potential;
  double rise = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double before = samples[i - 1].kinetic + samples[i - 1].potential;
    rise = std::max(rise, samples[i].kinetic + samples[i].potential - before);
  }
  // CVODE keeps the flights' energy to its tolerances; the fixed step's linearly implicit Euler (h = 2 ms) is first
  // order in the flights between impacts (measured: 7e-6 of E0 at most).
  CHECK(rise < (kind == heeltoe::IntegratorKind::Cvode ? 1e-6 : 1e-4) * std::abs(e0));
  CHECK(samples.back().kinetic + samples.back().potential < e0);
  // At rest, flat on its sole: the weight on it, the centre of pressure inside it.
  const heeltoe::WalkSample& last = samples.back();
  CHECK(last.v.norm() < 1e-8);
  CHECK(run.phases.back() == "bottom:sticking");
  const double weight = 2.0 * s.gravity;
  CHECK(std::abs(last.forces[0].normal - weight) < 1e-6 * weight);
  CHECK(std::abs(last.center_of_pressure[0].x()) < 0.25);
  CHECK(std::abs(last.center_of_pressure[0].y()) < 0.1);
  CHECK(last.residual.position < 1e-8);
}
