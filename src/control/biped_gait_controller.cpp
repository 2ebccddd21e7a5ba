#include "heeltoe/control/biped_gait_controller.hpp"

#include "heeltoe/core/error.hpp"

namespace heeltoe {

BipedGaitController::BipedGaitController(const Model& model, const ContactSet& contacts, const BipedLayout& layout,
                                         const PuppetParameters& puppet, bool feedback,
                                         const WalkingFeedbackParameters& parameters, int stance_leg)
    : stance_leg_(stance_leg), support_(stance_leg), until_contact_(puppet.knee_force_until_contact) {
  if (feedback && until_contact_)
    throw ArgumentError("BipedGaitController: knee_force_until_contact is a reading of the puppet input alone, not "
                        "of the feedback controller");
  if (feedback)
    feedback_ = std::make_unique<WalkingFeedbackController>(model, contacts, parameters, puppet, layout);
  else
    puppet_ = std::make_unique<PuppetController>(model, puppet, layout);
  for (int leg = 0; leg < 2; ++leg) {
    sole_[leg] = contacts.index(layout.legs[leg].contact);
    heel_[leg] = contacts[sole_[leg]].heel_contact;
    toe_[leg] = contacts[sole_[leg]].toe_contact;
  }
}

void BipedGaitController::torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors&, Data& workspace,
                                 Eigen::Ref<VectorX> tau) {
  // Eq. 25–27 with the support leg and T of the last event; the feedback law through its swing phase.
  if (feedback_) {
    GaitContext context;
    context.time = t;
    context.phase_origin = phase_origin_;
    context.support = support_;
    context.swing = swing_;
    feedback_->torque(workspace, q, v, context, tau);
  } else {
    puppet_->torque(workspace, q, t, phase_origin_, support_, tau, knee_force_on_);
  }
}

void BipedGaitController::start(double t, ConstVectorRef, ConstVectorRef, const ContactSensors& sensors) {
  // The stance leg supports from the start time; the other foot starts its swing as it stands.
  support_ = stance_leg_;
  phase_origin_ = t;
  const int w = 1 - support_;
  const ContactModes& c = sensors.committed;
  const bool point = c[heel_[w]].active() || c[toe_[w]].active();
  swing_ = c[sole_[w]].active() ? SwingPhase::PushOff : point ? SwingPhase::ToeOff : SwingPhase::Air;
  knee_force_on_ = true;
  swing_was_airborne_ = !swing_touches(c);
}

bool BipedGaitController::swing_touches(const ContactModes& c) const {
  const int w = 1 - support_;
  return c[sole_[w]].active() || c[heel_[w]].active() || c[toe_[w]].active();
}

void BipedGaitController::on_event(double t, ConstVectorRef, ConstVectorRef, const ContactSensors& sensors) {
  // Feedback: its own hook moves the swing phase and the support (a new step sets T).
  if (feedback_) {
    if (feedback_->on_event(sensors.committed, support_, swing_)) phase_origin_ = t;
    return;
  }
  // Puppet: the support passes to the foot that is flat and sticking while the other is not (entry into IV).
  const ContactModes& c = sensors.committed;
  for (int leg = 0; leg < 2; ++leg) {
    const bool mine = c[sole_[leg]].mode == ContactMode::Sticking;
    const bool other = c[sole_[1 - leg]].mode == ContactMode::Sticking;
    if (mine && !other && support_ != leg) {
      support_ = leg;
      phase_origin_ = t;
      // A new step: f_K acts on the new swing leg, which starts on the ground.
      knee_force_on_ = true;
      swing_was_airborne_ = false;
      return;
    }
  }
  // The literal reading: f_K stops once the floating foot, having been in the air, attaches to the ground.
  if (!until_contact_) return;
  if (!swing_touches(c)) swing_was_airborne_ = true;
  else if (swing_was_airborne_) knee_force_on_ = false;
}

}  // namespace heeltoe
