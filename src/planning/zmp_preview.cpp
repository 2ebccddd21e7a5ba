// Preview control of the ZMP on the cart-table model (planning/zmp_preview.hpp; Kajita et al. 2003, Katayama 1985).
#include "heeltoe/planning/zmp_preview.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw ArgumentError(std::string("ZmpPreview: ") + name + " must be positive and finite (got " +
                        std::to_string(value) + ")");
}

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

}  // namespace

ZmpPreview::ZmpPreview(const ZmpPreviewParameters& p) : parameters_(p) {
  require_positive(p.com_height, "com_height");
  require_positive(p.gravity, "gravity");
  require_positive(p.time_step, "time_step");
  require_positive(p.input_weight, "input_weight");
  if (!(p.error_weight >= 0.0) || !std::isfinite(p.error_weight))
    throw ArgumentError("ZmpPreview: error_weight must be non-negative and finite");
  if (!(p.preview_time >= p.time_step) || !std::isfinite(p.preview_time))
    throw ArgumentError("ZmpPreview: preview_time must be finite and at least time_step");
  const double t = p.time_step;
  // The cart-table sampled at T (Kajita Eq. 6–7).
  a_ << 1.0, t, 0.5 * t * t, 0.0, 1.0, t, 0.0, 0.0, 1.0;
  b_ << t * t * t / 6.0, 0.5 * t * t, t;
  output_ << 1.0, 0.0, -p.com_height / p.gravity;
  // Augmented with the error's sum: X = (Σe, x), Ã = [1 C A; 0 A], B̃ = (C B, B) (Katayama Eq. 25).
  Matrix4 aa = Matrix4::Zero();
  aa(0, 0) = 1.0;
  aa.block<1, 3>(0, 1) = output_ * a_;
  aa.block<3, 3>(1, 1) = a_;
  Vector4 bb;
  bb << output_.dot(b_), b_;
  Matrix4 q = Matrix4::Zero();
  q(0, 0) = p.error_weight;
  const double r = p.input_weight;
  // The Riccati equation P = Q + Ãᵀ P Ã − Ãᵀ P B̃ (R + B̃ᵀ P B̃)⁻¹ B̃ᵀ P Ã by fixed-point iteration from P = Q.
  Matrix4 pp = q;
  double change = 1.0;
  int iterations = 0;
  const auto riccati = [&](const Matrix4& x) {
    const double s = r + bb.dot(x * bb);
    const Eigen::RowVector4d k = (bb.transpose() * x * aa) / s;
    return Matrix4(q + aa.transpose() * x * aa - (aa.transpose() * x * bb) * k);
  };
  for (; iterations < 200000 && change > 1e-14; ++iterations) {
    const Matrix4 next = riccati(pp);
    change = (next - pp).cwiseAbs().maxCoeff() / std::max(1.0, next.cwiseAbs().maxCoeff());
    pp = 0.5 * (next + next.transpose());
  }
  riccati_residual_ = (riccati(pp) - pp).cwiseAbs().maxCoeff() / std::max(1.0, pp.cwiseAbs().maxCoeff());
  if (!(riccati_residual_ < 1e-10))
    throw SolverError("ZmpPreview: the Riccati iteration did not converge (relative residual " +
                      std::to_string(riccati_residual_) + " after " + std::to_string(iterations) + " iterations)");
  // Feedback gains K = (R + B̃ᵀ P B̃)⁻¹ B̃ᵀ P Ã = (G_i, G_x) (Katayama Eq. 28).
  const double s = r + bb.dot(pp * bb);
  const Eigen::RowVector4d k = (bb.transpose() * pp * aa) / s;
  integral_gain_ = k(0);
  state_gain_ = k.tail<3>();
  // Preview gains G_p(1) = −G_i, G_p(j) = (R + B̃ᵀ P B̃)⁻¹ B̃ᵀ X_{j−1}, X_1 = −Ã_cᵀ P Ĩ, X_j = Ã_cᵀ X_{j−1},
  // Ã_c = Ã − B̃ K (Katayama Eq. 29–30).
  const int n = static_cast<int>(std::lround(p.preview_time / t));
  const Matrix4 closed = aa - bb * k;
  Vector4 column = -closed.transpose() * pp * Vector4::UnitX();
  preview_gains_.assign(n, 0.0);
  preview_gains_[0] = -integral_gain_;
  for (int j = 1; j < n; ++j) {
    preview_gains_[j] = bb.dot(column) / s;
    column = closed.transpose() * column;
  }
}

double ZmpPreview::step(CartTableState& state, const double* reference) const {
  // The error's sum includes step k, then the servo law (Kajita Eq. 8) and the plant's step (Eq. 6).
  state.error_sum += zmp(state) - reference[0];
  double u = -integral_gain_ * state.error_sum - state_gain_.dot(state.x);
  for (int j = 1; j <= preview_steps(); ++j) u -= preview_gains_[j - 1] * reference[j];
  state.x = a_ * state.x + b_ * u;
  return u;
}

CartTablePlan plan_cart_table(const ZmpPreview& preview, const std::vector<double>& reference,
                              const CartTableState& start) {
  if (reference.empty()) throw ArgumentError("plan_cart_table: the ZMP reference is empty");
  const int n = preview.preview_steps();
  const int samples = static_cast<int>(reference.size());
  // The reference padded with its last value for the look-ahead of the final samples.
  std::vector<double> padded(reference);
  padded.resize(reference.size() + n + 1, reference.back());
  CartTablePlan plan;
  plan.com.reserve(samples);
  plan.zmp.reserve(samples);
  CartTableState state = start;
  for (int k = 0; k < samples; ++k) {
    plan.com.push_back(state.x);
    plan.zmp.push_back(preview.zmp(state));
    preview.step(state, padded.data() + k);
  }
  return plan;
}

}  // namespace heeltoe
