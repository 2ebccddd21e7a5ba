// The centre of mass from a zero-moment-point reference by preview control of the cart-table model (S. Kajita et
// al., "Biped walking pattern generation by using preview control of zero-moment point", ICRA 2003; the optimal
// preview servo of T. Katayama et al., Int. J. Control 41(3), 1985).
//
// Per horizontal axis, the cart-table (a linear inverted pendulum of constant height z_c) sampled at T with the jerk
// u as input (Kajita Eq. 6–7):
//
//   x_{k+1} = A x_k + B u_k,   x = (c, ċ, c̈),   A = [1 T T²/2; 0 1 T; 0 0 1],   B = (T³/6, T²/2, T)
//   p_k = C x_k,               C = (1, 0, −z_c / g)                                  (the ZMP)
//
// and the control that minimises Σ Q_e (p − p_ref)² + R u² over the future, knowing the reference N steps ahead
// (Kajita Eq. 8–9):
//
//   u_k = −G_i Σ_{i≤k} (p_i − p_ref,i) − G_x x_k − Σ_{j=1..N} G_p(j) p_ref,k+j
//
// The gains come from the discrete algebraic Riccati equation of the system augmented with the error's sum (Katayama
// Eq. 25–30), solved once at construction. step() does not allocate.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace heeltoe {

struct ZmpPreviewParameters {
  double com_height = 0.5;      // z_c (m), > 0
  double gravity = 9.81;        // g (m/s²), > 0
  double time_step = 0.005;     // T (s), > 0
  double preview_time = 1.6;    // N T (s), ≥ T
  double error_weight = 1.0;    // Q_e
  double input_weight = 1e-6;   // R, > 0
};

// One axis of the cart-table: the CoM state and the sum of the ZMP errors so far.
struct CartTableState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();   // (c, ċ, c̈): m, m/s, m/s²
  double error_sum = 0.0;                        // Σ (p_i − p_ref,i) (m)
};

class ZmpPreview {
 public:
  // Throws ArgumentError naming the parameter that is not positive and finite, or SolverError when the Riccati
  // iteration does not converge.
  explicit ZmpPreview(const ZmpPreviewParameters& parameters);

  // One step from k to k + 1: `reference` holds p_ref at k, k + 1, …, k + N (N + 1 values, m). Returns u_k (m/s³).
  double step(CartTableState& state, const double* reference) const;
  // The ZMP C x of a state (m).
  double zmp(const CartTableState& state) const { return output_.dot(state.x); }

  int preview_steps() const { return static_cast<int>(preview_gains_.size()); }   // N
  double integral_gain() const { return integral_gain_; }                         // G_i
  const Eigen::RowVector3d& state_gain() const { return state_gain_; }            // G_x
  const std::vector<double>& preview_gains() const { return preview_gains_; }    // G_p(1 … N)
  double riccati_residual() const { return riccati_residual_; }                  // max |P − DARE(P)|, relative
  const ZmpPreviewParameters& parameters() const { return parameters_; }

 private:
  ZmpPreviewParameters parameters_;
  Eigen::Matrix3d a_;
  Eigen::Vector3d b_;
  Eigen::RowVector3d output_;
  double integral_gain_ = 0.0;
  Eigen::RowVector3d state_gain_ = Eigen::RowVector3d::Zero();
  std::vector<double> preview_gains_;
  double riccati_residual_ = 0.0;
};

// The whole plan for a reference sampled at T from k = 0 (a plan from rest needs the reference constant over the
// first N T: a change within the preview at k = 0 kicks the jerk at once, the ZMP leaving the reference by several
// cm within a few steps) (the last value held beyond its end), from `start`: the CoM
// states and ZMPs at k = 0 … reference.size() − 1.
struct CartTablePlan {
  std::vector<Eigen::Vector3d> com;   // (c, ċ, c̈) per sample
  std::vector<double> zmp;            // C x per sample (m)
};
CartTablePlan plan_cart_table(const ZmpPreview& preview, const std::vector<double>& reference,
                              const CartTableState& start = {});

}  // namespace heeltoe
