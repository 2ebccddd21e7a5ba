// Internal: the bordered matrix [M −Ĵᵀ; J 0] of one contact mode, factored once and applied to many right-hand sides
// (the derivatives of the KKT dynamics and of the impact map). M is eliminated with its tree-sparse factor (RBDA
// §6.5), the m × m Schur operator A = J M⁻¹ Ĵᵀ is factored by full-pivoting LU, as in ConstrainedDynamics::solve.
// The right-hand sides come by the nv columns (3 nv for the KKT derivatives): M⁻¹ is formed once from the factor
// (invert_with_mass_factor) and applied as one dense product per block, instead of the factor's two sweeps per
// column (57 % of the derivatives' time on Talos before; as aba_derivatives does).
// Workspaces are sized at construction; factor and solve do not allocate.
#pragma once

#include "heeltoe/algorithms/mass_matrix_factor.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"

namespace heeltoe::detail {

class BorderedSolve {
 public:
  BorderedSolve(const Model& model, int max_rows);

  // Factors M (nv × nv) and A for the first m rows of J and Ĵ (capacity × nv). Returns false when M is not positive
  // definite or A is singular (pivots below tolerance × the largest).
  bool factor(const MatrixX& mass, const MatrixX& jacobian, const MatrixX& force_jacobian, int m, double tolerance);

  // [x; y] with M x − Ĵᵀ y = top, J x = bottom (first m rows), in place: top ← x (nv × k), bottom's first m rows ← y.
  void solve(Eigen::Ref<MatrixX> top, Eigen::Ref<MatrixX> bottom);

  int rows() const { return rows_; }

 private:
  const MatrixX* jacobian_ = nullptr;
  int rows_ = 0;
  // x ← M⁻¹ x (nv × k): a dense product with M⁻¹ where k ≤ nv, the factor's sweeps otherwise.
  void apply_inverse(Eigen::Ref<MatrixX> x);

  MassMatrixFactor mass_factor_;
  MatrixX inverse_;                            // M⁻¹ (nv × nv)
  MatrixX product_;                            // scratch of apply_inverse (nv × nv)
  MatrixX minv_force_jacobian_;                // Y = M⁻¹ Ĵᵀ (nv × max rows)
  ConstrainedDynamics::RowMatrix operator_;    // A = J Y
  Eigen::FullPivLU<ConstrainedDynamics::RowMatrix> lu_;
  MatrixX reduced_;                            // bottom − J x (max rows × nv columns at most)
};

}  // namespace heeltoe::detail
