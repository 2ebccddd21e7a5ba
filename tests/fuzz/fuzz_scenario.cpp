// libFuzzer target: the walking scenario reader (read_walk_scenario, no file read) on any text. Only ScenarioError
// may come out, and a scenario it returns has every number within walk_scenario_limits.hpp: no run of it can hang
// on a step, a sample interval or a period, nor overflow on a gravity or a mass of 1e300.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "heeltoe/scenarios/walk_scenario_limits.hpp"

namespace {

namespace limits = heeltoe::walk_limits;

// Aborts (a finding) when x is outside the limit.
void within(double x, const heeltoe::WalkLimit& limit) {
  if (!(x >= limit.lo && x <= limit.hi)) std::abort();
}

// Every bound the reader promises, on a scenario it returned.
void check_limits(const heeltoe::WalkScenario& s) {
  const heeltoe::IntegratorOptions& o = s.integrator;
  within(s.start_time, limits::kTime);
  within(s.end_time, limits::kTime);
  if (!(s.end_time >= s.start_time)) std::abort();
  within(o.fixed_step, limits::kFixedStep);
  if (o.max_step > 0.0) within(o.max_step, limits::kMaxStep);
  if (o.sample_interval != 0.0) within(o.sample_interval, limits::kSampleInterval);
  within(o.rtol, limits::kRelativeTolerance);
  within(o.atol, limits::kAbsoluteTolerance);
  within(o.event_time_tolerance, limits::kEventTimeTolerance);
  within(static_cast<double>(o.max_events), limits::kMaxEvents);
  within(o.zeno_event_count, limits::kZenoEvents);
  within(s.gravity, limits::kGravity);
  within(s.damping, limits::kDamping);
  within(s.drift_rate, limits::kDriftRate);
  for (const heeltoe::GroundRegion& r : s.ground) {
    within(r.height, limits::kPosition);
    within(r.friction, limits::kFriction);
  }
  for (const auto& [joint, angle] : s.joint_angles) within(angle, limits::kAngle);
  for (const auto& [joint, rate] : s.joint_rates) within(rate, limits::kRate);
  if (s.controller != heeltoe::ControllerKind::Zero) within(s.puppet.period, limits::kPuppetPeriod);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_limits(heeltoe::read_walk_scenario(heeltoe::KeyValueFile::parse(text, "fuzz.scn")));
  } catch (const heeltoe::ScenarioError&) {
  }
  return 0;
}
