// `heeltoe pd --case i|ii|iii`: the paper's PD + gravity compensation runs (Hernández-Santos et al. 2012, §6.2) on
// Table 4's sagittal 4-link chain and Table 5's frontal 2-link chain, written as CSV.
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

#include "cli_paths.hpp"
#include "commands.hpp"
#include "control_run.hpp"
#include "csv_output.hpp"
#include "heeltoe/io/output_files.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "run_size.hpp"
#include "heeltoe/heeltoe.hpp"
#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/io/dh_file.hpp"

namespace heeltoe::cli {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct PdCase {
  const char* name;
  const char* model;       // file in models/hernandez_biped/
  double duration;         // s
  double omega;            // default natural frequency of the gains (rad/s)
  // q_d1(t) and its rate; the other joints are held at 0.
  std::function<double(double)> q1, v1;
  const char* description;
};

// The paper's three cases. ω is chosen so that q1 settles (2 % band) near the time the paper reports
// (docs/results_hernandez.md): 8 s for (i) and (ii), 3.5 s for (iii).
const PdCase kCases[] = {
    {"i", "sagittal_4link.dh", 15.0, 0.68, [](double) { return kPi / 6; }, [](double) { return 0.0; },
     "sagittal 4-link chain (Table 4), q_d = (pi/6, 0, 0, 0)"},
    {"ii", "sagittal_4link.dh", 10.0, 0.68,
     [](double t) { return 0.0125 * (8 * kPi * t - std::sin(8 * kPi * t)) / kPi; },
     [](double t) { return 0.0125 * (8 * kPi - 8 * kPi * std::cos(8 * kPi * t)) / kPi; },
     "sagittal 4-link chain (Table 4), q_d1 = 0.0125 (8 pi t - sin 8 pi t) / pi (the printed formula with its t)"},
    {"ii-printed", "sagittal_4link.dh", 10.0, 0.68,
     [](double t) { return 0.0125 * (8 * kPi - std::sin(8 * kPi * t)) / kPi; },
     [](double t) { return -0.0125 * 8 * kPi * std::cos(8 * kPi * t) / kPi; },
     "sagittal 4-link chain (Table 4), q_d1 = 0.0125 (8 pi - sin 8 pi t) / pi exactly as printed"},
    {"iii", "frontal_2link.dh", 6.0, 1.6, [](double) { return kPi / 12; }, [](double) { return 0.0; },
     "frontal 2-link chain (Table 5), q_d = (pi/12, 0)"},
};

void help(std::ostream& out) {
  out << "usage: heeltoe pd --case i|ii|iii [options]\n\n"
         "PD control with gravity compensation, tau = Kp (q_d - q) + Kv (qdot_d - qdot) + g(q) (Eq. 35), on the\n"
         "paper's planar chains, simulated from rest at q = 0 (RK4 on the articulated-body algorithm).\n\n"
         "cases:\n";
  for (const PdCase& c : kCases) out << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.description << "\n";
  out << "\noptions:\n"
         "  --case C          which run (required)\n"
         "  --output FILE     CSV to write (default: pd_case_<C>.csv in the working folder); columns\n"
         "                    t, q.<joint>, v.<joint>, q_d.<joint>, tau.<joint>\n"
         "  --duration S      simulated time in s (default: 15, 10, 10, 6 for i, ii, ii-printed, iii)\n"
         "  --dt S            integration step in s (default 0.001)\n"
         "  --record-every N  write every N-th step (default 10)\n"
         "  --omega W         gains Kp = M_ii(q_d) W^2, Kv = 2 zeta M_ii(q_d) W (default 0.68 rad/s for i and ii,\n"
         "                    1.6 rad/s for iii: q1 settles near the times the paper reports)\n"
         "  --zeta Z          damping ratio of those gains (default 1)\n"
         "  --kp A,B,...      explicit Kp per joint (N m/rad), instead of --omega\n"
         "  --kv A,B,...      explicit Kv per joint (N m s/rad), with --kp\n"
         "  --model FILE      another DH description of the chain (default: models/hernandez_biped/<chain>.dh)\n"
         "  --allow-large     run even above 1e7 steps or 1e6 rows (refused without it: a mistyped option)\n"
         "  --quiet           no progress on stderr (about once a second in a long run) and no summary\n\n"
         "limits: --dt in [1e-12, 1] s and at most 1/rate of the fastest joint's closed loop, --duration in\n"
         "[1e-6, 1e6] s, --omega in [1e-3, 1e4] rad/s, --zeta in [0, 100], gains in [0, 1e9].\n";
}

// Every option of one run, checked.
struct PdOptions {
  bool help = false, allow_large = false, quiet = false;
  std::string case_name, output, model_file;
  const PdCase* chosen = nullptr;
  double duration = -1.0, dt = 1e-3, omega = -1.0, zeta = 1.0;   // −1: the case's default
  int record_every = 10;
  std::vector<double> kp, kv;
};

PdOptions parse_pd(int argc, char** argv) {
  PdOptions o;
  OptionReader in("pd", argc, argv);
  while (in.next()) {
    if (in.is("--help") || in.is("-h")) o.help = true;
    else if (in.is("--case")) o.case_name = in.choice({"i", "ii", "ii-printed", "iii"});
    else if (in.is("--output")) o.output = in.text();
    else if (in.is("--model")) o.model_file = in.text();
    else if (in.is("--duration")) o.duration = in.number(1e-6, 1e6, "simulated seconds, up to 11 days");
    else if (in.is("--dt")) o.dt = in.number(kMinStep, 1.0, kStepLimits);
    else if (in.is("--record-every")) o.record_every = static_cast<int>(in.whole(1, 1000000000, "steps between rows"));
    else if (in.is("--omega")) o.omega = in.number(1e-3, 1e4, "natural frequency of the gains in rad/s");
    else if (in.is("--zeta")) o.zeta = in.number(0.0, 100.0, "damping ratio of the gains");
    else if (in.is("--kp")) o.kp = in.numbers(0.0, 1e9, "stiffness gains in N m/rad");
    else if (in.is("--kv")) o.kv = in.numbers(0.0, 1e9, "damping gains in N m s/rad");
    else if (in.is("--allow-large")) o.allow_large = true;
    else if (in.is("--quiet")) o.quiet = true;
    else in.unknown();
  }
  if (o.help) return o;
  if (o.case_name.empty()) throw UsageError("--case i|ii|iii is required (see heeltoe pd --help)");
  if (o.kp.empty() != o.kv.empty()) throw UsageError("--kp and --kv go together");
  if (!o.kp.empty() && o.omega > 0.0) throw UsageError("give either --omega or --kp/--kv, not both");
  for (const PdCase& c : kCases)
    if (o.case_name == c.name) o.chosen = &c;
  if (o.duration < 0.0) o.duration = o.chosen->duration;
  if (o.omega < 0.0) o.omega = o.chosen->omega;
  if (o.output.empty()) o.output = "pd_case_" + o.case_name + ".csv";
  if (o.model_file.empty()) o.model_file = models_dir() + "/hernandez_biped/" + o.chosen->model;
  std::ostringstream what;
  what << "--duration " << o.duration << " s / --dt " << o.dt << " s";
  run_steps(o.duration, o.dt, 1.0 / o.record_every, o.allow_large, what.str());
  return o;
}

}  // namespace

void check_pd_options(int argc, char** argv) { parse_pd(argc, argv); }

int pd(int argc, char** argv) {
  const PdOptions o = parse_pd(argc, argv);
  if (o.help) {
    help(std::cout);
    return 0;
  }
  const PdCase* chosen = o.chosen;
  const std::string& output = o.output;
  const double duration = o.duration, dt = o.dt;
  OutputPlan plan;
  plan.input(o.model_file, "--model");
  plan.output(output, "--output");
  plan.check();
  const Model model = build_model(load_dh_file(o.model_file));
  const int n = model.nv();
  // The reference: q_d1(t) on the first joint, the others at zero.
  const auto reference = [&](double t, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v) {
    q.setZero();
    v.setZero();
    q[0] = chosen->q1(t);
    v[0] = chosen->v1(t);
  };
  VectorX q_end(n), v_end(n);
  reference(duration, q_end, v_end);
  PdGains gains;
  if (o.kp.empty()) {
    gains = critically_damped_gains(model, q_end, o.omega, o.zeta);
  } else {
    if (static_cast<int>(o.kp.size()) != n || static_cast<int>(o.kv.size()) != n)
      throw UsageError("--kp and --kv need " + std::to_string(n) + " values for model '" + model.name() + "'");
    gains.kp = Eigen::Map<const VectorX>(o.kp.data(), n);
    gains.kv = Eigen::Map<const VectorX>(o.kv.data(), n);
  }
  check_step_for_gains(model, q_end, gains, dt);
  FixedBaseSimulator sim(model, gains);
  // The reference is read at every stage of the integrator: the progress display's clock.
  Progress progress("pd", o.quiet);
  const auto watched = [&](double t, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v) {
    progress.at("simulating", t, duration);
    reference(t, q, v);
  };
  const auto samples = checked_run(sim, watched, VectorX::Zero(n), VectorX::Zero(n), duration, dt, o.record_every);

  CsvWriter file(output, control_columns(model.joint_names()));
  write_control_rows(file, samples);
  file.commit();

  // Summary: gains, final state and torque against g(q_d), and when q1 settled within 2 %.
  if (o.quiet) return 0;
  Data data(model);
  const ControlSample& last = samples.back();
  const VectorX g = gravity(model, data, last.q_desired);
  double settled = -1.0;
  for (auto it = samples.rbegin(); it != samples.rend(); ++it) {
    if (std::abs(it->q[0] - it->q_desired[0]) > 0.02 * std::abs(last.q_desired[0])) break;
    settled = it->t;
  }
  std::cout << "case " << chosen->name << ": " << chosen->description << "\n";
  std::cout << "gains Kp = [" << gains.kp.transpose() << "] N m/rad, Kv = [" << gains.kv.transpose()
            << "] N m s/rad\n";
  std::cout << "at t = " << last.t << " s: q = [" << last.q.transpose() << "] rad, q_d = [" << last.q_desired.transpose()
            << "] rad\n  tau = [" << last.tau.transpose() << "] N m, g(q_d) = [" << g.transpose() << "] N m\n";
  if (settled >= 0.0 && settled < last.t) std::cout << "q1 within 2 % of q_d1 from t = " << settled << " s\n";
  std::cout << "wrote " << samples.size() << " rows to " << output << "\n";
  return 0;
}

}  // namespace heeltoe::cli
