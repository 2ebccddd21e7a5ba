// A sampled whole-body motion and its linear interpolation (planning/motion_reference.hpp).
#include "heeltoe/planning/motion_reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// The velocity (nv) that takes q0 to q1 in time h: the joints' difference; a floating base's in its own frame.
VectorX rate_between(bool floating, const VectorX& q0, const VectorX& q1, double h, int nv) {
  VectorX v(nv);
  int qi = 0, vi = 0;
  if (floating) {
    const Eigen::Quaterniond r0(q0[6], q0[3], q0[4], q0[5]), r1(q1[6], q1[3], q1[4], q1[5]);
    const Eigen::AngleAxisd turn(r0.conjugate() * r1);
    v.head<3>() = turn.angle() * turn.axis() / h;
    v.segment<3>(3) = r0.conjugate() * Vector3((q1.head<3>() - q0.head<3>()) / h);
    qi = 7;
    vi = 6;
  }
  v.tail(nv - vi) = (q1.tail(q1.size() - qi) - q0.tail(q0.size() - qi)) / h;
  return v;
}

}  // namespace

MotionReference::MotionReference(const Model& model, double start, double interval,
                                 std::vector<VectorX> configurations)
    : start_(start), interval_(interval), q_(std::move(configurations)) {
  if (!(interval > 0.0) || !std::isfinite(interval) || !std::isfinite(start))
    throw ArgumentError("MotionReference: interval must be positive and finite, start finite");
  if (q_.size() < 2) throw ArgumentError("MotionReference: at least 2 configurations are needed");
  for (std::size_t k = 0; k < q_.size(); ++k)
    if (q_[k].size() != model.nq() || !q_[k].allFinite())
      throw ArgumentError("MotionReference: configuration " + std::to_string(k) + " has size " +
                          std::to_string(q_[k].size()) + " (expected nq = " + std::to_string(model.nq()) +
                          ") or is not finite");
  floating_ = model.njoints() >= 1 && model.joint_type(1) == JointType::Floating;
  const int n = static_cast<int>(q_.size()), nv = model.nv();
  // Velocities: the mean of the two neighbouring intervals' rates (one-sided at the ends); accelerations likewise.
  std::vector<VectorX> rates;
  for (int k = 0; k + 1 < n; ++k) rates.push_back(rate_between(floating_, q_[k], q_[k + 1], interval, nv));
  v_.resize(n);
  v_[0] = rates.front();
  v_[n - 1] = rates.back();
  for (int k = 1; k + 1 < n; ++k) v_[k] = 0.5 * (rates[k - 1] + rates[k]);
  // A floating base's linear velocity in its frame at the sample, R_kᵀ ṗ_k (ṗ_k by the same differences in world axes).
  if (floating_)
    for (int k = 0; k < n; ++k) {
      const int lo = std::max(0, k - 1), hi = std::min(n - 1, k + 1);
      const Eigen::Quaterniond r(q_[k][6], q_[k][3], q_[k][4], q_[k][5]);
      v_[k].segment<3>(3) = r.conjugate() * Vector3((q_[hi].head<3>() - q_[lo].head<3>()) / (interval * (hi - lo)));
    }
  a_.resize(n);
  for (int k = 0; k < n; ++k) {
    const int lo = std::max(0, k - 1), hi = std::min(n - 1, k + 1);
    a_[k] = (v_[hi] - v_[lo]) / (interval * (hi - lo));
  }
}

void MotionReference::evaluate(double t, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v, Eigen::Ref<VectorX> a) const {
  // The interval holding t and the weight of its right end.
  const int n = static_cast<int>(q_.size());
  const double s = std::clamp((t - start_) / interval_, 0.0, static_cast<double>(n - 1));
  const int k = std::min(n - 2, static_cast<int>(std::floor(s)));
  const double w = s - k;
  q = (1.0 - w) * q_[k] + w * q_[k + 1];
  v = (1.0 - w) * v_[k] + w * v_[k + 1];
  a = (1.0 - w) * a_[k] + w * a_[k + 1];
  if (floating_) q.segment<4>(3).normalize();
}

}  // namespace heeltoe
