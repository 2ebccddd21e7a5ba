// Tracking a footstep plan on the toe biped's soles (control/footstep_tracking.hpp).
#include "heeltoe/control/footstep_tracking.hpp"

#include <limits>

namespace heeltoe {

FootstepTrackingController::FootstepTrackingController(const Model& model, const ToeBipedFeet& feet,
                                                       const Ground& ground, const MotionReference& reference,
                                                       const FootstepPlan& plan, const PdGains& gains,
                                                       const DriftControl& drift)
    : feet_(feet), plan_(plan), tracking_(model, feet.set, ground, reference, gains, drift) {
  for (int foot = 0; foot < 2; ++foot)
    for (int sole : {feet.rear[foot], feet.toe[foot]}) {
      const std::vector<int> family = feet.set.with_alternatives(sole);
      foot_contacts_[foot].insert(foot_contacts_[foot].end(), family.begin(), family.end());
    }
}

bool FootstepTrackingController::foot_down(int foot, const ContactModes& modes) const {
  for (int i : foot_contacts_[foot])
    if (modes[i].active()) return true;
  return false;
}

double FootstepTrackingController::load_weight(int foot, double t) const {
  return t < full_until_[foot] ? 1.0 : plan_.load_weight(foot, t);
}

void FootstepTrackingController::torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors,
                                        Data& workspace, Eigen::Ref<VectorX> tau) {
  // Each foot's weight on all its contacts (a foot tipped onto an edge unloads as the flat sole would), then the
  // tracking law.
  for (int foot = 0; foot < 2; ++foot) {
    const double w = load_weight(foot, t);
    for (int i : foot_contacts_[foot]) tracking_.set_load_weight(i, w);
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
