// `heeltoe gait`: the 16-DOF biped of Hernández-Santos et al. (2012) walking five steps of the periodic gait
// (Eq. 23–29) through the IK, then tracking those joint trajectories with PD + gravity compensation (Eq. 35) on the
// 3-D model with the waist fixed. Two CSV files: gait_ik.csv and gait_tracking.csv.
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "csv_output.hpp"
#include "heeltoe/heeltoe.hpp"
#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/io/dh_file.hpp"
#include "heeltoe/planning/gait_ik.hpp"

namespace heeltoe::cli {

namespace {

void help(std::ostream& out) {
  const GaitParameters p;
  out << "usage: heeltoe gait [options]\n\n"
         "The paper's periodic gait (Eq. 23-29, Table 3) for the 16-DOF biped with the waist fixed: joint trajectories\n"
         "through the closed-form IK (Eq. 6-22, corrected) and the numerical IK within Table 1's limits, then the\n"
         "whole robot tracking them with PD + gravity compensation (Eq. 35), RK4 on the articulated-body algorithm.\n\n"
         "writes, into the --output folder:\n"
         "  gait_ik.csv        t, step, targets (waist, ankles, toe soles), q_d.<joint> (numerical IK),\n"
         "                     q_cf.<joint> (closed form), closed_form_within_limits, ik_error\n"
         "  gait_tracking.csv  t, q.<joint>, v.<joint>, q_d.<joint>, tau.<joint>\n\n"
         "options:\n"
         "  --output DIR         folder for the two files (default: the working folder)\n"
         "  --steps N            number of steps (default " << p.steps << ")\n"
         "  --step-length S      s, a foot's travel per swing in m (default " << p.step_length << ")\n"
         "  --step-period T      T_s in s (default " << p.step_period << ")\n"
         "  --step-height H      s_h in m (default " << p.step_height << ")\n"
         "  --hip-height H       h in m (default " << p.hip_height << ")\n"
         "  --hip-advance D      d, waist travel per step in m (default " << p.hip_advance << ")\n"
         "  --sway A             lateral waist sway amplitude in m (default " << p.sway_amplitude
      << "; Eq. 29 prints s = 0.3)\n"
         "  --stance-offset L    l_s, each ankle outside its hip in m (default " << p.stance_offset << ")\n"
         "  --sample-dt S        spacing of gait_ik.csv in s (default 0.005)\n"
         "  --no-tracking        write gait_ik.csv only\n"
         "  --dt S               integration step of the tracking run in s (default 0.0001)\n"
         "  --record-every N     write every N-th tracking step (default 10)\n"
         "  --omega W            gains Kp = M_ii(q_d(0)) W^2, Kv = 2 zeta M_ii W (default 100 rad/s)\n"
         "  --zeta Z             damping ratio of the gains (default 1)\n"
         "  --model FILE         DH description of the robot (default: models/hernandez_biped/hernandez_biped.dh)\n";
}

std::string join(const std::string& dir, const std::string& file) {
  return dir.empty() || dir == "." ? file : (dir.back() == '/' ? dir + file : dir + "/" + file);
}

}  // namespace

int gait(int argc, char** argv) {
  GaitParameters p;
  std::string output_dir = ".", model_file = std::string(HEELTOE_MODELS_DIR) + "/hernandez_biped/hernandez_biped.dh";
  double sample_dt = 0.005, dt = 1e-4, omega = 100.0, zeta = 1.0;
  int record_every = 10;
  bool tracking = true;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help(std::cout);
      return 0;
    } else if (arg == "--output") {
      output_dir = option_value(argc, argv, i);
    } else if (arg == "--model") {
      model_file = option_value(argc, argv, i);
    } else if (arg == "--steps") {
      const double n = option_positive(argc, argv, i);
      if (n != std::floor(n) || n > 1000) throw ArgumentError("--steps needs a whole number from 1 to 1000");
      p.steps = static_cast<int>(n);
    } else if (arg == "--step-length") {
      p.step_length = option_number(argc, argv, i);
    } else if (arg == "--step-period") {
      p.step_period = option_positive(argc, argv, i);
    } else if (arg == "--step-height") {
      p.step_height = option_number(argc, argv, i);
    } else if (arg == "--hip-height") {
      p.hip_height = option_positive(argc, argv, i);
    } else if (arg == "--hip-advance") {
      p.hip_advance = option_number(argc, argv, i);
    } else if (arg == "--sway") {
      p.sway_amplitude = option_number(argc, argv, i);
    } else if (arg == "--stance-offset") {
      p.stance_offset = option_number(argc, argv, i);
    } else if (arg == "--sample-dt") {
      sample_dt = option_positive(argc, argv, i);
    } else if (arg == "--no-tracking") {
      tracking = false;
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
    } else {
      throw ArgumentError("unknown option '" + arg + "' (see heeltoe gait --help)");
    }
  }

  // The robot, its leg dimensions and the gait.
  std::map<std::string, double> constants;
  const DhRobot robot = [&] {
    std::ifstream in(model_file);
    if (!in) throw ModelError(model_file + ": cannot open DH description file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_dh(text.str(), model_file, &constants);
  }();
  const Model model = build_model(robot);
  const LegGeometry leg = LegGeometry::from_dh_constants(constants);
  p.hip_lateral = leg.hip_lateral;
  p.foot_forward = leg.foot_forward;
  p.foot_down = leg.foot_down;
  if (constants.count("sole")) p.ankle_height = constants.at("sole");
  const PeriodicGait gait(p);
  const std::vector<std::string> joints = model.joint_names();
  const int nq = model.nq();

  // Five steps through the IK, every sample_dt.
  GaitIk ik(model, leg, gait);
  std::vector<std::string> columns = {"t", "step", "swing"};
  for (const char* point : {"waist", "r_ankle", "l_ankle", "r_toe_sole", "l_toe_sole"})
    for (const char* axis : {".x", ".y", ".z"}) columns.push_back(std::string(point) + axis);
  for (const char* prefix : {"q_d.", "q_cf."})
    for (const std::string& j : joints) columns.push_back(prefix + j);
  columns.push_back("closed_form_within_limits");
  columns.push_back("ik_error");
  CsvWriter ik_file(join(output_dir, "gait_ik.csv"), columns);
  const long samples = std::lround(std::floor(gait.duration() / sample_dt + 1e-9));
  double worst_ik = 0.0;
  int outside = 0, not_reached = 0;
  std::map<std::string, double> worst_violation;
  for (long k = 0; k <= samples; ++k) {
    const GaitJointSample& s = ik.solve(std::min(k * sample_dt, gait.duration()));
    worst_ik = std::max(worst_ik, s.error);
    if (!s.converged) ++not_reached;
    if (!s.closed_form_flags.within_limits) ++outside;
    for (int i = 0; i < nq; ++i) {
      const double lo = model.lower_limit()[i], hi = model.upper_limit()[i], q = s.q_closed_form[i];
      const double beyond = std::max(lo - q, q - hi);
      if (beyond > 0.0) worst_violation[joints[i]] = std::max(worst_violation[joints[i]], beyond);
    }
    ik_file.number(s.t).number(s.gait.step).text(s.gait.right.swing ? "right" : "left");
    for (const Vector3* x : {&s.gait.waist, &s.gait.right.ankle, &s.gait.left.ankle, &s.gait.right.toe_sole,
                             &s.gait.left.toe_sole})
      ik_file.number(x->x()).number(x->y()).number(x->z());
    for (const VectorX* q : {&s.q, &s.q_closed_form})
      for (int i = 0; i < nq; ++i) ik_file.number((*q)[i]);
    ik_file.number(s.closed_form_flags.within_limits ? 1 : 0).number(s.error);
    ik_file.end_row();
  }
  if (not_reached > 0)
    throw SolverError("the numerical IK did not reach the targets at " + std::to_string(not_reached) +
                      " samples (gait parameters beyond the robot's reach or limits?)");

  std::vector<ControlSample> run;
  PdGains gains;
  if (tracking) {
    // The reference on the grid of the integrator's stages (spacing dt/2), then the closed loop from q_d(0).
    const double h = 0.5 * dt;
    const long n = std::lround(std::ceil(gait.duration() / h - 1e-9));
    std::vector<VectorX> reference_samples;
    reference_samples.reserve(static_cast<size_t>(n + 1));
    ik.reset();
    for (long k = 0; k <= n; ++k) {
      const GaitJointSample& s = ik.solve(std::min(k * h, gait.duration()));
      if (!s.converged) throw SolverError("IK not reached at t = " + std::to_string(s.t) + ": " + s.message);
      reference_samples.push_back(s.q);
    }
    const SampledJointReference reference(0.0, h, reference_samples);
    VectorX q0(nq), v0(nq);
    reference(0.0, q0, v0);
    gains = critically_damped_gains(model, q0, omega, zeta);
    FixedBaseSimulator sim(model, gains);
    run = sim.run(std::cref(reference), q0, v0, gait.duration(), dt, record_every);
  }

  // Both files appear together, only once everything has worked.
  std::unique_ptr<CsvWriter> track_file;
  if (tracking) {
    track_file.reset(new CsvWriter(join(output_dir, "gait_tracking.csv"), control_columns(joints)));
    write_control_rows(*track_file, run);
  }
  ik_file.commit();
  if (track_file) track_file->commit();

  std::cout << "gait: " << p.steps << " steps of " << p.step_period << " s, s = " << p.step_length
            << " m, d = " << p.hip_advance << " m, s_h = " << p.step_height << " m, h = " << p.hip_height
            << " m, sway " << p.sway_amplitude << " m, stance offset " << p.stance_offset << " m\n";
  std::cout << "numerical IK: " << samples + 1 << " samples, largest task error " << worst_ik << "\n";
  std::cout << "closed form outside Table 1's ranges at " << outside << " samples";
  for (const auto& [joint, beyond] : worst_violation) std::cout << "; " << joint << " by up to " << beyond * 180 / M_PI << " deg";
  std::cout << "\nwrote " << ik_file.path() << "\n";
  if (tracking) {
    VectorX worst_error = VectorX::Zero(nq), peak_tau = VectorX::Zero(nq);
    for (const ControlSample& s : run) {
      worst_error = worst_error.cwiseMax((s.q - s.q_desired).cwiseAbs());
      peak_tau = peak_tau.cwiseMax(s.tau.cwiseAbs());
    }
    std::cout << "tracking (omega = " << omega << " rad/s, zeta = " << zeta << ", dt = " << dt << " s):\n";
    for (int i = 0; i < nq; ++i)
      std::cout << "  " << joints[i] << std::string(16 - std::min<size_t>(15, joints[i].size()), ' ') << "max |q - q_d| "
                << worst_error[i] * 180 / M_PI << " deg, peak |tau| " << peak_tau[i] << " N m\n";
    std::cout << "wrote " << join(output_dir, "gait_tracking.csv") << "\n";
  }
  return 0;
}

}  // namespace heeltoe::cli
