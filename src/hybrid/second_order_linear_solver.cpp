// The Newton matrix of a second-order system by block elimination (second_order_linear_solver.hpp).
#include "second_order_linear_solver.hpp"

#include <cmath>
#include <new>
#include <vector>

#include <sundials/sundials_dense.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace heeltoe::detail {

namespace {

// Every workspace, sized once when the solver is made (setup and solve allocate nothing).
struct SecondOrderSolver {
  sunindextype n = 0;                 // size of the whole matrix
  sunindextype m = 0;                 // half of it (0 when n is odd: never the block form)
  bool block = false;                 // the last setup used the block form
  SUNLinearSolver dense = nullptr;    // SUNDIALS' dense LU of the whole matrix, for any other form
  std::vector<double> diagonal;       // D: the diagonal of the top-right block (m)
  std::vector<double> schur;          // A₂₂ − A₂₁ D, then its LU, column-major (m × m)
  std::vector<double*> schur_columns; // column pointers into `schur` (m)
  std::vector<sunindextype> pivots;   // the LU's row interchanges (m)
  std::vector<double> rhs;            // b, copied before the solve overwrites x (n)
  long block_setups = 0, dense_setups = 0;
};

SecondOrderSolver* content(SUNLinearSolver s) { return static_cast<SecondOrderSolver*>(s->content); }

SUNLinearSolver_Type solver_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID solver_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) { return SUNLinSolInitialize(content(s)->dense); }
sunindextype last_flag(SUNLinearSolver s) { return SUNLinSolLastFlag(content(s)->dense); }

// A = [I D; A₂₁ A₂₂] with D diagonal, bit for bit (entries of exact zeros and ones), and no entry of A₂₁ larger
// than 1 in magnitude: then the dense LU's partial pivoting keeps the identity's rows as the first m pivots, and
// its arithmetic is the block elimination's, operation for operation.
bool has_block_form(const SecondOrderSolver& c, SUNMatrix a) {
  const sunindextype m = c.m;
  if (m == 0) return false;
  const double* data = SUNDenseMatrix_Data(a);
  const sunindextype n = c.n;
  for (sunindextype j = 0; j < n; ++j)
    for (sunindextype i = 0; i < m; ++i) {
      const double entry = data[j * n + i];
      if (j < m ? entry != (i == j ? 1.0 : 0.0) : (i != j - m && entry != 0.0)) return false;
    }
  for (sunindextype j = 0; j < m; ++j)
    for (sunindextype i = m; i < n; ++i)
      if (!(std::abs(data[j * n + i]) <= 1.0)) return false;
  return true;
}

int setup(SUNLinearSolver s, SUNMatrix a) {
  SecondOrderSolver& c = *content(s);
  c.block = has_block_form(c, a);
  if (!c.block) {
    ++c.dense_setups;
    return SUNLinSolSetup(c.dense, a);
  }
  ++c.block_setups;
  // S = A₂₂ − A₂₁ D column by column (column j of A₂₁ D is d_j times column j of A₂₁), then its LU.
  const sunindextype n = c.n, m = c.m;
  const double* data = SUNDenseMatrix_Data(a);
  for (sunindextype j = 0; j < m; ++j) {
    const double d = data[(m + j) * n + j];
    c.diagonal[j] = d;
    const double* lower_left = data + j * n + m;
    const double* lower_right = data + (m + j) * n + m;
    double* column = c.schur_columns[j];
    for (sunindextype i = 0; i < m; ++i) column[i] = lower_right[i] - lower_left[i] * d;
  }
  // SUNDIALS' own partial-pivoting LU (the dense solver's), on the half-size matrix; a zero pivot is recoverable.
  const sunindextype zero_pivot = SUNDlsMat_denseGETRF(c.schur_columns.data(), m, m, c.pivots.data());
  return zero_pivot > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

int solve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, realtype tol) {
  SecondOrderSolver& c = *content(s);
  if (!c.block) return SUNLinSolSolve(c.dense, a, x, b, tol);
  // δ₂ = S⁻¹ (b₂ − A₂₁ b₁), δ₁ = b₁ − D δ₂.
  const sunindextype n = c.n, m = c.m;
  const double* data = SUNDenseMatrix_Data(a);
  const double* bb = N_VGetArrayPointer(b);
  for (sunindextype i = 0; i < n; ++i) c.rhs[i] = bb[i];
  double* xx = N_VGetArrayPointer(x);
  double* lower = xx + m;
  for (sunindextype i = 0; i < m; ++i) lower[i] = c.rhs[m + i];
  for (sunindextype j = 0; j < m; ++j) {
    const double b1 = c.rhs[j];
    const double* lower_left = data + j * n + m;
    for (sunindextype i = 0; i < m; ++i) lower[i] -= lower_left[i] * b1;
  }
  SUNDlsMat_denseGETRS(c.schur_columns.data(), m, c.pivots.data(), lower);
  for (sunindextype i = 0; i < m; ++i) xx[i] = c.rhs[i] - c.diagonal[i] * lower[i];
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  SecondOrderSolver* c = content(s);
  if (c) {
    if (c->dense) SUNLinSolFree(c->dense);
    delete c;
  }
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_second_order_linear_solver(N_Vector y, SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->ops->gettype = solver_type;
  s->ops->getid = solver_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = free_solver;
  auto* c = new (std::nothrow) SecondOrderSolver;
  s->content = c;
  if (!c) {
    free_solver(s);
    return nullptr;
  }
  // The dense fallback owns a matrix of the same shape as CVODE's (its setup factors CVODE's matrix in place).
  const sunindextype n = N_VGetLength(y);
  c->n = n;
  c->m = n % 2 == 0 ? n / 2 : 0;
  c->diagonal.assign(c->m, 0.0);
  c->schur.assign(c->m * c->m, 0.0);
  c->schur_columns.resize(c->m);
  for (sunindextype j = 0; j < c->m; ++j) c->schur_columns[j] = c->schur.data() + j * c->m;
  c->pivots.assign(c->m, 0);
  c->rhs.assign(n, 0.0);
  SUNMatrix shape = SUNDenseMatrix(n, n, context);
  c->dense = shape ? SUNLinSol_Dense(y, shape, context) : nullptr;
  if (shape) SUNMatDestroy(shape);
  if (!c->dense) {
    free_solver(s);
    return nullptr;
  }
  return s;
}

long second_order_block_setups(SUNLinearSolver solver) { return content(solver)->block_setups; }
long second_order_dense_setups(SUNLinearSolver solver) { return content(solver)->dense_setups; }

}  // namespace heeltoe::detail
