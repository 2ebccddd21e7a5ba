// heeltoe_walk_timing: the speed of the walking simulator (docs/benchmarks.md, "The walking simulator").
//
//   heeltoe_walk_timing [--reps N] [--scenario FILE]... [--integrator cvode|fixed|both] [--out DIR]
//                       [--no-csv] [--kkt-ms T] [--no-kkt] [--no-runs] [--jacobian difference|analytic|both]
//
// Part 1, whole runs: every (scenario, integrator) pair is run N times by run_walk, the same call as `heeltoe walk`
// (model loading, the simulation, the state and event CSV files written into DIR). The runs go in rounds (each round
// runs every pair once) so that a slow spell of a shared machine falls on every pair alike. Per pair: the median
// wall time and its range, the median thread CPU time, the integrator's counts, the KKT solves and the wall time
// per KKT solve (the whole run's cost divided by its solves, so it includes everything else too).
// Part 2, one KKT solve: ConstrainedDynamics::solve of the walker's model near its initial state for several contact
// sets, and its parts (CRBA, nonlinear effects, Cholesky factor of M), timed in batches of about T ms in rounds;
// thread CPU time per call, median over the rounds. Each batch cycles over 16 states (the initial state with small
// random changes of every coordinate and rate), so that no call repeats the previous one's q (the solver keeps M
// and its factor while q repeats; one row times that case on purpose). Also one walker right-hand side and one
// guard evaluation, over the same states at changing times.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "heeltoe/algorithms/inverse_dynamics.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/algorithms/mass_matrix_factor.hpp"
#include "heeltoe/algorithms/mass_matrix.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"

namespace {

using namespace heeltoe;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n == 0 ? 0.0 : (n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]));
}

double lowest(const std::vector<double>& x) { return *std::min_element(x.begin(), x.end()); }
double highest(const std::vector<double>& x) { return *std::max_element(x.begin(), x.end()); }

std::string fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

// The machine's load average over 1, 5 and 15 minutes (Linux), for the record of a measurement.
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double one = 0.0, five = 0.0, fifteen = 0.0;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return fixed(one, 2) + ", " + fixed(five, 2) + ", " + fixed(fifteen, 2);
}

const char* kUsage =
    R"(usage: heeltoe_walk_timing [options]

Times the walking simulator: whole runs of the shipped scenarios (as `heeltoe walk`, CSV writing included) and one
KKT solve of Eq. 17. Prints Markdown tables on stdout (docs/benchmarks.md explains every column).

options:
  --reps N             runs of every (scenario, integrator) pair, in rounds (default 7)
  --scenario FILE      a scenario file (repeatable; default: scenarios/maeba_walk.scn, maeba_walk_feedback.scn)
  --integrator KIND    cvode, fixed or both (default both)
  --out DIR            folder for the CSV files of the runs (default: heeltoe_walk_timing.out in the working folder)
  --no-csv             do not write CSV files
  --kkt-ms T           batch length of the KKT micro-timing (ms, default 5)
  --kkt-rounds R       rounds of the KKT micro-timing (default 31)
  --no-kkt, --no-runs  skip one part
  --jacobian J         CVODE's Newton Jacobian: difference (CVODE's quotients, default), analytic (the KKT
                       derivatives, IntegratorOptions::analytic_jacobian) or both (alternated within each round)
)";

// One (scenario, integrator) pair and its measurements.
struct Cell {
  std::string path, name;
  IntegratorKind kind = IntegratorKind::Cvode;
  bool analytic = false;   // CVODE with the analytic Jacobian
  std::vector<double> wall, cpu;
  WalkRunResult last;
};

void time_runs(std::vector<Cell>& cells, int reps, const std::string& out, bool csv) {
  for (int round = 0; round < reps; ++round) {
    for (Cell& cell : cells) {
      WalkScenario scenario = load_walk_scenario(cell.path);
      scenario.integrator.kind = cell.kind;
      scenario.integrator.analytic_jacobian = cell.analytic;
      const std::string stem =
          out + "/" + scenario.name + "." + to_string(cell.kind) + (cell.analytic ? ".analytic" : "");
      scenario.state_csv = csv ? stem + ".state.csv" : "";
      scenario.events_csv = csv ? stem + ".events.csv" : "";
      const double cpu_start = thread_cpu_seconds();
      cell.last = run_walk(scenario);
      cell.cpu.push_back(thread_cpu_seconds() - cpu_start);
      cell.wall.push_back(cell.last.wall_seconds);
      cell.name = scenario.name;
    }
  }
  std::cout << "| scenario | integrator | simulated | end | wall time (s), median [min, max] | CPU time (s) | "
               "steps | right-hand sides | guard evaluations | Jacobians | KKT solves | wall µs per KKT solve | "
               "CSV rows |\n";
  std::cout << "| --- | --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const Cell& cell : cells) {
    const WalkRunResult& r = cell.last;
    const IntegratorStats& s = r.simulation.stats;
    const std::string end = r.turned_over ? "turnover" : r.succeeded ? "end time" : "failed: " + r.simulation.message;
    const double wall = median(cell.wall);
    std::cout << "| " << cell.name << " | " << to_string(cell.kind) << (cell.analytic ? " (analytic J)" : "") << " | "
              << fixed(r.simulation.time, 3)
              << " s | " << end << " | " << fixed(wall, 4) << " [" << fixed(lowest(cell.wall), 4) << ", "
              << fixed(highest(cell.wall), 4) << "] | " << fixed(median(cell.cpu), 4) << " | " << s.steps << " | "
              << s.rhs_evaluations << " | " << s.guard_evaluations << " | " << s.jacobian_evaluations << " | "
              << r.solves << " | " << fixed(1e6 * wall / static_cast<double>(std::max(1L, r.solves)), 2) << " | "
              << r.state_rows << " |\n";
  }
  std::cout << "\n" << reps << " runs per row, in rounds; wall time as `heeltoe walk` reports it (model loading, "
            << "simulation and CSV writing; process start not included); CPU time of the thread.\n\n";
}

// A callable timed in batches of about batch_ms, in rounds over all callables; thread CPU time per call (µs).
struct Micro {
  std::string name;
  std::function<void()> call;
  long per_batch = 1;
  std::vector<double> us;
};

void time_micro(std::vector<Micro>& cases, double batch_ms, int rounds) {
  // Calibration: calls per batch.
  for (Micro& m : cases) {
    m.call();
    long n = 1;
    for (;;) {
      const double start = thread_cpu_seconds();
      for (long k = 0; k < n; ++k) m.call();
      const double elapsed = thread_cpu_seconds() - start;
      if (elapsed > 0.2e-3 * batch_ms || n > (1L << 24)) {
        m.per_batch = std::max(1L, static_cast<long>(n * 1e-3 * batch_ms / std::max(elapsed, 1e-9)));
        break;
      }
      n *= 2;
    }
  }
  for (int round = 0; round < rounds; ++round) {
    for (Micro& m : cases) {
      const double start = thread_cpu_seconds();
      for (long k = 0; k < m.per_batch; ++k) m.call();
      m.us.push_back(1e6 * (thread_cpu_seconds() - start) / static_cast<double>(m.per_batch));
    }
  }
  std::cout << "| operation | µs per call, median [min, max] |\n| --- | ---: |\n";
  for (const Micro& m : cases)
    std::cout << "| " << m.name << " | " << fixed(median(m.us), 2) << " [" << fixed(lowest(m.us), 2) << ", "
              << fixed(highest(m.us), 2) << "] |\n";
  std::cout << "\nThread CPU time per call, median of " << rounds << " rounds of about " << batch_ms
            << " ms each.\n";
}

void time_kkt(const std::string& walk_path, const std::string& feedback_path, double batch_ms, int rounds) {
  // The walker's model (planar base, the scenario's damping and gravity) and contacts, at its initial state.
  WalkScenario scenario = load_walk_scenario(walk_path);
  scenario.state_csv.clear();
  scenario.events_csv.clear();
  Walker walker(scenario);
  const std::vector<double> x = walker.initial_state();
  const Model& model = walker.model();
  const ContactSet& contacts = walker.contacts();
  const int nv = model.nv();
  Data data(model);
  ConstrainedDynamics dynamics(model, contacts);
  const Ground ground(scenario.ground);
  const DriftControl drift = DriftControl::critically_damped(scenario.drift_rate);
  // States near the initial one: every coordinate moved by up to 1 mrad (or mm), every rate by up to 0.01.
  constexpr int kStates = 16;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> small(-1.0, 1.0);
  std::vector<std::vector<double>> states(kStates, x);
  std::vector<VectorX> qs(kStates), vs(kStates);
  for (int k = 0; k < kStates; ++k) {
    for (int i = 0; i < nv; ++i) {
      states[k][i] += 1e-3 * small(rng);
      states[k][nv + i] += 1e-2 * small(rng);
    }
    qs[k] = Eigen::Map<const VectorX>(states[k].data(), nv);
    vs[k] = Eigen::Map<const VectorX>(states[k].data() + nv, nv);
  }
  const VectorX& q = qs[0];
  const VectorX tau = VectorX::Constant(nv, 0.5);
  int next = 0;   // the state of the next call
  auto cycle = [&]() { return next = (next + 1) % kStates; };
  const int right = walker.sole_contact(0), left = walker.sole_contact(1);
  auto modes_with = [&](std::vector<std::pair<int, ContactState>> active) {
    ContactModes m = contacts.all_off();
    for (const auto& [c, state] : active) m[c] = state;
    return m;
  };
  const ContactModes none = contacts.all_off();
  const ContactModes one_sole = modes_with({{right, ContactState::sticking(0.0)}});
  const ContactModes sole_heel = modes_with({{right, ContactState::sticking(0.0)},
                                             {walker.heel_contact(1), ContactState::sliding(1)}});
  const ContactModes sole_sole = modes_with({{right, ContactState::sticking(0.0)}, {left, ContactState::sliding(1)}});
  const ContactModes two_soles =
      modes_with({{right, ContactState::sticking(0.0)}, {left, ContactState::sticking(0.0)}});
  Eigen::LLT<MatrixX> dense_factor(nv);
  MassMatrixFactor factor(model);
  crba(model, data, q);

  // The right-hand side and guards of both shipped walkers, at their initial states.
  WalkScenario feedback_scenario = load_walk_scenario(feedback_path);
  feedback_scenario.state_csv.clear();
  feedback_scenario.events_csv.clear();
  Walker feedback(feedback_scenario);
  const std::vector<double> xf = feedback.initial_state();
  std::vector<double> xdot(x.size()), g(64);

  std::vector<Micro> cases;
  auto add = [&](std::string name, std::function<void()> call) {
    cases.push_back({std::move(name), std::move(call), 1, {}});
  };
  auto kkt = [&](const ContactModes& modes) {
    const int k = cycle();
    dynamics.solve(data, qs[k], vs[k], tau, modes, ground, drift);
  };
  add("KKT solve, no contact", [&] { kkt(none); });
  add("KKT solve, one sole sticking (3 rows)", [&] { kkt(one_sole); });
  add("KKT solve, sole sticking + heel sliding (4 rows)", [&] { kkt(sole_heel); });
  add("KKT solve, sole sticking + sole sliding (5 rows)", [&] { kkt(sole_sole); });
  add("KKT solve, two soles sticking (6 rows)", [&] { kkt(two_soles); });
  add("KKT solve, one sole sticking, same q as the previous solve (M and its factor kept)",
      [&] { dynamics.solve(data, q, vs[cycle()], tau, one_sole, ground, drift); });
  add("  part: CRBA", [&] { crba(model, data, qs[cycle()]); });
  add("  part: nonlinear effects (RNEA, q̈ = 0)", [&] {
    const int k = cycle();
    nonlinear_effects(model, data, qs[k], vs[k]);
  });
  add("  part: factor of M (tree-sparse, RBDA §6.5)", [&] { factor.compute(data.mass_matrix); });
  add("  for comparison: Eigen's dense LLT of M", [&] { dense_factor.compute(data.mass_matrix); });
  add("forward kinematics (q, v)", [&] {
    const int k = cycle();
    forward_kinematics(model, data, qs[k], vs[k]);
  });
  add("gravity torque g(q) (RNEA, v = 0)", [&] { gravity(model, data, qs[cycle()]); });
  // The two controllers alone, at the same state (the feedback one with the right sole sticking).
  const PuppetController puppet(model, scenario.puppet, scenario.layout);
  const WalkingFeedbackController controller(model, contacts, feedback_scenario.feedback, feedback_scenario.puppet,
                                             feedback_scenario.layout);
  VectorX torque(nv);
  GaitContext context;
  context.time = 0.1;
  context.swing = heeltoe::SwingPhase::Air;
  add("puppet torque (Eq. 25-27)", [&] { puppet.torque(data, qs[cycle()], 0.1, 0.0, 0, torque); });
  add("feedback controller torque", [&] {
    const int k = cycle();
    controller.torque(data, qs[k], vs[k], context, torque);
  });
  // The feedback walker's states: its own initial state moved alike.
  std::vector<std::vector<double>> feedback_states(kStates, xf);
  for (int k = 0; k < kStates; ++k)
    for (std::size_t i = 0; i < xf.size(); ++i) feedback_states[k][i] += states[k][i] - x[i];
  double t = 0.1;
  add("walker right-hand side, " + scenario.name + " (puppet, " + walker.phase() + ")",
      [&] { walker.derivative(t += 1e-6, states[cycle()].data(), xdot.data()); });
  add("walker guards, " + scenario.name + " (" + std::to_string(walker.guard_count()) + " guards)",
      [&] { walker.guards(t += 1e-6, states[cycle()].data(), g.data()); });
  add("walker right-hand side, " + feedback_scenario.name + " (feedback, " + feedback.phase() + ")",
      [&] { feedback.derivative(t += 1e-6, feedback_states[cycle()].data(), xdot.data()); });
  add("walker guards, " + feedback_scenario.name + " (" + std::to_string(feedback.guard_count()) + " guards)",
      [&] { feedback.guards(t += 1e-6, feedback_states[cycle()].data(), g.data()); });
  time_micro(cases, batch_ms, rounds);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scenarios = HEELTOE_SCENARIOS_DIR;
  std::vector<std::string> paths;
  std::string integrator = "both", out = "heeltoe_walk_timing.out", jacobian = "difference";
  int reps = 7, kkt_rounds = 31;
  double kkt_ms = 5.0;
  bool csv = true, kkt = true, runs = true;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
        return argv[++i];
      };
      if (arg == "--help" || arg == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (arg == "--reps") {
        reps = std::stoi(value());
      } else if (arg == "--scenario") {
        paths.push_back(value());
      } else if (arg == "--integrator") {
        integrator = value();
      } else if (arg == "--out") {
        out = value();
      } else if (arg == "--no-csv") {
        csv = false;
      } else if (arg == "--kkt-ms") {
        kkt_ms = std::stod(value());
      } else if (arg == "--kkt-rounds") {
        kkt_rounds = std::stoi(value());
      } else if (arg == "--no-kkt") {
        kkt = false;
      } else if (arg == "--no-runs") {
        runs = false;
      } else if (arg == "--jacobian") {
        jacobian = value();
      } else {
        throw std::runtime_error("unknown option '" + arg + "' (see --help)");
      }
    }
    if (reps < 1 || kkt_rounds < 1 || !(kkt_ms > 0.0))
      throw std::runtime_error("--reps, --kkt-rounds and --kkt-ms must be positive");
    if (integrator != "cvode" && integrator != "fixed" && integrator != "both")
      throw std::runtime_error("--integrator must be cvode, fixed or both");
    if (jacobian != "difference" && jacobian != "analytic" && jacobian != "both")
      throw std::runtime_error("--jacobian must be difference, analytic or both");
    if (paths.empty()) paths = {scenarios + "/maeba_walk.scn", scenarios + "/maeba_walk_feedback.scn"};
    std::cout << "load average at the start: " << load_average() << "\n\n";
    if (runs) {
      if (csv) std::filesystem::create_directories(out);
      std::vector<Cell> cells;
      for (const std::string& path : paths)
        for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
          if (integrator != "both" && integrator != to_string(kind)) continue;
          Cell cell;
          cell.path = path;
          cell.kind = kind;
          for (bool analytic : {false, true}) {
            if (analytic ? jacobian == "difference" : jacobian == "analytic") continue;
            if (analytic && kind != IntegratorKind::Cvode) continue;
            cell.analytic = analytic;
            cells.push_back(cell);
          }
        }
      time_runs(cells, reps, out, csv);
    }
    if (kkt) time_kkt(scenarios + "/maeba_walk.scn", scenarios + "/maeba_walk_feedback.scn", kkt_ms, kkt_rounds);
    std::cout << "\nload average at the end: " << load_average() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "heeltoe_walk_timing: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
