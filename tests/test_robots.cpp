// Two robots besides the papers', each from its scenario file alone (no code of its own), against a result known in
// closed form: a box on an incline (Coulomb friction) and a rod dropped onto one end (the plastic impact map).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "shipped_scenario.hpp"

using test::samples_of;

TEST_CASE("a box on an incline slides down at g (sin θ − K cos θ), or stays when K > tan θ", "[walker][robots]") {
  // Meriam and Kraige, Engineering Mechanics: Dynamics, §3/4: a block on an incline of angle θ with friction ratio K.
  const double theta = GENERATE(10.0, 20.0, 30.0);
  const double ratio = GENERATE(0.5, 1.5);   // K / tan θ: slides below 1, stays above
  heeltoe::WalkScenario s = test::quiet_scenario("box_incline.scn");
  s.slope = theta * M_PI / 180.0;
  s.ground[0].friction = ratio * std::tan(s.slope);
  const double g = s.gravity, k = s.ground[0].friction;
  const double a = ratio < 1.0 ? g * (std::sin(s.slope) - k * std::cos(s.slope)) : 0.0;
  heeltoe::WalkRunResult run;
  const std::vector<heeltoe::WalkSample> samples = samples_of(s, run);
  INFO("θ = " << theta << "°, K = " << k << ": " << run.simulation.message);
  REQUIRE(run.succeeded);
  REQUIRE(samples.size() > 100);
  double worst = 0.0;
  for (const heeltoe::WalkSample& sample : samples) {
    // The box's centre: base_x (q[0]) and its rate; the box stays flat (q[2] = 0) on the ground (q[1] = 0.1 m).
    const double t = sample.time;
    worst = std::max(worst, std::abs(sample.q[0] - 0.5 * a * t * t));
    worst = std::max(worst, std::abs(sample.v[0] - a * t));
    CHECK(std::abs(sample.q[1] - 0.1) < 1e-9);
    CHECK(std::abs(sample.q[2]) < 1e-9);
  }
  CHECK(worst < 1e-9);
  CHECK(run.phases.front() == (ratio < 1.0 ? "bottom:sliding+" : "bottom:sticking"));
  CHECK(run.events.empty());
}

TEST_CASE("a rod dropped onto one end: angular momentum about the end conserved by the plastic impact",
          "[walker][robots]") {
  // W. J. Stronge, Impact Mechanics (2000), §3.1: a plastic impact whose impulse acts at the contact point keeps the
  // angular momentum about that point; the end sticks (K = 10), so the rod pivots about it after the impact.
  const heeltoe::WalkScenario s = test::quiet_scenario("rod_drop.scn");
  heeltoe::WalkRunResult run;
  const std::vector<heeltoe::WalkSample> samples = samples_of(s, run);
  INFO(run.simulation.message);
  REQUIRE(run.succeeded);
  REQUIRE(run.events.size() == 1);
  const double g = s.gravity, length = 1.0, mass = 1.0, phi = s.base_pose[2];
  const double drop = s.base_pose[1] - 0.5 * length * std::sin(phi);   // the end's height at the start
  const double v0 = std::sqrt(2.0 * g * drop);
  CHECK(run.events[0].time == Approx(std::sqrt(2.0 * drop / g)).epsilon(1e-9));
  CHECK(run.events[0].to == "end_b:sticking");
  // The first sample after the impact: ω⁺ = −3 v0 cos φ / (2 L), the centre moving about the end.
  const heeltoe::WalkSample* after = nullptr;
  for (const heeltoe::WalkSample& sample : samples)
    if (sample.time == run.events[0].time && sample.phase == "end_b:sticking") {
      after = &sample;
      break;
    }
  REQUIRE(after != nullptr);
  const double omega = -3.0 * v0 * std::cos(phi) / (2.0 * length);
  CHECK(after->v[2] == Approx(omega).epsilon(1e-9));
  CHECK(after->v[0] == Approx(omega * 0.5 * length * std::sin(phi)).epsilon(1e-9));
  CHECK(after->v[1] == Approx(omega * 0.5 * length * std::cos(phi)).epsilon(1e-9));
  // Energy lost in the impact: T⁺ = ½ (m L²/3) ω⁺² = (3/8) cos² φ of T⁻ = ½ m v0².
  CHECK(run.events[0].energy_after == Approx(0.5 * mass * length * length / 3.0 * omega * omega).epsilon(1e-9));
  CHECK(run.events[0].energy_after / run.events[0].energy_before == Approx(0.75 * std::cos(phi) * std::cos(phi)).epsilon(1e-8));
}
