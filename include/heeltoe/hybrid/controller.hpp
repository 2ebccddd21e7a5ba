// The one interface through which the contact simulator (contact_simulator.hpp) asks a controller for its torques.
//
// A controller is a law τ = u(t, q, v, sensors) plus a discrete state of its own. Its sensors report the contacts
// committed at the last event — never a mode the simulator is only trying — so that there is no algebraic loop
// between the controller and the mode choice. (During the choice at the initial state, before start(), they report
// the contacts the initial state proposes: the scenario's stance contact.) The law must be smooth in (t, q, v) while its discrete state stays the
// same (the right-hand side of a mode is smooth: DESIGN.md, "The hybrid loop"), and it must not allocate (it runs
// inside the ODE right-hand side). The controller changes its discrete state only in its hooks:
//   start(t, q, v, sensors)     once, at the initial state, with the contacts chosen there;
//   on_event(t, q, v, sensors)  after every event that committed new contact modes (a reset), with those modes.
// A controller that must react to contacts between events has no other way in: it decides in its hook, with
// hysteresis of its own (control/biped_gait_controller.hpp does so for the walking controllers).
#pragma once

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

// What a controller's sensors report: the contact set and the modes committed at the last event.
struct ContactSensors {
  const ContactSet& contacts;
  const ContactModes& committed;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // τ (nv values, the base coordinates included) at (t, q, v). `workspace` is a Data of the simulator's model that
  // the controller may use for its kinematics; the simulator overwrites it afterwards. Smooth, allocation-free.
  virtual void torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors, Data& workspace,
                      Eigen::Ref<VectorX> tau) = 0;
  // True when every torque() call leaves `workspace` holding the placements and joint transforms of a
  // forward_kinematics at the q it was given (its law computes them there, and no kinematics at another state):
  // the simulator's KKT solve then takes them from the workspace instead of computing them again. The default
  // promises nothing.
  virtual bool leaves_kinematics() const { return false; }
  // The hooks, the only places where the controller's discrete state may change.
  virtual void start(double /*t*/, ConstVectorRef /*q*/, ConstVectorRef /*v*/, const ContactSensors& /*sensors*/) {}
  virtual void on_event(double /*t*/, ConstVectorRef /*q*/, ConstVectorRef /*v*/, const ContactSensors& /*sensors*/) {}
};

// τ = 0: a passive robot (free falls, a box on an incline).
class ZeroController final : public Controller {
 public:
  void torque(double, ConstVectorRef, ConstVectorRef, const ContactSensors&, Data&, Eigen::Ref<VectorX> tau) override {
    tau.setZero();
  }
};

}  // namespace heeltoe
