// Every shipped scenario with both integrators: it runs to its end time or its turnover, never stops as Zeno or
// inconsistent, and every active contact's force stays inside its friction cone at every sample (a sticking row
// whose force left the cone unseen, or a sliding one whose friction is not on the cone, fails here).
#include <catch2/catch.hpp>

#include <string>

#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "shipped_scenario.hpp"

namespace {

// Runs `name` with `kind`: it must end at its end time or a turnover, every active force inside its cone.
void check_scenario(const std::string& name, heeltoe::IntegratorKind kind) {
  heeltoe::WalkScenario scenario = test::quiet_scenario(name);
  scenario.integrator.kind = kind;
  INFO(name << " with " << heeltoe::to_string(kind));

  // The cone at every sample: K λ_n − |λ_t| ≥ −slack, with the slack of the force witnesses' dead band (1e-6 of
  // the weight: a sample at an event root may sit inside the band).
  double worst_margin = 0.0;
  std::string worst;
  heeltoe::WalkRunOptions options;
  double weight = 0.0;
  options.on_sample = [&](const heeltoe::WalkSample& sample) {
    for (std::size_t c = 0; c < sample.forces.size(); ++c) {
      const heeltoe::ContactForce& f = sample.forces[c];
      if (!f.active) continue;
      if (f.friction_margin() < worst_margin) {
        worst_margin = f.friction_margin();
        worst = "contact " + std::to_string(c) + " at t = " + std::to_string(sample.time) + " s";
      }
    }
  };
  const heeltoe::WalkRunResult run = heeltoe::run_walk(scenario, options);
  INFO(run.simulation.message);
  REQUIRE(run.succeeded);
  CHECK((run.turned_over || run.simulation.reason == heeltoe::StopReason::EndTime));
  weight = 0.0;
  {
    heeltoe::Walker walker(scenario);
    weight = walker.model().total_mass() * scenario.gravity;
  }
  INFO("worst friction margin " << worst_margin << " N, " << worst);
  CHECK(worst_margin >= -1e-6 * weight);
}

}  // namespace

TEST_CASE("every shipped scenario ends as a simulation should, with both integrators, inside the friction cone",
          "[walker][scenarios]") {
  const std::string name = GENERATE(as<std::string>{}, "maeba_walk.scn", "maeba_walk_feedback.scn",
                                    "maeba_free_fall_toe.scn", "maeba_free_fall_slide.scn", "box_incline.scn",
                                    "rod_drop.scn", "box_incline_3d.scn", "box_tumble.scn");
  const heeltoe::IntegratorKind kind = GENERATE(heeltoe::IntegratorKind::Cvode, heeltoe::IntegratorKind::FixedStep);
  if (name == "maeba_walk_feedback.scn" && kind == heeltoe::IntegratorKind::FixedStep) return;   // below
  check_scenario(name, kind);
}

// On the ice a swing toe grazes the ground and departs at 1e-7 m/s; the fixed step's projection after each step
// moves it by more than the witness's 1e-9 m band, so its gap witness fires again and again: impacts accumulate.
// The simulator steps through each accumulation by time-stepping (HybridSystem::pass_accumulation), counts it as a
// passage, and the run goes on to its turnover as CVODE's does.
TEST_CASE("the feedback scenario with the fixed-step integrator steps through its accumulating impacts",
          "[walker][scenarios]") {
  check_scenario("maeba_walk_feedback.scn", heeltoe::IntegratorKind::FixedStep);
  heeltoe::WalkScenario scenario = test::quiet_scenario("maeba_walk_feedback.scn");
  scenario.integrator.kind = heeltoe::IntegratorKind::FixedStep;
  const heeltoe::WalkRunResult run = heeltoe::run_walk(scenario);
  REQUIRE(run.turned_over);
  int accumulations = 0;
  for (const heeltoe::WalkEvent& e : run.events)
    if (e.condition.find("impacts accumulate") != std::string::npos) {
      ++accumulations;
      CHECK(e.energy_after <= e.energy_before + 1.0);   // no jump across a 1e-4 s step
    }
  CHECK(accumulations >= 1);
  CHECK(run.passages >= accumulations);
  CHECK(run.events.back().time == Approx(19.69).margin(0.1));
}

// The Fig. 8 free fall: a limp leg whose toe lands on ground of friction ratio 10 meets Painlevé's paradox (sticking
// needs a force outside the cone, sliding a pulling normal force, release sinks the toe). The run steps through by
// time-stepping, says so in its report and its event log, and the energy does not rise across the passage.
TEST_CASE("the Fig. 8 free fall passes a Painlevé instant by time-stepping, without energy gain", "[walker][scenarios]") {
  heeltoe::WalkScenario scenario = test::quiet_scenario("maeba_free_fall_toe.scn");
  const heeltoe::WalkRunResult run = heeltoe::run_walk(scenario);
  INFO(run.simulation.message);
  REQUIRE(run.succeeded);
  CHECK(run.turned_over);
  CHECK(run.passages >= 1);
  int logged = 0;
  for (const heeltoe::WalkEvent& e : run.events) {
    if (e.condition.find("time-stepping") == std::string::npos) continue;
    ++logged;
    // Kinetic energy after the passage: at most what it was plus the work gravity can do over it (a fraction of a
    // joule over 1e-4 s for this 60 kg robot falling at a few m/s), never a jump.
    CHECK(e.energy_after <= e.energy_before + 1.0);
  }
  CHECK(logged == run.passages);
}

// The paper read literally: its Eq. 23 impact is frictionless and normal-only. The toe landing then leaves the rear
// sole sliding (with Coulomb friction the impact sticks it), and the run still ends by the same turnover.
TEST_CASE("the paper's scenario with the frictionless impact of Eq. 23 as printed", "[walker][scenarios]") {
  heeltoe::WalkScenario literal = test::quiet_scenario("maeba_walk.scn");
  heeltoe::WalkScenario coulomb = literal;
  literal.frictionless_impact = true;
  const heeltoe::WalkRunResult a = heeltoe::run_walk(literal), b = heeltoe::run_walk(coulomb);
  REQUIRE(a.succeeded);
  REQUIRE(b.succeeded);
  REQUIRE(!a.events.empty());
  REQUIRE(!b.events.empty());
  // The same landing instant (the first event); after it, the rear sole slides only without friction in the impact.
  CHECK(a.events[0].time == Approx(b.events[0].time).epsilon(1e-12));
  CHECK(a.events[0].to.find("rear flat sliding") != std::string::npos);
  CHECK(b.events[0].to.find("rear flat sticking") != std::string::npos);
  CHECK(a.turned_over);
  CHECK(a.events.back().time == Approx(b.events.back().time).margin(0.01));
}

TEST_CASE("the paper's scenario with f_K stopped once the floating foot attaches", "[walker][scenarios]") {
  // Seed 001: f_K acts "until the floating foot attaches to the ground". The swing toe touches at the first event;
  // from then on the knee force is off, the head force alone pulls, and the fall comes earlier.
  heeltoe::WalkScenario literal = test::quiet_scenario("maeba_walk.scn");
  const heeltoe::WalkScenario formula = literal;
  literal.puppet.knee_force_until_contact = true;
  heeltoe::Walker walker(literal);
  const std::vector<double> x0 = walker.initial_state();
  REQUIRE(walker.gait_controller() != nullptr);
  CHECK(walker.gait_controller()->knee_force_on());
  std::vector<bool> on_after_event;
  heeltoe::IntegratorOptions options = literal.integrator;
  options.on_event = [&](const heeltoe::Event&) { on_after_event.push_back(walker.gait_controller()->knee_force_on()); };
  const heeltoe::SimulationResult run = heeltoe::simulate(walker, literal.start_time, x0, literal.end_time, options);
  REQUIRE(run.reason == heeltoe::StopReason::SystemStop);   // a turnover
  REQUIRE(on_after_event.size() >= 2);
  // The first event is the swing toe's landing: f_K stops there and stays off (no new step follows).
  CHECK(walker.events().front().condition == "left_sole.toe gap <= 0");
  for (bool on : on_after_event) CHECK_FALSE(on);
  // The formula's run turns over later: f_K keeps lifting the swing knee.
  const heeltoe::WalkRunResult b = heeltoe::run_walk(formula);
  REQUIRE(b.turned_over);
  CHECK(walker.events().back().time < b.events.back().time - 0.05);
}

TEST_CASE("the knee force's literal reading belongs to the puppet input", "[walker][scenarios]") {
  const std::string text = "[robot]\nurdf = " HEELTOE_MODELS_DIR "/maeba_biped/maeba_biped.urdf\n"
                           "[controller]\ntype = feedback\nknee_force_acts = until_contact\n";
  CHECK_THROWS_WITH(heeltoe::read_walk_scenario(heeltoe::KeyValueFile::parse(text, "x.scn")),
                    Catch::Contains("[controller] knee_force_acts") && Catch::Contains("puppet"));
  const std::string bad = "[robot]\nurdf = " HEELTOE_MODELS_DIR "/maeba_biped/maeba_biped.urdf\n"
                          "[controller]\ntype = puppet\nknee_force_acts = sometimes\n";
  CHECK_THROWS_WITH(heeltoe::read_walk_scenario(heeltoe::KeyValueFile::parse(bad, "x.scn")), Catch::Contains("expected one of"));
}
