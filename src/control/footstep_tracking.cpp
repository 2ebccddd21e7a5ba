// Tracking a footstep plan on the toe biped's soles (control/footstep_tracking.hpp).
#include "heeltoe/control/footstep_tracking.hpp"

#include <limits>

namespace heeltoe {

FootstepTrackingController::FootstepTrackingController(const Model& model, const ToeBipedFeet& feet,
                                                       const Ground& ground, const MotionReference& reference,
                                                       const FootstepPlan& plan, const PdGains& gains,
                                                       const DriftControl& drift)
    : feet_(feet), plan_(plan), tracking_(model, feet.set, ground, reference, gains, drift) {}

bool FootstepTrackingController::foot_down(int foot, const ContactModes& modes) const {
  return modes[feet_.rear[foot]].active() || modes[feet_.toe[foot]].active();
}

double FootstepTrackingController::load_weight(int foot, double t) const {
  return t < full_until_[foot] ? 1.0 : plan_.load_weight(foot, t);
}

void FootstepTrackingController::torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors,
                                        Data& workspace, Eigen::Ref<VectorX> tau) {
  // Each foot's weight on both its soles, then the tracking law.
  for (int foot = 0; foot < 2; ++foot) {
    const double w = load_weight(foot, t);
    tracking_.set_load_weight(feet_.rear[foot], w);
    tracking_.set_load_weight(feet_.toe[foot], w);
  }
  tracking_.torque(t, q, v, sensors, workspace, tau);
}

void FootstepTrackingController::start(double, ConstVectorRef, ConstVectorRef, const ContactSensors& sensors) {
  for (int foot = 0; foot < 2; ++foot) down_[foot] = foot_down(foot, sensors.committed);
  foot_events_.clear();
}

void FootstepTrackingController::on_event(double t, ConstVectorRef, ConstVectorRef, const ContactSensors& sensors) {
  for (int foot = 0; foot < 2; ++foot) {
    const bool down = foot_down(foot, sensors.committed);
    if (down == down_[foot]) continue;
    down_[foot] = down;
    foot_events_.push_back({t, foot, !down});
    if (down) {
      // Landed: full weight until this foot's next shift (or for good).
      full_until_[foot] = std::numeric_limits<double>::infinity();
      for (int k = 0; k < plan_.steps(); ++k)
        if (plan_.step(k).foot == foot && plan_.shift_time(k) > t) {
          full_until_[foot] = plan_.shift_time(k);
          break;
        }
    }
  }
}

}  // namespace heeltoe
