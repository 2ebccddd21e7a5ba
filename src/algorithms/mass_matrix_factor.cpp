// M = Lᵀ L with the tree's branch-induced sparsity (RBDA §6.5, Tables 6.3 and 6.4).
#include "heeltoe/algorithms/mass_matrix_factor.hpp"

#include <cmath>
#include <string>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

MassMatrixFactor::MassMatrixFactor(const Model& model) : parent_(model.nv(), -1), factor_(model.nv(), model.nv()) {
  // λ(i): the previous coordinate of the same joint, else the last coordinate of the nearest ancestor joint that
  // has coordinates.
  for (int b = 1; b < model.nbodies(); ++b) {
    const int iv = model.v_index(b), n = model.joint_nv(b);
    if (n == 0) continue;
    int above = -1;
    for (int a = model.parent(b); a > 0; a = model.parent(a))
      if (model.joint_nv(a) > 0) {
        above = model.v_index(a) + model.joint_nv(a) - 1;
        break;
      }
    parent_[iv] = above;
    for (int k = 1; k < n; ++k) parent_[iv + k] = iv + k - 1;
  }
  factor_.setZero();
}

bool MassMatrixFactor::compute(const MatrixX& mass) {
  const int n = static_cast<int>(parent_.size());
  if (mass.rows() != n || mass.cols() != n)
    throw ArgumentError("MassMatrixFactor::compute: mass matrix is " + std::to_string(mass.rows()) + " x " +
                        std::to_string(mass.cols()) + ", expected " + std::to_string(n) + " x " + std::to_string(n));
  valid_ = false;
  // The ancestor entries of M's lower triangle (the only ones read below).
  for (int k = 0; k < n; ++k) {
    factor_(k, k) = mass(k, k);
    for (int i = parent_[k]; i >= 0; i = parent_[i]) factor_(k, i) = mass(k, i);
  }
  // Leaves to root (RBDA Table 6.3): L_kk = √H_kk, L_ki = H_ki / L_kk over the ancestors i of k, then
  // H_ij −= L_ki L_kj over the pairs of ancestors j ≤ i of k.
  for (int k = n - 1; k >= 0; --k) {
    const double pivot = factor_(k, k);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double diagonal = std::sqrt(pivot);
    factor_(k, k) = diagonal;
    for (int i = parent_[k]; i >= 0; i = parent_[i]) factor_(k, i) /= diagonal;
    for (int i = parent_[k]; i >= 0; i = parent_[i]) {
      const double lki = factor_(k, i);
      for (int j = i; j >= 0; j = parent_[j]) factor_(i, j) -= lki * factor_(k, j);
    }
  }
  valid_ = true;
  return true;
}

void MassMatrixFactor::solve_column(double* x) const {
  const int n = static_cast<int>(parent_.size());
  // Lᵀ y = x, leaves to root: y_i = x_i / L_ii, then x_j −= L_ij y_i over the ancestors j of i (Table 6.4).
  for (int i = n - 1; i >= 0; --i) {
    const double yi = x[i] / factor_(i, i);
    x[i] = yi;
    for (int j = parent_[i]; j >= 0; j = parent_[j]) x[j] -= factor_(i, j) * yi;
  }
  // L z = y, root to leaves: z_i = (y_i − Σ_j L_ij z_j) / L_ii over the ancestors j of i.
  for (int i = 0; i < n; ++i) {
    double yi = x[i];
    for (int j = parent_[i]; j >= 0; j = parent_[j]) yi -= factor_(i, j) * x[j];
    x[i] = yi / factor_(i, i);
  }
}

void MassMatrixFactor::solve_in_place(Eigen::Ref<MatrixX> x) const {
  if (x.rows() != static_cast<Eigen::Index>(parent_.size()))
    throw ArgumentError("MassMatrixFactor::solve_in_place: x has " + std::to_string(x.rows()) + " rows, expected " +
                        std::to_string(parent_.size()));
  if (!valid_) throw SolverError("MassMatrixFactor::solve_in_place: no valid factor (compute failed or was not run)");
  for (Eigen::Index c = 0; c < x.cols(); ++c) solve_column(x.col(c).data());
}

}  // namespace heeltoe
