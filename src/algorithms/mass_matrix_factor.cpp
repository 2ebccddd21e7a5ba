// M = Lᵀ L with the tree's branch-induced sparsity (RBDA §6.5, Tables 6.3 and 6.4).
#include "heeltoe/algorithms/mass_matrix_factor.hpp"

#include <cmath>
#include <string>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

bool factor_mass_matrix(const std::vector<int>& parent, const MatrixX& mass, RowMatrixX& factor) {
  const int n = static_cast<int>(parent.size());
  // The ancestor entries of M's lower triangle (the only ones read below).
  for (int k = 0; k < n; ++k) {
    factor(k, k) = mass(k, k);
    for (int i = parent[k]; i >= 0; i = parent[i]) factor(k, i) = mass(k, i);
  }
  // Leaves to root (RBDA Table 6.3): L_kk = √H_kk, L_ki = H_ki / L_kk over the ancestors i of k, then
  // H_ij −= L_ki L_kj over the pairs of ancestors j ≤ i of k.
  for (int k = n - 1; k >= 0; --k) {
    const double pivot = factor(k, k);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double diagonal = std::sqrt(pivot);
    factor(k, k) = diagonal;
    for (int i = parent[k]; i >= 0; i = parent[i]) factor(k, i) /= diagonal;
    for (int i = parent[k]; i >= 0; i = parent[i]) {
      const double lki = factor(k, i);
      for (int j = i; j >= 0; j = parent[j]) factor(i, j) -= lki * factor(k, j);
    }
  }
  return true;
}

void solve_with_factor_transpose(const std::vector<int>& parent, const RowMatrixX& factor, double* x) {
  // Lᵀ y = x, leaves to root: y_i = x_i / L_ii, then x_j −= L_ij y_i over the ancestors j of i (Table 6.4).
  const int n = static_cast<int>(parent.size());
  for (int i = n - 1; i >= 0; --i) {
    const double yi = x[i] / factor(i, i);
    x[i] = yi;
    for (int j = parent[i]; j >= 0; j = parent[j]) x[j] -= factor(i, j) * yi;
  }
}

void solve_with_factor(const std::vector<int>& parent, const RowMatrixX& factor, double* x) {
  // L z = y, root to leaves: z_i = (y_i − Σ_j L_ij z_j) / L_ii over the ancestors j of i (Table 6.4).
  const int n = static_cast<int>(parent.size());
  for (int i = 0; i < n; ++i) {
    double yi = x[i];
    for (int j = parent[i]; j >= 0; j = parent[j]) yi -= factor(i, j) * x[j];
    x[i] = yi / factor(i, i);
  }
}

void solve_with_factor_transpose_on_path(const std::vector<int>& parent, const RowMatrixX& factor, int last,
                                         double* x) {
  // The sweep of solve_with_factor_transpose over the path only: off the path x stays zero, so y_i = 0 there and
  // nothing flows from it into its ancestors.
  for (int i = last; i >= 0; i = parent[i]) {
    const double yi = x[i] / factor(i, i);
    x[i] = yi;
    for (int j = parent[i]; j >= 0; j = parent[j]) x[j] -= factor(i, j) * yi;
  }
}

void solve_with_mass_factor(const std::vector<int>& parent, const RowMatrixX& factor, double* x) {
  // M⁻¹ x = L⁻¹ (L⁻ᵀ x).
  solve_with_factor_transpose(parent, factor, x);
  solve_with_factor(parent, factor, x);
}

namespace {

// y ← y − l x over k entries: a plain loop that the compiler vectorises (short columns, no expression overhead).
inline void subtract_scaled(double* y, double l, const double* x, Eigen::Index k) {
  for (Eigen::Index r = 0; r < k; ++r) y[r] -= l * x[r];
}

inline void divide(double* y, double d, Eigen::Index k) {
  for (Eigen::Index r = 0; r < k; ++r) y[r] /= d;
}

}  // namespace

void solve_transposed_with_mass_factor(const std::vector<int>& parent, const RowMatrixX& factor,
                                       Eigen::Ref<MatrixX> xt) {
  const int n = static_cast<int>(parent.size());
  const Eigen::Index k = xt.rows(), stride = xt.outerStride();
  double* const x = xt.data();
  // The sweeps of solve_with_mass_factor with column i of xt (row i of X = M⁻¹ B) in place of x_i.
  for (int i = n - 1; i >= 0; --i) {
    divide(x + i * stride, factor(i, i), k);
    for (int j = parent[i]; j >= 0; j = parent[j]) subtract_scaled(x + j * stride, factor(i, j), x + i * stride, k);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = parent[i]; j >= 0; j = parent[j]) subtract_scaled(x + i * stride, factor(i, j), x + j * stride, k);
    divide(x + i * stride, factor(i, i), k);
  }
}

void invert_with_mass_factor(const std::vector<int>& parent, const RowMatrixX& factor, MatrixX& inverse) {
  const int n = static_cast<int>(parent.size());
  const Eigen::Index stride = inverse.outerStride();
  double* const x = inverse.data();
  inverse.setIdentity();
  // Lᵀ Y = I from the leaves: column i of Y is zero above row i (only descendants, of larger index, feed it).
  for (int i = n - 1; i >= 0; --i) {
    double* const xi = x + i * stride + i;
    divide(xi, factor(i, i), n - i);
    for (int j = parent[i]; j >= 0; j = parent[j]) subtract_scaled(x + j * stride + i, factor(i, j), xi, n - i);
  }
  // L X = Y from the root, rows r ≥ i of each column i only (M⁻¹ is symmetric), then the other triangle.
  for (int i = 0; i < n; ++i) {
    double* const xi = x + i * stride + i;
    for (int j = parent[i]; j >= 0; j = parent[j]) subtract_scaled(xi, factor(i, j), x + j * stride + i, n - i);
    divide(xi, factor(i, i), n - i);
  }
  for (int c = 1; c < n; ++c)
    for (int r = 0; r < c; ++r) inverse(r, c) = inverse(c, r);
}

MassMatrixFactor::MassMatrixFactor(const Model& model)
    : parent_(coordinate_parents(model)), factor_(RowMatrixX::Zero(model.nv(), model.nv())) {}

bool MassMatrixFactor::compute(const MatrixX& mass) {
  const int n = static_cast<int>(parent_.size());
  if (mass.rows() != n || mass.cols() != n)
    throw ArgumentError("MassMatrixFactor::compute: mass matrix is " + std::to_string(mass.rows()) + " x " +
                        std::to_string(mass.cols()) + ", expected " + std::to_string(n) + " x " + std::to_string(n));
  valid_ = factor_mass_matrix(parent_, mass, factor_);
  return valid_;
}

void MassMatrixFactor::solve_in_place(Eigen::Ref<MatrixX> x) const {
  if (x.rows() != static_cast<Eigen::Index>(parent_.size()))
    throw ArgumentError("MassMatrixFactor::solve_in_place: x has " + std::to_string(x.rows()) + " rows, expected " +
                        std::to_string(parent_.size()));
  if (!valid_) throw SolverError("MassMatrixFactor::solve_in_place: no valid factor (compute failed or was not run)");
  for (Eigen::Index c = 0; c < x.cols(); ++c) solve_with_mass_factor(parent_, factor_, x.col(c).data());
}

}  // namespace heeltoe
