// RNEA, CRBA and ABA agree with each other on random states of branching trees with every base type.
#include <catch2/catch.hpp>

#include "test_models.hpp"

using namespace heeltoe;

namespace {

// On random states: M a + h = RNEA, M symmetric positive definite, ABA inverts RNEA, g = h at rest (also from the
// placements alone, and as the gradient of the potential energy), T = ½ vᵀ M v.
void check_consistency(const Model& model, unsigned seed, int trials) {
  Data data(model);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 2.0);
    const VectorX a = test::random_vector(model.nv(), rng, 2.0);
    const VectorX tau = rnea(model, data, q, v, a);
    const MatrixX mass = crba(model, data, q);
    const VectorX h = nonlinear_effects(model, data, q, v);
    CHECK((mass * a + h - tau).norm() <= 1e-10 * (1.0 + tau.norm()));
    CHECK((mass - mass.transpose()).norm() <= 1e-12 * mass.norm());
    CHECK(Eigen::SelfAdjointEigenSolver<MatrixX>(mass).eigenvalues().minCoeff() > 0.0);
    CHECK((aba(model, data, q, v, tau) - a).norm() <= 1e-9 * (1.0 + a.norm()));
    const VectorX g = gravity(model, data, q);
    const VectorX h0 = nonlinear_effects(model, data, q, VectorX::Zero(model.nv()));
    CHECK((g - h0).norm() <= 1e-12 * (1.0 + g.norm()));
    // h and g from the kinematics already in data are h and g (the same arithmetic, after CRBA and after forward
    // kinematics; g leaves the twists of forward_kinematics(q, v) as they were); g is the gradient of the potential
    // energy along v: dV/dε V(q ⊕ ε v) = g · v (central differences).
    crba(model, data, q);
    CHECK(test::relative_error(nonlinear_effects_from_kinematics(model, data, v), h) <= 1e-14);
    forward_kinematics(model, data, q, v);
    const auto twists = data.body_velocity;
    const VectorX g_placements = gravity_from_kinematics(model, data);
    CHECK(test::relative_error(g_placements, g) <= 1e-14);
    for (int b = 0; b < model.nbodies(); ++b) CHECK(data.body_velocity[b] == twists[b]);
    const double eps = 1e-6;
    const double dv = (potential_energy(model, data, integrate(model, q, v, eps)) -
                       potential_energy(model, data, integrate(model, q, v, -eps))) / (2.0 * eps);
    CHECK(dv == Approx(g_placements.dot(v)).margin(1e-6 * (1.0 + g.norm() * v.norm())));
    CHECK(kinetic_energy(model, data, q, v) == Approx(0.5 * v.dot(mass * v)).epsilon(1e-12));
  }
}

}  // namespace

TEST_CASE("M a + h equals RNEA, and ABA inverts RNEA", "[dynamics]") {
  for (Base base : {Base::Fixed, Base::Planar, Base::Floating}) check_consistency(test::branching_tree(base), 11, 20);
}

TEST_CASE("the two papers' robots pass the same consistency checks", "[dynamics]") {
  struct Case {
    const char* file;
    Base base;
  };
  const Case cases[] = {{"/maeba_biped/maeba_biped.urdf", Base::Planar},
                        {"/maeba_biped/maeba_biped.urdf", Base::Floating},
                        {"/hernandez_biped/hernandez_biped.urdf", Base::Fixed},
                        {"/hernandez_biped/hernandez_biped.urdf", Base::Floating},
                        {"/hernandez_biped/sagittal_4link.urdf", Base::Fixed},
                        {"/hernandez_biped/frontal_2link.urdf", Base::Fixed}};
  for (const Case& c : cases) {
    INFO(c.file << " with base " << static_cast<int>(c.base));
    check_consistency(load_urdf(std::string(HEELTOE_MODELS_DIR) + c.file, c.base), 23, 10);
  }
}
