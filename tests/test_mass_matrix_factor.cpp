// The sparse factor M = Lᵀ L (RBDA §6.5) against the dense matrix it factors and Eigen's dense LLT, on random
// states of branching trees with every base type and on both papers' robots.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>

#include "allocation_counter.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

// The ancestors of coordinate i by the factor's parents, i itself included.
std::vector<int> ancestors(const std::vector<int>& parent, int i) {
  std::vector<int> out;
  for (int j = i; j >= 0; j = parent[j]) out.push_back(j);
  return out;
}

void check_factor(const Model& model, unsigned seed, int trials) {
  Data data(model);
  MassMatrixFactor factor(model);
  const int n = model.nv();
  const std::vector<int>& parent = factor.parents();
  REQUIRE(static_cast<int>(parent.size()) == n);
  for (int i = 0; i < n; ++i) CHECK(parent[i] < i);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    const VectorX q = random_configuration(model, rng);
    const MatrixX mass = crba(model, data, q);
    // Branch-induced sparsity: M_ij = 0 unless one of i, j is an ancestor of the other (CRBA writes exact zeros).
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) {
        const std::vector<int> up = ancestors(parent, i);
        if (std::find(up.begin(), up.end(), j) == up.end()) CHECK(mass(i, j) == 0.0);
      }
    REQUIRE(factor.compute(mass));
    // Lᵀ L = M, with L's entries off the ancestor pattern taken as zero.
    MatrixX l = MatrixX::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j : ancestors(parent, i)) l(i, j) = factor.factor()(i, j);
    CHECK((l.transpose() * l - mass).cwiseAbs().maxCoeff() <= 1e-12 * mass.cwiseAbs().maxCoeff());
    // Solves agree with Eigen's dense LLT, for a vector and for the columns of a block.
    const Eigen::LLT<MatrixX> dense(mass);
    const VectorX b = test::random_vector(n, rng, 3.0);
    VectorX x = b;
    factor.solve_in_place(x);
    const VectorX expected = dense.solve(b);
    CHECK(test::relative_error(x, expected) <= 1e-10);
    CHECK(test::relative_error(mass * x, b) <= 1e-10);
    MatrixX block = MatrixX::Zero(n, 5);
    for (int c = 0; c < 5; ++c) block.col(c) = test::random_vector(n, rng, 2.0);
    const MatrixX rhs = block;
    auto three = block.leftCols(3);
    factor.solve_in_place(three);
    CHECK(test::relative_error(MatrixX(block.leftCols(3)), MatrixX(dense.solve(rhs.leftCols(3)))) <= 1e-10);
    CHECK(block.rightCols(2) == rhs.rightCols(2));
  }
}

}  // namespace

TEST_CASE("the sparse mass-matrix factor reproduces M and solves as a dense Cholesky factor", "[dynamics]") {
  for (bool aligned : {false, true})
    for (Base base : test::all_bases) {
      INFO(test::base_name(base) << " base, " << (aligned ? "axis-aligned" : "arbitrary") << " joint axes");
      check_factor(aligned ? test::axis_aligned_tree(base) : test::branching_tree(base), 31, 10);
    }
  for (const char* file : {"/maeba_biped/maeba_biped.urdf", "/hernandez_biped/hernandez_biped.urdf"})
    for (Base base : {Base::Planar, Base::Floating}) {
      INFO(file << " on a " << test::base_name(base) << " base");
      check_factor(load_urdf(std::string(HEELTOE_MODELS_DIR) + file, base), 32, 5);
    }
}

TEST_CASE("the sparse mass-matrix factor: parents of the planar and floating bases", "[dynamics]") {
  // Planar: x, z, pitch in a chain; the floating base's six coordinates too; the first joint after the base hangs
  // from the base's last coordinate.
  for (Base base : {Base::Planar, Base::Floating}) {
    const Model model = test::branching_tree(base);
    const MassMatrixFactor factor(model);
    const int nbase = base == Base::Planar ? 3 : 6;
    CHECK(factor.parents()[0] == -1);
    for (int i = 1; i < nbase; ++i) CHECK(factor.parents()[i] == i - 1);
    CHECK(factor.parents()[model.v_index("waist")] == nbase - 1);
    CHECK(factor.parents()[model.v_index("torso")] == model.v_index("waist"));
    CHECK(factor.parents()[model.v_index("hip")] == model.v_index("waist"));
  }
}

TEST_CASE("the sparse mass-matrix factor refuses a matrix that is not positive definite", "[dynamics]") {
  const Model model = test::branching_tree(Base::Fixed);
  Data data(model);
  MassMatrixFactor factor(model);
  std::mt19937 rng(4);
  MatrixX mass = crba(model, data, random_configuration(model, rng));
  VectorX x = VectorX::Ones(model.nv());
  CHECK_THROWS_AS(factor.solve_in_place(x), SolverError);   // nothing factored yet
  REQUIRE(factor.compute(mass));
  CHECK(factor.valid());
  mass(2, 2) = -1.0;
  CHECK_FALSE(factor.compute(mass));
  CHECK_FALSE(factor.valid());
  CHECK_THROWS_AS(factor.solve_in_place(x), SolverError);
  mass(2, 2) = std::nan("");
  CHECK_FALSE(factor.compute(mass));
  CHECK_THROWS_WITH(factor.compute(MatrixX::Identity(3, 3)), Catch::Contains("is 3 x 3, expected"));
  VectorX wrong = VectorX::Ones(model.nv() + 1);
  CHECK_THROWS_WITH(factor.solve_in_place(wrong), Catch::Contains("x has 8 rows, expected 7"));
}

TEST_CASE("the sparse mass-matrix factor does not allocate", "[dynamics][allocations]") {
  REQUIRE(test::AllocationCounter::available());
  const Model model = test::branching_tree(Base::Floating);
  Data data(model);
  MassMatrixFactor factor(model);
  std::mt19937 rng(8);
  const MatrixX mass = crba(model, data, random_configuration(model, rng));
  VectorX x = VectorX::Ones(model.nv());
  MatrixX block = MatrixX::Ones(model.nv(), 4);
  auto cols = block.leftCols(3);
  CHECK(test::allocations_in([&] { factor.compute(mass); }) == 0);
  CHECK(test::allocations_in([&] { factor.solve_in_place(x); }) == 0);
  CHECK(test::allocations_in([&] { factor.solve_in_place(cols); }) == 0);
}

TEST_CASE("invert_with_mass_factor gives M⁻¹ on every tree and base, without allocating", "[dynamics][allocations]") {
  std::mt19937 rng(17);
  for (Base base : test::all_bases) {
    const Model model = test::branching_tree(base);
    Data data(model);
    const VectorX q = random_configuration(model, rng);
    const MatrixX mass = crba(model, data, q);
    const std::vector<int> parent = coordinate_parents(model);
    RowMatrixX factor = RowMatrixX::Zero(model.nv(), model.nv());
    REQUIRE(factor_mass_matrix(parent, mass, factor));
    MatrixX inverse(model.nv(), model.nv());
    CHECK(test::allocations_in([&] { invert_with_mass_factor(parent, factor, inverse); }) == 0);
    // Against Eigen's dense inverse, and M M⁻¹ = I (M of these trees has a condition number below 1e4).
    const MatrixX dense = Eigen::LLT<MatrixX>(mass).solve(MatrixX::Identity(model.nv(), model.nv()));
    INFO(test::base_name(base));
    CHECK((inverse - dense).cwiseAbs().maxCoeff() < 1e-11 * (1.0 + dense.cwiseAbs().maxCoeff()));
    CHECK((mass * inverse - MatrixX::Identity(model.nv(), model.nv())).cwiseAbs().maxCoeff() < 1e-11);
  }
}

TEST_CASE("the factor's half sweeps: L⁻ᵀ then L⁻¹ is M⁻¹, and the sweep on a support path equals the full one",
          "[dynamics][allocations]") {
  // With L from the factor (its ancestor pattern, zeros elsewhere): Lᵀ (L⁻ᵀ x) = x and L (L⁻¹ y) = y against dense
  // triangular products; for x zero outside the support path of a coordinate, the path-only sweep gives the full
  // sweep's result, zero outside the path, without allocating.
  std::mt19937 rng(23);
  for (Base base : test::all_bases) {
    INFO(test::base_name(base) << " base");
    const Model model = test::branching_tree(base);
    Data data(model);
    const int n = model.nv();
    const std::vector<int> parent = coordinate_parents(model);
    RowMatrixX factor = RowMatrixX::Zero(n, n);
    REQUIRE(factor_mass_matrix(parent, crba(model, data, random_configuration(model, rng)), factor));
    MatrixX l = MatrixX::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j : ancestors(parent, i)) l(i, j) = factor(i, j);
    const VectorX x = test::random_vector(n, rng, 2.0);
    VectorX y = x;
    solve_with_factor_transpose(parent, factor, y.data());
    CHECK(test::relative_error(VectorX(l.transpose() * y), x) <= 1e-12);
    VectorX z = y;
    solve_with_factor(parent, factor, z.data());
    CHECK(test::relative_error(VectorX(l * z), y) <= 1e-12);
    VectorX both = x;
    solve_with_mass_factor(parent, factor, both.data());
    CHECK(both == z);
    // Every coordinate's support path: x on the path only.
    for (int last = 0; last < n; ++last) {
      const std::vector<int> path = ancestors(parent, last);
      VectorX on_path = VectorX::Zero(n);
      for (int i : path) on_path[i] = x[i];
      VectorX full = on_path, partial = on_path;
      solve_with_factor_transpose(parent, factor, full.data());
      CHECK(test::allocations_in([&] { solve_with_factor_transpose_on_path(parent, factor, last, partial.data()); }) == 0);
      CHECK(partial == full);
      for (int i = 0; i < n; ++i)
        if (std::find(path.begin(), path.end(), i) == path.end()) CHECK(partial[i] == 0.0);
    }
  }
}
