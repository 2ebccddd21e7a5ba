// Centre of mass: its Jacobian against finite differences, its velocity against J_com v, and its position against
// the mass-weighted body centres and the total linear momentum.
#include <catch2/catch.hpp>

#include "test_models.hpp"

using namespace heeltoe;
using test::relative_error;

TEST_CASE("centre-of-mass Jacobian matches finite differences and gives the CoM velocity", "[center_of_mass]") {
  constexpr double h = 1e-5;
  for (Base base : test::all_bases) {
    const Model model = test::branching_tree(base);
    Data data(model);
    std::mt19937 rng(41);
    for (int trial = 0; trial < 10; ++trial) {
      INFO(test::base_name(base) << " base, trial " << trial);
      const VectorX q = random_configuration(model, rng);
      const VectorX v = test::random_vector(model.nv(), rng, 2.0);
      const Matrix3X jac = center_of_mass_jacobian(model, data, q);
      Matrix3X fd(3, model.nv());
      for (int i = 0; i < model.nv(); ++i) {
        const Vector3 plus = center_of_mass(model, data, integrate(model, q, VectorX::Unit(model.nv(), i), h));
        const Vector3 minus = center_of_mass(model, data, integrate(model, q, VectorX::Unit(model.nv(), i), -h));
        fd.col(i) = (plus - minus) / (2.0 * h);
      }
      CHECK(relative_error(jac, fd) <= 1e-7);
      const Vector3 com_velocity = center_of_mass_velocity(model, data, q, v);
      CHECK(relative_error(com_velocity, Vector3(jac * v)) <= 1e-13);
      // m ċ is the linear part of the total momentum.
      const Vector6 momentum = total_momentum(model, data, q, v);
      CHECK(relative_error(Vector3(model.total_mass() * com_velocity), Vector3(momentum.tail<3>())) <= 1e-13);
    }
  }
}

TEST_CASE("centre of mass is the mass-weighted mean of the body centres", "[center_of_mass]") {
  for (Base base : test::all_bases) {
    INFO(test::base_name(base) << " base");
    const Model model = test::branching_tree(base);
    Data data(model);
    std::mt19937 rng(42);
    const VectorX q = random_configuration(model, rng);
    const Vector3 com = center_of_mass(model, data, q);
    Vector3 first_moment = Vector3::Zero();
    double mass = 0.0;
    for (int b = 1; b < model.nbodies(); ++b) {
      const Inertia& in = model.body_inertia(b);
      first_moment += in.mass * data.body_placement[b].act_point(in.com);
      mass += in.mass;
    }
    CHECK(mass == Approx(model.total_mass()).epsilon(1e-14));
    CHECK(relative_error(com, Vector3(first_moment / mass)) <= 1e-14);
    // The merged head counts: the model's mass includes every link.
    CHECK(model.total_mass() > 0.0);
  }
}

TEST_CASE("a massless model has no centre of mass", "[center_of_mass]") {
  ModelBuilder b("massless");
  JointSpec j;
  j.name = "hinge";
  b.add_joint(ModelBuilder::world, j, "link", Inertia());
  const Model model = b.build();
  Data data(model);
  CHECK_THROWS_WITH(center_of_mass(model, data, model.neutral_configuration()),
                    Catch::Contains("center_of_mass") && Catch::Contains("no mass"));
}

TEST_CASE("the centre-of-mass velocity from kinematics already in Data is the full call's, bit for bit",
          "[center_of_mass]") {
  std::mt19937 rng(21);
  for (Base base : test::all_bases) {
    INFO(test::base_name(base) << " base");
    const Model model = test::branching_tree(base);
    Data data(model);
    const VectorX q = random_configuration(model, rng), v = test::random_vector(model.nv(), rng, 2.0);
    const Vector3 full = center_of_mass_velocity(model, data, q, v), com = data.com;
    // Kinematics of another state first: the call reads what is in Data.
    forward_kinematics(model, data, random_configuration(model, rng), test::random_vector(model.nv(), rng, 2.0));
    CHECK(center_of_mass_velocity_from_kinematics(model, data) != full);
    forward_kinematics(model, data, q, v);
    CHECK(center_of_mass_velocity_from_kinematics(model, data) == full);
    CHECK(data.com == com);
  }
}
