// Leg IK: closed-form sagittal and frontal round trips through the DH model's FK, out-of-reach and out-of-range
// targets, and the numerical IK over a grid of reachable targets, with and without the toe joint.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "allocation_counter.hpp"
#include "heeltoe/io/dh_file.hpp"
#include "heeltoe/kinematics/leg_ik.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

struct Biped {
  DhRobot robot;
  std::map<std::string, double> constants;
  Model model;
  LegGeometry leg;
  Biped() {
    std::ifstream in(HEELTOE_MODELS_DIR "/hernandez_biped/hernandez_biped.dh");
    std::ostringstream text;
    text << in.rdbuf();
    robot = parse_dh(text.str(), "hernandez_biped.dh", &constants);
    model = build_model(robot);
    leg = LegGeometry::from_dh_constants(constants);
  }
};

const Biped& biped() {
  static const Biped b;
  return b;
}

const std::vector<std::string> kRightLeg = {"r_hip_yaw",     "r_hip_roll",  "r_hip_pitch",  "r_knee",
                                            "r_ankle_pitch", "r_ankle_yaw", "r_ankle_roll", "r_toe"};

VectorX with_right_leg(const std::array<double, 8>& q_leg) {
  const Model& m = biped().model;
  VectorX q = VectorX::Zero(m.nq());
  for (int i = 0; i < 8; ++i) q[m.q_index(kRightLeg[i])] = q_leg[i];
  return q;
}

Vector2 sagittal(const Vector3& p) { return Vector2(p.x(), p.z()); }

double pose_error(const Transform& a, const Transform& b) {
  return std::max((a.rotation - b.rotation).cwiseAbs().maxCoeff(),
                  (a.translation - b.translation).cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("Closed-form sagittal IK (Eq. 6–14, corrected) inverts the DH model's FK", "[ik]") {
  const Biped& b = biped();
  Data data(b.model);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> hip(-1.2, 0.2), knee(0.05, 2.0), ankle(-0.5, 0.6);
  for (int trial = 0; trial < 200; ++trial) {
    const double q3 = hip(rng), q4 = knee(rng), q5 = ankle(rng);
    const double foot_pitch = q3 + q4 + q5;
    // Toe kept flat: θ8 = φ.
    const VectorX q = with_right_leg({0, 0, q3, q4, q5, 0, 0, foot_pitch});
    forward_kinematics(b.model, data, q);
    auto at = [&](const char* f) { return frame_placement(b.model, data, b.model.frame_index(f)); };
    const Vector2 hip_point = sagittal(at("right_leg_dh2").translation);
    const Vector2 ankle_point = sagittal(at("r_ankle").translation);
    const Vector2 toe_joint = sagittal(at("right_leg_dh7").translation);
    REQUIRE((at("r_toe_sole").rotation - Matrix3::Identity()).norm() < 1e-12);   // the toe is flat
    const SagittalIk s = sagittal_ik_toe(b.leg, hip_point, ankle_point, toe_joint);
    CHECK(s.flags.reachable);
    CHECK(s.flags.message.empty());
    CHECK(std::abs(s.hip_pitch - q3) < 1e-12);
    CHECK(std::abs(s.knee - q4) < 1e-12);
    CHECK(std::abs(s.ankle_pitch - q5) < 1e-12);
    CHECK(std::abs(s.toe - foot_pitch) < 1e-12);
    // Eq. 12 for a flat foot: θ3 + θ4 + θ5 = 0 when φ = 0.
    const SagittalIk flat = sagittal_ik(b.leg, hip_point, ankle_point, 0.0);
    CHECK(std::abs(flat.hip_pitch + flat.knee + flat.ankle_pitch) < 1e-14);
  }
}

TEST_CASE("Closed-form frontal + sagittal IK places a flat sole exactly (yaw zero)", "[ik]") {
  const Biped& b = biped();
  Data data(b.model);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(-0.12, 0.12), uy(-0.10, 0.02), uz(-0.50, -0.36);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3 target(ux(rng), uy(rng), uz(rng));   // ankle relative to the right hip centre
    const LegIk ik = leg_ik_flat_foot(b.leg, target);
    REQUIRE(ik.flags.reachable);
    forward_kinematics(b.model, data, with_right_leg(ik.q));
    const Transform hip = frame_placement(b.model, data, b.model.frame_index("right_leg_dh1"));
    const Transform ankle = frame_placement(b.model, data, b.model.frame_index("r_ankle"));
    const Transform sole = frame_placement(b.model, data, b.model.frame_index("r_sole"));
    CHECK((ankle.translation - hip.translation - target).norm() < 1e-12);
    CHECK((sole.rotation - Matrix3::Identity()).norm() < 1e-12);
    // The frontal closed form (Eq. 19–20) gives the same rolls from the hip's lateral offset and height.
    const FrontalIk f = frontal_ik(-target.y(), -target.z());
    CHECK(std::abs(f.hip_roll - ik.q[1]) < 1e-14);
    CHECK(std::abs(f.ankle_roll - ik.q[6]) < 1e-14);
  }
}

TEST_CASE("Out-of-reach and out-of-range targets are flagged with the nearest finite solution", "[ik]") {
  const Biped& b = biped();
  const Vector2 hip(0.0, 0.0);
  // Too far: the leg stretches toward the target.
  const SagittalIk far = sagittal_ik(b.leg, hip, Vector2(0.3, -0.5), 0.0);
  CHECK_FALSE(far.flags.reachable);
  CHECK_THAT(far.flags.message, Catch::Contains("outside the leg's reach"));
  CHECK(far.knee == 0.0);
  const double direction = std::atan2(0.3, 0.5);   // inclination of the hip → target line (backward positive)
  CHECK(far.hip_pitch == Approx(-direction).margin(1e-14));
  for (double x : {far.hip_pitch, far.knee, far.ankle_pitch, far.toe}) CHECK(std::isfinite(x));
  // Degenerate: ankle on the hip.
  const SagittalIk folded = sagittal_ik(b.leg, hip, hip, 0.0);
  for (double x : {folded.hip_pitch, folded.knee, folded.ankle_pitch, folded.toe}) CHECK(std::isfinite(x));
  // A toe joint at the wrong distance from the ankle.
  const SagittalIk toe = sagittal_ik_toe(b.leg, hip, Vector2(0.0, -0.35), Vector2(0.3, -0.4));
  CHECK_FALSE(toe.flags.reachable);
  CHECK_THAT(toe.flags.message, Catch::Contains("toe joint is"));
  // Non-finite input is an error, not a NaN.
  CHECK_THROWS_AS(sagittal_ik(b.leg, hip, Vector2(NAN, 0.0)), ArgumentError);
  CHECK_THROWS_AS(frontal_ik(0.1, 0.0), ArgumentError);
  // Limits: Table 1 flags a hip roll the right leg cannot make (adduction).
  const LegIk inward = leg_ik_flat_foot(b.leg, Vector3(0.0, 0.05, -0.45));
  IkFlags flags = inward.flags;
  const Model& m = b.model;
  std::vector<double> lo, hi;
  for (const std::string& j : kRightLeg) {
    lo.push_back(m.lower_limit()[m.q_index(j)]);
    hi.push_back(m.upper_limit()[m.q_index(j)]);
  }
  check_limits(inward.q.data(), lo.data(), hi.data(), kRightLeg, flags);
  CHECK(flags.reachable);
  CHECK_FALSE(flags.within_limits);
  CHECK_THAT(flags.message, Catch::Contains("r_hip_roll"));
}

TEST_CASE("Numerical IK: FK(IK(x)) = x to 1e-9 over a grid of reachable sole poses", "[ik]") {
  const Biped& b = biped();
  const Model& m = b.model;
  Data data(m);
  NumericalIk ik(m, "r_sole", kRightLeg);
  // A rest posture with the knee bent, away from the straight-knee singularity.
  const VectorX rest = with_right_leg({0.0, 0.05, -0.3, 0.6, -0.3, 0.0, 0.05, 0.0});
  std::vector<double> lo, hi;
  for (const std::string& j : kRightLeg) {
    lo.push_back(m.lower_limit()[m.q_index(j)]);
    hi.push_back(m.upper_limit()[m.q_index(j)]);
  }
  int solved = 0;
  double worst = 0.0;
  // Within Table 1's ranges a flat sole is reachable only near full extension (the ankle's 30° dorsiflexion limit).
  for (double x : {-0.04, -0.02, 0.0, 0.03, 0.06})
    for (double y : {-0.04, -0.02, -0.005})
      for (double z : {-0.515, -0.525, -0.535})
        for (double yaw : {-0.2, 0.0, 0.3}) {
          // Reachable by construction: the closed form finds a flat-foot solution within Table 1's limits.
          const Vector3 ankle(x, y, z);
          LegIk closed = leg_ik_flat_foot(b.leg, ankle);
          check_limits(closed.q.data(), lo.data(), hi.data(), kRightLeg, closed.flags);
          INFO(closed.flags.message);
          REQUIRE(closed.flags.reachable);
          REQUIRE(closed.flags.within_limits);
          // The yawed target turns the flat sole about the vertical through the ankle (FK of a posture with yaw).
          std::array<double, 8> with_yaw = closed.q;
          with_yaw[5] = yaw;
          forward_kinematics(m, data, with_right_leg(with_yaw));
          const Transform target = frame_placement(m, data, m.frame_index("r_sole"));
          const NumericalIkResult& r = ik.solve(target, rest);
          CHECK(r.converged);
          forward_kinematics(m, data, r.q);
          const double e = pose_error(frame_placement(m, data, m.frame_index("r_sole")), target);
          worst = std::max(worst, e);
          CHECK(e < 1e-9);
          for (int i = 0; i < 8; ++i) {
            const double qi = r.q[m.q_index(kRightLeg[i])];
            CHECK(qi >= lo[i]);
            CHECK(qi <= hi[i]);
          }
          ++solved;
        }
  CHECK(solved == 135);
  CHECK(worst < 1e-9);
}

TEST_CASE("Numerical IK uses the toe joint's redundancy to reach a toe pose a flat foot cannot", "[ik]") {
  const Biped& b = biped();
  const Model& m = b.model;
  Data data(m);
  const VectorX rest = with_right_leg({0.0, 0.05, -0.3, 0.6, -0.3, 0.0, 0.05, 0.0});
  // Toe sole flat, lower than a flat foot can reach: the ankle would be 0.415 m below the hip pitch axis, beyond
  // l4 + l5 = 0.4 m. Lifting the heel about the toe joint raises the ankle (the paper's motivation for the toe).
  const Transform target(Matrix3::Identity(), Vector3(b.leg.foot_forward, -b.leg.hip_lateral, -0.64));
  NumericalIk with_toe(m, "r_toe_sole", kRightLeg);
  const NumericalIkResult& r = with_toe.solve(target, rest);
  INFO(r.message << " q = " << r.q.transpose());
  REQUIRE(r.converged);
  forward_kinematics(m, data, r.q);
  CHECK(pose_error(frame_placement(m, data, m.frame_index("r_toe_sole")), target) < 1e-9);
  const double toe = r.q[m.q_index("r_toe")];
  CHECK(toe > 0.1);                     // heel lifted
  CHECK(toe <= 60.0 * M_PI / 180.0);    // Table 1
  // Without the toe joint the same pose is out of reach: flagged, finite, within limits.
  std::vector<std::string> no_toe(kRightLeg.begin(), kRightLeg.end() - 1);
  NumericalIk without_toe(m, "r_toe_sole", no_toe);
  const NumericalIkResult& f = without_toe.solve(target, rest);
  CHECK_FALSE(f.converged);
  CHECK(f.error > 1e-3);
  CHECK_THAT(f.message, Catch::Contains("not reached"));
  CHECK(f.q.allFinite());
  // Far away: a clear failure, never a NaN; joints stay inside their limits.
  const NumericalIkResult& g = with_toe.solve(Transform(Matrix3::Identity(), Vector3(0.0, -0.075, -1.5)), rest);
  CHECK_FALSE(g.converged);
  CHECK(g.q.allFinite());
  for (int i = 0; i < m.nq(); ++i) {
    CHECK(g.q[i] >= m.lower_limit()[i]);
    CHECK(g.q[i] <= m.upper_limit()[i]);
  }
  CHECK_THROWS_AS(with_toe.solve(Transform(Matrix3::Identity(), Vector3(NAN, 0, 0)), rest), ArgumentError);
  CHECK_THROWS_AS(NumericalIk(m, "no_such_frame", kRightLeg), ModelError);
}

TEST_CASE("Numerical IK: joint weights steer the redundancy, and bad options and geometry are errors", "[ik]") {
  const Biped& b = biped();
  const Model& m = b.model;
  Data data(m);
  const VectorX rest = with_right_leg({0.0, 0.05, -0.3, 0.6, -0.3, 0.0, 0.05, 0.0});
  // A sole turned 0.3 rad about the vertical: hip yaw and ankle yaw share the turn; weighting the hip yaw 100×
  // moves it to the ankle.
  forward_kinematics(m, data, with_right_leg({0.15, 0.05, -0.3, 0.6, -0.3, 0.15, 0.05, 0.0}));
  const Transform target = frame_placement(m, data, m.frame_index("r_sole"));
  NumericalIk ik(m, "r_sole", kRightLeg);
  NumericalIkOptions options;
  const double hip_plain = std::abs(ik.solve(target, rest, options).q[m.q_index("r_hip_yaw")]);
  options.joint_weights = VectorX::Ones(8);
  options.joint_weights[0] = 100.0;
  const NumericalIkResult& r = ik.solve(target, rest, options);
  REQUIRE(r.converged);
  CHECK(std::abs(r.q[m.q_index("r_hip_yaw")]) < 0.2 * hip_plain);
  forward_kinematics(m, data, r.q);
  CHECK(pose_error(frame_placement(m, data, m.frame_index("r_sole")), target) < 1e-9);
  options.joint_weights = VectorX::Ones(3);
  CHECK_THROWS_AS(ik.solve(target, rest, options), ArgumentError);
  options.joint_weights = VectorX::Zero(8);
  CHECK_THROWS_AS(ik.solve(target, rest, options), ArgumentError);
  // Position-only: any orientation, origin placed.
  NumericalIkOptions position;
  position.position_only = true;
  const Transform moved(Matrix3::Identity(), target.translation + Vector3(0.02, -0.01, 0.03));
  const NumericalIkResult& p = ik.solve(moved, rest, position);
  REQUIRE(p.converged);
  forward_kinematics(m, data, p.q);
  CHECK((frame_placement(m, data, m.frame_index("r_sole")).translation - moved.translation).norm() < 1e-9);
  // The closed forms need ankle axes that meet.
  std::map<std::string, double> c = b.constants;
  c["l6"] = 0.01;
  CHECK_THROWS_WITH(LegGeometry::from_dh_constants(c), Catch::Contains("l6 = l9 = 0"));
  c["l6"] = 0.0;
  c.erase("l3");
  CHECK_THROWS_WITH(LegGeometry::from_dh_constants(c), Catch::Contains("'l3'"));
}

TEST_CASE("Leg IK does not allocate once constructed (reachable targets)", "[ik][allocations]") {
  REQUIRE(test::AllocationCounter::available());
  const Biped& b = biped();
  const Model& m = b.model;
  Data data(m);
  const VectorX rest = with_right_leg({0.0, 0.05, -0.3, 0.6, -0.3, 0.0, 0.05, 0.0});
  forward_kinematics(m, data, with_right_leg({0.1, 0.1, -0.4, 0.7, -0.3, 0.05, 0.1, 0.0}));
  const Transform target = frame_placement(m, data, m.frame_index("r_sole"));
  NumericalIk ik(m, "r_sole", kRightLeg);
  const NumericalIkOptions options;
  ik.solve(target, rest, options);   // the result's message buffer and vectors exist after a first call
  test::AllocationCounter::start();
  const NumericalIkResult& r = ik.solve(target, rest, options);
  const long numerical = test::AllocationCounter::stop();
  CHECK(r.converged);
  CHECK(numerical == 0);
  test::AllocationCounter::start();
  const SagittalIk s = sagittal_ik(b.leg, Vector2(0.0, -0.14), Vector2(0.05, -0.5), 0.1);
  const LegIk flat = leg_ik_flat_foot(b.leg, Vector3(0.02, -0.03, -0.5));
  const FrontalIk f = frontal_ik(0.05, 0.5);
  CHECK(test::AllocationCounter::stop() == 0);
  CHECK(s.flags.reachable);
  CHECK(flat.flags.reachable);
  CHECK(f.flags.reachable);
}
