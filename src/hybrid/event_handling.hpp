// What both integrators share: the guard checks at a restart, the reset cascade, the event log, Zeno detection and
// the samples. Private to src/hybrid.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "heeltoe/hybrid/integrator.hpp"
#include "heeltoe/hybrid/witness_probe.hpp"

namespace heeltoe::detail {

// True if guard value g is on the side where its mode has ended.
inline bool on_firing_side(Crossing crossing, double g) {
  switch (crossing) {
    case Crossing::Falling: return g <= 0.0;
    case Crossing::Rising: return g >= 0.0;
    case Crossing::Either: return false;   // no holding side to check
  }
  return false;
}

// True if the guard crossed in its direction between two consecutive values.
inline bool crossed(Crossing crossing, double before, double after) {
  const bool falls = before > 0.0 && after <= 0.0;
  const bool rises = before < 0.0 && after >= 0.0;
  switch (crossing) {
    case Crossing::Falling: return falls;
    case Crossing::Rising: return rises;
    case Crossing::Either: return falls || rises;
  }
  return false;
}

// CVODE's root direction for a crossing: −1 decreasing, +1 increasing, 0 both.
inline int cvode_direction(Crossing crossing) {
  switch (crossing) {
    case Crossing::Falling: return -1;
    case Crossing::Rising: return 1;
    case Crossing::Either: return 0;
  }
  return 0;
}

// Throws ArgumentError for a bad x0 size or value, t_end < t0 or non-positive tolerances; `function` names the caller.
void check_simulation_arguments(const HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                                const IntegratorOptions& options, const char* function);

class EventHandling {
 public:
  EventHandling(HybridSystem& system, const IntegratorOptions& options, SimulationResult& result);

  // Checks the guards at the start (t0, x) and cascades resets where one is on its firing side. Returns false if the
  // run stops (result.reason and message set).
  bool start(double& t, std::vector<double>& x);
  // An event at t: `fired` guards crossed. Samples before and after, resets, logs, cascades, checks Zeno. Returns
  // false if the run stops. A reset that steps through the instant (ResetOutcome::time_advanced) moves t.
  bool event(double& t, std::vector<double>& x, std::vector<int> fired);

  // Marks the run stopped for `reason` at t with a message.
  void stop(StopReason reason, double t, const std::string& message);
  // Whether the caller's IntegratorOptions::interrupt asks to stop at t (then the run is stopped as Interrupted).
  bool interrupted(double t);

  void sample(double t, const std::vector<double>& x, SampleKind kind) const;
  // The run's result, ended at t in state x: the end time as the reason unless something stopped it before, and
  // the last sample.
  SimulationResult finish(double t, const std::vector<double>& x);

  // Guards of the current mode held in the dead band (contract point 4): they started within guard_zero_tolerance
  // of zero without a visible departure. Such a guard fires when it leaves the band on its firing side and is armed
  // (an ordinary guard again) when it leaves the band on its holding side.
  bool pending(int guard) const { return guard < static_cast<int>(pending_.size()) && pending_[guard]; }
  int pending_count() const;
  void arm(int guard) { pending_.at(guard) = 0; }
  // The value the integrators watch: g itself, or g shifted to the firing edge of the band when pending.
  double watched(int guard, double g) const;
  // For a pending guard: the value whose crossing (in the direction arm_crossing) arms it.
  double arming(int guard, double g) const;
  // The guard's dead band: guard_zero_tolerance × HybridSystem::guard_scale.
  double band(int guard) const;
  Crossing arm_crossing(int guard) const;

 private:
  // The guards on their firing side at (t, x), after probing those near zero (contract point 4); sets pending_.
  std::vector<int> guards_on_firing_side(double t, const std::vector<double>& x);
  // Offers the system to step through accumulating events (HybridSystem::pass_accumulation); true if it did (t, x
  // moved, the event logged).
  bool pass_accumulation(double& t, std::vector<double>& x);
  // Runs reset() and the cascade that may follow; returns false if the run stops.
  bool reset_and_cascade(double& t, std::vector<double>& x, std::vector<int> fired, bool cascade);

  HybridSystem& system_;
  const IntegratorOptions& options_;
  SimulationResult& result_;
  std::deque<double> recent_event_times_;
  std::vector<char> pending_;   // per guard of the current mode
  bool beyond_band_ = false;    // the last check found a guard beyond the band on its firing side
  WitnessProbe probe_;                 // the look-ahead at a restart
  std::vector<Crossing> crossings_;    // per guard of the current mode
  std::vector<double> bands_;
};

}  // namespace heeltoe::detail
