// simulate_cvode: a HybridSystem on SUNDIALS CVODE 6.x (BDF, dense direct solver, root finding).
#include <cmath>
#include <memory>
#include <string>

#include <cvode/cvode.h>
#include <cvode/cvode_proj.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "event_handling.hpp"
#include "second_order_linear_solver.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// What the C callbacks see: the system, the statistics, and the first error thrown inside a callback (exceptions
// must not cross CVODE's C frames).
struct CallbackContext {
  HybridSystem* system = nullptr;
  IntegratorStats* stats = nullptr;
  const detail::EventHandling* events = nullptr;
  std::vector<double> guard_values;   // the system's guards (guard count)
  std::vector<int> pending;           // guards in the dead band: their arming roots follow the guards
  std::vector<double> projected;   // workspace of the projection callback (state size)
  std::string error;               // message of a heeltoe::Error thrown in a callback
  std::string cvode_message;       // last message of CVODE's error handler
};

int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* ctx = static_cast<CallbackContext*>(user_data);
  try {
    ctx->system->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    ++ctx->stats->rhs_evaluations;
    return 0;
  } catch (const Error& e) {
    if (ctx->error.empty()) ctx->error = e.what();
    return -1;   // unrecoverable: CVode returns CV_RHSFUNC_FAIL
  }
}

// Roots 0 … n−1 are the watched guards (shifted to the band's firing edge when pending), roots n … n+p−1 the
// arming edges of the p pending guards.
int root_callback(realtype t, N_Vector y, realtype* gout, void* user_data) {
  auto* ctx = static_cast<CallbackContext*>(user_data);
  try {
    const int n = static_cast<int>(ctx->guard_values.size());
    ctx->system->guards(t, N_VGetArrayPointer(y), ctx->guard_values.data());
    ++ctx->stats->guard_evaluations;
    for (int i = 0; i < n; ++i) gout[i] = ctx->events->watched(i, ctx->guard_values[i]);
    for (std::size_t k = 0; k < ctx->pending.size(); ++k)
      gout[n + k] = ctx->events->arming(ctx->pending[k], ctx->guard_values[ctx->pending[k]]);
    return 0;
  } catch (const Error& e) {
    if (ctx->error.empty()) ctx->error = e.what();
    return -1;
  }
}

// CVODE's Jacobian hook: the system's ∂f/∂x into CVODE's dense (column-major) matrix.
int jacobian_callback(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jacobian, void* user_data, N_Vector /*t1*/,
                      N_Vector /*t2*/, N_Vector /*t3*/) {
  auto* ctx = static_cast<CallbackContext*>(user_data);
  try {
    ctx->system->jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(jacobian));
    return 0;
  } catch (const Error& e) {
    if (ctx->error.empty()) ctx->error = e.what();
    return -1;
  }
}

// CVODE's projection hook: corr = Π(y) − y.
int projection_callback(realtype t, N_Vector ycur, N_Vector corr, realtype /*eps*/, N_Vector /*err*/,
                        void* user_data) {
  auto* ctx = static_cast<CallbackContext*>(user_data);
  try {
    const double* y = N_VGetArrayPointer(ycur);
    double* c = N_VGetArrayPointer(corr);
    const std::size_t n = ctx->projected.size();
    for (std::size_t i = 0; i < n; ++i) ctx->projected[i] = y[i];
    ctx->system->project(t, ctx->projected.data());
    for (std::size_t i = 0; i < n; ++i) c[i] = ctx->projected[i] - y[i];
    return 0;
  } catch (const Error& e) {
    if (ctx->error.empty()) ctx->error = e.what();
    return -1;
  }
}

void error_handler(int /*code*/, const char* module, const char* function, char* message, void* user_data) {
  auto* ctx = static_cast<CallbackContext*>(user_data);
  ctx->cvode_message = std::string(module) + "::" + function + ": " + message;
}

// Owns every SUNDIALS object of one run.
struct CvodeSession {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  ~CvodeSession() {
    if (memory) CVodeFree(&memory);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

void check_flag(int flag, const char* call) {
  if (flag < 0) throw SolverError(std::string("simulate_cvode: ") + call + " failed: " + CVodeGetReturnFlagName(flag));
}

}  // namespace

SimulationResult simulate_cvode(HybridSystem& system, double t0, const std::vector<double>& x0, double t_end,
                                const IntegratorOptions& options) {
  detail::check_simulation_arguments(system, t0, x0, t_end, options, "simulate_cvode");
  const int n = system.state_size();
  SimulationResult result;
  result.time = t0;
  std::vector<double> x = x0;
  detail::EventHandling events(system, options, result);
  auto finish = [&](double t) { return events.finish(t, x); };
  double t_start = t0;   // later than t0 if the start's reset stepped through time (contract point 7)
  if (!events.start(t_start, x)) return finish(t_start);

  // SUNDIALS objects: context, state vector, dense matrix and solver, BDF memory.
  CallbackContext ctx;
  ctx.events = &events;
  ctx.system = &system;
  ctx.stats = &result.stats;
  ctx.projected.resize(n);
  CvodeSession s;
  if (SUNContext_Create(nullptr, &s.context) != 0) throw SolverError("simulate_cvode: SUNContext_Create failed");
  s.y = N_VNew_Serial(n, s.context);
  double* y = N_VGetArrayPointer(s.y);
  for (int i = 0; i < n; ++i) y[i] = x[i];
  s.memory = CVodeCreate(CV_BDF, s.context);
  if (!s.memory) throw SolverError("simulate_cvode: CVodeCreate failed");
  check_flag(CVodeInit(s.memory, rhs_callback, t_start, s.y), "CVodeInit");
  check_flag(CVodeSetUserData(s.memory, &ctx), "CVodeSetUserData");
  check_flag(CVodeSetErrHandlerFn(s.memory, error_handler, &ctx), "CVodeSetErrHandlerFn");
  check_flag(CVodeSStolerances(s.memory, options.rtol, options.atol), "CVodeSStolerances");
  s.matrix = SUNDenseMatrix(n, n, s.context);
  // The Newton matrix by block elimination where q̇ = v, else by the dense LU (second_order_linear_solver.hpp).
  s.solver = detail::make_second_order_linear_solver(s.y, s.context);
  if (!s.matrix || !s.solver)
    throw SolverError("simulate_cvode: the dense matrix or its linear solver could not be made");
  check_flag(CVodeSetLinearSolver(s.memory, s.solver, s.matrix), "CVodeSetLinearSolver");
  if (options.analytic_jacobian && system.provides_jacobian())
    check_flag(CVodeSetJacFn(s.memory, jacobian_callback), "CVodeSetJacFn");
  check_flag(CVodeSetMaxNumSteps(s.memory, options.max_internal_steps), "CVodeSetMaxNumSteps");
  if (options.max_step > 0.0) check_flag(CVodeSetMaxStep(s.memory, options.max_step), "CVodeSetMaxStep");
  check_flag(CVodeSetNoInactiveRootWarn(s.memory), "CVodeSetNoInactiveRootWarn");
  // Within a mode the Jacobian changes slowly, and every reset re-initialises CVODE (a new Jacobian): keep each one
  // longer than CVODE's default 51 steps (docs/benchmarks.md, "The walking simulator").
  check_flag(CVodeSetJacEvalFrequency(s.memory, options.max_jacobian_age), "CVodeSetJacEvalFrequency");
  if (options.project_every_step) {
    check_flag(CVodeSetProjFn(s.memory, projection_callback), "CVodeSetProjFn");
    check_flag(CVodeSetProjErrEst(s.memory, SUNFALSE), "CVodeSetProjErrEst");
  }

  // The current mode's guards and their directions go to CVODE's root finder.
  std::vector<int> directions, roots_found;
  auto install_guards = [&]() {
    const int n_guards = system.guard_count();
    ctx.guard_values.resize(n_guards);
    ctx.pending.clear();
    for (int i = 0; i < n_guards; ++i)
      if (events.pending(i)) ctx.pending.push_back(i);
    const int n_roots = n_guards + static_cast<int>(ctx.pending.size());
    check_flag(CVodeRootInit(s.memory, n_roots, n_roots > 0 ? root_callback : nullptr), "CVodeRootInit");
    if (n_roots > 0) {
      directions.resize(n_roots);
      for (int i = 0; i < n_guards; ++i) directions[i] = detail::cvode_direction(system.guard_crossing(i));
      for (std::size_t k = 0; k < ctx.pending.size(); ++k)
        directions[n_guards + k] = detail::cvode_direction(events.arm_crossing(ctx.pending[k]));
      check_flag(CVodeSetRootDirection(s.memory, directions.data()), "CVodeSetRootDirection");
    }
    roots_found.assign(std::max(n_roots, 1), 0);
    check_flag(CVodeSetStopTime(s.memory, t_end), "CVodeSetStopTime");
  };
  install_guards();

  // Main loop: integrate to the next sample time; at a root, reset and re-initialise.
  long steps_before_reinit = 0;
  double t = t_start;
  const double interval = options.sample_interval;
  long sample_index = 1;
  auto next_sample_time = [&]() { return interval > 0.0 ? std::min(t0 + sample_index * interval, t_end) : t_end; };
  while (t < t_end) {
    if (events.interrupted(t)) return finish(t);
    const double t_out = next_sample_time();
    double t_reached = t;
    const int flag = CVode(s.memory, t_out, s.y, &t_reached, CV_NORMAL);
    long steps = 0;
    CVodeGetNumSteps(s.memory, &steps);
    result.stats.steps = steps_before_reinit + steps;
    t = t_reached;
    for (int i = 0; i < n; ++i) x[i] = y[i];
    if (flag < 0) {
      if (!ctx.error.empty()) {
        events.stop(StopReason::SystemError, t, ctx.error);
      } else {
        events.stop(StopReason::IntegratorFailure, t,
                    std::string(CVodeGetReturnFlagName(flag)) +
                        (ctx.cvode_message.empty() ? "" : " (" + ctx.cvode_message + ")"));
      }
      return finish(t);
    }
    if (flag == CV_ROOT_RETURN) {
      const int n_guards = system.guard_count();
      check_flag(CVodeGetRootInfo(s.memory, roots_found.data()), "CVodeGetRootInfo");
      std::vector<int> fired;
      for (int i = 0; i < n_guards; ++i)
        if (roots_found[i] != 0) fired.push_back(i);
      if (fired.empty()) {
        // Only arming roots: those guards leave the dead band on their holding side and become ordinary guards.
        for (std::size_t k = 0; k < ctx.pending.size(); ++k)
          if (roots_found[n_guards + k] != 0) events.arm(ctx.pending[k]);
      } else if (!events.event(t, x, fired)) {
        return finish(t);
      }
      // A reset that stepped through time (contract point 7): the samples it passed are not taken.
      while (interval > 0.0 && t0 + sample_index * interval <= t) ++sample_index;
      if (t >= t_end) break;
      // Restart at the event time from the reset state, with the new mode's guards.
      for (int i = 0; i < n; ++i) y[i] = x[i];
      steps_before_reinit += steps;
      long jac = 0;
      CVodeGetNumJacEvals(s.memory, &jac);
      result.stats.jacobian_evaluations += jac;
      check_flag(CVodeReInit(s.memory, t, s.y), "CVodeReInit");
      install_guards();
      continue;
    }
    // A sample time (or t_end) reached.
    if (interval > 0.0 && t >= t_out && t < t_end) {
      events.sample(t, x, SampleKind::Regular);
      ++sample_index;
    }
    if (t >= t_end) break;
  }
  long jac = 0;
  CVodeGetNumJacEvals(s.memory, &jac);
  result.stats.jacobian_evaluations += jac;
  return finish(t_end);
}

}  // namespace heeltoe
