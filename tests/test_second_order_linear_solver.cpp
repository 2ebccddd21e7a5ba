// CVODE's linear solver for second-order systems (src/hybrid/second_order_linear_solver.hpp): on a Newton matrix of
// the block form [I D; A₂₁ A₂₂] with |A₂₁| ≤ 1 it returns SUNDIALS' dense LU solution bit for bit from the half-size
// elimination; on any other matrix it is the dense solver; it allocates nothing in setup and solve.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "../src/hybrid/second_order_linear_solver.hpp"
#include "allocation_counter.hpp"

using namespace heeltoe;

namespace {

// The two solvers on one matrix and right-hand side, each with its own copies (both factor their matrix in place).
struct SolverPair {
  SUNContext context = nullptr;
  int n = 0;
  N_Vector y = nullptr, b = nullptr, x_block = nullptr, x_dense = nullptr;
  SUNMatrix a_block = nullptr, a_dense = nullptr;
  SUNLinearSolver block = nullptr, dense = nullptr;

  explicit SolverPair(int size) : n(size) {
    SUNContext_Create(nullptr, &context);
    y = N_VNew_Serial(n, context);
    b = N_VNew_Serial(n, context);
    x_block = N_VNew_Serial(n, context);
    x_dense = N_VNew_Serial(n, context);
    a_block = SUNDenseMatrix(n, n, context);
    a_dense = SUNDenseMatrix(n, n, context);
    block = detail::make_second_order_linear_solver(y, context);
    dense = SUNLinSol_Dense(y, a_dense, context);
  }
  ~SolverPair() {
    SUNLinSolFree(block);
    SUNLinSolFree(dense);
    SUNMatDestroy(a_block);
    SUNMatDestroy(a_dense);
    for (N_Vector v : {y, b, x_block, x_dense}) N_VDestroy(v);
    SUNContext_Free(&context);
  }
  // A: column-major n × n.
  void set(const std::vector<double>& a, const std::vector<double>& rhs) {
    for (int k = 0; k < n * n; ++k) SUNDenseMatrix_Data(a_block)[k] = SUNDenseMatrix_Data(a_dense)[k] = a[k];
    for (int i = 0; i < n; ++i) N_VGetArrayPointer(b)[i] = rhs[i];
  }
  // Setup and solve with both; returns the setup flags (block, dense).
  std::pair<int, int> solve() {
    const int flag_block = SUNLinSolSetup(block, a_block);
    const int flag_dense = SUNLinSolSetup(dense, a_dense);
    if (flag_block == 0) SUNLinSolSolve(block, a_block, x_block, b, 0.0);
    if (flag_dense == 0) SUNLinSolSolve(dense, a_dense, x_dense, b, 0.0);
    return {flag_block, flag_dense};
  }
  bool same_solution() const {
    for (int i = 0; i < n; ++i)
      if (N_VGetArrayPointer(x_block)[i] != N_VGetArrayPointer(x_dense)[i]) return false;
    return true;
  }
};

// A Newton matrix I − γ J of a second-order system, J = [0 E; J_q J_v] with E ≈ I (a difference quotient's
// diagonal), m = n / 2, column-major; `lower_left_scale` bounds |A₂₁|.
std::vector<double> newton_matrix(int m, double lower_left_scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = 2 * m;
  const double gamma = 1e-3;
  std::vector<double> a(n * n, 0.0);
  auto at = [&](int i, int j) -> double& { return a[j * n + i]; };
  for (int i = 0; i < m; ++i) {
    at(i, i) = 1.0;
    at(i, m + i) = -gamma * (1.0 + 1e-8 * unit(rng));
  }
  for (int j = 0; j < n; ++j)
    for (int i = m; i < n; ++i) at(i, j) = (j < m ? lower_left_scale : 5.0) * unit(rng) + (i == j ? 3.0 : 0.0);
  return a;
}

std::vector<double> random_vector(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = unit(rng);
  return v;
}

}  // namespace

TEST_CASE("the second-order solver gives the dense LU's solution bit for bit on the block form", "[cvode]") {
  std::mt19937 rng(7);
  for (int m : {1, 2, 5, 11}) {
    SolverPair pair(2 * m);
    for (int trial = 0; trial < 20; ++trial) {
      pair.set(newton_matrix(m, 1.0, rng), random_vector(2 * m, rng));
      REQUIRE(pair.solve() == std::pair<int, int>(0, 0));
      CHECK(pair.same_solution());
    }
    CHECK(detail::second_order_block_setups(pair.block) == 20);
    CHECK(detail::second_order_dense_setups(pair.block) == 0);
  }
}

TEST_CASE("the second-order solver hands every other matrix to the dense LU", "[cvode]") {
  std::mt19937 rng(11);
  const int m = 11, n = 2 * m;
  SolverPair pair(n);
  // |A₂₁| above 1: the dense LU pivots into the lower rows.
  std::vector<double> a = newton_matrix(m, 50.0, rng);
  pair.set(a, random_vector(n, rng));
  REQUIRE(pair.solve() == std::pair<int, int>(0, 0));
  CHECK(pair.same_solution());
  // An entry off the diagonal of the top-right block, and one off the identity in the top-left block.
  a = newton_matrix(m, 1.0, rng);
  a[(m + 3) * n + 2] = 1e-300;
  pair.set(a, random_vector(n, rng));
  REQUIRE(pair.solve() == std::pair<int, int>(0, 0));
  CHECK(pair.same_solution());
  a = newton_matrix(m, 1.0, rng);
  a[4 * n + 4] = 1.0 + 1e-16 * 2;
  pair.set(a, random_vector(n, rng));
  REQUIRE(pair.solve() == std::pair<int, int>(0, 0));
  CHECK(pair.same_solution());
  CHECK(detail::second_order_dense_setups(pair.block) == 3);
  CHECK(detail::second_order_block_setups(pair.block) == 0);
  // An odd size (a floating base: nq = nv + 1) never has the block form.
  SolverPair odd(7);
  std::vector<double> identity(49, 0.0);
  for (int i = 0; i < 7; ++i) identity[i * 7 + i] = 2.0;
  odd.set(identity, random_vector(7, rng));
  REQUIRE(odd.solve() == std::pair<int, int>(0, 0));
  CHECK(odd.same_solution());
  CHECK(detail::second_order_dense_setups(odd.block) == 1);
}

TEST_CASE("the second-order solver reports a singular reduced matrix as CVODE's recoverable failure", "[cvode]") {
  // [I D; A₂₁ A₂₂] with A₂₂ = A₂₁ D: the reduced matrix is zero.
  const int m = 3, n = 6;
  std::vector<double> a(n * n, 0.0);
  for (int i = 0; i < m; ++i) {
    a[i * n + i] = 1.0;
    a[(m + i) * n + i] = -0.5;
    a[i * n + m + i] = 0.25;
    a[(m + i) * n + m + i] = 0.25 * -0.5;
  }
  SolverPair pair(n);
  pair.set(a, std::vector<double>(n, 1.0));
  const std::pair<int, int> flags = pair.solve();
  CHECK(flags.first == SUNLS_LUFACT_FAIL);
  CHECK(flags.first == flags.second);
}

TEST_CASE("the second-order solver allocates nothing in setup and solve", "[cvode][allocations]") {
  REQUIRE(test::AllocationCounter::available());
  std::mt19937 rng(3);
  SolverPair pair(22);
  pair.set(newton_matrix(11, 1.0, rng), random_vector(22, rng));
  CHECK(test::allocations_in([&] {
          SUNLinSolSetup(pair.block, pair.a_block);
          SUNLinSolSolve(pair.block, pair.a_block, pair.x_block, pair.b, 0.0);
        }) == 0);
  CHECK(detail::second_order_block_setups(pair.block) == 1);
}
