// A footstep plan: ZMP reference, ankle trajectories and load weights (planning/footstep_plan.hpp).
#include "heeltoe/planning/footstep_plan.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// Minimum jerk from 0 to 1 over s ∈ [0, 1] (zero velocity and acceleration at both ends), clamped outside.
double minimum_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

// p0 before t0, p1 after t1, linear between.
Eigen::Vector2d ramp(double t, double t0, double t1, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) {
  const double s = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
  return p0 + s * (p1 - p0);
}

void check_timing(double value, const char* name, bool zero_allowed) {
  if (!std::isfinite(value) || value < 0.0 || (!zero_allowed && value == 0.0))
    throw ArgumentError(std::string("FootstepPlan: timing.") + name + " must be " +
                        (zero_allowed ? "non-negative" : "positive") + " and finite");
}

}  // namespace

FootstepPlan::FootstepPlan(const std::array<Eigen::Vector2d, 2>& start, std::vector<Footstep> steps,
                           const FootstepTiming& timing)
    : timing_(timing), steps_(std::move(steps)) {
  check_timing(timing.lead_in, "lead_in", false);
  check_timing(timing.double_support, "double_support", false);
  check_timing(timing.single_support, "single_support", false);
  check_timing(timing.settle, "settle", true);
  check_timing(timing.lift_height, "lift_height", false);
  check_timing(timing.landing_depth, "landing_depth", true);
  check_timing(timing.zmp_lead, "zmp_lead", true);
  check_timing(timing.landing_lead, "landing_lead", true);
  check_timing(timing.weight_floor, "weight_floor", true);
  if (timing.zmp_lead >= timing.single_support || timing.landing_lead >= timing.single_support)
    throw ArgumentError("FootstepPlan: timing.zmp_lead and timing.landing_lead must be shorter than single_support");
  for (const Eigen::Vector2d& p : start)
    if (!p.allFinite()) throw ArgumentError("FootstepPlan: a start ankle position is not finite");
  // The ankles after each step.
  feet_.push_back(start);
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    const Footstep& s = steps_[k];
    if (s.foot != 0 && s.foot != 1)
      throw ArgumentError("FootstepPlan: step " + std::to_string(k) + " moves foot " + std::to_string(s.foot) +
                          " (0 right, 1 left)");
    if (!s.target.allFinite())
      throw ArgumentError("FootstepPlan: step " + std::to_string(k) + "'s target is not finite");
    std::array<Eigen::Vector2d, 2> next = feet_.back();
    next[static_cast<std::size_t>(s.foot)] = s.target;
    feet_.push_back(next);
  }
}

double FootstepPlan::shift_time(int k) const {
  return timing_.lead_in + k * (timing_.double_support + timing_.single_support);
}
double FootstepPlan::lift_time(int k) const { return shift_time(k) + timing_.double_support; }
double FootstepPlan::landing_time(int k) const { return lift_time(k) + timing_.single_support; }
double FootstepPlan::end() const { return shift_time(steps()) + timing_.double_support + timing_.settle; }

const std::array<Eigen::Vector2d, 2>& FootstepPlan::feet_after(int k) const {
  if (k < -1 || k >= steps()) throw ArgumentError("FootstepPlan::feet_after: no step " + std::to_string(k));
  return feet_[static_cast<std::size_t>(k + 1)];
}

Eigen::Vector2d FootstepPlan::zmp(double t) const {
  const auto midpoint = [&](int k) { return Eigen::Vector2d(0.5 * (feet_after(k)[0] + feet_after(k)[1])); };
  // Each step's shift: from where the ZMP was to the stance ankle (from the last landing − zmp_lead, or from the
  // lead-in's end), then held through the swing.
  Eigen::Vector2d p = midpoint(-1);
  for (int k = 0; k < steps(); ++k) {
    const double from = k == 0 ? shift_time(0) : shift_time(k) - timing_.zmp_lead;
    if (t < from) return p;
    const Eigen::Vector2d stance = feet_after(k - 1)[static_cast<std::size_t>(1 - step(k).foot)];
    if (t < lift_time(k)) return ramp(t, from, lift_time(k), p, stance);
    p = stance;
  }
  // After the last landing: to the feet's midpoint over T_ds.
  if (steps() == 0) return p;
  const double from = shift_time(steps()) - timing_.zmp_lead;
  return ramp(t, from, shift_time(steps()) + timing_.double_support, p, midpoint(steps() - 1));
}

Eigen::Vector3d FootstepPlan::ankle(int foot, double t) const {
  if (foot != 0 && foot != 1) throw ArgumentError("FootstepPlan::ankle: foot " + std::to_string(foot));
  const auto f = static_cast<std::size_t>(foot);
  Eigen::Vector3d a(feet_[0][f].x(), feet_[0][f].y(), 0.0);
  for (int k = 0; k < steps(); ++k) {
    if (step(k).foot != foot) continue;
    if (t < lift_time(k)) return a;
    // Swing: minimum jerk in (x, y); a bump of height h, ending landing_depth below the ground.
    const double s = (t - lift_time(k)) / timing_.single_support;
    const Eigen::Vector2d p0 = a.head<2>(), p1 = step(k).target;
    if (t < landing_time(k)) {
      const Eigen::Vector2d p = p0 + minimum_jerk(s) * (p1 - p0);
      const double z = 16.0 * timing_.lift_height * s * s * (1.0 - s) * (1.0 - s) -
                       timing_.landing_depth * minimum_jerk(s);
      return Eigen::Vector3d(p.x(), p.y(), z);
    }
    // Landed: the depth taken back over the next double support.
    const double back = minimum_jerk((t - landing_time(k)) / timing_.double_support);
    a = Eigen::Vector3d(p1.x(), p1.y(), -timing_.landing_depth * (1.0 - back));
  }
  return a;
}

double FootstepPlan::load_weight(int foot, double t) const {
  if (foot != 0 && foot != 1) throw ArgumentError("FootstepPlan::load_weight: foot " + std::to_string(foot));
  for (int k = 0; k < steps(); ++k) {
    if (step(k).foot != foot || t < shift_time(k) || t >= landing_time(k) - timing_.landing_lead) continue;
    // From 1 at the shift's start through 0 at the lift, on to −weight_floor.
    const double w = 1.0 - (t - shift_time(k)) / timing_.double_support;
    return std::max(w, -timing_.weight_floor);
  }
  return 1.0;
}

}  // namespace heeltoe
