// The contact simulator in 3-D on a floating base (a box): a point sliding on an incline whose slip turns, against an
// independent integration of the same equations and the closed-form stop time; a box dropped tilted onto a corner
// that tips onto an edge and comes to rest flat; a frictionless slide keeping its invariants; no allocation in the
// right-hand side while a spatial contact slides.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/algorithms/configuration.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "allocation_counter.hpp"

#include "contact_test_models.hpp"

using namespace heeltoe;

namespace {

constexpr double kGravity = 9.81;

Model floating_box() { return test::floating_box(kGravity); }

// A run with every sample (regular ones and those around events) read back through the simulator.
struct Run {
  SimulationResult result;
  std::vector<ContactSample> samples;
  std::vector<SampleKind> kinds;
};

Run simulate_run(ContactSimulator& sim, const std::vector<double>& x0, double t_end, IntegratorOptions options) {
  Run run;
  options.on_sample = [&](double t, const double* x, SampleKind kind) {
    run.samples.push_back(sim.sample(t, x));
    run.kinds.push_back(kind);
  };
  run.result = simulate(sim, 0.0, x0, t_end, options);
  return run;
}

ContactSimulatorOptions simulator_options(const IntegratorOptions& integrator) {
  return ContactSimulatorOptions::from(integrator, DriftControl::critically_damped(20.0), false);
}

Matrix3 rotation_of(const VectorX& q) { return Quaternion(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix(); }

bool fired(const ContactEvent& e, WitnessKind kind) {
  for (const Witness& w : e.fired)
    if (w.kind == kind) return true;
  return false;
}

// The same equations in the plane's coordinates (fall line e₁, across e₂), integrated by the classical RK4:
// ẍ = a e₁ − b v/|v| with a = g sin θ, b = K g cos θ, and the path length s (ṡ = |v|).
struct PlanarSlide {
  double a, b;
  double t = 0.0;
  Vector2 x = Vector2::Zero(), v = Vector2::Zero();
  double s = 0.0;
  void rate(const Vector2& vel, Vector2& acc) const { acc = Vector2(a, 0.0) - b * vel / vel.norm(); }
  void step(double h) {
    Vector2 k1, k2, k3, k4;
    rate(v, k1);
    rate(v + 0.5 * h * k1, k2);
    rate(v + 0.5 * h * k2, k3);
    rate(v + h * k3, k4);
    const Vector2 v1 = v, v2 = v + 0.5 * h * k1, v3 = v + 0.5 * h * k2, v4 = v + h * k3;
    x += h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
    s += h / 6.0 * (v1.norm() + 2.0 * v2.norm() + 2.0 * v3.norm() + v4.norm());
    v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    t += h;
  }
  void advance_to(double t_end, double h) {
    while (t < t_end - 1e-15) step(std::min(h, t_end - t));
  }
};

}  // namespace

TEST_CASE("a point on an incline sliding across the fall line: its slip turns, q(t) as an RK4 integration of "
          "m ẍ = m g_t − K f_n v̂, energy falls by the friction work, and it stops at the closed-form time",
          "[hybrid][spatial][simulator]") {
  // The box's centre as a spatial point contact: friction acts at the centre of mass, so the box translates (a
  // point mass). With the angle φ of the slip from the fall line, v sin φ = C tan^μ(φ/2) with μ = K / tan θ (from
  // dv/dφ = v (a cos φ − b)/(−a sin φ)); for μ > 1 it stops at t = (C / 2a) [u₀^(μ−1)/(μ−1) + u₀^(μ+1)/(μ+1)],
  // u₀ = tan(φ₀/2) — from across the fall line (φ₀ = 90°), t = (v₀/a) μ/(μ² − 1).
  const double theta = 0.3, heading = GENERATE(0.0, 2.1);
  const double ratio = GENERATE(0.5, 1.6);   // μ = K / tan θ
  const double k = ratio * std::tan(theta), v0 = 1.0;
  INFO("heading " << heading << ", K / tan θ = " << ratio);
  const Model model = floating_box();
  ContactSet set;
  const int centre = set.add_point(model, "centre", 1, Vector3::Zero(), ContactSpace::Spatial);
  const Ground ground = Ground::inclined(theta, heading, k);
  const GroundPlane& plane = ground.plane(0);
  const Vector3 n = plane.normal(), fall = (-Vector3::UnitZ() + n.z() * n).normalized(), across = n.cross(fall);
  // The centre on the plane, the box turned with it, moving across the fall line.
  VectorX q = model.neutral_configuration(), v = VectorX::Zero(model.nv());
  const Vector3 origin = plane.offset * n;
  q.head<3>() = origin;
  q.segment<4>(3) = Quaternion(plane.basis).coeffs();
  v.segment<3>(3) = plane.basis.transpose() * (v0 * across);
  ContactModes proposed = set.all_off();
  proposed[centre] = ContactState::sliding_along(across);

  IntegratorOptions io;
  io.rtol = 1e-10;
  io.atol = 1e-12;
  io.sample_interval = 0.01;
  ZeroController zero;
  ContactSimulator sim(model, set, ground, {}, zero, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, proposed);
  REQUIRE(sim.modes()[centre].mode == ContactMode::Sliding);
  const double a = kGravity * std::sin(theta), b = k * kGravity * std::cos(theta);
  const double stop = ratio > 1.0 ? v0 / a * ratio / (ratio * ratio - 1.0) : -1.0;
  const double t_end = ratio > 1.0 ? stop + 0.3 : 1.0;
  const Run run = simulate_run(sim, x0, t_end, io);
  REQUIRE(run.result.completed());

  // The slip turned (a re-anchoring event) before any stop; a stop only where K > tan θ, at the closed-form time.
  int turns = 0, stops = 0;
  double stop_time = -1.0;
  for (const ContactEvent& e : sim.events()) {
    if (fired(e, WitnessKind::SlipTurn)) {
      ++turns;
      CHECK(e.after[centre].mode == ContactMode::Sliding);
      CHECK(std::abs(e.energy_after - e.energy_before) < 1e-12);
    }
    if (fired(e, WitnessKind::Slip)) {
      ++stops;
      stop_time = e.time;
      CHECK(e.after[centre].mode == ContactMode::Sticking);
    }
  }
  CHECK(turns >= 1);
  CHECK(stops == (ratio > 1.0 ? 1 : 0));
  if (ratio > 1.0) CHECK(std::abs(stop_time - stop) < 1e-6);

  // q(t) against the reference, and E(0) − E(t) = b m s(t), while it slides; at rest after the stop.
  PlanarSlide reference{a, b};
  reference.v = Vector2(0.0, v0);
  const double mass = model.total_mass(), e0 = run.samples.front().kinetic + run.samples.front().potential;
  int compared = 0;
  for (const ContactSample& s : run.samples) {
    const Vector3 centre_position = s.q.head<3>();
    const double energy = s.kinetic + s.potential;
    if (ratio > 1.0 && s.time > stop - 1e-4) {
      if (s.time > stop + 1e-6) {
        CHECK(s.v.norm() < 1e-9);
        CHECK(std::abs(s.forces[centre].tangential - mass * a) < 1e-9 * mass * kGravity);
      }
      continue;
    }
    reference.advance_to(s.time, 1e-5);
    const Vector3 expected = origin + reference.x.x() * fall + reference.x.y() * across;
    CHECK((centre_position - expected).norm() < 1e-6);
    CHECK(std::abs((e0 - energy) - b * mass * reference.s) <= 1e-6 * std::max(b * mass * reference.s, 1e-3));
    CHECK(rotation_of(s.q).isApprox(plane.basis, 1e-9));
    ++compared;
  }
  CHECK(compared > 20);
  // At rest: the whole energy lost is the friction work of the reference's whole path.
  if (ratio > 1.0) {
    reference.advance_to(stop - 1e-4, 1e-5);
    const ContactSample& last = run.samples.back();
    const Vector3 expected = origin + reference.x.x() * fall + reference.x.y() * across;
    CHECK((last.q.head<3>() - expected).norm() < 1e-6);
    CHECK(std::abs((e0 - last.kinetic - last.potential) - b * mass * reference.s) < 1e-6 * b * mass * reference.s);
  }
}

TEST_CASE("a box dropped tilted onto a corner on K = 1 tips onto an edge, then flat, and comes to rest sticking",
          "[hybrid][spatial][simulator]") {
  const double roll = GENERATE(0.05, -0.12), pitch = GENERATE(0.08, -0.03);
  INFO("roll " << roll << ", pitch " << pitch);
  const Model model = floating_box();
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground(0.0, 1.0);
  // Tilted, its lowest corner 5 mm above the ground, at rest.
  const Matrix3 r = (Eigen::AngleAxisd(roll, Vector3::UnitX()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
                     Eigen::AngleAxisd(0.3, Vector3::UnitZ())).toRotationMatrix();
  double lowest = 0.0;
  for (double cx : {-0.25, 0.25})
    for (double cy : {-0.1, 0.1}) lowest = std::min(lowest, (r * Vector3(cx, cy, -0.1)).z());
  VectorX q = model.neutral_configuration(), v = VectorX::Zero(model.nv());
  q.head<3>() = Vector3(0.1, -0.2, 0.005 - lowest);
  q.segment<4>(3) = Quaternion(r).coeffs();

  IntegratorOptions io;
  io.sample_interval = 0.01;
  ZeroController zero;
  ContactSimulator sim(model, set, ground, {}, zero, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, set.all_off());
  const Run run = simulate_run(sim, x0, 1.5, io);
  INFO(run.result.message);
  REQUIRE(run.result.completed());

  // Kinetic energy never rises across an event; after each, J v⁺ = 0 on the new rows.
  bool corner = false, edge = false;
  for (const ContactEvent& e : sim.events()) {
    CHECK(e.energy_after <= e.energy_before * (1.0 + 1e-12) + 1e-15);
    for (int c = 0; c < set.size(); ++c) {
      if (!e.after[c].active()) continue;
      corner = corner || (set[c].kind == ContactKind::Point);
      edge = edge || (set[c].kind == ContactKind::Line);
    }
  }
  for (std::size_t i = 0; i < run.samples.size(); ++i)
    if (run.kinds[i] == SampleKind::AfterEvent) CHECK(run.samples[i].residual.velocity < 1e-10);
  CHECK(corner);
  CHECK(edge);
  // At rest, flat, sticking.
  const ContactSample& last = run.samples.back();
  CHECK(sim.modes()[sole].mode == ContactMode::Sticking);
  CHECK(last.v.norm() < 1e-9);
  CHECK(std::abs(rotation_of(last.q)(2, 2) - 1.0) < 1e-12);
  CHECK(std::abs(last.q[2] - 0.1) < 1e-10);
  CHECK(std::abs(last.forces[sole].normal - model.total_mass() * kGravity) < 1e-9 * model.total_mass() * kGravity);
}

TEST_CASE("a box sliding and spinning on a frictionless floor keeps its energy, horizontal momentum and vertical "
          "angular momentum", "[hybrid][spatial][simulator]") {
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground(0.0, 0.0);
  VectorX q = model.neutral_configuration(), v = VectorX::Zero(model.nv());
  q[2] = 0.1;
  v.head<3>() = Vector3(0.0, 0.0, 2.0);        // spin about the vertical (base frame = world here)
  v.segment<3>(3) = Vector3(0.7, -0.4, 0.0);
  ContactModes proposed = set.all_off();
  proposed[sole] = ContactState::sliding_along(Vector3(0.7, -0.4, 0.0).normalized());
  IntegratorOptions io;
  io.rtol = 1e-10;
  io.atol = 1e-12;
  io.sample_interval = 0.05;
  ZeroController zero;
  ContactSimulator sim(model, set, ground, {}, zero, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, proposed);
  const Run run = simulate_run(sim, x0, 2.0, io);
  REQUIRE(run.result.completed());
  const ContactSample& first = run.samples.front();
  const Vector6 h0 = total_momentum(model, data, first.q, first.v);
  const double e0 = first.kinetic + first.potential;
  for (const ContactSample& s : run.samples) {
    const Vector6 h = total_momentum(model, data, s.q, s.v);
    CHECK(std::abs(s.kinetic + s.potential - e0) < 1e-9 * e0);
    CHECK((h.segment<2>(3) - h0.segment<2>(3)).norm() < 1e-8 * h0.segment<2>(3).norm());   // CVODE, rtol 1e-10
    // Angular momentum about the vertical through the centre of mass.
    const Vector3 lc = h.head<3>() - s.com.cross(Vector3(h.tail<3>()));
    const Vector3 lc0 = h0.head<3>() - first.com.cross(Vector3(h0.tail<3>()));
    CHECK(std::abs(lc.z() - lc0.z()) < 1e-9);
  }
}

TEST_CASE("the right-hand side of a floating box whose spatial contact slides does not allocate",
          "[hybrid][spatial][simulator][allocations]") {
  if (!test::AllocationCounter::available()) return;
  const Model model = floating_box();
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground = Ground::inclined(0.2, 0.5, 0.1);
  const GroundPlane& plane = ground.plane(0);
  VectorX q = model.neutral_configuration(), v = VectorX::Zero(model.nv());
  q.head<3>() = plane.offset * plane.normal() + 0.1 * plane.normal();
  q.segment<4>(3) = Quaternion(plane.basis).coeffs();
  v.segment<3>(3) = Vector3(0.3, 0.2, 0.0);
  v[2] = 0.5;
  ContactModes proposed = set.all_off();
  proposed[sole] = ContactState::sliding_along(plane.tangent1());
  IntegratorOptions io;
  ZeroController zero;
  ContactSimulator sim(model, set, ground, {}, zero, simulator_options(io));
  std::vector<double> x = sim.start(0.0, q, v, proposed);
  REQUIRE(sim.modes()[sole].mode == ContactMode::Sliding);
  std::vector<double> xdot(x.size()), g(sim.guard_count());
  sim.derivative(0.0, x.data(), xdot.data());
  sim.guards(0.0, x.data(), g.data());
  // New states each call (the simulator keeps the last solve of an identical state).
  const long allocations = test::allocations_in([&] {
    for (int i = 1; i <= 5; ++i) {
      x[model.nq() + 4] += 1e-3;
      sim.derivative(1e-3 * i, x.data(), xdot.data());
      sim.guards(1e-3 * i, x.data(), g.data());
    }
  });
  CHECK(allocations == 0);
}

namespace {

// A yaw torque about the vertical through the box's centre that grows at `rate` (N m/s).
class YawRamp final : public Controller {
 public:
  explicit YawRamp(double rate) : rate_(rate) {}
  void torque(double t, ConstVectorRef, ConstVectorRef, const ContactSensors&, Data&, Eigen::Ref<VectorX> tau) override {
    tau.setZero();
    tau[2] = rate_ * t;   // base frame = world while the box stays upright
  }

 private:
  double rate_;
};

}  // namespace

// Hidden: the engine has no spinning mode for a sole yet (docs/contact.md, "Sliding friction of a sole"): at the
// onset the mode choice finds no consistent mode and Painlevé's rule gives up after 0.1 s of time-stepping
// ("no consistent contact modes after 1000 time-stepping steps", measured). Run it by name.
TEST_CASE("spin onset: a box twisted by a growing yaw torque starts spinning when it reaches K rho m g",
          "[.][hybrid][spatial][simulator][spin]") {
  const Model model = floating_box();
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const double K = 0.5;
  const Ground ground(0.0, K);
  VectorX q = model.neutral_configuration(), v = VectorX::Zero(model.nv());
  q[2] = 0.1;
  ContactModes proposed = set.all_off();
  proposed[sole] = ContactState::sticking_at(Vector3::Zero());
  IntegratorOptions io;
  io.sample_interval = 0.01;
  const double rate = 2.0;   // N m/s
  YawRamp twist(rate);
  ContactSimulator sim(model, set, ground, {}, twist, simulator_options(io));
  const std::vector<double> x0 = sim.start(0.0, q, v, proposed);
  const Run run = simulate_run(sim, x0, 1.5, io);
  INFO(run.result.message);
  REQUIRE(run.result.completed());
  // Sticking until the yaw torque reaches the torsion bound K ρ m g, then spinning about the centre: one spin event
  // at t* = K ρ m g / rate, no translation, and the yaw rate of I_zz ψ̈ = τ(t) − K ρ m g, ψ̇ = rate (t − t*)² / 2 I_zz.
  const double bound = K * set[sole].torsion_radius * model.total_mass() * kGravity, onset = bound / rate;
  REQUIRE(!sim.events().empty());
  CHECK(fired(sim.events().front(), WitnessKind::Spin));
  CHECK(std::abs(sim.events().front().time - onset) < 1e-6);
  const double izz = 0.04833333333333333;
  const ContactSample& last = run.samples.back();
  CHECK(std::abs(last.v[2] - rate * std::pow(last.time - onset, 2) / (2.0 * izz)) < 1e-6);
  CHECK(last.q.head<2>().norm() < 1e-9);
}
