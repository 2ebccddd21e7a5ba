// The contact simulator's analytic Jacobian of its right-hand side (HybridSystem::jacobian, src/hybrid/
// contact_jacobian.cpp) against central differences of its right-hand side, on the feedback walker (its controller's
// ∂τ/∂(q, v) differenced, the KKT derivatives analytic) at its start and at perturbed states of the same mode; no
// allocation; and CVODE with IntegratorOptions::analytic_jacobian: the same events as with CVODE's own Jacobian.
#include <catch2/catch.hpp>

#include <random>

#include "allocation_counter.hpp"
#include "shipped_scenario.hpp"
#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walker.hpp"

using namespace heeltoe;

TEST_CASE("the walker's analytic Jacobian matches central differences of its right-hand side", "[hybrid][jacobian]") {
  Walker walker(::test::quiet_scenario("maeba_walk_feedback.scn"));
  REQUIRE(walker.provides_jacobian());
  const std::vector<double> x0 = walker.initial_state();
  const int n = walker.state_size();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  for (int sample = 0; sample < 3; ++sample) {
    std::vector<double> x = x0;
    if (sample > 0)
      for (double& xi : x) xi += noise(rng);
    const double t = 0.0;
    std::vector<double> analytic(n * n), plus(n), minus(n);
    walker.jacobian(t, x.data(), analytic.data());
    const double h = 1e-6;
    double worst = 0.0, scale = 1.0;
    for (int j = 0; j < n; ++j) {
      std::vector<double> xs = x;
      xs[j] = x[j] + h;
      walker.derivative(t, xs.data(), plus.data());
      xs[j] = x[j] - h;
      walker.derivative(t, xs.data(), minus.data());
      for (int i = 0; i < n; ++i) {
        const double difference = (plus[i] - minus[i]) / (2.0 * h);
        worst = std::max(worst, std::abs(analytic[j * n + i] - difference));
        scale = std::max(scale, std::abs(difference));
      }
    }
    INFO("sample " << sample << ": worst " << worst << " of " << scale);
    CHECK(worst < 1e-6 * scale);
    CHECK(heeltoe::test::allocations_in([&] { walker.jacobian(t, x.data(), analytic.data()); }) == 0);
  }
}

TEST_CASE("CVODE with the analytic Jacobian finds the same events as with its difference Jacobian",
          "[hybrid][jacobian][cvode]") {
  WalkScenario scenario = ::test::quiet_scenario("maeba_walk.scn");
  const WalkRunResult difference = run_walk(scenario);
  scenario.integrator.analytic_jacobian = true;
  const WalkRunResult analytic = run_walk(scenario);
  REQUIRE(analytic.events.size() == difference.events.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < analytic.events.size(); ++k) {
    CHECK(analytic.events[k].from == difference.events[k].from);
    CHECK(analytic.events[k].to == difference.events[k].to);
    worst = std::max(worst, std::abs(analytic.events[k].time - difference.events[k].time));
  }
  // The two Newton iterations differ within CVODE's tolerance (rtol 1e-8): event times to its own noise, which a
  // change of rtol by 1 % shows as 4e-8 s on this run (docs/benchmarks.md).
  INFO("largest event time difference " << worst << " s");
  CHECK(worst < 1e-6);
  CHECK(analytic.simulation.stats.jacobian_evaluations > 0);
}
