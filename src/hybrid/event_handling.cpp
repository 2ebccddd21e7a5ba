#include "event_handling.hpp"

#include <algorithm>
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
    case StopReason::Interrupted: return "interrupted";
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
  // Steps and sample intervals that cannot advance t at the end time (t + h == t in double) would never finish.
  const double t_far = std::max(std::abs(t0), std::abs(t_end));
  auto advances = [&](double h) { return t_far + h != t_far; };
  if (!std::isfinite(options.sample_interval) || options.sample_interval < 0.0 ||
      (options.sample_interval > 0.0 && !advances(options.sample_interval)))
    throw ArgumentError(f + ": sample_interval must be 0 (no periodic samples) or a step that advances t at t_end");
  if (options.kind == IntegratorKind::FixedStep &&
      (!std::isfinite(options.fixed_step) || !(options.fixed_step > 0.0) || !advances(options.fixed_step)))
    throw ArgumentError(f + ": fixed_step must be positive and advance t at t_end");
  if (!(options.passage_step > 0.0) || !advances(options.passage_step) || !(options.max_passage_time >= 0.0))
    throw ArgumentError(f + ": passage_step must be positive and advance t, max_passage_time non-negative");
}

EventHandling::EventHandling(HybridSystem& system, const IntegratorOptions& options, SimulationResult& result)
    : system_(system), options_(options), result_(result), probe_(system.state_size()) {}

void EventHandling::stop(StopReason reason, double t, const std::string& message) {
  result_.reason = reason;
  result_.time = t;
  result_.message = std::string(to_string(reason)) + " at " + format_time(t) + (message.empty() ? "" : ": " + message);
}

bool EventHandling::interrupted(double t) {
  if (!options_.interrupt || !options_.interrupt()) return false;
  stop(StopReason::Interrupted, t, "the caller asked to stop");
  return true;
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
// +1 for a guard that holds while positive, −1 for one that holds while negative (the probe's convention).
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
  // Each guard judged with its band by the look-ahead probe (witness_probe.hpp): the same verdict as the
  // simulator's mode choice reaches.
  crossings_.resize(n_guards);
  bands_.resize(n_guards);
  for (int i = 0; i < n_guards; ++i) {
    crossings_[i] = system_.guard_crossing(i);
    bands_[i] = band(i);
  }
  const long rhs_before = probe_.derivative_calls(), guards_before = probe_.value_calls();
  const std::vector<WitnessVerdict>* verdicts = nullptr;
  try {
    verdicts = &probe_.judge([&](double s, const double* y, double* ydot) { system_.derivative(s, y, ydot); },
                             [&](double s, const double* y, double* g) { system_.guards(s, y, g); }, crossings_,
                             bands_, t, x.data(), options_.guard_probe_time);
  } catch (const SolverError&) {
    for (int i = 0; i < n_guards; ++i)
      if (!std::isfinite(probe_.values_at_start()[i]))
        throw SolverError("guard '" + system_.guard_name(i) + "' of mode '" + system_.mode_name() +
                          "' is not finite at " + format_time(t));
    throw;
  }
  result_.stats.rhs_evaluations += probe_.derivative_calls() - rhs_before;
  result_.stats.guard_evaluations += probe_.value_calls() - guards_before;
  for (int i = 0; i < n_guards; ++i) {
    switch ((*verdicts)[i]) {
      case WitnessVerdict::Fires:
        firing.push_back(i);
        if (std::abs(probe_.values_at_start()[i]) > bands_[i]) beyond_band_ = true;
        break;
      case WitnessVerdict::Held: pending_[i] = 1; break;
      default: break;
    }
  }
  return firing;
}

bool EventHandling::reset_and_cascade(double& t, std::vector<double>& x, std::vector<int> fired, bool cascade) {
  bool state_changed = true;
  for (int depth = 0;; ++depth) {
    if (depth > options_.max_cascade) {
      // Resets that keep changing the state while a guard heads straight back to its firing side: events pile up
      // at one instant (Zeno). A reset that changes nothing, or leaves a guard beyond the band: a wrong mode.
      if (state_changed && !beyond_band_ && pass_accumulation(t, x)) {
        // Events piling up at one instant, stepped through by the system (contract point 5).
        fired = guards_on_firing_side(t, x);
        if (fired.empty()) {
          sample(t, x, SampleKind::AfterEvent);
          return true;
        }
        depth = -1;
        continue;
      }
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
    if (outcome.time_advanced > 0.0) {
      t += outcome.time_advanced;
      recent_event_times_.clear();   // a passage through time, not events piling up at one instant
      depth = -1;
    }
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
      // Impacts accumulating: the system may step through the accumulation (contract point 5), else Zeno.
      if (pass_accumulation(t, x)) {
        fired = guards_on_firing_side(t, x);
        if (fired.empty()) {
          sample(t, x, SampleKind::AfterEvent);
          return true;
        }
        depth = -1;
        continue;
      }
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

bool EventHandling::pass_accumulation(double& t, std::vector<double>& x) {
  Event event;
  event.time = t;
  event.from_mode = system_.mode_name();
  event.cascade = true;
  const ResetOutcome outcome = system_.pass_accumulation(t, x.data());
  if (!(outcome.time_advanced > 0.0)) return false;
  ++result_.stats.resets;
  t += outcome.time_advanced;
  recent_event_times_.clear();
  event.to_mode = system_.mode_name();
  event.condition = outcome.condition;
  result_.events.push_back(event);
  if (options_.on_event) options_.on_event(result_.events.back());
  return true;
}

bool EventHandling::start(double& t, std::vector<double>& x) {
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

bool EventHandling::event(double& t, std::vector<double>& x, std::vector<int> fired) {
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
