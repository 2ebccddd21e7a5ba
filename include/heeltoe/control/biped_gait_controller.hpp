// The walking controllers of seed 001 behind the simulator's Controller interface: the feed-forward puppet input
// (Eq. 25–27, puppet.hpp) or the puppet input with posture and swing feedback (walking_feedback.hpp), on the two
// legs of a BipedLayout.
//
// Its discrete state — the support leg, the phase origin T of Eq. 26 and, with feedback, the swing foot's
// SwingPhase — changes only in the hooks, from the contacts committed at events:
//   puppet     the support passes to a leg whose sole becomes flat and sticking (it was not at the last commit)
//              while the other's is not (the entry into phase IV), and T is that event's time;
//   feedback   WalkingFeedbackController::on_event: the support passes when the swing sole, down flat, sticks.
// At the start the support is the scenario's stance leg and, with feedback, the other foot starts its swing as it
// stands (flat: push-off; on its heel or toe: toe-off; in the air: air). With
// PuppetParameters::knee_force_until_contact (the puppet input only), f_K stops at the first event that commits a
// contact of the swing foot after it has been in the air, and acts again from the next step.
#pragma once

#include <memory>

#include "heeltoe/control/puppet.hpp"
#include "heeltoe/control/walking_feedback.hpp"
#include "heeltoe/hybrid/controller.hpp"

namespace heeltoe {

class BipedGaitController final : public Controller {
 public:
  // The puppet input alone (feedback = false) or with feedback, for the legs of `layout`, whose soles are the
  // contacts BipedLeg::contact of `contacts` (with their ".heel" and ".toe" points). Support starts on `stance_leg`.
  // Model and contacts must outlive the controller. Throws ModelError or ArgumentError naming what is missing.
  BipedGaitController(const Model& model, const ContactSet& contacts, const BipedLayout& layout,
                      const PuppetParameters& puppet, bool feedback, const WalkingFeedbackParameters& parameters,
                      int stance_leg);

  void torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors, Data& workspace,
              Eigen::Ref<VectorX> tau) override;
  // Both laws run forward kinematics at (q, v) or q and read only those (tests/test_biped_gait_controller.cpp).
  bool leaves_kinematics() const override { return true; }
  void start(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) override;
  void on_event(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) override;

  int support_leg() const { return support_; }
  double phase_origin() const { return phase_origin_; }
  SwingPhase swing_phase() const { return swing_; }
  bool knee_force_on() const { return knee_force_on_; }

 private:
  std::unique_ptr<PuppetController> puppet_;
  std::unique_ptr<WalkingFeedbackController> feedback_;
  int sole_[2] = {-1, -1}, heel_[2] = {-1, -1}, toe_[2] = {-1, -1};
  int stance_leg_ = 0;
  int support_ = 0;
  double phase_origin_ = 0.0;
  SwingPhase swing_ = SwingPhase::Air;
  bool until_contact_ = false;     // PuppetParameters::knee_force_until_contact
  bool swing_was_airborne_ = false;
  bool knee_force_on_ = true;
  bool was_flat_sticking_[2] = {false, false};   // each sole's sticking at the last commit (the puppet's rule)
  bool swing_touches(const ContactModes& committed) const;
};

}  // namespace heeltoe
