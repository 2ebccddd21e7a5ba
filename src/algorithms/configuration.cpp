// Configuration space: vector space for 1-DOF joints, SE(3) for a floating base (exponential and logarithm maps).
#include "heeltoe/algorithms/configuration.hpp"

#include <cmath>

namespace heeltoe {

namespace {

// SO(3) exponential of a rotation vector as a unit quaternion (cos(θ/2), sin(θ/2) w/θ): continuous in w, so that
// integrate(q, v·dt) moves the coordinates q continuously with dt (a rotation matrix converted back to a
// quaternion could come out with either sign).
Quaternion exp_quaternion(const Vector3& w) {
  const double t = w.norm();
  if (t < 1e-12) return Quaternion(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  return Quaternion(Eigen::AngleAxisd(t, w / t));
}

// SO(3) logarithm: the rotation vector of R.
Vector3 log3(const Matrix3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// V(ω) of the SE(3) exponential: p = V(ω) v for a unit-time constant twist (ω, v) (Murray–Li–Sastry Eq. 2.36).
Matrix3 se3_left_jacobian(const Vector3& w) {
  const double t = w.norm();
  const Matrix3 k = skew(w);
  if (t < 1e-6) return Matrix3::Identity() + 0.5 * k + k * k / 6.0;
  return Matrix3::Identity() + (1.0 - std::cos(t)) / (t * t) * k + (t - std::sin(t)) / (t * t * t) * k * k;
}

Quaternion base_quaternion(ConstVectorRef q, int iq) {
  return Quaternion(q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]).normalized();
}

void store_quaternion(Eigen::Ref<VectorX> q, int iq, const Quaternion& quat) {
  q[iq + 3] = quat.x();
  q[iq + 4] = quat.y();
  q[iq + 5] = quat.z();
  q[iq + 6] = quat.w();
}

}  // namespace

VectorX integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt) {
  check_vector(q, model.nq(), "q", "integrate");
  check_vector(v, model.nv(), "v", "integrate");
  VectorX out = q;
  for (int b = 1; b < model.nbodies(); ++b) {
    const int iq = model.q_index(b), iv = model.v_index(b);
    if (model.joint_type(b) != JointType::Floating) {
      out[iq] += v[iv] * dt;
      continue;
    }
    // M⁺ = M exp(ξ dt) with the body twist ξ = (ω, v).
    const Vector3 w = v.segment<3>(iv) * dt, lin = v.segment<3>(iv + 3) * dt;
    const Quaternion quat = base_quaternion(q, iq);
    out.segment<3>(iq) = q.segment<3>(iq) + quat.toRotationMatrix() * (se3_left_jacobian(w) * lin);
    store_quaternion(out, iq, (quat * exp_quaternion(w)).normalized());
  }
  return out;
}

VectorX difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1) {
  check_vector(q0, model.nq(), "q0", "difference");
  check_vector(q1, model.nq(), "q1", "difference");
  VectorX v(model.nv());
  for (int b = 1; b < model.nbodies(); ++b) {
    const int iq = model.q_index(b), iv = model.v_index(b);
    if (model.joint_type(b) != JointType::Floating) {
      v[iv] = q1[iq] - q0[iq];
      continue;
    }
    // ξ = log(M0⁻¹ M1).
    const Matrix3 r0 = base_quaternion(q0, iq).toRotationMatrix(), r1 = base_quaternion(q1, iq).toRotationMatrix();
    const Vector3 w = log3(r0.transpose() * r1);
    const Vector3 dp = r0.transpose() * (q1.segment<3>(iq) - q0.segment<3>(iq));
    v.segment<3>(iv) = w;
    v.segment<3>(iv + 3) = se3_left_jacobian(w).inverse() * dp;
  }
  return v;
}

void normalize(const Model& model, Eigen::Ref<VectorX> q) {
  check_vector(q, model.nq(), "q", "normalize");
  for (int b = 1; b < model.nbodies(); ++b) {
    if (model.joint_type(b) != JointType::Floating) continue;
    const int iq = model.q_index(b);
    const double n = q.segment<4>(iq + 3).norm();
    if (n < 1e-12)
      throw ArgumentError("normalize: the quaternion of joint '" + model.joint_name(b) + "' is zero");
    q.segment<4>(iq + 3) /= n;
  }
}

VectorX configuration_rate(const Model& model, ConstVectorRef q, ConstVectorRef v) {
  VectorX qdot(model.nq());
  configuration_rate(model, q, v, qdot);
  return qdot;
}

void configuration_rate(const Model& model, ConstVectorRef q, ConstVectorRef v, Eigen::Ref<VectorX> qdot) {
  check_vector(q, model.nq(), "q", "configuration_rate");
  check_vector(v, model.nv(), "v", "configuration_rate");
  if (qdot.size() != model.nq())
    throw ArgumentError("configuration_rate: qdot has size " + std::to_string(qdot.size()) + ", expected " +
                        std::to_string(model.nq()));
  for (int b = 1; b < model.nbodies(); ++b) {
    const int iq = model.q_index(b), iv = model.v_index(b);
    if (model.joint_type(b) != JointType::Floating) {
      qdot[iq] = v[iv];
      continue;
    }
    // ṗ = R v, q̇uat = ½ quat ⊗ (ω, 0).
    const Quaternion quat(q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]);
    qdot.segment<3>(iq) = quat.normalized().toRotationMatrix() * v.segment<3>(iv + 3);
    const Quaternion w(0.0, v[iv], v[iv + 1], v[iv + 2]);
    const Quaternion rate = quat * w;
    store_quaternion(qdot, iq, Quaternion(0.5 * rate.w(), 0.5 * rate.x(), 0.5 * rate.y(), 0.5 * rate.z()));
  }
}

VectorX random_configuration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  VectorX q(model.nq());
  for (int b = 1; b < model.nbodies(); ++b) {
    const int iq = model.q_index(b);
    if (model.joint_type(b) == JointType::Floating) {
      for (int k = 0; k < 3; ++k) q[iq + k] = unit(rng);
      Eigen::Vector4d quat(normal(rng), normal(rng), normal(rng), normal(rng));
      q.segment<4>(iq + 3) = quat.normalized();
      continue;
    }
    const double span = model.joint_type(b) == JointType::Revolute ? M_PI : 1.0;
    const double lo = std::isfinite(model.lower_limit()[iq]) ? model.lower_limit()[iq] : -span;
    const double hi = std::isfinite(model.upper_limit()[iq]) ? model.upper_limit()[iq] : span;
    q[iq] = lo + 0.5 * (unit(rng) + 1.0) * (hi - lo);
  }
  return q;
}

}  // namespace heeltoe
