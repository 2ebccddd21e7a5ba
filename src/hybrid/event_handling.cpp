#include "event_handling.hpp"

#include <cmath>
#include <sstream>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

const char* to_string(Crossing crossing) {
  switch (crossing) {
    case Crossing::Falling: return "falling";
    case Crossing::Rising: return "rising";
    case Crossing::Either: return "either";
  }
  return "?";
}

const char* to_string(IntegratorKind kind) { return kind == IntegratorKind::Cvode ? "cvode" : "fixed"; }

IntegratorKind parse_integrator_kind(const std::string& text, const std::string& what) {
  if (text == "cvode") return IntegratorKind::Cvode;
  if (text == "fixed") return IntegratorKind::FixedStep;
  throw ArgumentError(what + ": integrator must be 'cvode' or 'fixed', not '" + text + "'");
}

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::EndTime: return "end time";
    case StopReason::SystemStop: return "stopped by the system";
    case StopReason::Zeno: return "Zeno behaviour";
    case StopReason::TooManyEvents: return "too many events";
    case StopReason::InconsistentReset: return "inconsistent reset";
    case StopReason::SystemError: return "system error";
    case StopReason::IntegratorFailure: return "integrator failure";
  }
  return "?";
}

SimulationResult simulate(HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                          const IntegratorOptions& options) {
  return options.kind == IntegratorKind::Cvode ? simulate_cvode(system, t0, x0, t_end, options)
                                               : simulate_fixed_step(system, t0, x0, t_end, options);
}

namespace detail {

namespace {

std::string format_time(double t) {
  std::ostringstream s;
  s.precision(12);
  s << "t = " << t << " s";
  return s.str();
}

std::string guard_names(const HybridSystem& system, const std::vector<int>& guards) {
  std::string names;
  for (int g : guards) names += (names.empty() ? "" : " & ") + system.guard_name(g);
  return names;
}

}  // namespace

void check_simulation_arguments(const HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                                const IntegratorOptions& options, const char* function) {
  const std::string f = function;
  if (static_cast<int>(x0.size()) != system.state_size())
    throw ArgumentError(f + ": x0 has size " + std::to_string(x0.size()) + ", expected the system's state size " +
                        std::to_string(system.state_size()));
  for (std::size_t i = 0; i < x0.size(); ++i)
    if (!std::isfinite(x0[i])) throw ArgumentError(f + ": x0[" + std::to_string(i) + "] is not finite");
  if (!std::isfinite(t0) || !std::isfinite(t_end) || t_end < t0)
    throw ArgumentError(f + ": t_end must be finite and at least t0");
  if (!(options.rtol > 0.0) || !(options.atol > 0.0)) throw ArgumentError(f + ": rtol and atol must be positive");
  if (!(options.event_time_tolerance > 0.0)) throw ArgumentError(f + ": event_time_tolerance must be positive");
  if (options.max_jacobian_age < 1) throw ArgumentError(f + ": max_jacobian_age must be at least 1");
  if (options.zeno_event_count < 2 || options.max_cascade < 0)
    throw ArgumentError(f + ": zeno_event_count must be at least 2 and max_cascade non-negative");
}

EventHandling::EventHandling(HybridSystem& system, const IntegratorOptions& options, SimulationResult& result)
    : system_(system), options_(options), result_(result) {
  const int n = system.state_size();
  probe_state_.resize(n);
  probe_rate_.resize(n);
}

void EventHandling::stop(StopReason reason, double t, const std::string& message) {
  result_.reason = reason;
  result_.time = t;
  result_.message = std::string(to_string(reason)) + " at " + format_time(t) + (message.empty() ? "" : ": " + message);
}

void EventHandling::sample(double t, const std::vector<double>& x, SampleKind kind) const {
  if (options_.on_sample) options_.on_sample(t, x.data(), kind);
}

SimulationResult EventHandling::finish(double t, const std::vector<double>& x) {
  result_.state = x;
  if (result_.reason == StopReason::EndTime) stop(StopReason::EndTime, t, "");
  sample(result_.time, x, SampleKind::End);
  return result_;
}

int EventHandling::pending_count() const {
  int n = 0;
  for (char p : pending_) n += p ? 1 : 0;
  return n;
}

namespace {
// +1 for a guard that holds while positive, −1 for one that holds while negative.
double holding_sign(Crossing c) { return c == Crossing::Rising ? -1.0 : 1.0; }
}  // namespace

double EventHandling::band(int guard) const { return options_.guard_zero_tolerance * system_.guard_scale(guard); }

double EventHandling::watched(int guard, double g) const {
  if (!pending(guard)) return g;
  return g + holding_sign(system_.guard_crossing(guard)) * band(guard);
}

double EventHandling::arming(int guard, double g) const {
  return g - holding_sign(system_.guard_crossing(guard)) * band(guard);
}

Crossing EventHandling::arm_crossing(int guard) const {
  return system_.guard_crossing(guard) == Crossing::Rising ? Crossing::Falling : Crossing::Rising;
}

std::vector<int> EventHandling::guards_on_firing_side(double t, const std::vector<double>& x) {
  const int n_guards = system_.guard_count();
  std::vector<int> firing;
  pending_.assign(n_guards, 0);
  beyond_band_ = false;
  if (n_guards == 0) return firing;
  guard_values_.resize(n_guards);
  system_.guards(t, x.data(), guard_values_.data());
  ++result_.stats.guard_evaluations;
  bool need_probe = false;
  for (int i = 0; i < n_guards; ++i) {
    if (!std::isfinite(guard_values_[i]))
      throw SolverError("guard '" + system_.guard_name(i) + "' of mode '" + system_.mode_name() + "' is not finite at " +
                        format_time(t));
    if (system_.guard_crossing(i) != Crossing::Either && std::abs(guard_values_[i]) <= band(i)) need_probe = true;
  }
  if (need_probe) {
    // Two classical Runge–Kutta steps of the probe time, accurate to fourth order: the first sees guards that
    // depart at first order (a separating velocity), the second those that depart at second order (a heel lifting
    // from rest: gap ~ ½ a t²). An Euler probe would not do: its own second-order error (½ ε² fᵀ∇²g f without the
    // ∇g·Df f term) is of the size of the second-order departure it must judge.
    const double dt = options_.guard_probe_time;
    const std::size_t n = x.size();
    probe_values_.resize(n_guards);
    probe_values_2_.resize(n_guards);
    probe_stage_.resize(n);
    probe_sum_.resize(n);
    for (std::size_t k = 0; k < n; ++k) probe_state_[k] = x[k];
    for (int substep = 0; substep < 2; ++substep) {
      const double t0 = t + substep * dt;
      // k1 … k4 (RK4), accumulated in probe_sum_ with weights 1, 2, 2, 1.
      const double stage_time[4] = {t0, t0 + 0.5 * dt, t0 + 0.5 * dt, t0 + dt};
      const double stage_step[4] = {0.0, 0.5 * dt, 0.5 * dt, dt};
      const double weight[4] = {1.0, 2.0, 2.0, 1.0};
      for (std::size_t k = 0; k < n; ++k) probe_sum_[k] = 0.0;
      for (int stage = 0; stage < 4; ++stage) {
        for (std::size_t k = 0; k < n; ++k)
          probe_stage_[k] = probe_state_[k] + (stage == 0 ? 0.0 : stage_step[stage] * probe_rate_[k]);
        system_.derivative(stage_time[stage], probe_stage_.data(), probe_rate_.data());
        ++result_.stats.rhs_evaluations;
        for (std::size_t k = 0; k < n; ++k) probe_sum_[k] += weight[stage] * probe_rate_[k];
      }
      for (std::size_t k = 0; k < n; ++k) probe_state_[k] += dt / 6.0 * probe_sum_[k];
      system_.guards(t0 + dt, probe_state_.data(), substep == 0 ? probe_values_.data() : probe_values_2_.data());
      ++result_.stats.guard_evaluations;
    }
  }
  // Moves of the probed guard below this are rounding noise, or a departure too slow to trust over the next step
  // (a gap that grows at third order after a grazing touch: 1e-13 m over the probe, where one step of a
  // first-order integrator, or its bisection, can err by more and see it close again at once).
  for (int i = 0; i < n_guards; ++i) {
    const Crossing c = system_.guard_crossing(i);
    if (c == Crossing::Either) continue;
    const double g = guard_values_[i], eps = band(i), noise = 1e-2 * eps;
    if (std::abs(g) <= eps) {
      // Near zero: leaving the band [−ε, ε] on the firing side within the probe → the mode is wrong; moving
      // steadily to the holding side (at first order: a separating velocity; at second order: a heel lifting from
      // rest) → an ordinary guard; anything else (a contact released at zero force, whose gap grows at third order,
      // a slip velocity that starts with a dip of rounding size) → held in the dead band.
      const double sign = holding_sign(c);
      const double g0 = sign * g, g1 = sign * probe_values_[i], g2 = sign * probe_values_2_[i];
      if (g1 < -eps || g2 < -eps) {
        firing.push_back(i);
      } else if (!(g1 >= g0 - noise && g2 > g1 + noise)) {
        pending_[i] = 1;
      }
    } else if (on_firing_side(c, g)) {
      firing.push_back(i);
      beyond_band_ = true;
    }
  }
  return firing;
}

bool EventHandling::reset_and_cascade(double t, std::vector<double>& x, std::vector<int> fired, bool cascade) {
  bool state_changed = true;
  for (int depth = 0;; ++depth) {
    if (depth > options_.max_cascade) {
      // Resets that keep changing the state while a guard heads straight back to its firing side: events pile up
      // at one instant (Zeno). A reset that changes nothing, or leaves a guard beyond the band: a wrong mode.
      if (state_changed && !beyond_band_) {
        stop(StopReason::Zeno, t,
             std::to_string(options_.max_cascade + 1) + " events within 0 s at one instant: guard(s) '" +
                 guard_names(system_, fired) + "' of mode '" + system_.mode_name() + "' fire again at once");
      } else {
        stop(StopReason::InconsistentReset, t,
             "after " + std::to_string(options_.max_cascade) + " resets at one instant, guard(s) '" +
                 guard_names(system_, fired) + "' of mode '" + system_.mode_name() +
                 "' still start on their firing side (the mode choice is wrong)");
      }
      return false;
    }
    Event event;
    event.time = t;
    event.from_mode = system_.mode_name();
    event.fired = fired;
    event.cascade = cascade || depth > 0;
    const std::string names = guard_names(system_, fired);
    const std::vector<double> before_reset = x;
    const ResetOutcome outcome = system_.reset(t, x.data(), fired);
    state_changed = x != before_reset;
    ++result_.stats.resets;
    event.to_mode = system_.mode_name();
    event.condition = outcome.condition.empty() ? names : outcome.condition;
    result_.events.push_back(event);
    if (options_.on_event) options_.on_event(result_.events.back());
    if (outcome.stop) {
      sample(t, x, SampleKind::AfterEvent);
      stop(StopReason::SystemStop, t, outcome.stop_reason.empty() ? event.condition : outcome.stop_reason);
      return false;
    }
    // Zeno: too many events in a short window, or in all.
    recent_event_times_.push_back(t);
    while (static_cast<int>(recent_event_times_.size()) > options_.zeno_event_count) recent_event_times_.pop_front();
    if (static_cast<int>(recent_event_times_.size()) == options_.zeno_event_count &&
        t - recent_event_times_.front() <= options_.zeno_window) {
      sample(t, x, SampleKind::AfterEvent);
      std::ostringstream why;
      why << options_.zeno_event_count << " events within " << (t - recent_event_times_.front())
          << " s (limit: " << options_.zeno_window << " s), last '" << event.condition << "' from mode '"
          << event.from_mode << "' to '" << event.to_mode << "'";
      stop(StopReason::Zeno, t, why.str());
      return false;
    }
    if (static_cast<long>(result_.events.size()) > options_.max_events) {
      sample(t, x, SampleKind::AfterEvent);
      stop(StopReason::TooManyEvents, t, "more than " + std::to_string(options_.max_events) + " events");
      return false;
    }
    // The new mode's guards must all start on their holding side.
    fired = guards_on_firing_side(t, x);
    if (fired.empty()) {
      sample(t, x, SampleKind::AfterEvent);
      return true;
    }
  }
}

bool EventHandling::start(double t, std::vector<double>& x) {
  try {
    std::vector<int> firing = guards_on_firing_side(t, x);
    if (firing.empty()) {
      sample(t, x, SampleKind::Start);
      return true;
    }
    sample(t, x, SampleKind::Start);
    return reset_and_cascade(t, x, firing, true);
  } catch (const Error& e) {
    stop(StopReason::SystemError, t, e.what());
    return false;
  }
}

bool EventHandling::event(double t, std::vector<double>& x, std::vector<int> fired) {
  try {
    sample(t, x, SampleKind::BeforeEvent);
    return reset_and_cascade(t, x, std::move(fired), false);
  } catch (const Error& e) {
    stop(StopReason::SystemError, t, e.what());
    return false;
  }
}

}  // namespace detail
}  // namespace heeltoe
