// `heeltoe pd --case i|ii|iii`: the paper's PD + gravity compensation runs (Hernández-Santos et al. 2012, §6.2) on
// Table 4's sagittal 4-link chain and Table 5's frontal 2-link chain, written as CSV.
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "csv_output.hpp"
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
         "  --model FILE      another DH description of the chain (default: models/hernandez_biped/<chain>.dh)\n";
}

}  // namespace

int pd(int argc, char** argv) {
  std::string case_name, output, model_file;
  double duration = -1.0, dt = 1e-3, omega = -1.0, zeta = 1.0;
  int record_every = 10;
  std::vector<double> kp, kv;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help(std::cout);
      return 0;
    } else if (arg == "--case") {
      case_name = option_value(argc, argv, i);
    } else if (arg == "--output") {
      output = option_value(argc, argv, i);
    } else if (arg == "--model") {
      model_file = option_value(argc, argv, i);
    } else if (arg == "--duration") {
      duration = option_positive(argc, argv, i);
    } else if (arg == "--dt") {
      dt = option_positive(argc, argv, i);
    } else if (arg == "--record-every") {
      const double n = option_positive(argc, argv, i);
      if (n != std::floor(n)) throw ArgumentError("--record-every needs a whole number");
      record_every = static_cast<int>(n);
    } else if (arg == "--omega") {
      omega = option_positive(argc, argv, i);
    } else if (arg == "--zeta") {
      zeta = option_number(argc, argv, i);
      if (zeta < 0.0) throw ArgumentError("--zeta must be non-negative");
    } else if (arg == "--kp") {
      kp = option_list(argc, argv, i);
    } else if (arg == "--kv") {
      kv = option_list(argc, argv, i);
    } else {
      throw ArgumentError("unknown option '" + arg + "' (see heeltoe pd --help)");
    }
  }
  if (case_name.empty()) throw ArgumentError("--case i|ii|iii is required (see heeltoe pd --help)");
  const PdCase* chosen = nullptr;
  for (const PdCase& c : kCases)
    if (case_name == c.name) chosen = &c;
  if (!chosen) throw ArgumentError("unknown case '" + case_name + "' (i, ii, ii-printed or iii)");
  if (kp.empty() != kv.empty()) throw ArgumentError("--kp and --kv go together");
  if (!kp.empty() && omega > 0.0) throw ArgumentError("give either --omega or --kp/--kv, not both");
  if (duration < 0.0) duration = chosen->duration;
  if (omega < 0.0) omega = chosen->omega;
  if (output.empty()) output = "pd_case_" + case_name + ".csv";
  if (model_file.empty()) model_file = std::string(HEELTOE_MODELS_DIR) + "/hernandez_biped/" + chosen->model;

  const Model model = build_model(load_dh_file(model_file));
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
  if (kp.empty()) {
    gains = critically_damped_gains(model, q_end, omega, zeta);
  } else {
    if (static_cast<int>(kp.size()) != n || static_cast<int>(kv.size()) != n)
      throw ArgumentError("--kp and --kv need " + std::to_string(n) + " values for model '" + model.name() + "'");
    gains.kp = Eigen::Map<const VectorX>(kp.data(), n);
    gains.kv = Eigen::Map<const VectorX>(kv.data(), n);
  }
  FixedBaseSimulator sim(model, gains);
  const auto samples = sim.run(reference, VectorX::Zero(n), VectorX::Zero(n), duration, dt, record_every);

  CsvWriter file(output, control_columns(model.joint_names()));
  write_control_rows(file, samples);
  file.commit();

  // Summary: gains, final state and torque against g(q_d), and when q1 settled within 2 %.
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
