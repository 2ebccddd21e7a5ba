// The shipped scenario files for the tests: their path, and a scenario loaded without its output files.
#pragma once

#include <string>
#include <vector>

#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"

namespace test {

inline std::string scenario_path(const std::string& name) {
  return std::string(HEELTOE_MODELS_DIR "/../scenarios/") + name;
}

// The scenario as shipped, its state and event CSV left unwritten.
inline heeltoe::WalkScenario quiet_scenario(const std::string& name) {
  heeltoe::WalkScenario s = heeltoe::load_walk_scenario(scenario_path(name));
  s.state_csv.clear();
  s.events_csv.clear();
  return s;
}

// Runs `s` (with `kind`), keeping every sample; the run's result in `run`.
inline std::vector<heeltoe::WalkSample> samples_of(const heeltoe::WalkScenario& s, heeltoe::WalkRunResult& run,
                                                   heeltoe::IntegratorKind kind = heeltoe::IntegratorKind::Cvode) {
  heeltoe::WalkScenario scenario = s;
  scenario.integrator.kind = kind;
  std::vector<heeltoe::WalkSample> out;
  heeltoe::WalkRunOptions options;
  options.on_sample = [&](const heeltoe::WalkSample& sample) { out.push_back(sample); };
  run = heeltoe::run_walk(scenario, options);
  return out;
}

}  // namespace test
