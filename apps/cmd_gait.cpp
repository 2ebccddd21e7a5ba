// `heeltoe gait`: the 16-DOF biped of Hernández-Santos et al. (2012) walking five steps of the periodic gait
// (Eq. 23–29) through the IK, then tracking those joint trajectories with PD + gravity compensation (Eq. 35) on the
// 3-D model with the waist fixed. Two CSV files: gait_ik.csv and gait_tracking.csv.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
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
         "  --model FILE         DH description of the robot (default: models/hernandez_biped/hernandez_biped.dh)\n"
         "  --allow-large        run even above 1e6 rows of gait_ik.csv or 1e6 tracking steps\n"
         "  --quiet              no progress on stderr (about once a second in a long run) and no summary\n\n"
         "limits: lengths within 10 m, --step-period in [0.01, 100] s, --sample-dt in [1e-6, 100] s, --dt in\n"
         "[1e-12, 1] s and at most 1/rate of the fastest joint's closed loop, --omega in [1e-3, 1e4] rad/s.\n";
}

std::string join(const std::string& dir, const std::string& file) {
  return dir.empty() || dir == "." ? file : (dir.back() == '/' ? dir + file : dir + "/" + file);
}

// Every option of one run, checked.
struct GaitOptions {
  bool help = false, tracking = true, allow_large = false, quiet = false;
  GaitParameters p;
  std::string output_dir = ".", model_file;
  double sample_dt = 0.005, dt = 1e-4, omega = 100.0, zeta = 1.0;
  int record_every = 10;
};

// Lengths of the gait (m): the legs are 0.3 m long, 10 m is beyond any reach and keeps the IK's arithmetic finite.
constexpr double kMaxGaitLength = 10.0;
constexpr const char* kLength = "m; no leg reaches beyond 10 m";
// The tracking's reference is solved by IK on a grid of dt/2, and held in memory: 1e6 steps is about a minute and
// 300 MB.
constexpr double kMaxTrackingSteps = 1e6;

GaitOptions parse_gait(int argc, char** argv) {
  GaitOptions o;
  GaitParameters& p = o.p;
  o.model_file = models_dir() + "/hernandez_biped/hernandez_biped.dh";
  OptionReader in("gait", argc, argv);
  while (in.next()) {
    if (in.is("--help") || in.is("-h")) o.help = true;
    else if (in.is("--output")) o.output_dir = in.text();
    else if (in.is("--model")) o.model_file = in.text();
    else if (in.is("--steps")) p.steps = static_cast<int>(in.whole(1, 1000, "steps of the gait"));
    else if (in.is("--step-length")) p.step_length = in.number(-kMaxGaitLength, kMaxGaitLength, kLength);
    else if (in.is("--step-period")) p.step_period = in.number(0.01, 100.0, "s; a step from 10 ms to 100 s");
    else if (in.is("--step-height")) p.step_height = in.number(-kMaxGaitLength, kMaxGaitLength, kLength);
    else if (in.is("--hip-height")) p.hip_height = in.number(1e-3, kMaxGaitLength, kLength);
    else if (in.is("--hip-advance")) p.hip_advance = in.number(-kMaxGaitLength, kMaxGaitLength, kLength);
    else if (in.is("--sway")) p.sway_amplitude = in.number(-kMaxGaitLength, kMaxGaitLength, kLength);
    else if (in.is("--stance-offset")) p.stance_offset = in.number(-kMaxGaitLength, kMaxGaitLength, kLength);
    else if (in.is("--sample-dt")) o.sample_dt = in.number(1e-6, 100.0, "s between rows of gait_ik.csv");
    else if (in.is("--no-tracking")) o.tracking = false;
    else if (in.is("--dt")) o.dt = in.number(kMinStep, 1.0, kStepLimits);
    else if (in.is("--record-every")) o.record_every = static_cast<int>(in.whole(1, 1000000000, "steps between rows"));
    else if (in.is("--omega")) o.omega = in.number(1e-3, 1e4, "natural frequency of the gains in rad/s");
    else if (in.is("--zeta")) o.zeta = in.number(0.0, 100.0, "damping ratio of the gains");
    else if (in.is("--allow-large")) o.allow_large = true;
    else if (in.is("--quiet")) o.quiet = true;
    else in.unknown();
  }
  // The sizes of both parts of the run (gait.duration() is steps × step period).
  const double duration = p.steps * p.step_period;
  std::ostringstream ik, track;
  ik << "--steps " << p.steps << " x --step-period " << p.step_period << " s / --sample-dt " << o.sample_dt << " s";
  run_steps(duration, o.sample_dt, 1.0, o.allow_large, ik.str(), kMaxRows);
  track << "--steps " << p.steps << " x --step-period " << p.step_period << " s / --dt " << o.dt << " s";
  if (o.tracking) run_steps(duration, o.dt, 1.0 / o.record_every, o.allow_large, track.str(), kMaxTrackingSteps);
  return o;
}

// What the IK pass found, for the summary.
struct IkSummary {
  long samples = 0;
  double worst_error = 0.0;
  int outside = 0, not_reached = 0;
  std::map<std::string, double> worst_violation;   // by joint: how far the closed form leaves Table 1 (rad)
};

// One row of gait_ik.csv every sample_dt (their number is bounded by parse_gait: at most kMaxRows).
IkSummary write_ik_rows(CsvWriter& ik_file, GaitIk& ik, const PeriodicGait& gait, const Model& model,
                        double sample_dt, Progress& progress) {
  const std::vector<std::string> joints = model.joint_names();
  const int nq = model.nq();
  IkSummary out;
  const long samples = static_cast<long>(std::floor(gait.duration() / sample_dt + 1e-9));
  out.samples = samples + 1;
  for (long k = 0; k <= samples; ++k) {
    const GaitJointSample& s = ik.solve(std::min(k * sample_dt, gait.duration()));
    progress.at("IK", s.t, gait.duration());
    out.worst_error = std::max(out.worst_error, s.error);
    if (!s.converged) ++out.not_reached;
    if (!s.closed_form_flags.within_limits) ++out.outside;
    for (int i = 0; i < nq; ++i) {
      const double lo = model.lower_limit()[i], hi = model.upper_limit()[i], q = s.q_closed_form[i];
      const double beyond = std::max(lo - q, q - hi);
      if (beyond > 0.0) out.worst_violation[joints[i]] = std::max(out.worst_violation[joints[i]], beyond);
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
  return out;
}

// The robot tracking q_d: the reference on the grid of the integrator's stages (spacing dt/2, bounded by
// parse_gait), then the closed loop from q_d(0).
std::vector<ControlSample> track(const Model& model, GaitIk& ik, const PeriodicGait& gait, const GaitOptions& o,
                                 Progress& progress) {
  const int nq = model.nq();
  const double h = 0.5 * o.dt;
  const long n = static_cast<long>(std::ceil(gait.duration() / h - 1e-9));
  std::vector<VectorX> reference_samples;
  reference_samples.reserve(static_cast<size_t>(n + 1));
  ik.reset();
  for (long k = 0; k <= n; ++k) {
    const GaitJointSample& s = ik.solve(std::min(k * h, gait.duration()));
    progress.at("IK of the tracking reference", s.t, gait.duration());
    if (!s.converged) throw SolverError("IK not reached at t = " + std::to_string(s.t) + ": " + s.message);
    reference_samples.push_back(s.q);
  }
  const SampledJointReference reference(0.0, h, reference_samples);
  VectorX q0(nq), v0(nq);
  reference(0.0, q0, v0);
  const PdGains gains = critically_damped_gains(model, q0, o.omega, o.zeta);
  check_step_for_gains(model, q0, gains, o.dt);
  FixedBaseSimulator sim(model, gains);
  // The reference is read at every stage of the integrator: the progress display's clock.
  const auto watched = [&](double t, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v) {
    progress.at("tracking", t, gait.duration());
    reference(t, q, v);
  };
  return checked_run(sim, watched, q0, v0, gait.duration(), o.dt, o.record_every);
}

// Tracking errors and peak torques per joint.
void print_tracking(const std::vector<ControlSample>& run, const std::vector<std::string>& joints,
                    const GaitOptions& o, const std::string& path) {
  const int nq = static_cast<int>(joints.size());
  VectorX worst_error = VectorX::Zero(nq), peak_tau = VectorX::Zero(nq);
  for (const ControlSample& s : run) {
    worst_error = worst_error.cwiseMax((s.q - s.q_desired).cwiseAbs());
    peak_tau = peak_tau.cwiseMax(s.tau.cwiseAbs());
  }
  std::cout << "tracking (omega = " << o.omega << " rad/s, zeta = " << o.zeta << ", dt = " << o.dt << " s):\n";
  for (int i = 0; i < nq; ++i)
    std::cout << "  " << joints[i] << std::string(16 - std::min<size_t>(15, joints[i].size()), ' ') << "max |q - q_d| "
              << worst_error[i] * 180 / M_PI << " deg, peak |tau| " << peak_tau[i] << " N m\n";
  std::cout << "wrote " << path << "\n";
}

}  // namespace

void check_gait_options(int argc, char** argv) { parse_gait(argc, argv); }

int gait(int argc, char** argv) {
  const GaitOptions o = parse_gait(argc, argv);
  if (o.help) {
    help(std::cout);
    return 0;
  }
  GaitParameters p = o.p;
  const std::string& output_dir = o.output_dir;
  const bool tracking = o.tracking;
  const double sample_dt = o.sample_dt;
  OutputPlan plan;
  plan.input(o.model_file, "--model");
  plan.output(join(output_dir, "gait_ik.csv"), "--output");
  if (tracking) plan.output(join(output_dir, "gait_tracking.csv"), "--output");
  plan.check();

  // The robot, its leg dimensions and the gait.
  std::map<std::string, double> constants;
  const DhRobot robot = load_dh_file(o.model_file, &constants);
  const Model model = build_model(robot);
  const LegGeometry leg = LegGeometry::from_dh_constants(constants);
  p.hip_lateral = leg.hip_lateral;
  p.foot_forward = leg.foot_forward;
  p.foot_down = leg.foot_down;
  if (constants.count("sole")) p.ankle_height = constants.at("sole");
  const PeriodicGait gait(p);
  const std::vector<std::string> joints = model.joint_names();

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
  Progress progress("gait", o.quiet);
  const IkSummary summary = write_ik_rows(ik_file, ik, gait, model, sample_dt, progress);
  if (summary.not_reached > 0)
    throw SolverError("the numerical IK did not reach the targets at " + std::to_string(summary.not_reached) +
                      " samples (gait parameters beyond the robot's reach or limits?)");

  const std::vector<ControlSample> run =
      tracking ? track(model, ik, gait, o, progress) : std::vector<ControlSample>();

  // Both files appear together, only once everything has worked.
  std::unique_ptr<CsvWriter> track_file;
  if (tracking) {
    track_file.reset(new CsvWriter(join(output_dir, "gait_tracking.csv"), control_columns(joints)));
    write_control_rows(*track_file, run);
  }
  std::vector<CsvWriter*> files = {&ik_file};
  if (track_file) files.push_back(track_file.get());
  commit_together(files);
  if (o.quiet) return 0;

  std::cout << "gait: " << p.steps << " steps of " << p.step_period << " s, s = " << p.step_length
            << " m, d = " << p.hip_advance << " m, s_h = " << p.step_height << " m, h = " << p.hip_height
            << " m, sway " << p.sway_amplitude << " m, stance offset " << p.stance_offset << " m\n";
  std::cout << "numerical IK: " << summary.samples << " samples, largest task error " << summary.worst_error << "\n";
  std::cout << "closed form outside Table 1's ranges at " << summary.outside << " samples";
  for (const auto& [joint, beyond] : summary.worst_violation) std::cout << "; " << joint << " by up to " << beyond * 180 / M_PI << " deg";
  std::cout << "\nwrote " << ik_file.path() << "\n";
  if (tracking) print_tracking(run, joints, o, join(output_dir, "gait_tracking.csv"));
  return 0;
}

}  // namespace heeltoe::cli
