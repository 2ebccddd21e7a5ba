// Event-driven integration of a HybridSystem (see hybrid_system.hpp for the contract).
//
// Two integrators share one interface, one event log and one set of stop reasons:
//
//   simulate_cvode       SUNDIALS CVODE (6.x): variable-order BDF with a dense direct linear solver and a
//                        difference-quotient Jacobian, the right choice for stiff models (joint damping d = 50 on
//                        light links puts eigenvalues of M⁻¹D near 5000 s⁻¹). Guards go to CVODE's root finder with
//                        their crossing directions (CVodeSetRootDirection); after every reset the solver is
//                        re-initialised at the event time (CVodeReInit, CVodeRootInit, CVodeSetRootDirection).
//                        Roots are located to CVODE's own time tolerance (~1e-14 relative), far inside 1e-9 s.
//   simulate_fixed_step  a fixed step h (the paper's 0.002 s) of the linearly implicit (Rosenbrock–W) Euler method
//                          x⁺ = x + h (I − h J)⁻¹ f(t, x),
//                        with J a finite-difference Jacobian of f refreshed every `jacobian_refresh` steps and after
//                        every reset. It is L-stable, so the stiff damping modes are damped rather than amplified
//                        (an explicit Euler step at 2 ms would blow up). After every step the state is projected
//                        onto the constraints (HybridSystem::project, where the system has one): a first-order
//                        step leaves an O(h) drift that stabilisation in the right-hand side cannot remove. A
//                        guard crossing inside a step is found by bisection on the length s of a step from its
//                        start, x(s) = x + s (I − s J)⁻¹ f, down to event_time_tolerance; after the event the grid
//                        of multiples of h is resumed.
//
// Both check the guards at the start and after every reset (contract, point 4), count events against Zeno
// behaviour (point 5) and turn any heeltoe::Error from the system into StopReason::SystemError (point 6).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "heeltoe/hybrid/hybrid_system.hpp"

namespace heeltoe {

enum class IntegratorKind { Cvode, FixedStep };

const char* to_string(IntegratorKind kind);
// "cvode" or "fixed"; throws ArgumentError naming `what` otherwise.
IntegratorKind parse_integrator_kind(const std::string& text, const std::string& what = "integrator");

// Where a sample handed to IntegratorOptions::on_sample comes from.
enum class SampleKind {
  Start,         // the initial state, after the initial guard check
  Regular,       // a multiple of sample_interval
  BeforeEvent,   // the state at an event time, before reset (mode still the old one)
  AfterEvent,    // the state at an event time, after reset (new mode)
  End,           // the last state of the run, whatever the stop reason
};

// One entry of the event log.
struct Event {
  double time = 0.0;            // s
  std::string from_mode;        // mode before the reset
  std::string to_mode;          // mode after the reset
  std::string condition;        // ResetOutcome::condition, or the names of the guards that fired
  std::vector<int> fired;       // indices of the fired guards in the from-mode
  bool cascade = false;         // fired at the restart instant of a previous reset (or at the start)
};

enum class StopReason {
  EndTime,             // reached t_end
  SystemStop,          // reset() asked to stop (e.g. turnover); see SimulationResult::message
  Zeno,                // too many events within zeno_window
  TooManyEvents,       // more than max_events in the whole run
  InconsistentReset,   // a guard stayed on its firing side after max_cascade resets at one instant
  SystemError,         // derivative(), guards(), reset() or project() threw heeltoe::Error
  IntegratorFailure,   // CVODE failed (step size too small, convergence failures, too much work)
  Interrupted,         // IntegratorOptions::interrupt asked to stop (a user's Ctrl-C in a binding)
};

const char* to_string(StopReason reason);

struct IntegratorStats {
  long steps = 0;                  // accepted steps (CVODE internal steps, or fixed steps)
  long rhs_evaluations = 0;        // calls of derivative(), including Jacobian differences
  long guard_evaluations = 0;      // calls of guards()
  long jacobian_evaluations = 0;   // dense Jacobians formed (CVODE setups, or fixed-step refreshes)
  long resets = 0;                 // calls of reset()
};

struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::Cvode;

  // CVODE.
  double rtol = 1e-8;                // relative tolerance
  double atol = 1e-10;               // absolute tolerance (every state component)
  double max_step = 0.01;            // cap on the internal step (s), against missed grazing roots; ≤ 0: no cap
  long max_internal_steps = 2000000; // per call to CVode between two outputs
  bool project_every_step = false;   // CVODE: call HybridSystem::project after every step (CVodeSetProjFn);
                                     // the fixed-step integrator always projects
  long max_jacobian_age = 150;       // steps a difference Jacobian is kept at most (CVodeSetJacEvalFrequency; CVODE's
                                     // own default is 51); CVODE forms one sooner when its Newton iteration fails
                                     // or the step size changes much, and after every reset (≥ 1)
  bool analytic_jacobian = false;    // CVODE: the system's own Jacobian (HybridSystem::jacobian; ContactSimulator:
                                     // the KKT derivatives, docs/hybrid.md) where it provides one, instead of
                                     // CVODE's difference quotients. Off by default (docs/benchmarks.md: its events
                                     // and wall time against the difference Jacobian)

  // Fixed step.
  double fixed_step = 0.002;         // h (s)
  int jacobian_refresh = 10;         // steps between finite-difference Jacobians (≥ 1)

  // Events.
  double event_time_tolerance = 1e-9;   // s; the fixed-step bisection stops there (CVODE is much tighter)
  double guard_zero_tolerance = 1e-9;   // a guard this close to zero after a reset is probed (contract point 4)
  double guard_probe_time = 1e-5;       // s; the probe's two RK4 steps along ẋ = f(t, x) are this long
  int max_cascade = 8;                  // resets allowed at one instant
  int zeno_event_count = 20;            // this many events …
  double zeno_window = 1e-3;            // … within this many seconds is Zeno behaviour
  long max_events = 100000;             // in the whole run
  // Passages (contract point 7): where no contact mode is consistent, a system may step through the instant by
  // Moreau's time-stepping with steps of passage_step (s), for at most max_passage_time (s) at a time.
  double passage_step = 1e-4;
  double max_passage_time = 0.1;

  // Output: samples every sample_interval (s; ≤ 0: only start, events and end), before and after every event.
  // The fixed-step integrator samples at the grid points nearest to these times.
  double sample_interval = 0.002;
  std::function<void(double t, const double* x, SampleKind kind)> on_sample;
  std::function<void(const Event& event)> on_event;
  // Polled before every step of the fixed-step integrator and before every CVODE call (to the next sample time or
  // event): returning true stops the run there (StopReason::Interrupted). For a caller that must stay responsive
  // (the Python package checks for Ctrl-C here); it should be cheap, it is called thousands of times per second.
  std::function<bool()> interrupt;
};

struct SimulationResult {
  StopReason reason = StopReason::EndTime;
  std::string message;                 // human-readable: the stop reason with its time and cause
  double time = 0.0;                   // time reached (s)
  std::vector<double> state;           // state at `time`
  std::vector<Event> events;           // every event, in order
  IntegratorStats stats;
  bool completed() const { return reason == StopReason::EndTime; }
};

// Runs `system` from (t0, x0) to t_end with the integrator options.kind. x0 has system.state_size() values.
// Throws ArgumentError for bad arguments (sizes, t_end < t0, non-positive tolerances); every failure during the run
// is reported in the result instead.
SimulationResult simulate(HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                          const IntegratorOptions& options = {});
SimulationResult simulate_cvode(HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                                const IntegratorOptions& options = {});
SimulationResult simulate_fixed_step(HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                                     const IntegratorOptions& options = {});

}  // namespace heeltoe
