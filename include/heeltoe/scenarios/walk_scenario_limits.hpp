// The ranges a walking scenario's numbers must lie in, each with the reason for its limits. The scenario reader
// (walk_scenario_file.hpp) refuses a value outside them naming `file:line: [section] key`, and `heeltoe walk`
// checks its overriding options (--end, --step, --rtol, --atol) against the same ranges: no value read can make a run
// hang (a step or sample interval below the resolution of t), overflow (a gravity of 1e300) or show a library
// function's name instead of the key at fault. docs/scenarios.md lists them.
#pragma once

#include "heeltoe/model/builder.hpp"

namespace heeltoe {

// One range [lo, hi] and why.
struct WalkLimit {
  double lo, hi;
  const char* why;   // "s; …", shown after the range
};

namespace walk_limits {

// Times: at |t| = 1e6 s (11 days) a double still resolves 1.2e-10 s, below the smallest step and sample interval.
constexpr WalkLimit kTime{-1e6, 1e6, "s; beyond 11 days of simulated time a double no longer resolves a step of t"};
// Steps (fixed step, CVODE's cap): above the resolution of t at kTime, and short enough not to step over a phase.
constexpr WalkLimit kFixedStep{1e-9, 0.1,
                               "s; a step below 1e-9 s is lost in the rounding of t, one above 0.1 s steps over "
                               "whole contact phases"};
constexpr WalkLimit kMaxStep{1e-9, 1e6, "s, or 0 for no cap; a cap below 1e-9 s is lost in the rounding of t"};
// Sample interval: 0 for none, else above the resolution of t (1e-300 looped for ever in the sampling loop).
constexpr WalkLimit kSampleInterval{1e-9, 1e6,
                                    "s, or 0 for no regular samples; an interval below 1e-9 s is lost in the "
                                    "rounding of t"};
// CVODE's tolerances: below 1e-14 (relative) no double-precision step meets them; above 1e-2 the contact states
// and events are off by percent, and the run's first steps leave the constraints (the mass matrix then fails).
constexpr WalkLimit kRelativeTolerance{1e-14, 1e-2, "CVODE cannot meet less than 1e-14; above 1e-2 the run is not "
                                                    "an accurate one"};
constexpr WalkLimit kAbsoluteTolerance{1e-16, 1e-2, "m, rad, m/s, rad/s; above 1e-2 the run is not an accurate one"};
constexpr WalkLimit kEventTimeTolerance{1e-12, 1e-3,
                                        "s; below 1e-12 s the bisection is lost in the rounding of t, above 1 ms "
                                        "events land visibly late"};
constexpr WalkLimit kZenoWindow{1e-12, 1e6, "s"};
constexpr WalkLimit kZenoEvents{2, 1e6, "events"};
constexpr WalkLimit kMaxEvents{1, 1e7, "events in the whole run; each writes two rows of the state file"};
constexpr WalkLimit kJacobianRefresh{1, 1e6, "fixed steps between finite-difference Jacobians"};

// Physics: gravity above 100 g, damping or drift rates beyond these make every product of the dynamics overflow or
// the constraint rows stiffer than any integrator step resolves.
constexpr WalkLimit kGravity{1e-3, 1e3, "m/s^2; from 1e-4 g to 100 g"};
constexpr WalkLimit kDamping{0.0, ModelBuilder::kMaxDamping, "N m s/rad, as for a URDF's joints"};
constexpr WalkLimit kDriftRate{0.0, 1e4, "1/s; the Baumgarte gain r^2 above 1e8 makes the rows stiffer than any "
                                         "step resolves"};
// Lengths and positions: those of a URDF (ModelBuilder::kMaxLength).
constexpr WalkLimit kPosition{-ModelBuilder::kMaxLength, ModelBuilder::kMaxLength, "m, as for a URDF's origins"};
// A friction ratio of 1e3 already never lets a contact slide; beyond it only the friction margin loses digits.
constexpr WalkLimit kFriction{0.0, 1e3, "a ratio above 1e3 is sticking anyway"};
// Angles and rates (after conversion from degrees): beyond these a posture is a typing error.
constexpr WalkLimit kAngle{-1e3, 1e3, "rad; 160 turns"};
constexpr WalkLimit kRate{-1e4, 1e4, "rad/s or m/s"};
// The puppet input (seed 001 Eq. 25-27): a period below 10 ms is a vibration that no step resolves (1e-300 hung).
constexpr WalkLimit kPuppetPeriod{0.01, 1e6, "s; the paper's is 2.9 s"};
constexpr WalkLimit kForce{-1e6, 1e6, "N"};
// Gains and targets of the feedback controller: far below 1e9 for any robot; larger ones overflow its products.
constexpr WalkLimit kFeedbackValue{-1e9, 1e9, "the controller's gains and lengths"};

}  // namespace walk_limits

}  // namespace heeltoe
