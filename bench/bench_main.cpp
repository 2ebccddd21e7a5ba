// heeltoe beside Pinocchio: RNEA, CRBA, ABA, a foot frame's Jacobian and the derivatives of RNEA and ABA on the same
// random states, in one process.
//
//   heeltoe_bench <manifest> [--states N] [--rounds R] [--batch-ms T] [--tolerance E] [--profile ALGORITHM]
//
// The manifest (written by bench/prepare_models.py) lists `<label> <base> <urdf> <pinocchio archive> <frame>` per
// line. heeltoe loads the URDF itself; Pinocchio loads the text archive its own URDF parser produced. Before timing,
// every output of both libraries is compared on every state (1e-9 relative to the largest entry, or --tolerance); a
// mismatch stops the run with a non-zero exit. Timing goes in rounds: each round times every cell of the table once, a batch of
// about T ms of heeltoe's call over the N states, then the same number of Pinocchio's calls. A cell's time is the
// median over the R rounds, and its ratio the median of the R paired ratios (heeltoe's batch over the Pinocchio
// batch timed right after it), so that a slow spell of the machine falls on both libraries and on every cell alike.
// Time is the thread's CPU time, so that a batch preempted by another process is not charged for the wait.
// --profile rnea|crba|aba|jacobian|rnea_derivatives|aba_derivatives|kkt runs only heeltoe's call, about 2 s per model
// (HEELTOE_PROFILE_SECONDS), for a profiler (perf, callgrind); kkt only on the models with the KKT cell. aba and
// crba are timed against Pinocchio's faster Convention (LOCAL or WORLD, chosen per model by a short paired
// measurement and named in the table).
#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "pinocchio_peer.hpp"

namespace {

using heeltoe::Base;
using heeltoe::JointType;
using heeltoe::MatrixX;
using heeltoe::VectorX;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct Entry {
  std::string label, base, urdf, archive, frame;
};

struct Options {
  std::string manifest;
  int states = 32;
  int rounds = 31;
  double batch_ms = 5.0;
  double tolerance = 1e-9;   // largest relative difference allowed between the libraries' outputs
  std::string profile;   // run only this heeltoe call, for a profiler
};

Base parse_base(const std::string& b) {
  if (b == "fixed") return Base::Fixed;
  if (b == "planar") return Base::Planar;
  if (b == "floating") return Base::Floating;
  throw std::runtime_error("unknown base '" + b + "'");
}

// Coordinates of heeltoe's q and v in Pinocchio's vectors, matched by joint name.
struct Layout {
  int nq_pin = 0;
  std::vector<int> v_to_pin;   // heeltoe v index → Pinocchio v index (a permutation of 0 … nv−1)
  // Per heeltoe joint: heeltoe q index, Pinocchio q index, Pinocchio nq, type.
  struct Coord { int iq, pin_iq, pin_nq; JointType type; };
  std::vector<Coord> coords;

  Layout(const heeltoe::Model& model, const bench::PinocchioPeer& peer) : nq_pin(peer.nq()), v_to_pin(model.nv(), -1) {
    if (model.nv() != peer.nv())
      throw std::runtime_error("nv differs: heeltoe " + std::to_string(model.nv()) + ", Pinocchio " +
                               std::to_string(peer.nv()));
    if (model.njoints() != static_cast<int>(peer.joints().size()))
      throw std::runtime_error("joint count differs: heeltoe " + std::to_string(model.njoints()) + ", Pinocchio " +
                               std::to_string(peer.joints().size()));
    for (int b = 1; b < model.nbodies(); ++b) {
      const auto it = std::find_if(peer.joints().begin(), peer.joints().end(),
                                   [&](const bench::PeerJoint& j) { return j.name == model.joint_name(b); });
      if (it == peer.joints().end()) throw std::runtime_error("Pinocchio has no joint " + model.joint_name(b));
      const int iv = model.v_index(b);
      coords.push_back({model.q_index(b), it->idx_q, it->nq, model.joint_type(b)});
      if (model.joint_type(b) == JointType::Floating) {
        // heeltoe v = (ω, v), Pinocchio v = (v, ω), both in the base frame.
        for (int k = 0; k < 3; ++k) {
          v_to_pin[iv + k] = it->idx_v + 3 + k;
          v_to_pin[iv + 3 + k] = it->idx_v + k;
        }
      } else {
        v_to_pin[iv] = it->idx_v;
      }
    }
  }

  VectorX q_to_pin(const VectorX& q) const {
    VectorX out(nq_pin);
    for (const Coord& c : coords) {
      if (c.type == JointType::Floating) out.segment<7>(c.pin_iq) = q.segment<7>(c.iq);  // (x y z qx qy qz qw)
      else if (c.pin_nq == 2) out.segment<2>(c.pin_iq) << std::cos(q[c.iq]), std::sin(q[c.iq]);  // continuous
      else out[c.pin_iq] = q[c.iq];
    }
    return out;
  }
  VectorX v_to_pin_vec(const VectorX& x) const {
    VectorX out(x.size());
    for (int i = 0; i < x.size(); ++i) out[v_to_pin[i]] = x[i];
    return out;
  }
  VectorX v_from_pin(const VectorX& x) const {
    VectorX out(x.size());
    for (int i = 0; i < x.size(); ++i) out[i] = x[v_to_pin[i]];
    return out;
  }
  // An nv × nv matrix (rows and columns in Pinocchio's v order) in heeltoe's order.
  MatrixX square_from_pin(const MatrixX& full) const {
    const int n = static_cast<int>(v_to_pin.size());
    MatrixX out(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) out(i, j) = full(v_to_pin[i], v_to_pin[j]);
    return out;
  }
  // Pinocchio's upper-triangular M (or M⁻¹), symmetrised, in heeltoe's order.
  MatrixX mass_from_pin(const MatrixX& upper) const {
    return square_from_pin(upper.selfadjointView<Eigen::Upper>());
  }
  // Pinocchio's [linear; angular] rows and its column order → heeltoe's [angular; linear] and column order.
  Matrix6X jacobian_from_pin(const Matrix6X& j) const {
    Matrix6X out(6, j.cols());
    for (int i = 0; i < j.cols(); ++i) out.col(i) << j.col(v_to_pin[i]).tail<3>(), j.col(v_to_pin[i]).head<3>();
    return out;
  }
};

// Largest entry difference relative to the largest entry of the reference (or 1, if smaller).
double relative_error(const MatrixX& a, const MatrixX& reference) {
  return (a - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
}

struct State {
  VectorX q, v, a, tau;            // heeltoe's order
  VectorX q_pin, v_pin, a_pin, tau_pin;
  VectorX tau_damped;              // τ + D v (heeltoe's KKT solve adds D v; Pinocchio has no damping)
};

// CPU time of this thread (ns): time spent preempted by other processes on a shared machine is not counted.
double thread_cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

// ns per call of one batch of `calls` calls cycling over the states.
double batch_ns(const std::function<double(const State&)>& call, const std::vector<State>& states, long calls) {
  volatile double sink = 0.0;
  const double start = thread_cpu_ns();
  for (long i = 0; i < calls; ++i) sink = sink + call(states[i % states.size()]);
  return (thread_cpu_ns() - start) / static_cast<double>(calls);
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// The p-quantile (0 ≤ p ≤ 1) by linear interpolation between order statistics.
double quantile(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  const double at = p * static_cast<double>(x.size() - 1);
  const size_t i = static_cast<size_t>(at);
  return i + 1 < x.size() ? x[i] + (at - static_cast<double>(i)) * (x[i + 1] - x[i]) : x.back();
}

using Call = std::function<double(const State&)>;

// One cell of the table: a heeltoe call and the Pinocchio call it is compared with, on one model's states.
struct Cell {
  std::string model, algorithm;
  const std::vector<State>* states;
  Call heeltoe, pinocchio;
  long calls = 0;                          // per batch
  std::vector<double> heeltoe_ns, pinocchio_ns, ratio;
};

// One model, both libraries, its states; kept alive for all rounds.
struct Case {
  Entry entry;
  heeltoe::Model model;
  heeltoe::Data data;
  bench::PinocchioPeer peer;
  int frame;
  std::vector<State> states;
  // Both feet flat and sticking (floating models whose frame names a left foot): the KKT cell.
  heeltoe::ContactSet feet;
  std::unique_ptr<heeltoe::ConstrainedDynamics> kkt;
  heeltoe::ContactModes feet_modes;
  std::vector<State> rest_states;   // the states with both feet at rest
  Case(const Entry& e, heeltoe::Model m)
      : entry(e), model(std::move(m)), data(model), peer(e.archive, e.frame), frame(model.frame_index(e.frame)) {}
};

std::vector<Entry> read_manifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open manifest " + path);
  std::vector<Entry> entries;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    Entry e;
    if (s >> e.label >> e.base >> e.urdf >> e.archive >> e.frame) entries.push_back(e);
  }
  return entries;
}

Options parse_options(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--states") opt.states = std::stoi(value());
    else if (arg == "--rounds") opt.rounds = std::stoi(value());
    else if (arg == "--batch-ms") opt.batch_ms = std::stod(value());
    else if (arg == "--tolerance") opt.tolerance = std::stod(value());
    else if (arg == "--profile") opt.profile = value();
    else if (arg == "--help" || arg == "-h") {
      std::cout << "usage: heeltoe_bench <manifest> [--states N] [--rounds R] [--batch-ms T] [--tolerance E] [--profile ALG]\n";
      std::exit(0);
    } else if (opt.manifest.empty()) opt.manifest = arg;
    else throw std::runtime_error("unexpected argument " + arg);
  }
  if (opt.manifest.empty()) throw std::runtime_error("usage: heeltoe_bench <manifest> [--states N] [--rounds R] [--batch-ms T] [--tolerance E] [--profile ALG]");
  return opt;
}

// Largest relative difference of every output of both libraries over the states; false beyond `tolerance`.
bool outputs_agree(Case& c, const Layout& layout, double tolerance) {
  const heeltoe::Model& model = c.model;
  heeltoe::Data& data = c.data;
  bench::PinocchioPeer& peer = c.peer;
  const char* names[] = {"rnea", "crba", "crba WORLD", "aba", "aba WORLD", "frame Jacobian",
                         "frame Jacobian (all joints)", "dtau/dq", "dtau/dv", "dtau/da", "dddq/dq", "dddq/dv",
                         "dddq/dtau"};
  double err[13] = {};
  auto update = [&](int k, const MatrixX& mine, const MatrixX& theirs) {
    err[k] = std::max(err[k], relative_error(mine, theirs));
  };
  for (const State& s : c.states) {
    update(0, heeltoe::rnea(model, data, s.q, s.v, s.a), layout.v_from_pin(peer.rnea(s.q_pin, s.v_pin, s.a_pin)));
    const MatrixX mass = heeltoe::crba(model, data, s.q);
    update(1, mass, layout.mass_from_pin(peer.crba(s.q_pin)));
    update(2, mass, layout.mass_from_pin(peer.crba_world(s.q_pin)));
    const VectorX ddq = heeltoe::aba(model, data, s.q, s.v, s.tau);
    update(3, ddq, layout.v_from_pin(peer.aba(s.q_pin, s.v_pin, s.tau_pin)));
    update(4, ddq, layout.v_from_pin(peer.aba_world(s.q_pin, s.v_pin, s.tau_pin)));
    const Matrix6X jh = heeltoe::frame_jacobian(model, data, s.q, c.frame, heeltoe::ReferenceFrame::World);
    update(5, jh, layout.jacobian_from_pin(peer.frame_jacobian(s.q_pin)));
    update(6, jh, layout.jacobian_from_pin(peer.frame_jacobian_all_joints(s.q_pin)));
    const heeltoe::DynamicsDerivatives& id = heeltoe::rnea_derivatives(model, data, s.q, s.v, s.a);
    peer.rnea_derivatives(s.q_pin, s.v_pin, s.a_pin);
    update(7, id.d_dq, layout.square_from_pin(peer.dtau_dq()));
    update(8, id.d_dv, layout.square_from_pin(peer.dtau_dv()));
    update(9, id.d_du, layout.mass_from_pin(peer.mass_upper()));
    const heeltoe::DynamicsDerivatives& fd = heeltoe::aba_derivatives(model, data, s.q, s.v, s.tau);
    peer.aba_derivatives(s.q_pin, s.v_pin, s.tau_pin);
    update(10, fd.d_dq, layout.square_from_pin(peer.ddq_dq()));
    update(11, fd.d_dv, layout.square_from_pin(peer.ddq_dv()));
    update(12, fd.d_du, layout.mass_from_pin(peer.minv()));
  }
  std::fprintf(stderr, "%s: largest relative difference over %zu states:", c.entry.label.c_str(), c.states.size());
  bool ok = true;
  for (int k = 0; k < 13; ++k) {
    std::fprintf(stderr, "%s %s %.1e", k ? "," : "", names[k], err[k]);
    ok = ok && err[k] <= tolerance;
  }
  std::fprintf(stderr, "\n");
  return ok;
}

// Pinocchio's faster Convention (LOCAL or WORLD) for one call on this machine: the median of a few short paired
// batches. Returns true for WORLD.
bool world_is_faster(const Call& local, const Call& world, const std::vector<State>& states) {
  std::vector<double> ratio;
  const long calls = std::max<long>(static_cast<long>(states.size()), static_cast<long>(2e6 / batch_ns(local, states, 200)));
  for (int r = 0; r < 9; ++r) ratio.push_back(batch_ns(world, states, calls) / batch_ns(local, states, calls));
  return median(ratio) < 1.0;
}

// The table's cells of one model: heeltoe's call beside Pinocchio's.
void add_cells(Case& c, const std::string& name, std::vector<Cell>& cells) {
  const heeltoe::Model& model = c.model;
  heeltoe::Data& data = c.data;
  bench::PinocchioPeer& peer = c.peer;
  const int frame = c.frame;
  auto cell = [&](const std::string& algorithm, const Call& h, const Call& p) {
    Cell x;
    x.model = name;
    x.algorithm = algorithm;
    x.states = &c.states;
    x.heeltoe = h;
    x.pinocchio = p;
    cells.push_back(std::move(x));
  };
  // Each call returns one entry of its result so that nothing is optimised away.
  cell("rnea", [&model, &data](const State& s) { return heeltoe::rnea(model, data, s.q, s.v, s.a)[0]; },
       [&peer](const State& s) { return peer.rnea(s.q_pin, s.v_pin, s.a_pin)[0]; });
  const Call crba_local = [&peer](const State& s) { return peer.crba(s.q_pin)(0, 0); };
  const Call crba_world = [&peer](const State& s) { return peer.crba_world(s.q_pin)(0, 0); };
  const bool crba_w = world_is_faster(crba_local, crba_world, c.states);
  cell(std::string("crba (Pinocchio ") + (crba_w ? "WORLD" : "LOCAL") + ")",
       [&model, &data](const State& s) { return heeltoe::crba(model, data, s.q)(0, 0); }, crba_w ? crba_world : crba_local);
  const Call aba_local = [&peer](const State& s) { return peer.aba(s.q_pin, s.v_pin, s.tau_pin)[0]; };
  const Call aba_world = [&peer](const State& s) { return peer.aba_world(s.q_pin, s.v_pin, s.tau_pin)[0]; };
  const bool aba_w = world_is_faster(aba_local, aba_world, c.states);
  cell(std::string("aba (Pinocchio ") + (aba_w ? "WORLD" : "LOCAL") + ")",
       [&model, &data](const State& s) { return heeltoe::aba(model, data, s.q, s.v, s.tau)[0]; }, aba_w ? aba_world : aba_local);
  const Call jacobian = [&model, &data, frame](const State& s) {
    return heeltoe::frame_jacobian(model, data, s.q, frame)(2, 0);
  };
  cell("frame Jacobian (" + c.entry.frame + ")", jacobian,
       [&peer](const State& s) { return peer.frame_jacobian(s.q_pin)(0, 0); });
  cell("frame Jacobian vs all joints (" + c.entry.frame + ")", jacobian,
       [&peer](const State& s) { return peer.frame_jacobian_all_joints(s.q_pin)(0, 0); });
  cell("rnea derivatives",
       [&model, &data](const State& s) { return heeltoe::rnea_derivatives(model, data, s.q, s.v, s.a).d_dq(0, 0); },
       [&peer](const State& s) { peer.rnea_derivatives(s.q_pin, s.v_pin, s.a_pin); return peer.dtau_dq()(0, 0); });
  cell("aba derivatives",
       [&model, &data](const State& s) { return heeltoe::aba_derivatives(model, data, s.q, s.v, s.tau).d_dq(0, 0); },
       [&peer](const State& s) { peer.aba_derivatives(s.q_pin, s.v_pin, s.tau_pin); return peer.ddq_dq()(0, 0); });
}

// One KKT solve with both feet flat and sticking (two spatial soles, 12 rows) beside Pinocchio's constraintDynamics
// with two 6-D contacts (mu = 0: exact), on the states with v projected so that both feet are at rest, where both
// compute the same q̈. Only for a floating model whose frame names a left foot ("left" → "right" names the other).
// False when the outputs differ beyond `tolerance`.
bool add_kkt_cell(Case& c, const Layout& layout, const std::string& name, std::vector<Cell>& cells,
                  double tolerance) {
  const std::string left = c.entry.frame;
  const std::size_t at = left.find("left");
  if (c.entry.base != "floating" || at == std::string::npos) return true;
  const std::string right = std::string(left).replace(at, 4, "right");
  for (const std::string& f : {left, right}) c.feet.add_sole_rectangle(c.model, f, f, -0.1, 0.1, -0.065, 0.065);
  c.kkt = std::make_unique<heeltoe::ConstrainedDynamics>(c.model, c.feet);
  c.feet_modes = c.feet.all_off();
  c.feet_modes[c.feet.index(left)] = c.feet_modes[c.feet.index(right)] = heeltoe::ContactState::sticking_at(heeltoe::Vector3::Zero());
  c.peer.set_contact_frames({left, right});
  const heeltoe::Ground ground;
  double err = 0.0;
  c.rest_states = c.states;
  for (State& s : c.rest_states) {
    MatrixX j(12, c.model.nv());
    j << heeltoe::frame_jacobian(c.model, c.data, s.q, c.model.frame_index(left)),
        heeltoe::frame_jacobian(c.model, c.data, s.q, c.model.frame_index(right));
    s.v -= j.transpose() * (j * j.transpose()).ldlt().solve(j * s.v);
    s.v_pin = layout.v_to_pin_vec(s.v);
    s.tau_damped = s.tau + c.model.damping().cwiseProduct(s.v);
    const VectorX mine = c.kkt->solve(c.data, s.q, s.v, s.tau_damped, c.feet_modes, ground);
    err = std::max(err, relative_error(mine, layout.v_from_pin(c.peer.constraint_dynamics(s.q_pin, s.v_pin, s.tau_pin))));
  }
  std::fprintf(stderr, "%s: KKT solve with both feet flat, largest relative difference %.1e\n", c.entry.label.c_str(), err);
  Cell x;
  x.model = name;
  x.algorithm = "KKT solve, both feet flat (2 × 6 rows; Pinocchio constraintDynamics, 2 × CONTACT_6D)";
  x.states = &c.rest_states;
  x.heeltoe = [&c, ground](const State& s) { return c.kkt->solve(c.data, s.q, s.v, s.tau_damped, c.feet_modes, ground)[0]; };
  x.pinocchio = [&c](const State& s) { return c.peer.constraint_dynamics(s.q_pin, s.v_pin, s.tau_pin)[0]; };
  cells.push_back(std::move(x));
  return err <= tolerance;
}

// The same random states for both, drawn in heeltoe's coordinates.
void draw_states(Case& c, const Layout& layout, int count) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random_vector = [&](int n, double scale) {
    VectorX x(n);
    for (int i = 0; i < n; ++i) x[i] = scale * unit(rng);
    return x;
  };
  c.states.resize(count);
  for (State& s : c.states) {
    s.q = heeltoe::random_configuration(c.model, rng);
    s.v = random_vector(c.model.nv(), 2.0);
    s.a = random_vector(c.model.nv(), 2.0);
    s.tau = heeltoe::rnea(c.model, c.data, s.q, s.v, s.a);
    s.q_pin = layout.q_to_pin(s.q);
    s.v_pin = layout.v_to_pin_vec(s.v);
    s.a_pin = layout.v_to_pin_vec(s.a);
    s.tau_pin = layout.v_to_pin_vec(s.tau);
  }
}

// --profile: only heeltoe's call, about 2 s per model, for a profiler (kkt: the KKT cell's solve on its states).
void profile(Case& c, const std::string& algorithm) {
  const heeltoe::Model& model = c.model;
  heeltoe::Data& data = c.data;
  const int frame = c.frame;
  if (algorithm == "kkt" && !c.kkt) return;
  const std::vector<State>& states = algorithm == "kkt" ? c.rest_states : c.states;
  const heeltoe::Ground ground;
  const Call call = [&](const State& s) {
    if (algorithm == "kkt") return c.kkt->solve(data, s.q, s.v, s.tau_damped, c.feet_modes, ground)[0];
    if (algorithm == "rnea") return heeltoe::rnea(model, data, s.q, s.v, s.a)[0];
    if (algorithm == "crba") return heeltoe::crba(model, data, s.q)(0, 0);
    if (algorithm == "aba") return heeltoe::aba(model, data, s.q, s.v, s.tau)[0];
    if (algorithm == "rnea_derivatives") return heeltoe::rnea_derivatives(model, data, s.q, s.v, s.a).d_dq(0, 0);
    if (algorithm == "aba_derivatives") return heeltoe::aba_derivatives(model, data, s.q, s.v, s.tau).d_dq(0, 0);
    return heeltoe::frame_jacobian(model, data, s.q, frame)(2, 0);
  };
  const double ns = batch_ns(call, states, 2000);
  const double seconds = std::getenv("HEELTOE_PROFILE_SECONDS") ? std::atof(std::getenv("HEELTOE_PROFILE_SECONDS")) : 2.0;
  std::fprintf(stderr, "%s: profiling heeltoe %s, %.0f ns/call\n", c.entry.label.c_str(), algorithm.c_str(),
               batch_ns(call, states, static_cast<long>(seconds * 1e9 / ns)));
}

}  // namespace

int main(int argc, char** argv) try {
  const Options opt = parse_options(argc, argv);
  std::vector<std::unique_ptr<Case>> cases;
  std::vector<Cell> cells;
  for (const Entry& e : read_manifest(opt.manifest)) {
    // <mimic> joints as independent coordinates, as Pinocchio loads them.
    heeltoe::UrdfOptions options;
    options.mimic_as_independent = true;
    options.massless_inertia_as_written = true;
    cases.push_back(std::make_unique<Case>(e, heeltoe::load_urdf(e.urdf, parse_base(e.base), options)));
    Case& c = *cases.back();
    const Layout layout(c.model, c.peer);
    std::cerr << e.label << ": nq " << c.model.nq() << ", nv " << c.model.nv() << ", Pinocchio joints: "
              << c.peer.type_summary() << ", frame " << e.frame << "\n";
    draw_states(c, layout, opt.states);
    // Both compute the same thing: every output on every state, before any timing.
    if (!outputs_agree(c, layout, opt.tolerance)) {
      std::cerr << e.label << ": heeltoe and Pinocchio disagree beyond " << opt.tolerance << "; no timing\n";
      return 1;
    }
    const std::string name = e.label + " (" + std::to_string(c.model.nv()) + ")";
    std::vector<Cell> model_cells;
    if (opt.profile.empty()) add_cells(c, name, model_cells);
    if ((opt.profile.empty() || opt.profile == "kkt") && !add_kkt_cell(c, layout, name, model_cells, opt.tolerance)) {
      std::cerr << e.label << ": heeltoe's and Pinocchio's contact dynamics disagree beyond " << opt.tolerance << "\n";
      return 1;
    }
    if (!opt.profile.empty()) profile(c, opt.profile);
    for (Cell& x : model_cells) cells.push_back(std::move(x));
  }
  if (!opt.profile.empty()) return 0;

  // Batch sizes from a short calibration of heeltoe's call, and a warm-up of both.
  for (Cell& c : cells) {
    const double probe = batch_ns(c.heeltoe, *c.states, 2000);
    c.calls = std::max<long>(static_cast<long>(c.states->size()), static_cast<long>(opt.batch_ms * 1e6 / probe));
    batch_ns(c.pinocchio, *c.states, c.calls / 4);
  }
  // Rounds: every cell once per round, heeltoe's batch then Pinocchio's.
  for (int r = 0; r < opt.rounds; ++r)
    for (Cell& c : cells) {
      const double h = batch_ns(c.heeltoe, *c.states, c.calls);
      const double p = batch_ns(c.pinocchio, *c.states, c.calls);
      c.heeltoe_ns.push_back(h);
      c.pinocchio_ns.push_back(p);
      c.ratio.push_back(h / p);
    }

  std::printf("| model (nv) | algorithm | heeltoe ns/call | Pinocchio ns/call | ratio heeltoe/Pinocchio | ratio spread "
              "(quartiles) |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | ---: |\n");
  for (const Cell& c : cells)
    std::printf("| %s | %s | %.0f | %.0f | %.2f | %.2f–%.2f |\n", c.model.c_str(), c.algorithm.c_str(),
                median(c.heeltoe_ns), median(c.pinocchio_ns), median(c.ratio), quantile(c.ratio, 0.25),
                quantile(c.ratio, 0.75));
  std::printf("\nthread CPU time per call, median of %d rounds (one batch of about %.0f ms per library and cell per "
              "round); ratio: median of the paired ratios, spread: their quartiles; %d random states per model\n",
              opt.rounds, opt.batch_ms, opt.states);
  return 0;
} catch (const std::exception& ex) {
  std::cerr << "heeltoe_bench: " << ex.what() << "\n";
  return 1;
}
