// The contact simulator's one tolerance policy: every slack and threshold of its events, derived from the time to
// which an event is located.
//
// An event root is known to δt = IntegratorOptions::event_time_tolerance (1e-9 s by default; CVODE locates roots
// much closer). Whatever the root's state says is off by δt times its rate, and the rates of a walking robot are
// bounded by a few scales (the robot's weight W sets the force scale):
//
//   quantity              rate scale                               slack = δt × rate     (δt = 1e-9 s)
//   a gap, a position     speed 10 m/s                             gap                   1e-8 m
//   a velocity            acceleration 10 m/s² (about g)           velocity              1e-8 m/s
//   an acceleration       jerk 1e3 m/s³                            acceleration          1e-6 m/s²
//   a force               the weight in 1 ms: 1e3 W per second     force                 1e-6 W
//
// Two thresholds follow from those slacks:
//   touch_gap = gap: a point within it of the ground, at an event, is at the ground;
//   touch_velocity = gap / zeno_window (1e-5 m/s): a point approaching the ground slower than this closes its touch
//     gap no sooner than the integrator's Zeno window, so an impact there would only start an accumulation; it lands
//     at rest instead (its normal velocity is projected to zero).
// The witnesses' dead bands after a reset (contract point 4 of hybrid_system.hpp) are IntegratorOptions::
// guard_zero_tolerance in each witness's own units at a rate of one unit per second, forces at the force rate:
// guard_scale is force_rate for a force witness and 1 for a gap, a speed or a distance.
#pragma once

namespace heeltoe {

struct EventTolerances {
  // The rate scales of the table above.
  static constexpr double kSpeed = 10.0;          // m/s
  static constexpr double kAcceleration = 10.0;   // m/s²
  static constexpr double kJerk = 1e3;            // m/s³
  static constexpr double kForceRatePerWeight = 1e3;   // 1/s: the force rate is this times the weight

  double time = 1e-9;              // δt (s)
  double gap = 1e-8;               // m
  double velocity = 1e-8;          // m/s
  double acceleration = 1e-6;      // m/s²
  double force_rate = 1.0;         // N/s
  double force = 1e-9;             // N
  double touch_gap = 1e-8;         // m
  double touch_velocity = 1e-5;    // m/s

  // The policy for an event time tolerance δt (s), the integrator's Zeno window (s) and the robot's weight (N).
  // Throws ArgumentError naming the culprit when one is not positive and finite.
  static EventTolerances derive(double time_tolerance, double zeno_window, double weight);
};

}  // namespace heeltoe
