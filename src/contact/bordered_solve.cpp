// The bordered matrix of one contact mode by its Schur complement (constrained_dynamics.hpp's solution method).
#include "bordered_solve.hpp"

namespace heeltoe::detail {

BorderedSolve::BorderedSolve(const Model& model, int max_rows) : mass_factor_(model) {
  const int rows = std::max(1, max_rows);
  minv_force_jacobian_.setZero(model.nv(), rows);
  inverse_.setZero(model.nv(), model.nv());
  product_.setZero(model.nv(), model.nv());
  reduced_.setZero(rows, std::max(1, model.nv()));
}

bool BorderedSolve::factor(const MatrixX& mass, const MatrixX& jacobian, const MatrixX& force_jacobian, int m,
                           double tolerance) {
  // M = Lᵀ L, Y = M⁻¹ Ĵᵀ, A = J Y and its LU.
  jacobian_ = &jacobian;
  rows_ = m;
  if (!mass_factor_.compute(mass)) return false;
  invert_with_mass_factor(mass_factor_.parents(), mass_factor_.factor(), inverse_);
  if (m == 0) return true;
  auto y = minv_force_jacobian_.leftCols(m);
  y = force_jacobian.topRows(m).transpose();
  apply_inverse(y);
  operator_.resize(m, m);
  operator_.noalias() = jacobian.topRows(m).lazyProduct(y);
  lu_.setThreshold(tolerance);
  lu_.compute(operator_);
  return lu_.rank() == m && lu_.maxPivot() > 0.0;
}

void BorderedSolve::solve(Eigen::Ref<MatrixX> top, Eigen::Ref<MatrixX> bottom) {
  // x = M⁻¹ top + Y y with y = A⁻¹ (bottom − J M⁻¹ top), column by column for y (fixed-capacity vectors).
  const int m = rows_;
  apply_inverse(top);
  if (m == 0) return;
  for (int start = 0; start < top.cols(); start += static_cast<int>(reduced_.cols())) {
    const int k = std::min<int>(static_cast<int>(reduced_.cols()), static_cast<int>(top.cols()) - start);
    auto reduced = reduced_.topLeftCorner(m, k);
    reduced.noalias() = jacobian_->topRows(m) * top.middleCols(start, k);
    reduced = bottom.block(0, start, m, k) - reduced;
    for (int c = 0; c < k; ++c) {
      const ConstrainedDynamics::RowVector column = lu_.solve(ConstrainedDynamics::RowVector(reduced.col(c)));
      bottom.col(start + c).head(m) = column;
    }
  }
  top.noalias() += minv_force_jacobian_.leftCols(m) * bottom.topRows(m);
}

void BorderedSolve::apply_inverse(Eigen::Ref<MatrixX> x) {
  if (x.cols() > product_.cols()) {
    mass_factor_.solve_in_place(x);
    return;
  }
  auto product = product_.leftCols(x.cols());
  product.noalias() = inverse_ * x;
  x = product;
}

}  // namespace heeltoe::detail
