// CRBA against an independent construction: column i of M is RNEA(q, 0, e_i) − g(q).
#include <catch2/catch.hpp>

#include "test_models.hpp"

using namespace heeltoe;

TEST_CASE("crba equals the mass matrix built column by column from RNEA", "[dynamics]") {
  for (bool aligned : {false, true})
    for (Base base : {Base::Fixed, Base::Planar, Base::Floating}) {
      const Model model = aligned ? test::axis_aligned_tree(base) : test::branching_tree(base);
      Data data(model);
      std::mt19937 rng(21);
      for (int trial = 0; trial < 10; ++trial) {
        const VectorX q = random_configuration(model, rng);
        const VectorX zero = VectorX::Zero(model.nv());
        const VectorX g = gravity(model, data, q);
        MatrixX expected(model.nv(), model.nv());
        for (int i = 0; i < model.nv(); ++i) expected.col(i) = rnea(model, data, q, zero, VectorX::Unit(model.nv(), i)) - g;
        const MatrixX mass = crba(model, data, q);
        CHECK((mass - expected).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
        // Both triangles, exactly symmetric.
        CHECK(mass == mass.transpose());
      }
    }
}

TEST_CASE("RNEA, CRBA and ABA agree on a tree of ±x, ±y, ±z joints", "[dynamics]") {
  for (Base base : {Base::Fixed, Base::Planar, Base::Floating}) {
    const Model model = test::axis_aligned_tree(base);
    Data data(model);
    std::mt19937 rng(12);
    for (int trial = 0; trial < 10; ++trial) {
      const VectorX q = random_configuration(model, rng);
      const VectorX v = test::random_vector(model.nv(), rng, 2.0);
      const VectorX a = test::random_vector(model.nv(), rng, 2.0);
      const VectorX tau = rnea(model, data, q, v, a);
      const MatrixX mass = crba(model, data, q);
      const VectorX h = nonlinear_effects(model, data, q, v);
      CHECK((mass * a + h - tau).norm() <= 1e-10 * (1.0 + tau.norm()));
      CHECK((aba(model, data, q, v, tau) - a).norm() <= 1e-9 * (1.0 + a.norm()));
    }
  }
}

TEST_CASE("crba from the placements already in Data is crba, bit for bit", "[dynamics]") {
  std::mt19937 rng(31);
  for (Base base : {Base::Fixed, Base::Planar, Base::Floating}) {
    const Model model = test::branching_tree(base);
    Data data(model);
    const VectorX q = random_configuration(model, rng);
    const MatrixX full = crba(model, data, q);
    // Placements of another configuration: the call reads what is in Data.
    forward_kinematics(model, data, random_configuration(model, rng));
    CHECK(crba_from_kinematics(model, data) != full);
    forward_kinematics(model, data, q);
    CHECK(crba_from_kinematics(model, data) == full);
  }
}
