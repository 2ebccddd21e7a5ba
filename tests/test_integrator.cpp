// The event-driven integrators on systems with known answers: a dropped point mass, a bouncing ball (event-time
// sequence), a Zeno ball, guard directions, inconsistent resets and failures inside the system.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "heeltoe/core/error.hpp"
#include "heeltoe/hybrid/integrator.hpp"

namespace {

using heeltoe::Crossing;
using heeltoe::HybridSystem;
using heeltoe::IntegratorKind;
using heeltoe::IntegratorOptions;
using heeltoe::ResetOutcome;
using heeltoe::SimulationResult;
using heeltoe::StopReason;

constexpr double kGravity = 9.8;

// A point mass above the ground, x = (z, ż). One mode "flight" with the guard z (falling). At impact the velocity
// is reversed and scaled by the restitution; restitution < 0 means "stop at the first impact".
class Ball : public HybridSystem {
 public:
  explicit Ball(double restitution) : restitution_(restitution) {}
  int state_size() const override { return 2; }
  std::string mode_name() const override { return "flight"; }
  void derivative(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -kGravity;
  }
  int guard_count() const override { return 1; }
  std::string guard_name(int) const override { return "z"; }
  void guards(double, const double* x, double* g) override { g[0] = x[0]; }
  ResetOutcome reset(double, double* x, const std::vector<int>& fired) override {
    REQUIRE(fired == std::vector<int>{0});
    ResetOutcome out;
    out.condition = "z <= 0";
    if (restitution_ < 0.0) {
      out.stop = true;
      out.stop_reason = "landed";
      return out;
    }
    x[0] = 0.0;                        // projection onto the ground
    x[1] = -restitution_ * x[1];       // impact law
    return out;
  }

 private:
  double restitution_;
};

IntegratorOptions precise(IntegratorKind kind) {
  IntegratorOptions o;
  o.kind = kind;
  o.rtol = 1e-12;
  o.atol = 1e-12;
  o.sample_interval = 0.0;
  return o;
}

}  // namespace

TEST_CASE("a dropped point mass hits the ground at sqrt(2h/g)", "[hybrid]") {
  const double height = 1.3;
  const double exact = std::sqrt(2.0 * height / kGravity);
  SECTION("CVODE to 1e-9 s") {
    Ball ball(-1.0);
    const SimulationResult r = heeltoe::simulate(ball, 0.0, {height, 0.0}, 5.0, precise(IntegratorKind::Cvode));
    REQUIRE(r.reason == StopReason::SystemStop);
    REQUIRE(r.events.size() == 1);
    CHECK(std::abs(r.events[0].time - exact) < 1e-9);
    CHECK(r.time == r.events[0].time);
    CHECK(r.message.find("landed") != std::string::npos);
    CHECK(r.events[0].condition == "z <= 0");
    CHECK(std::abs(r.state[0]) < 1e-9);
  }
  SECTION("fixed step: the root of its own last step to 1e-9 s, and within a step of the exact time") {
    Ball ball(-1.0);
    IntegratorOptions o = precise(IntegratorKind::FixedStep);
    o.fixed_step = 0.002;
    const SimulationResult r = heeltoe::simulate(ball, 0.0, {height, 0.0}, 5.0, o);
    REQUIRE(r.reason == StopReason::SystemStop);
    REQUIRE(r.events.size() == 1);
    // The linearly implicit Euler step on ż = v, v̇ = −g is z⁺ = z + s v − s² g, v⁺ = v − s g: replay the grid
    // and solve the last step's quadratic exactly.
    double z = height, v = 0.0, t = 0.0;
    const double h = o.fixed_step;
    while (z + h * v - h * h * kGravity > 0.0) {
      z += h * v - h * h * kGravity;
      v -= h * kGravity;
      t += h;
    }
    const double s = (v + std::sqrt(v * v + 4.0 * kGravity * z)) / (2.0 * kGravity);   // z + s v − g s² = 0
    CHECK(std::abs(r.events[0].time - (t + s)) < 1e-9);
    CHECK(std::abs(r.events[0].time - exact) < h);
  }
}

TEST_CASE("a bouncing ball: the sequence of impact times", "[hybrid]") {
  const double height = 1.0, e = 0.8;
  // t1 = sqrt(2h/g); each flight after impact k lasts 2 e^k v1 / g.
  const double v1 = std::sqrt(2.0 * kGravity * height);
  std::vector<double> expected{std::sqrt(2.0 * height / kGravity)};
  for (int k = 1; k < 8; ++k) expected.push_back(expected.back() + 2.0 * std::pow(e, k) * v1 / kGravity);
  const double t_end = expected.back() + 0.01;
  auto run = [&](IntegratorKind kind, double h) {
    Ball ball(e);
    IntegratorOptions o = precise(kind);
    o.fixed_step = h;
    int samples_after_event = 0;
    o.on_sample = [&](double, const double* x, heeltoe::SampleKind k) {
      if (k == heeltoe::SampleKind::AfterEvent) {
        ++samples_after_event;
        CHECK(x[0] == 0.0);
        CHECK(x[1] > 0.0);
      }
    };
    const SimulationResult r = heeltoe::simulate(ball, 0.0, {height, 0.0}, t_end, o);
    INFO(heeltoe::to_string(kind) << ": " << r.message);
    REQUIRE(r.reason == StopReason::EndTime);
    REQUIRE(r.events.size() == expected.size());
    CHECK(samples_after_event == static_cast<int>(expected.size()));
    for (const heeltoe::Event& event : r.events) {
      CHECK_FALSE(event.cascade);
      CHECK(event.from_mode == "flight");
      CHECK(event.to_mode == "flight");
    }
    return r.events;
  };
  SECTION("CVODE: limited by its tolerances only") {
    const auto events = run(IntegratorKind::Cvode, 0.0);
    for (std::size_t k = 0; k < expected.size(); ++k) CHECK(std::abs(events[k].time - expected[k]) < 1e-8);
  }
  SECTION("fixed step: first-order convergence of every event time") {
    const double h = 1e-4;
    const auto coarse = run(IntegratorKind::FixedStep, h);
    const auto fine = run(IntegratorKind::FixedStep, h / 2.0);
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const double error_coarse = std::abs(coarse[k].time - expected[k]);
      const double error_fine = std::abs(fine[k].time - expected[k]);
      CHECK(error_coarse < 50.0 * h);
      CHECK(error_fine < 0.6 * error_coarse);
      CHECK(error_fine > 0.4 * error_coarse);
    }
  }
}

TEST_CASE("a ball with restitution below 1 is Zeno: the run stops with a clear reason", "[hybrid]") {
  const double height = 1.0, e = 0.5;
  const double t1 = std::sqrt(2.0 * height / kGravity);
  const double zeno_time = t1 * (1.0 + 2.0 * e / (1.0 - e));   // t1 + Σ 2 eᵏ v1 / g
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    Ball ball(e);
    IntegratorOptions o;
    o.kind = kind;
    o.sample_interval = 0.01;
    const auto start = std::chrono::steady_clock::now();
    const SimulationResult r = heeltoe::simulate(ball, 0.0, {height, 0.0}, 10.0, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO(heeltoe::to_string(kind) << ": " << r.message);
    CHECK(r.reason == StopReason::Zeno);
    CHECK(r.message.find("Zeno") != std::string::npos);
    CHECK(r.message.find("events within") != std::string::npos);
    // CVODE reaches the accumulation point of the exact flights; the first-order fixed step shortens each flight
    // by about one step, so its accumulation point comes O(h) earlier.
    CHECK(r.time < zeno_time + 1e-3);
    CHECK(r.time > zeno_time - (kind == IntegratorKind::Cvode ? 1e-3 : 50.0 * o.fixed_step));
    CHECK(seconds < 2.0);
  }
}

namespace {

// The same ball, able to step through its accumulation of impacts: at rest on the ground after the remaining
// flights, whose total length is Σ 2 eᵏ v / g = 2 v / (g (1 − e)) from a bounce at upward speed v.
class SettlingBall : public Ball {
 public:
  explicit SettlingBall(double restitution) : Ball(restitution), e_(restitution) {}
  std::string mode_name() const override { return resting_ ? "rest" : "flight"; }
  int guard_count() const override { return resting_ ? 0 : 1; }
  void derivative(double t, const double* x, double* xdot) override {
    Ball::derivative(t, x, xdot);
    if (resting_) xdot[1] = 0.0;
  }
  ResetOutcome pass_accumulation(double t, double* x) override {
    ResetOutcome out;
    out.time_advanced = 2.0 * x[1] / (kGravity * (1.0 - e_));
    settled_at = t + out.time_advanced;
    out.condition = "impacts accumulate";
    x[0] = x[1] = 0.0;
    resting_ = true;
    return out;
  }

 private:
  double e_;
  bool resting_ = false;

 public:
  double settled_at = 0.0;
};

}  // namespace

TEST_CASE("a system that steps through its accumulation of impacts runs on past the Zeno point", "[hybrid]") {
  const double height = 1.0, e = 0.5;
  const double t1 = std::sqrt(2.0 * height / kGravity);
  const double zeno_time = t1 * (1.0 + 2.0 * e / (1.0 - e));
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    SettlingBall ball(e);
    IntegratorOptions o = precise(kind);
    const SimulationResult r = heeltoe::simulate(ball, 0.0, {height, 0.0}, 10.0, o);
    INFO(heeltoe::to_string(kind) << ": " << r.message);
    REQUIRE(r.reason == StopReason::EndTime);
    CHECK(r.time == 10.0);
    CHECK(r.state[0] == 0.0);
    // One event is the passage, logged with the system's condition, at the Zeno point's time after it.
    REQUIRE(!r.events.empty());
    const heeltoe::Event& last = r.events.back();
    CHECK(last.condition == "impacts accumulate");
    CHECK(last.to_mode == "rest");
    CHECK(static_cast<int>(r.events.size()) > o.max_cascade);   // the bounces, then the passage
    // The ball settles at the accumulation point of its flights (as in the Zeno test above: the fixed step's flights
    // are O(h) short).
    CHECK(ball.settled_at == Approx(zeno_time).margin(kind == IntegratorKind::Cvode ? 1e-3 : 50.0 * o.fixed_step));
  }
}

namespace {

// A ball thrown up through the line z = 1: it passes upward at t_up and downward at t_down.
class ThroughLine : public HybridSystem {
 public:
  ThroughLine(Crossing crossing, bool guard_is_line_minus_z) : crossing_(crossing), flip_(guard_is_line_minus_z) {}
  int state_size() const override { return 2; }
  std::string mode_name() const override { return mode_; }
  void derivative(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = -kGravity;
  }
  int guard_count() const override { return mode_ == "flight" ? 1 : 0; }
  std::string guard_name(int) const override { return "line"; }
  Crossing guard_crossing(int) const override { return crossing_; }
  void guards(double, const double* x, double* g) override { g[0] = flip_ ? 1.0 - x[0] : x[0] - 1.0; }
  ResetOutcome reset(double, double*, const std::vector<int>&) override {
    if (crossing_ != Crossing::Either) mode_ = "done";
    return {};
  }

 private:
  Crossing crossing_;
  bool flip_;
  std::string mode_ = "flight";
};

}  // namespace

TEST_CASE("guards fire only in their declared direction", "[hybrid]") {
  const double v0 = 6.0;   // apex at v0²/2g ≈ 1.84 m
  const double root = std::sqrt(v0 * v0 - 2.0 * kGravity);
  const double t_up = (v0 - root) / kGravity, t_down = (v0 + root) / kGravity;
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    IntegratorOptions o = precise(kind);
    o.fixed_step = 1e-3;
    const double tol = kind == IntegratorKind::Cvode ? 1e-9 : 2e-3;
    INFO(heeltoe::to_string(kind));
    SECTION("rising guard z − 1 (holds below the line) fires on the way up only") {
      ThroughLine sys(Crossing::Rising, false);
      const SimulationResult r = heeltoe::simulate(sys, 0.0, {0.0, v0}, 2.0, o);
      REQUIRE(r.events.size() == 1);
      CHECK(std::abs(r.events[0].time - t_up) < tol);
      CHECK(r.events[0].to_mode == "done");
    }
    SECTION("falling guard 1 − z fires on the way up only") {
      ThroughLine sys(Crossing::Falling, true);
      const SimulationResult r = heeltoe::simulate(sys, 0.0, {0.0, v0}, 2.0, o);
      REQUIRE(r.events.size() == 1);
      CHECK(std::abs(r.events[0].time - t_up) < tol);
    }
    SECTION("a guard with either direction fires both ways, once each") {
      ThroughLine sys(Crossing::Either, false);
      const SimulationResult r = heeltoe::simulate(sys, 0.0, {0.0, v0}, 2.0, o);
      REQUIRE(r.reason == StopReason::EndTime);
      REQUIRE(r.events.size() == 2);
      CHECK(std::abs(r.events[0].time - t_up) < tol);
      CHECK(std::abs(r.events[1].time - t_down) < tol);
    }
  }
}

namespace {

// A reset that forgets to change anything: the guard starts on its firing side after the reset.
class StuckBall : public Ball {
 public:
  StuckBall() : Ball(0.0) {}
  ResetOutcome reset(double, double* x, const std::vector<int>&) override {
    x[1] = -1.0;   // still moving down: wrong mode choice
    return {};
  }
};

// A right-hand side that fails after some time (a singular constraint system, say).
class FailingBall : public Ball {
 public:
  FailingBall() : Ball(1.0) {}
  void derivative(double t, const double* x, double* xdot) override {
    if (t > 0.2) throw heeltoe::SolverError("the constraint system is singular (test)");
    Ball::derivative(t, x, xdot);
  }
};

}  // namespace

TEST_CASE("inconsistent resets, bad starts and failures end with named reasons", "[hybrid]") {
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    IntegratorOptions o;
    o.kind = kind;
    INFO(heeltoe::to_string(kind));
    SECTION("a guard left on its firing side by the reset") {
      StuckBall ball;
      const SimulationResult r = heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 2.0, o);
      CHECK(r.reason == StopReason::InconsistentReset);
      CHECK(r.message.find("'z'") != std::string::npos);
      CHECK(r.message.find("flight") != std::string::npos);
      CHECK(static_cast<int>(r.events.size()) == o.max_cascade + 1);
      CHECK(r.events.back().cascade);
    }
    SECTION("a state starting on a guard's firing side triggers a reset at t0") {
      Ball ball(0.5);
      const SimulationResult r = heeltoe::simulate(ball, 0.0, {-0.01, -1.0}, 0.05, o);
      REQUIRE(r.events.size() >= 1);
      CHECK(r.events[0].time == 0.0);
      CHECK(r.events[0].cascade);
      CHECK(r.reason == StopReason::EndTime);
    }
    SECTION("an error thrown by the system") {
      FailingBall ball;
      const SimulationResult r = heeltoe::simulate(ball, 0.0, {10.0, 0.0}, 2.0, o);
      CHECK(r.reason == StopReason::SystemError);
      CHECK(r.message.find("singular (test)") != std::string::npos);
      CHECK(r.time <= 0.2 + 0.01);
      CHECK(r.state.size() == 2);
    }
    SECTION("bad arguments throw") {
      Ball ball(0.5);
      CHECK_THROWS_AS(heeltoe::simulate(ball, 0.0, {1.0}, 1.0, o), heeltoe::ArgumentError);
      CHECK_THROWS_AS(heeltoe::simulate(ball, 1.0, {1.0, 0.0}, 0.0, o), heeltoe::ArgumentError);
      CHECK_THROWS_AS(heeltoe::simulate(ball, 0.0, {NAN, 0.0}, 1.0, o), heeltoe::ArgumentError);
      IntegratorOptions no_age = o;
      no_age.max_jacobian_age = 0;
      CHECK_THROWS_WITH(heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 1.0, no_age),
                        Catch::Contains("max_jacobian_age must be at least 1"));
    }
  }
}

TEST_CASE("CVODE keeps a difference Jacobian at most max_jacobian_age steps, for the same solution", "[hybrid]") {
  // A long fall (no impact): the solver sets up its Newton matrix now and then; with age 1 every set-up forms a new
  // Jacobian, with a long age only the first.
  Ball ball(0.5);
  IntegratorOptions o = precise(IntegratorKind::Cvode);
  o.max_jacobian_age = 1;
  const SimulationResult fresh = heeltoe::simulate(ball, 0.0, {100.0, 0.0}, 3.0, o);
  o.max_jacobian_age = 100000;
  const SimulationResult kept = heeltoe::simulate(ball, 0.0, {100.0, 0.0}, 3.0, o);
  REQUIRE(fresh.completed());
  REQUIRE(kept.completed());
  CHECK(kept.stats.jacobian_evaluations >= 1);
  CHECK(fresh.stats.jacobian_evaluations > kept.stats.jacobian_evaluations);
  const double z = 100.0 - 0.5 * kGravity * 9.0;
  CHECK(fresh.state[0] == Approx(z).margin(1e-8));
  CHECK(kept.state[0] == Approx(z).margin(1e-8));
}

TEST_CASE("samples come at the requested interval and bracket every event", "[hybrid]") {
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    Ball ball(0.9);
    IntegratorOptions o;
    o.kind = kind;
    o.sample_interval = 0.01;
    o.fixed_step = 0.002;
    std::vector<double> regular;
    int before = 0, after = 0, start = 0, end = 0;
    o.on_sample = [&](double t, const double*, heeltoe::SampleKind k) {
      switch (k) {
        case heeltoe::SampleKind::Regular: regular.push_back(t); break;
        case heeltoe::SampleKind::BeforeEvent: ++before; break;
        case heeltoe::SampleKind::AfterEvent: ++after; break;
        case heeltoe::SampleKind::Start: ++start; break;
        case heeltoe::SampleKind::End: ++end; break;
      }
    };
    const SimulationResult r = heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 1.0, o);
    INFO(heeltoe::to_string(kind));
    REQUIRE(r.reason == StopReason::EndTime);
    CHECK(start == 1);
    CHECK(end == 1);
    CHECK(before == static_cast<int>(r.events.size()));
    CHECK(after == static_cast<int>(r.events.size()));
    REQUIRE(regular.size() == 99);
    for (std::size_t k = 0; k < regular.size(); ++k) CHECK(std::abs(regular[k] - 0.01 * (k + 1)) < 1e-6);
  }
}

namespace {

// A mass resting on the ground (z = 0, ż = 0) pushed with acceleration `push`: the gap guard starts at zero and
// departs (or not) only at second order.
class Resting : public HybridSystem {
 public:
  explicit Resting(double push) : push_(push) {}
  int state_size() const override { return 2; }
  std::string mode_name() const override { return mode_; }
  void derivative(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = mode_ == "lifting" ? push_ : 0.0;
  }
  int guard_count() const override { return mode_ == "lifting" ? 1 : 0; }
  std::string guard_name(int) const override { return "gap"; }
  void guards(double, const double* x, double* g) override { g[0] = x[0]; }
  ResetOutcome reset(double, double* x, const std::vector<int>&) override {
    mode_ = "resting";
    x[1] = 0.0;
    return {};
  }

 private:
  double push_;
  std::string mode_ = "lifting";
};

}  // namespace

TEST_CASE("a guard at zero after a reset: departing at second order, held in the band, or wrong at once", "[hybrid]") {
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    IntegratorOptions o;
    o.kind = kind;
    INFO(heeltoe::to_string(kind));
    Resting lifted(1.0);
    const SimulationResult up = heeltoe::simulate(lifted, 0.0, {0.0, 0.0}, 0.1, o);
    CHECK(up.events.empty());
    CHECK(up.reason == StopReason::EndTime);
    CHECK(std::abs(up.state[0] - 0.005) < 2e-4);   // ½ a t² (the first-order fixed step is off by ≈ a h t / 2)
    // Pressed into the ground: it moves by less than the band within the probe, so it is held in the band and
    // fires when the gap reaches −ε, at ½ t² = ε.
    Resting pressed(-1.0);
    const SimulationResult down = heeltoe::simulate(pressed, 0.0, {0.0, 0.0}, 0.1, o);
    REQUIRE(down.events.size() == 1);
    const double expected = std::sqrt(2.0 * o.guard_zero_tolerance);
    CHECK(down.events[0].time > 0.5 * expected);
    CHECK(down.events[0].time < (kind == IntegratorKind::Cvode ? 1.5 * expected : expected + 2.0 * o.fixed_step));
    CHECK_FALSE(down.events[0].cascade);
    CHECK(down.events[0].to_mode == "resting");
    // Pressed hard (beyond the band within the probe): the mode is wrong at once, a cascade at t0.
    Resting slammed(-1e3);
    const SimulationResult hard = heeltoe::simulate(slammed, 0.0, {0.0, 0.0}, 0.1, o);
    REQUIRE(hard.events.size() == 1);
    CHECK(hard.events[0].time == 0.0);
    CHECK(hard.events[0].cascade);
  }
}

namespace {

// The resting mass with its gap measured in a coarser unit: a dead band guard_scale times the tolerance.
class ScaledResting : public Resting {
 public:
  ScaledResting(double push, double scale) : Resting(push), scale_(scale) {}
  double guard_scale(int) const override { return scale_; }

 private:
  double scale_;
};

}  // namespace

TEST_CASE("a guard's scale widens its dead band after a reset", "[hybrid]") {
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    IntegratorOptions o;
    o.kind = kind;
    INFO(heeltoe::to_string(kind));
    // Slammed into the ground: wrong at once with the plain band (above), but inside a band 1e6 times wider for the
    // whole probe, so it is held there and fires when the gap reaches −1e6 ε, at ½ a t² = 1e6 ε.
    ScaledResting slammed(-1e3, 1e6);
    const SimulationResult r = heeltoe::simulate(slammed, 0.0, {0.0, 0.0}, 0.1, o);
    REQUIRE(r.events.size() == 1);
    CHECK_FALSE(r.events[0].cascade);
    const double expected = std::sqrt(2.0 * 1e6 * o.guard_zero_tolerance / 1e3);
    CHECK(r.events[0].time > 0.5 * expected);
    CHECK(r.events[0].time < (kind == IntegratorKind::Cvode ? 1.5 * expected : expected + 2.0 * o.fixed_step));
  }
}

namespace {

// z''' = jerk from rest at z = 0: the gap guard departs only at third order (like a heel released at zero force).
class Jerked : public HybridSystem {
 public:
  explicit Jerked(double jerk) : jerk_(jerk) {}
  int state_size() const override { return 3; }
  std::string mode_name() const override { return mode_; }
  void derivative(double, const double* x, double* xdot) override {
    xdot[0] = x[1];
    xdot[1] = x[2];
    xdot[2] = mode_ == "free" ? jerk_ : 0.0;
  }
  int guard_count() const override { return mode_ == "free" ? 1 : 0; }
  std::string guard_name(int) const override { return "gap"; }
  void guards(double, const double* x, double* g) override { g[0] = x[0]; }
  ResetOutcome reset(double, double* x, const std::vector<int>&) override {
    mode_ = "landed";
    x[1] = x[2] = 0.0;
    return {};
  }

 private:
  double jerk_;
  std::string mode_ = "free";
};

}  // namespace

TEST_CASE("a guard at zero that departs only at third order is held in a dead band", "[hybrid]") {
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    IntegratorOptions o;
    o.kind = kind;
    o.rtol = 1e-10;
    o.atol = 1e-13;
    INFO(heeltoe::to_string(kind));
    // Departing upward: no event at all (armed silently once the gap exceeds the band).
    Jerked up(6.0);
    const SimulationResult r_up = heeltoe::simulate(up, 0.0, {0.0, 0.0, 0.0}, 0.5, o);
    CHECK(r_up.events.empty());
    CHECK(r_up.reason == StopReason::EndTime);
    CHECK(std::abs(r_up.state[0] - 0.125) < 2e-2);   // t³ for jerk 6
    // Moving into the ground: one event, when the gap leaves the band on its firing side, not a cascade at t0.
    Jerked down(-6.0);
    const SimulationResult r_down = heeltoe::simulate(down, 0.0, {0.0, 0.0, 0.0}, 0.5, o);
    REQUIRE(r_down.events.size() == 1);
    CHECK_FALSE(r_down.events[0].cascade);
    const double expected = std::cbrt(o.guard_zero_tolerance);   // t³ = ε
    CHECK(r_down.events[0].time > 0.0);
    CHECK(r_down.events[0].time < (kind == IntegratorKind::Cvode ? 2.0 * expected : expected + 2.0 * o.fixed_step));
    CHECK(r_down.events[0].to_mode == "landed");
  }
}

TEST_CASE("steps and sample intervals that cannot advance time are refused, not looped on", "[hybrid]") {
  // A library user's options that the scenario reader would refuse: t + h == t at t_end would never finish.
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    Ball ball(0.5);
    IntegratorOptions o;
    o.kind = kind;
    o.sample_interval = 1e-300;
    CHECK_THROWS_WITH(heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 1.0, o), Catch::Contains("sample_interval"));
    o.sample_interval = -1.0;
    CHECK_THROWS_WITH(heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 1.0, o), Catch::Contains("sample_interval"));
    o.sample_interval = 0.01;
    o.passage_step = 0.0;
    CHECK_THROWS_WITH(heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 1.0, o), Catch::Contains("passage_step"));
  }
  Ball ball(0.5);
  IntegratorOptions o;
  o.kind = IntegratorKind::FixedStep;
  o.fixed_step = 1e-300;
  CHECK_THROWS_WITH(heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 1.0, o), Catch::Contains("fixed_step"));
  // A step that does advance t: fine.
  o.fixed_step = 1e-3;
  CHECK(heeltoe::simulate(ball, 0.0, {0.1, 0.0}, 0.01, o).reason == StopReason::EndTime);
}

TEST_CASE("a caller's interrupt stops the run where it is polled, with its reason", "[hybrid]") {
  // The ball bounces (restitution 1) for 10 s; the caller asks to stop at its 50th poll.
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::FixedStep}) {
    Ball ball(1.0);
    IntegratorOptions o = precise(kind);
    o.sample_interval = 0.01;
    int polls = 0;
    o.interrupt = [&polls]() { return ++polls >= 50; };
    const SimulationResult r = heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 10.0, o);
    CHECK(r.reason == StopReason::Interrupted);
    CHECK(polls == 50);
    CHECK(r.time > 0.0);
    CHECK(r.time < 10.0);
    CHECK(r.message.find("interrupted at") == 0);
    CHECK(r.state.size() == 2);
    // Not asked: the same run reaches its end.
    o.interrupt = [] { return false; };
    CHECK(heeltoe::simulate(ball, 0.0, {1.0, 0.0}, 10.0, o).reason == StopReason::EndTime);
  }
}
