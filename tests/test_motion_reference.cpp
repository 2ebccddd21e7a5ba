// The sampled whole-body reference (planning/motion_reference.hpp): velocities and accelerations of analytic motions
// of a floating-base robot (the base turning about a fixed axis at a constant rate while it moves, joints along
// quadratics), the interpolation between samples, and bad input named.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/planning/motion_reference.hpp"

using namespace heeltoe;

namespace {

// The base turning at ω about a fixed unit axis (base frame = world at t = 0) and moving at a constant world
// velocity; joint i at c_i t² + d_i t.
VectorX analytic(const Model& model, double t, const Vector3& axis, double rate, const Vector3& velocity) {
  VectorX q = model.neutral_configuration();
  q.head<3>() = velocity * t;
  const Eigen::Quaterniond r(Eigen::AngleAxisd(rate * t, axis));
  q[3] = r.x(), q[4] = r.y(), q[5] = r.z(), q[6] = r.w();
  for (int i = 7; i < model.nq(); ++i) q[i] = 0.3 * std::sin(i) * t * t + 0.1 * i * t;
  return q;
}

}  // namespace

TEST_CASE("motion reference: the base's rates in its own frame and the joints' rates of analytic motions",
          "[planning][motion_reference]") {
  const Model model = load_urdf(HEELTOE_MODELS_DIR "/hernandez_biped/hernandez_biped.urdf", Base::Floating);
  const Vector3 axis = Vector3(0.2, -0.5, 1.0).normalized(), velocity(0.3, -0.1, 0.05);
  const double rate = 0.7, dt = 0.01;
  std::vector<VectorX> samples;
  for (int k = 0; k <= 100; ++k) samples.push_back(analytic(model, k * dt, axis, rate, velocity));
  const MotionReference reference(model, 0.0, dt, samples);
  CHECK(reference.end() == Approx(1.0));
  VectorX q(model.nq()), v(model.nv()), a(model.nv());
  for (double t : {0.2, 0.355, 0.5, 0.8}) {
    reference.evaluate(t, q, v, a);
    // The base: ω = rate · axis in its own frame (the axis is fixed by the turn), the linear velocity R(t)ᵀ v_world
    // (to the interpolation's second order in dt).
    const Eigen::Quaterniond r(Eigen::AngleAxisd(rate * t, axis));
    CHECK((v.head<3>() - rate * axis).norm() < 1e-9);
    CHECK((v.segment<3>(3) - r.conjugate() * velocity).norm() < 1e-4);
    // The joints: velocity 2 c t + d and acceleration 2 c (exact for quadratics at the samples, linear between).
    for (int i = 7; i < model.nq(); ++i) {
      const double c = 0.3 * std::sin(i), d = 0.1 * i;
      CHECK(v[i - 1] == Approx(2.0 * c * t + d).margin(1e-9));
      CHECK(a[i - 1] == Approx(2.0 * c).margin(1e-9));
      CHECK(q[i] == Approx(c * t * t + d * t).margin(0.25 * std::abs(c) * dt * dt + 1e-12));
    }
    CHECK(std::abs(q.segment<4>(3).norm() - 1.0) < 1e-12);
  }
  // Clamped outside the span: the first and last samples.
  reference.evaluate(-1.0, q, v, a);
  CHECK((q - samples.front()).norm() == 0.0);
  reference.evaluate(5.0, q, v, a);
  CHECK((q - samples.back()).norm() < 1e-15);
}

TEST_CASE("motion reference: bad input is named", "[planning][motion_reference]") {
  const Model model = load_urdf(HEELTOE_MODELS_DIR "/hernandez_biped/hernandez_biped.urdf", Base::Floating);
  const VectorX q = model.neutral_configuration();
  CHECK_THROWS_WITH(MotionReference(model, 0.0, 0.0, {q, q}), Catch::Contains("interval"));
  CHECK_THROWS_WITH(MotionReference(model, 0.0, 0.01, {q}), Catch::Contains("at least 2"));
  CHECK_THROWS_WITH(MotionReference(model, 0.0, 0.01, {q, VectorX::Zero(3)}), Catch::Contains("configuration 1"));
  VectorX bad = q;
  bad[9] = std::nan("");
  CHECK_THROWS_WITH(MotionReference(model, 0.0, 0.01, {q, bad}), Catch::Contains("not finite"));
}
