// A whole-body motion sampled at a constant interval: the reference a tracking controller follows
// (control/contact_tracking.hpp). Configurations q (nq) and, from them, velocities and accelerations (nv) by central
// differences; between samples each is interpolated linearly in time (the quaternion normalised), so the reference
// is continuous in t and reading it does not allocate.
//
// Floating base: q = (position, quaternion x y z w, joints), v = (ω, v) in the base frame (DESIGN.md). The base's
// angular rate per interval is log(R_kᵀ R_k+1) / T (averaged over the two intervals at a sample), its linear velocity
// at sample k is R_kᵀ ṗ_k with ṗ_k the central difference of the positions.
#pragma once

#include <vector>

#include "heeltoe/model/model.hpp"

namespace heeltoe {

class MotionReference {
 public:
  // `configurations` at t = start + k · interval (at least 2, each of size nq). Throws ArgumentError for wrong sizes
  // or a non-positive interval.
  MotionReference(const Model& model, double start, double interval, std::vector<VectorX> configurations);

  // q, v, a at t (clamped into the sampled span). Sizes nq, nv, nv.
  void evaluate(double t, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v, Eigen::Ref<VectorX> a) const;

  double start() const { return start_; }
  double end() const { return start_ + interval_ * (static_cast<double>(q_.size()) - 1.0); }
  double interval() const { return interval_; }
  const std::vector<VectorX>& configurations() const { return q_; }
  const std::vector<VectorX>& velocities() const { return v_; }
  const std::vector<VectorX>& accelerations() const { return a_; }

 private:
  bool floating_ = false;
  double start_ = 0.0, interval_ = 0.0;
  std::vector<VectorX> q_, v_, a_;   // per sample: nq, nv, nv
};

}  // namespace heeltoe
