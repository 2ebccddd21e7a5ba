// simulate_fixed_step: the linearly implicit (Rosenbrock–W) Euler method at a fixed step, with guard crossings
// located by bisection on the length of the step.
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "event_handling.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// The step x(s) = x + s (I − s J)⁻¹ f(t, x) of any length s from one start point, with its workspaces.
class LinearlyImplicitEuler {
 public:
  LinearlyImplicitEuler(HybridSystem& system, IntegratorStats& stats, double h)
      : system_(system), stats_(stats), n_(system.state_size()), h_(h), jacobian_(n_, n_), iteration_(n_, n_),
        lu_h_(n_), lu_trial_(n_), rate_(n_), perturbed_rate_(n_), perturbed_(n_), increment_(n_) {}

  // f(t, x) at the start of a step; refreshes J when asked (finite differences, one column per state).
  void start(double t, const double* x, bool refresh_jacobian) {
    system_.derivative(t, x, rate_.data());
    ++stats_.rhs_evaluations;
    if (!refresh_jacobian) return;
    const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
    for (int j = 0; j < n_; ++j) {
      for (int i = 0; i < n_; ++i) perturbed_[i] = x[i];
      const double delta = root_eps * std::max(std::abs(x[j]), 1.0);
      perturbed_[j] += delta;
      system_.derivative(t, perturbed_.data(), perturbed_rate_.data());
      ++stats_.rhs_evaluations;
      jacobian_.col(j) = (perturbed_rate_ - rate_) / delta;
    }
    ++stats_.jacobian_evaluations;
    factor(h_, lu_h_);
  }

  // x_out = x + s (I − s J)⁻¹ f for the f and J of the last start().
  void step(const double* x, double s, double* x_out) {
    Eigen::PartialPivLU<MatrixXd>* lu = &lu_h_;
    if (s != h_) {
      factor(s, lu_trial_);
      lu = &lu_trial_;
    }
    increment_.noalias() = lu->solve(rate_);
    for (int i = 0; i < n_; ++i) x_out[i] = x[i] + s * increment_[i];
  }

 private:
  using MatrixXd = Eigen::MatrixXd;
  void factor(double s, Eigen::PartialPivLU<MatrixXd>& lu) {
    iteration_ = -s * jacobian_;
    iteration_.diagonal().array() += 1.0;
    lu.compute(iteration_);
  }

  HybridSystem& system_;
  IntegratorStats& stats_;
  int n_;
  double h_;
  MatrixXd jacobian_, iteration_;               // J and I − s J (n × n)
  Eigen::PartialPivLU<MatrixXd> lu_h_, lu_trial_;   // factors of I − h J and of a trial length
  Eigen::VectorXd rate_, perturbed_rate_, perturbed_, increment_;   // (n)
};

// True if a watched guard crossed (pending guards are watched at the firing edge of their dead band).
bool any_crossed(const HybridSystem& system, const detail::EventHandling& events, const std::vector<double>& before,
                 const std::vector<double>& after, std::vector<int>* which) {
  bool any = false;
  if (which) which->clear();
  for (std::size_t i = 0; i < before.size(); ++i) {
    const int g = static_cast<int>(i);
    if (detail::crossed(system.guard_crossing(g), events.watched(g, before[i]), events.watched(g, after[i]))) {
      any = true;
      if (which) which->push_back(static_cast<int>(i));
    }
  }
  return any;
}

}  // namespace

SimulationResult simulate_fixed_step(HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                                     const IntegratorOptions& options) {
  detail::check_simulation_arguments(system, t0, x0, t_end, options, "simulate_fixed_step");
  if (!(options.fixed_step > 0.0) || options.jacobian_refresh < 1)
    throw ArgumentError("simulate_fixed_step: fixed_step must be positive and jacobian_refresh at least 1");
  const int n = system.state_size();
  const double h = options.fixed_step;
  SimulationResult result;
  result.time = t0;
  std::vector<double> x = x0;
  detail::EventHandling events(system, options, result);
  auto finish = [&](double t) { return events.finish(t, x); };
  double t_start = t0;   // later than t0 if the start's reset stepped through time (contract point 7)
  if (!events.start(t_start, x)) return finish(t_start);

  LinearlyImplicitEuler method(system, result.stats, h);
  std::vector<double> x_next(n), x_trial(n), x_event(n);
  std::vector<double> g_start, g_next, g_trial, g_event;
  std::vector<int> fired;
  auto evaluate_guards = [&](double t, const std::vector<double>& state, std::vector<double>& g) {
    g.resize(system.guard_count());
    if (!g.empty()) system.guards(t, state.data(), g.data());
    ++result.stats.guard_evaluations;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!std::isfinite(g[i]))
        throw SolverError("guard '" + system.guard_name(static_cast<int>(i)) + "' of mode '" + system.mode_name() +
                          "' is not finite at t = " + std::to_string(t) + " s");
  };
  auto finite = [](const std::vector<double>& v) {
    for (double e : v)
      if (!std::isfinite(e)) return false;
    return true;
  };

  double t = t_start;
  const double t_stop = t_end - 1e-12 * std::max(1.0, std::abs(t_end));   // t_end up to rounding of the grid
  long grid_index = 1;
  long steps_since_jacobian = options.jacobian_refresh;   // forces a Jacobian on the first step
  double next_sample = options.sample_interval > 0.0 ? t0 + options.sample_interval : t_end;
  long sample_index = 1;
  bool guards_stale = true;
  try {
    while (t < t_stop) {
      if (events.interrupted(t)) return finish(t);
      // The next point of the grid t0 + k h, never closer than h/100 (after an event), clipped to t_end.
      double t_next = t0 + grid_index * h;
      while (t_next - t < 0.01 * h) t_next = t0 + (++grid_index) * h;
      if (t_next > t_end) t_next = t_end;
      const double s = t_next - t;

      if (guards_stale) {
        evaluate_guards(t, x, g_start);
        // A guard near zero after a reset that has passed the departure probe (contract point 4): count it on its
        // holding side, so that a crossing within the very next step is seen.
        for (std::size_t i = 0; i < g_start.size(); ++i) {
          const Crossing c = system.guard_crossing(static_cast<int>(i));
          if (c != Crossing::Either && !events.pending(static_cast<int>(i)) &&
              std::abs(g_start[i]) <= events.band(static_cast<int>(i)))
            g_start[i] = (c == Crossing::Falling ? 1.0 : -1.0) * std::numeric_limits<double>::min();
        }
      }
      guards_stale = false;
      const bool refresh = steps_since_jacobian >= options.jacobian_refresh;
      method.start(t, x.data(), refresh);
      if (refresh) steps_since_jacobian = 0;
      method.step(x.data(), s, x_next.data());
      system.project(t_next, x_next.data());
      if (!finite(x_next)) {
        events.stop(StopReason::IntegratorFailure, t, "the fixed step produced a non-finite state");
        return finish(t);
      }
      evaluate_guards(t_next, x_next, g_next);
      ++result.stats.steps;
      ++steps_since_jacobian;

      if (any_crossed(system, events, g_start, g_next, nullptr)) {
        // Bisection on the step length: [lo, hi] brackets the first crossing of any guard.
        double lo = 0.0, hi = s;
        x_event = x_next;
        g_event = g_next;
        while (hi - lo > options.event_time_tolerance) {
          const double mid = 0.5 * (lo + hi);
          method.step(x.data(), mid, x_trial.data());
          system.project(t + mid, x_trial.data());
          evaluate_guards(t + mid, x_trial, g_trial);
          if (any_crossed(system, events, g_start, g_trial, nullptr)) {
            hi = mid;
            x_event = x_trial;
            g_event = g_trial;
          } else {
            lo = mid;
          }
        }
        any_crossed(system, events, g_start, g_event, &fired);
        t += hi;
        x = x_event;
        if (!events.event(t, x, fired)) return finish(t);
        guards_stale = true;
        steps_since_jacobian = options.jacobian_refresh;   // the mode changed: new Jacobian
        continue;
      }
      t = t_next;
      x = x_next;
      // Pending guards that left their dead band on the holding side become ordinary guards.
      for (std::size_t i = 0; i < g_next.size(); ++i) {
        const int g = static_cast<int>(i);
        if (events.pending(g) && detail::on_firing_side(events.arm_crossing(g), events.arming(g, g_next[i])))
          events.arm(g);
      }
      g_start.swap(g_next);
      ++grid_index;
      // Samples at the grid points nearest to multiples of sample_interval.
      if (options.sample_interval > 0.0 && t >= next_sample - 0.5 * h && t < t_stop) {
        events.sample(t, x, SampleKind::Regular);
        while (next_sample <= t + 0.5 * h) next_sample = t0 + (++sample_index) * options.sample_interval;
      }
    }
  } catch (const Error& e) {
    events.stop(StopReason::SystemError, t, e.what());
    return finish(t);
  }
  return finish(t_end);
}

}  // namespace heeltoe
