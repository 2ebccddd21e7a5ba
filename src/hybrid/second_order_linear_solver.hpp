// CVODE's linear solver for the Newton matrix of a second-order system, private to simulate_cvode.
//
// CVODE's Newton iteration solves A δ = b with A = I − γ J. For a state x = (q, v) with q̇ = v (a fixed or planar
// base) J = [0 I; J_q J_v], and A has the block form
//     A = [ I    D  ]      D = −γ I (diagonal: CVODE's difference quotient of q̇ = v gives ((v_j + ε) − v_j)/ε,
//         [ A₂₁  A₂₂]      which is not exactly 1, but every entry off the diagonal is exactly 0),
// so δ₁ = b₁ − D δ₂ and (A₂₂ − A₂₁ D) δ₂ = b₂ − A₂₁ b₁: one LU of half the size (an eighth of the work) and two
// triangular solves of half the size per Newton iteration, instead of those of the whole matrix (the block
// elimination of a second-order system, Hairer & Wanner, Solving ODEs II, §IV.8).
//
// The solver checks that form, bit for bit, in every setup, and that no entry of A₂₁ exceeds 1 in magnitude: then
// SUNDIALS' dense LU with partial pivoting (SUNDlsMat_denseGETRF) takes the identity's rows as its first m pivots and
// does exactly the arithmetic above, operation for operation, and so the results are those of the dense solver bit
// for bit (compiled without fused multiply-adds, as SUNDIALS and heeltoe's default build are: this file is compiled
// with -ffp-contract=off). Otherwise (a larger A₂₁, where the dense LU pivots into it; a floating base, whose q̇ is not
// v; any other system) the whole matrix goes to SUNDIALS' dense solver. It needs no flag from the system.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

namespace heeltoe::detail {

// A SUNLinearSolver (direct) for CVODE's dense matrix of size n × n, n = size of `y`; free it with SUNLinSolFree.
SUNLinearSolver make_second_order_linear_solver(N_Vector y, SUNContext context);

// Setups since the solver was made that used the block form, and that factored the whole matrix (for the tests).
long second_order_block_setups(SUNLinearSolver solver);
long second_order_dense_setups(SUNLinearSolver solver);

}  // namespace heeltoe::detail
