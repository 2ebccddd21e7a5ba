// The periodic gait (Eq. 23–29 as read): the functions' end values, continuity of the Cartesian and joint
// trajectories, periodicity, and the joint trajectories through the closed-form and numerical IK.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "allocation_counter.hpp"
#include "heeltoe/io/dh_file.hpp"
#include "heeltoe/planning/gait_ik.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

struct Biped {
  std::map<std::string, double> constants;
  Model model;
  LegGeometry leg;
  Biped() {
    std::ifstream in(HEELTOE_MODELS_DIR "/hernandez_biped/hernandez_biped.dh");
    std::ostringstream text;
    text << in.rdbuf();
    model = build_model(parse_dh(text.str(), "hernandez_biped.dh", &constants));
    leg = LegGeometry::from_dh_constants(constants);
  }
};

const Biped& biped() {
  static const Biped b;
  return b;
}

// Every Cartesian point of a sample, stacked (waist, right ankle, right toe sole, left ankle, left toe sole).
Eigen::Matrix<double, 15, 1> points(const GaitSample& g) {
  Eigen::Matrix<double, 15, 1> x;
  x << g.waist, g.right.ankle, g.right.toe_sole, g.left.ankle, g.left.toe_sole;
  return x;
}

}  // namespace

TEST_CASE("Gait functions (Eq. 23–29): end values and slopes", "[gait]") {
  const double T = 0.25, A = 0.3, H = 0.05, h = 1e-7;
  CHECK(gait_cycloid(0.0, T, A) == 0.0);
  CHECK(gait_cycloid(T, T, A) == Approx(A).epsilon(1e-14));
  CHECK(gait_cycloid(T / 2, T, A) == Approx(A / 2).epsilon(1e-14));
  // Zero velocity at lift-off and touch-down, peak velocity 2A/T at mid-step.
  CHECK(std::abs(gait_cycloid(h, T, A) / h) < 1e-6);
  CHECK(std::abs((gait_cycloid(T, T, A) - gait_cycloid(T - h, T, A)) / h) < 1e-6);
  CHECK((gait_cycloid(T / 2 + h, T, A) - gait_cycloid(T / 2 - h, T, A)) / (2 * h) == Approx(2 * A / T).epsilon(1e-6));
  CHECK(gait_lift(0.0, T, H) == 0.0);
  CHECK(std::abs(gait_lift(T, T, H)) < 1e-16);
  CHECK(gait_lift(T / 2, T, H) == Approx(H));
  CHECK(gait_sway(T / 2, T, 0.05) == Approx(0.05));
  CHECK(gait_sway(1.5 * T, T, 0.05) == Approx(-0.05));
  GaitParameters bad;
  bad.step_period = 0.0;
  CHECK_THROWS_WITH(PeriodicGait(bad), Catch::Contains("step period"));
  bad = GaitParameters();
  bad.steps = 0;
  CHECK_THROWS_AS(PeriodicGait(bad), ArgumentError);
  CHECK_THROWS_AS(PeriodicGait().at(NAN), ArgumentError);
}

TEST_CASE("Cartesian gait: continuous with continuous velocity, periodic, one foot on the ground", "[gait]") {
  const PeriodicGait gait;
  const GaitParameters& p = gait.parameters();
  const double T = p.step_period, h = 1e-6;
  // Across every step boundary: no jump in position, and the one-sided slopes agree.
  for (int k = 1; k < p.steps; ++k) {
    const double t = k * T;
    const auto before = points(gait.at(t - h)), at = points(gait.at(t)), after = points(gait.at(t + h));
    CHECK((at - before).cwiseAbs().maxCoeff() < 1e-5);
    CHECK((after - at).cwiseAbs().maxCoeff() < 1e-5);
    CHECK(((after - at) / h - (at - before) / h).cwiseAbs().maxCoeff() < 1e-3);
  }
  for (double t = 0.0; t <= gait.duration() - 2 * T; t += 0.01) {
    const GaitSample a = gait.at(t), b = gait.at(t + T), c = gait.at(t + 2 * T);
    // Eq. 27–29: the waist advances d per step; its sway repeats every stride.
    CHECK(b.waist.x() - a.waist.x() == Approx(p.hip_advance).epsilon(1e-12));
    CHECK(c.waist.y() == Approx(a.waist.y()).margin(1e-14));
    CHECK(c.waist.z() == p.hip_height);
    // Eq. 23–26: each foot advances s per stride, with the same heights.
    for (auto foot : {&GaitSample::right, &GaitSample::left}) {
      CHECK((c.*foot).ankle.x() - (a.*foot).ankle.x() == Approx(p.step_length).epsilon(1e-12));
      CHECK((c.*foot).ankle.z() == Approx((a.*foot).ankle.z()).margin(1e-14));
      CHECK((c.*foot).toe_sole.z() == Approx((a.*foot).toe_sole.z()).margin(1e-14));
    }
    // Exactly one foot swings; the other stands flat on the ground.
    CHECK(a.right.swing != a.left.swing);
    const FootTarget& stance = a.right.swing ? a.left : a.right;
    CHECK(stance.toe_sole.z() == 0.0);
    CHECK(stance.ankle.z() == p.ankle_height);
  }
  // Mid-swing lift is s_h (Fig. 9); the stance foot does not move within a step.
  const GaitSample mid = gait.at(0.5 * T);
  CHECK(mid.right.swing);
  CHECK(mid.right.toe_sole.z() == Approx(p.step_height));
  CHECK(gait.at(0.1 * T).left.ankle == gait.at(0.9 * T).left.ankle);
}

TEST_CASE("Gait joint trajectories: closed form and numerical IK are continuous, periodic and reach the targets",
          "[gait]") {
  const Biped& b = biped();
  const Model& m = b.model;
  Data data(m);
  GaitParameters p;
  p.hip_advance = 0.5 * p.step_length;   // exactly periodic relative motion (Table 3's 0.148 drifts 2 mm a step)
  const PeriodicGait gait(p);
  const BipedLegs legs;
  GaitIk ik(m, b.leg, gait, legs);
  const double dt = 1e-3;
  const int n = static_cast<int>(std::round(gait.duration() / dt));
  std::vector<VectorX> numeric, closed;
  bool closed_form_leaves_limits = false;
  double swing_pitch_max = 0.0;
  for (int k = 0; k <= n; ++k) {
    const GaitJointSample& s = ik.solve(k * dt);
    INFO("t = " << s.t << ": " << s.message);
    REQUIRE(s.converged);
    closed_form_leaves_limits = closed_form_leaves_limits || !s.closed_form_flags.within_limits;
    CHECK(s.closed_form_flags.reachable);
    numeric.push_back(s.q);
    closed.push_back(s.q_closed_form);
    // The numerical solution is within the limits and puts both toe soles where the gait wants them.
    for (int i = 0; i < m.nq(); ++i) {
      CHECK(s.q[i] >= m.lower_limit()[i]);
      CHECK(s.q[i] <= m.upper_limit()[i]);
    }
    if (k % 25 == 0) {
      forward_kinematics(m, data, s.q);
      for (const auto& [frame, foot] : {std::make_pair(legs.right_ankle, s.gait.right),
                                        std::make_pair(legs.left_ankle, s.gait.left)}) {
        const Transform x = frame_placement(m, data, m.frame_index(frame));
        CHECK((x.translation - (foot.ankle - s.gait.waist)).norm() < 1e-9);
        // Stance: sole flat. Swing: only a pitch about y is allowed.
        const Matrix3& r = x.rotation;
        if (!foot.swing) CHECK((r - Matrix3::Identity()).norm() < 1e-9);
        CHECK(std::abs(r(0, 1)) + std::abs(r(1, 0)) + std::abs(r(1, 2)) + std::abs(r(2, 1)) < 1e-9);
        if (foot.swing) swing_pitch_max = std::max(swing_pitch_max, std::atan2(r(0, 2), r(0, 0)));
      }
    }
    // Where the closed form keeps Table 1's ranges, the numerical IK returns it.
    if (s.closed_form_flags.within_limits) CHECK((s.q - s.q_closed_form).cwiseAbs().maxCoeff() < 1e-9);
  }
  // The paper's flat-foot closed form asks the ankle for more than 30° of dorsiflexion in mid-swing; the numerical
  // IK keeps the limit and points the swing toes down instead (by up to about 6°).
  CHECK(closed_form_leaves_limits);
  CHECK(swing_pitch_max > 0.05);
  CHECK(swing_pitch_max < 0.15);
  // Continuity: increments shrink with the step (a jump would not); bounded joint speeds.
  auto largest_increment = [&](const std::vector<VectorX>& q, int stride) {
    double worst = 0.0;
    for (size_t k = stride; k < q.size(); k += stride) worst = std::max(worst, (q[k] - q[k - stride]).cwiseAbs().maxCoeff());
    return worst;
  };
  for (const auto* q : {&numeric, &closed}) {
    const double d1 = largest_increment(*q, 1), d2 = largest_increment(*q, 2), d4 = largest_increment(*q, 4);
    CHECK(d1 < 0.03);                 // < 30 rad/s
    CHECK(d2 < 2.2 * d1);
    CHECK(d4 < 2.2 * d2);
  }
  // Periodic: every joint repeats after a stride (two steps).
  const int stride = static_cast<int>(std::round(2 * p.step_period / dt));
  double numeric_period = 0.0, closed_period = 0.0;
  for (int k = 0; k + stride <= n; ++k) {
    numeric_period = std::max(numeric_period, (numeric[k + stride] - numeric[k]).cwiseAbs().maxCoeff());
    closed_period = std::max(closed_period, (closed[k + stride] - closed[k]).cwiseAbs().maxCoeff());
  }
  CHECK(closed_period < 1e-12);
  CHECK(numeric_period < 1e-8);
}

TEST_CASE("Table 3's d = 0.148 m: every instant of the five steps is solved within the limits", "[gait]") {
  const Biped& b = biped();
  const PeriodicGait gait;   // Table 3
  GaitIk ik(b.model, b.leg, gait);
  double worst = 0.0;
  for (double t = 0.0; t <= gait.duration() + 1e-12; t += 0.005) {
    const GaitJointSample& s = ik.solve(t);
    CHECK(s.converged);
    worst = std::max(worst, s.error);
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("The gait functions and the gait IK within the limits do not allocate", "[gait][allocations]") {
  REQUIRE(test::AllocationCounter::available());
  const Biped& b = biped();
  const PeriodicGait gait;
  GaitIk ik(b.model, b.leg, gait);
  ik.solve(0.0);
  test::AllocationCounter::start();
  const GaitSample g = gait.at(0.4);
  const GaitJointSample& s = ik.solve(0.002);   // early in a step: the closed form is within the limits
  CHECK(test::AllocationCounter::stop() == 0);
  CHECK(s.converged);
  CHECK(s.closed_form_flags.within_limits);
  CHECK(g.step == 1);
}
