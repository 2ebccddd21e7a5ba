// How large a run of the command may be: the limits below keep a mistyped option from running for hours or filling
// the disk, and --allow-large lifts the soft ones.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "options.hpp"

namespace heeltoe::cli {

// A step below this is lost in the rounding of t (at t = 10 s a double resolves 2e-15 s) long before it is accurate.
constexpr double kMinStep = 1e-12;   // s
constexpr const char* kStepLimits = "s; a step below 1e-12 s is lost in the rounding of t, one above 1 s skips the motion";
// Without --allow-large: about a minute of computing for the 16-DOF robot, and a CSV file of a few hundred MB.
constexpr double kMaxSteps = 1e7;
constexpr double kMaxRows = 1e6;
// Even with --allow-large: counts that still fit the integers that hold them.
constexpr double kHardMaxSteps = 1e12;

// Refuses `count` (of `unit`: "steps", "rows of the state file") above `soft_limit` without --allow-large, and
// above kHardMaxSteps always; `what` names the options that make it ("--duration 15 s / --dt 1e-07 s").
inline void run_count(double count, double soft_limit, bool allow_large, const std::string& what, const char* unit) {
  const std::string more = " (use --allow-large to run it anyway)";
  if (!(count <= kHardMaxSteps)) {
    std::ostringstream s;
    s << what << " makes " << count << " " << unit << ", more than any run can take (" << kHardMaxSteps << ")";
    throw UsageError(s.str());
  }
  if (!allow_large && count > soft_limit)
    throw UsageError(what + " makes " + std::to_string(static_cast<long long>(count)) + " " + unit +
                     ", more than the " + std::to_string(static_cast<long long>(soft_limit)) + " allowed" + more);
}

// The number of steps of `span` / `step` (both already finite and positive), refused above the limits; `what`
// names the options ("--duration 15 / --dt 1e-07"), `rows_per_step` the rows written per step; `max_steps` is the
// soft limit when a step costs more than an RK4 step of the 16-DOF robot.
inline long run_steps(double span, double step, double rows_per_step, bool allow_large, const std::string& what,
                      double max_steps = kMaxSteps) {
  const double steps = std::ceil(span / step - 1e-9);
  run_count(steps, max_steps, allow_large, what, "steps");
  const double rows = steps * rows_per_step;
  if (!allow_large && rows > kMaxRows)
    throw UsageError(what + " writes " + std::to_string(static_cast<long long>(rows)) + " rows, more than the " +
                     std::to_string(static_cast<long long>(kMaxRows)) + " allowed (use --allow-large to run it anyway)");
  return static_cast<long>(steps);
}

}  // namespace heeltoe::cli
