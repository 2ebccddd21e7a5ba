// The joint-space mass matrix factored with the tree's branch-induced sparsity (RBDA §6.5, Tables 6.3 and 6.4).
//
// M(q) has M_ij = 0 unless coordinate i is an ancestor or a descendant of coordinate j in the tree (the parent of a
// coordinate is the previous coordinate of its joint, or the last coordinate of the parent joint). Factored as
//
//   M = Lᵀ L,   L lower triangular with L_ij ≠ 0 only for j = i or j an ancestor of i,
//
// working from the leaves to the root, there is no fill-in: the factor costs O(Σ_i d_i²) and each solve O(Σ_i d_i)
// for coordinate depths d_i, instead of O(n³) and O(n²) for a dense Cholesky factor, and the loops run over the
// ancestors only. A general LLT on a small dynamic matrix spends most of its time in loop and blocking overhead; this
// one is a handful of scalar loops.
//
// Workspaces are sized at construction; compute and the solves do not allocate.
#pragma once

#include <vector>

#include "heeltoe/model/data.hpp"

namespace heeltoe {

// The factor and the solve on caller-owned storage (Data's mass_factor and coordinate_parent, for the algorithms
// that factor M inside Data): `parent` is coordinate_parents(model), `factor` is nv × nv.
// factor_mass_matrix reads M (nv × nv) on and below its diagonal at the ancestor entries and returns false when a
// pivot is not positive; solve_with_mass_factor replaces x (nv) by M⁻¹ x.
bool factor_mass_matrix(const std::vector<int>& parent, const MatrixX& mass, RowMatrixX& factor);
void solve_with_mass_factor(const std::vector<int>& parent, const RowMatrixX& factor, double* x);
// The two halves of that solve (RBDA Table 6.4; M⁻¹ = L⁻¹ L⁻ᵀ): x ← L⁻ᵀ x (leaves to root), x ← L⁻¹ x (root to
// leaves). solve_with_mass_factor is the one after the other, operation for operation.
void solve_with_factor_transpose(const std::vector<int>& parent, const RowMatrixX& factor, double* x);
void solve_with_factor(const std::vector<int>& parent, const RowMatrixX& factor, double* x);
// x ← L⁻ᵀ x for an x that is zero outside the support path of coordinate `last` (`last` and its ancestors), such as
// the transposed Jacobian row of a point on a body: the leaves-to-root sweep on that path only, O(d²) for its length
// d instead of O(Σ_i d_i). L⁻ᵀ x is zero outside the path too, with the full sweep's values.
void solve_with_factor_transpose_on_path(const std::vector<int>& parent, const RowMatrixX& factor, int last,
                                         double* x);
// X = M⁻¹ B for many right-hand sides at once, given and returned transposed: xt = Bᵀ on entry, Xᵀ on return
// (k × nv, any k). The sweeps of solve_with_mass_factor, each step on a whole contiguous column of xt, so that they
// run over the k right-hand sides in vector instructions.
void solve_transposed_with_mass_factor(const std::vector<int>& parent, const RowMatrixX& factor,
                                       Eigen::Ref<MatrixX> xt);
// M⁻¹ (nv × nv) from the factor: the two sweeps on I, each column only from its own index down (Lᵀ's sweep on e_i
// leaves rows above i zero, and the symmetric half suffices), then mirrored: O(Σ_i d_i (nv − i)) updates, a third
// of solve_transposed_with_mass_factor on I.
void invert_with_mass_factor(const std::vector<int>& parent, const RowMatrixX& factor, MatrixX& inverse);

class MassMatrixFactor {
 public:
  using RowMatrixX = heeltoe::RowMatrixX;

  // The coordinates' parents λ(i) from the model's tree. The model need not outlive the factor.
  explicit MassMatrixFactor(const Model& model);

  // Factors M = Lᵀ L (RBDA Table 6.3). M (nv × nv) is read on and below its diagonal, at the tree's ancestor
  // entries only. Returns false when a pivot is not positive (M is not positive definite); the factor is then
  // unusable until the next successful compute. Throws ArgumentError for a wrong size.
  bool compute(const MatrixX& mass);

  // x ← M⁻¹ x (RBDA Table 6.4: Lᵀ y = x, then L x = y), for each column of x (nv × k; a vector is one column).
  // Throws ArgumentError for a wrong size, SolverError without a valid factor.
  void solve_in_place(Eigen::Ref<MatrixX> x) const;

  // λ(i): the parent coordinate of coordinate i, −1 for a coordinate whose joint hangs from the world (nv).
  const std::vector<int>& parents() const { return parent_; }
  // L on and below the diagonal, at the ancestor entries (nv × nv, row-major); other entries are left as they were.
  const RowMatrixX& factor() const { return factor_; }
  // The factor of the last successful compute holds.
  bool valid() const { return valid_; }

 private:
  std::vector<int> parent_;
  RowMatrixX factor_;
  bool valid_ = false;
};

}  // namespace heeltoe
