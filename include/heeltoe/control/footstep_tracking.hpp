// Tracking a footstep plan on the toe biped's soles (docs/toe_walking.md, "One step"): the contact-consistent
// tracking controller (contact_tracking.hpp) on the plan's whole-body reference (planning/toe_biped_walk.hpp), with
// each foot's load weight in the wrench split from the plan (planning/footstep_plan.hpp): a smooth load transfer over
// each double support, the lifting foot's weight crossing zero at the planned lift so that its sole's normal force
// does too and the simulator's lift witness releases it. The contact changes happen only through the engine's
// witnesses; the controller sees them in its event hook (on_event), logs each foot's lift and landing, and from a
// landing on gives the landed foot the weight 1 (it carries load at once, even when it touched down before the
// plan's landing) until that foot's next shift. A foot's weight is on all its contacts: both soles and their edges
// and corners (a foot tipped onto an edge unloads as its flat sole would).
//
// Smooth in (t, q, v) between events (the weights are continuous, piecewise linear in t); torque() allocates nothing.
#pragma once

#include <array>
#include <vector>

#include "heeltoe/control/contact_tracking.hpp"
#include "heeltoe/planning/footstep_plan.hpp"
#include "heeltoe/planning/toe_biped_stance.hpp"

namespace heeltoe {

// A foot's contact change as the controller saw it at an event.
struct FootEvent {
  double time = 0.0;    // s
  int foot = 0;         // 0 right, 1 left
  bool lifted = false;  // true: both its soles went off; false: one of them landed
};

class FootstepTrackingController final : public Controller {
 public:
  // The model, feet, ground, reference and plan must outlive the controller. Gains as ContactTrackingController's.
  FootstepTrackingController(const Model& model, const ToeBipedFeet& feet, const Ground& ground,
                             const MotionReference& reference, const FootstepPlan& plan, const PdGains& gains,
                             const DriftControl& drift = {});

  void torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors, Data& workspace,
              Eigen::Ref<VectorX> tau) override;
  void start(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) override;
  void on_event(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) override;

  const std::vector<FootEvent>& foot_events() const { return foot_events_; }
  const ContactTrackingController& tracking() const { return tracking_; }
  // The weight the controller gives `foot` at t (the plan's, or 1 after a landing).
  double load_weight(int foot, double t) const;

 private:
  bool foot_down(int foot, const ContactModes& modes) const;

  const ToeBipedFeet& feet_;
  const FootstepPlan& plan_;
  ContactTrackingController tracking_;
  // Each foot's contacts: both its soles with their edges and corners (the foot is down while any is active, and
  // each carries the foot's load weight).
  std::array<std::vector<int>, 2> foot_contacts_;
  std::array<bool, 2> down_{{true, true}};           // each foot on the ground at the last event
  std::array<double, 2> full_until_{{-1.0, -1.0}};   // weight 1 until this time (s), after a landing
  std::vector<FootEvent> foot_events_;
};

}  // namespace heeltoe
