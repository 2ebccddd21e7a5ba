// The contract between a hybrid dynamical system and heeltoe's event-driven integrators.
//
// A hybrid system is a smooth ODE ẋ = f_m(t, x) per discrete mode m, a set of guards per mode, and a reset that
// runs when a guard crosses. The integrators (simulate_cvode, simulate_fixed_step in integrator.hpp) rely on:
//
// 1. Modes. The system owns its current mode. Within a mode the right-hand side is smooth: derivative() never tests
//    a threshold, never switches mode, never allocates (workspaces are sized in the constructor). The state size is
//    fixed for the whole run (a mechanism keeps all its coordinates; contacts add constraints, not states).
//
// 2. Guards. Each mode has guard_count() scalar guards g_i(t, x), each with a name and a Crossing:
//      Falling (the default): g_i > 0 while the mode holds; the mode ends when g_i crosses from + to ≤ 0.
//      Rising:                g_i < 0 while the mode holds; the mode ends when g_i crosses from − to ≥ 0.
//      Either:                any sign change ends the mode.
//    Typical guards: a gap (height of a point above the ground), a normal contact force, a friction margin
//    μ λ_n − |λ_t|, a slip velocity times its direction, a sole angle. Guards must be continuous in (t, x) within the
//    mode. The integrators locate a crossing to event_time_tolerance (1e-9 s by default) and only in the declared
//    direction: a Falling guard rising through zero is not an event.
//
// 3. Resets. When guards cross at time t_e, the integrator hands reset() the state at t_e and the indices of every
//    guard that crossed there. reset() may, in this order: project the state onto the constraints of the new mode
//    (interpolated states at a root are slightly off the manifold), apply an impact map where a contact closes,
//    choose the new mode, and describe what happened (ResetOutcome). It may also stop the run (a turnover) with a
//    reason. The integrator then re-initialises itself at t_e from the new state (CVodeReInit, and CVodeRootInit
//    with the new mode's guards and directions) and logs the event (time, from-mode, to-mode, condition).
//
// 4. No guard at zero after a reset. Right after a reset every guard of the new mode must be strictly on its
//    holding side. CVODE never reports a root at its initial time, so a guard that starts on the wrong side would
//    silently be missed. The integrator checks every guard at the restart instant:
//      - on its holding side: fine;
//      - within guard_zero_tolerance (ε) of zero: it probes the guard two short Runge–Kutta steps ahead along
//        ẋ = f(t, x). If the guard leaves the band [−ε, ε] on its firing side within the probe, the mode is wrong
//        (below). If it moves steadily to its holding side (at first order: a contact separating with a velocity,
//        a slip velocity growing from rest; or at second order: a heel lifting from rest), the mode stands. Any
//        other guard (a contact released at zero force, whose gap grows only at third order) is held in a dead
//        band: it fires if it leaves [−ε, ε] on its firing side, and becomes an ordinary guard once it leaves the
//        band on its holding side (no reset, no event);
//      - beyond the band on its firing side, or leaving the band that way within the probe: the mode is wrong;
//        the guard is treated as having fired at t_e and reset() runs again (a cascade, logged with
//        cascade = true). A cascade longer than max_cascade ends the run: with StopReason::Zeno if every reset
//        changed the state and the guards only head back to their firing side at once (events piling up at one
//        instant), with StopReason::InconsistentReset naming the guard otherwise — never a loop.
//
// 5. Chattering and Zeno behaviour. More than zeno_event_count events within zeno_window seconds (stick/slip
//    toggling, a ball bouncing ever lower) end the run with StopReason::Zeno and the time; so does exceeding
//    max_events. A guard with a double root (a foot grazing the ground) can be missed by a long step: cap the step
//    with IntegratorOptions::max_step. Before it stops for Zeno behaviour, the integrator offers the system
//    pass_accumulation(): a system that can step through the accumulation by a method of its own (time-stepping,
//    whose steps treat every impact within a step at once) does so and reports the time it took, as a passage
//    (point 7); the run goes on from there, and stops as Zeno only if the system cannot.
//
// 7. Passages. Where no mode is consistent (rigid contact with Coulomb friction can have none: Painlevé's paradox)
//    reset() may step the state through the instant by a method of its own (time-stepping) and report the time it
//    took in ResetOutcome::time_advanced: the integrators resume at t_e + time_advanced, their samples after it.
//
// 6. Failures. derivative(), guards() and reset() may throw heeltoe::Error (a singular constraint system, a
//    non-finite state); the integrator catches it, stops with StopReason::SystemError and the message, and returns
//    the last good state. No exception crosses the CVODE C callbacks.
#pragma once

#include <string>
#include <vector>

namespace heeltoe {

// The crossing that ends a mode.
enum class Crossing {
  Falling,   // holds while g > 0; fires when g goes to ≤ 0
  Rising,    // holds while g < 0; fires when g goes to ≥ 0
  Either,    // fires on any sign change
};

const char* to_string(Crossing crossing);

// What reset() did at an event.
struct ResetOutcome {
  std::string condition;      // what fired, in words (e.g. "F_R < 0", "z6 <= 0"); the guard names if left empty
  bool stop = false;          // end the run here (e.g. a turnover)
  std::string stop_reason;    // why, when stop is true
  double time_advanced = 0.0; // s the reset has moved the state forward (a time-stepping passage through an
                              // instant where no mode is consistent, contract point 7); the run resumes there
};

class HybridSystem {
 public:
  virtual ~HybridSystem() = default;

  // Size of the continuous state x (constant over the run).
  virtual int state_size() const = 0;
  // Name of the current mode (written in the event log).
  virtual std::string mode_name() const = 0;

  // ẋ = f_m(t, x) in the current mode (state_size() values each). Smooth, allocation-free.
  virtual void derivative(double t, const double* x, double* xdot) = 0;

  // The current mode's guards.
  virtual int guard_count() const = 0;
  virtual std::string guard_name(int guard) const = 0;
  virtual Crossing guard_crossing(int /*guard*/) const { return Crossing::Falling; }
  // The size of one unit of this guard against the integrator's tolerances: its dead band after a reset is
  // IntegratorOptions::guard_zero_tolerance × guard_scale (e.g. a force guard in newtons on a 100 N robot may want
  // a wider band than a gap in metres). Positive.
  virtual double guard_scale(int /*guard*/) const { return 1.0; }
  // g (guard_count() values) at (t, x). Allocation-free.
  virtual void guards(double t, const double* x, double* g) = 0;

  // Runs at an event: `fired` lists the guards that crossed at t. May change x and the mode (see the contract).
  virtual ResetOutcome reset(double t, double* x, const std::vector<int>& fired) = 0;

  // Optional: move x onto the current mode's constraint manifold (positions and velocities), in place. Returns
  // false if the system has no constraints to project onto. CVODE calls it after every step when
  // IntegratorOptions::project_every_step is set.
  virtual bool project(double /*t*/, double* /*x*/) { return false; }

  // Optional (contract point 5): events accumulate at (t, x). Step through the accumulation, changing x and the
  // mode, and report time_advanced > 0 and a condition; or leave both untouched (time_advanced = 0: the run stops
  // as Zeno behaviour).
  virtual ResetOutcome pass_accumulation(double /*t*/, double* /*x*/) { return {}; }

  // Optional: whether jacobian() gives ∂f_m/∂x of the current mode (else an integrator differences f_m).
  virtual bool provides_jacobian() const { return false; }
  // ∂f_m/∂x at (t, x) into `jacobian` (state_size()² values, column-major). Allocation-free; called only when
  // provides_jacobian() (CVODE: IntegratorOptions::analytic_jacobian).
  virtual void jacobian(double /*t*/, const double* /*x*/, double* /*jacobian*/) {}
};

}  // namespace heeltoe
