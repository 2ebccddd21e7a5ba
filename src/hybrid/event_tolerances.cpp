// The contact simulator's tolerance policy (event_tolerances.hpp): each slack is the event time tolerance times its
// rate scale.
#include "heeltoe/hybrid/event_tolerances.hpp"

#include <cmath>
#include <string>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

EventTolerances EventTolerances::derive(double time_tolerance, double zeno_window, double weight) {
  auto check = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0.0))
      throw ArgumentError(std::string("event tolerances: ") + name + " must be positive and finite, not " +
                          std::to_string(value));
  };
  check(time_tolerance, "the event time tolerance");
  check(zeno_window, "the Zeno window");
  check(weight, "the robot's weight");
  EventTolerances t;
  t.time = time_tolerance;
  // Slack = δt × rate scale (the header's table).
  t.gap = time_tolerance * kSpeed;
  t.velocity = time_tolerance * kAcceleration;
  t.acceleration = time_tolerance * kJerk;
  t.force_rate = kForceRatePerWeight * weight;
  t.force = time_tolerance * t.force_rate;
  // The thresholds: at the ground within the gap slack; slower than the gap per Zeno window lands at rest.
  t.touch_gap = t.gap;
  t.touch_velocity = t.gap / zeno_window;
  return t;
}

}  // namespace heeltoe
