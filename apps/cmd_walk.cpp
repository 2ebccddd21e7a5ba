// `heeltoe walk`: run a walking scenario (default: the paper's, scenarios/maeba_walk.scn) and write its state and
// event CSV files (columns in docs/cli.md).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "cli_paths.hpp"
#include "commands.hpp"
#include "heeltoe/io/output_files.hpp"
#include "heeltoe/io/urdf.hpp"
#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "heeltoe/scenarios/walk_scenario_limits.hpp"
#include "moving_mass.hpp"
#include "options.hpp"
#include "run_size.hpp"
#include "user_message.hpp"

namespace heeltoe::cli {

namespace {

const char* kWalkHelp =
    R"(usage: heeltoe walk [options]

Runs a scenario (any robot its file describes: the 9-link biped of seed 001, a box, a rod, a floating 3-D robot)
through its contact phases and writes two CSV files: the state every sample interval and around every event, and
the event log (docs/cli.md lists every column).

options:
  --scenario FILE         scenario file (default: scenarios/maeba_walk.scn, the paper's walking run)
  --end T                 end time (s), instead of the scenario's [run] end
  --state-csv PATH        state CSV (default: the scenario's [output] state_csv, in the working folder)
  --events-csv PATH       event CSV (default: the scenario's [output] events_csv)
  --integrator KIND       cvode (BDF with root finding, default) or fixed (linearly implicit Euler, fixed step)
  --rtol X, --atol X      CVODE tolerances
  --step H                fixed step (s), for --integrator fixed
  --analytic-jacobian     CVODE: the KKT derivatives as the Newton Jacobian (planar and fixed bases) instead of
                          CVODE's difference quotients (docs/benchmarks.md: its events and time)
  --allow-large           run even above 1e6 integration steps or 1e5 rows of the state file
  --quiet                 no progress on stderr and no summary on stdout
  --help                  this text

limits (as for the scenario's keys, docs/scenarios.md): --end in [-1e6, 1e6] s and not before the start,
--step in [1e-9, 0.1] s, --rtol in [1e-14, 1e-2], --atol in [1e-16, 1e-2].

The run succeeds (exit 0) when it reaches its end time or the robot turns over; both files are then written
atomically. Any other stop (Zeno behaviour, an inconsistent contact state, a singular constraint system, an
integrator failure) writes nothing, says why on stderr and exits with 1.
)";

// Without --allow-large: a fixed step of the walker costs about 0.2 ms (a million steps: minutes), and a row of the
// state file about 4 kB (1e5 rows: 400 MB).
constexpr double kMaxWalkSteps = 1e6;
constexpr double kMaxWalkRows = 1e5;

// A number of the command line that replaces the scenario's, if given.
struct Override {
  bool given = false;
  double value = 0.0;
};

// The command line, checked.
struct WalkOptions {
  bool help = false, quiet = false, allow_large = false, analytic_jacobian = false;
  std::string scenario_path = scenarios_dir() + "/maeba_walk.scn";
  std::string state_csv, events_csv, integrator;   // empty: the scenario's
  Override end, rtol, atol, step;
};

Override limited(OptionReader& in, const WalkLimit& limit) { return {true, in.number(limit.lo, limit.hi, limit.why)}; }

WalkOptions parse_walk(int argc, char** argv) {
  WalkOptions o;
  OptionReader in("walk", argc, argv);
  while (in.next()) {
    if (in.is("--help") || in.is("-h")) o.help = true;
    else if (in.is("--quiet")) o.quiet = true;
    else if (in.is("--allow-large")) o.allow_large = true;
    else if (in.is("--analytic-jacobian")) o.analytic_jacobian = true;
    else if (in.is("--scenario")) o.scenario_path = in.text();
    else if (in.is("--end")) o.end = limited(in, walk_limits::kTime);
    else if (in.is("--state-csv")) o.state_csv = in.text();
    else if (in.is("--events-csv")) o.events_csv = in.text();
    else if (in.is("--integrator")) o.integrator = in.choice({"cvode", "fixed"});
    else if (in.is("--rtol")) o.rtol = limited(in, walk_limits::kRelativeTolerance);
    else if (in.is("--atol")) o.atol = limited(in, walk_limits::kAbsoluteTolerance);
    else if (in.is("--step")) o.step = limited(in, walk_limits::kFixedStep);
    else in.unknown();
  }
  return o;
}

// "--end 20 s" when the option gave the value, else "[run] end 20 s" (the scenario's key).
std::string named(bool option_given, const char* option, const char* key, double value) {
  std::ostringstream s;
  s << (option_given ? option : key) << " " << value << " s";
  return s.str();
}

// The run's size before it starts: rows of the state file, and integration steps (the fixed step's, or at least
// the span over CVODE's step cap).
void check_walk_size(const WalkScenario& s, const WalkOptions& o) {
  const IntegratorOptions& in = s.integrator;
  const double span = s.end_time - s.start_time;
  std::string time = named(o.end.given, "--end", "[run] end", s.end_time);
  if (s.start_time != 0.0) time += " from " + named(false, "", "[run] start", s.start_time);
  if (in.sample_interval > 0.0)
    run_count(std::floor(span / in.sample_interval) + 1.0, kMaxWalkRows, o.allow_large,
              time + " / " + named(false, "", "[run] sample_interval", in.sample_interval), "rows of the state file");
  if (in.kind == IntegratorKind::FixedStep)
    run_count(std::ceil(span / in.fixed_step), kMaxWalkSteps, o.allow_large,
              time + " / " + named(o.step.given, "--step", "[run] fixed_step", in.fixed_step), "steps");
  else if (in.max_step > 0.0)
    run_count(std::ceil(span / in.max_step), kMaxWalkSteps, o.allow_large,
              time + " / " + named(false, "", "[run] max_step", in.max_step), "steps at least");
}

// The scenario with the command line's overrides, its files and size checked: nothing has run yet.
WalkScenario prepare_walk(const WalkOptions& o) {
  WalkScenario scenario = load_walk_scenario(o.scenario_path);
  if (o.end.given) scenario.end_time = o.end.value;
  if (!(scenario.end_time >= scenario.start_time)) {
    std::ostringstream m;
    m << "--end " << scenario.end_time << " is before the scenario's start time " << scenario.start_time << " s";
    throw UsageError(m.str());
  }
  if (!o.state_csv.empty()) scenario.state_csv = o.state_csv;
  if (!o.events_csv.empty()) scenario.events_csv = o.events_csv;
  IntegratorOptions& in = scenario.integrator;
  if (!o.integrator.empty()) in.kind = parse_integrator_kind(o.integrator, "walk: --integrator");
  if (o.rtol.given) in.rtol = o.rtol.value;
  if (o.atol.given) in.atol = o.atol.value;
  if (o.step.given) in.fixed_step = o.step.value;
  if (o.analytic_jacobian) in.analytic_jacobian = true;

  // Outputs: regular files or absent, in existing folders, none an input, none shared.
  OutputPlan plan;
  plan.input(o.scenario_path, "--scenario");
  plan.input(scenario.urdf, "[robot] urdf");
  if (!scenario.state_csv.empty())
    plan.output(scenario.state_csv, o.state_csv.empty() ? "[output] state_csv" : "--state-csv");
  if (!scenario.events_csv.empty())
    plan.output(scenario.events_csv, o.events_csv.empty() ? "[output] events_csv" : "--events-csv");
  plan.check();
  check_walk_size(scenario, o);
  check_every_joint_moves_mass(load_urdf(scenario.urdf, Base::Planar), "URDF '" + scenario.urdf + "'");
  return scenario;
}

// The summary on stdout.
void print_summary(const WalkScenario& scenario, const std::string& scenario_path, const WalkRunResult& run) {
  std::cout << "scenario " << scenario.name << " (" << scenario_path << "), integrator "
            << to_string(scenario.integrator.kind) << "\n";
  std::cout << "ended: " << run.simulation.message << "\n";
  std::cout << "phases:";
  for (const std::string& p : run.phases) std::cout << " " << p;
  std::cout << "\n";
  std::cout << "heel strikes (z6 <= 0): " << run.heel_strikes << ", stance changes: " << run.steps
            << ", events: " << run.events.size() << "\n";
  std::cout << "max |C(q)| = " << run.max_position_residual << ", max |J v| = " << run.max_velocity_residual << "\n";
  const IntegratorStats& stats = run.simulation.stats;
  std::cout << "wall time " << run.wall_seconds << " s, " << stats.steps << " steps, " << run.solves
            << " KKT solves (" << stats.rhs_evaluations << " right-hand sides, " << stats.jacobian_evaluations
            << " Jacobians, " << stats.guard_evaluations << " guard evaluations)\n";
  if (run.passages > 0)
    std::cout << "instants with no consistent contact mode, stepped through by time-stepping (Painleve's rule): "
              << run.passages << "\n";
  if (!scenario.state_csv.empty()) std::cout << "wrote " << scenario.state_csv << " (" << run.state_rows << " rows)\n";
  if (!scenario.events_csv.empty()) std::cout << "wrote " << scenario.events_csv << "\n";
}

// Why the run failed, and the last events that led there, on stderr.
void print_failure(const WalkRunResult& run) {
  std::cerr << "heeltoe walk: the run failed: " << without_function_names(run.simulation.message) << "\n";
  const std::size_t shown = std::min<std::size_t>(run.events.size(), 12);
  if (shown > 0) std::cerr << "heeltoe walk: the last " << shown << " of " << run.events.size() << " events:\n";
  for (std::size_t i = run.events.size() - shown; i < run.events.size(); ++i) {
    const WalkEvent& e = run.events[i];
    std::cerr << "  t = " << e.time << " s  " << e.from << " -> " << e.to << "  (" << e.condition << ")\n";
  }
  std::cerr << "heeltoe walk: no output written\n";
}

}  // namespace

void check_walk_options(int argc, char** argv) {
  const WalkOptions o = parse_walk(argc, argv);
  if (!o.help) prepare_walk(o);
}

int walk(int argc, char** argv) {
  const WalkOptions o = parse_walk(argc, argv);
  if (o.help) {
    std::cout << kWalkHelp;
    return 0;
  }
  const WalkScenario scenario = prepare_walk(o);
  WalkRunOptions options;
  if (!o.quiet) options.progress = [](const std::string& line) { std::cerr << "heeltoe walk: " << line << "\n"; };
  const WalkRunResult run = run_walk(scenario, options);
  if (!run.succeeded) {
    print_failure(run);
    return 1;
  }
  if (!o.quiet) print_summary(scenario, o.scenario_path, run);
  return 0;
}

}  // namespace heeltoe::cli
