// Products with transforms whose rotation turns about a coordinate axis (spatial/axis_rotation.hpp) agree with
// Transform's general product, and the placements of the recursions (model/joint_calc.hpp, compose_body_placement)
// agree with it for every joint type and axis, on random states.
#include <catch2/catch.hpp>

#include "heeltoe/model/joint_calc.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

// Largest entry difference relative to max(1, largest entry of `expected`).
template <class A, class B>
double relative_difference(const A& actual, const B& expected) {
  return (actual - expected).cwiseAbs().maxCoeff() / std::max(1.0, expected.cwiseAbs().maxCoeff());
}

// A chain of every joint type and axis, placements with the identity rotation (the fast paths), a rotated placement
// and a general axis (the general path), and a floating base.
Model every_joint_chain() {
  std::mt19937 rng(21);
  ModelBuilder b("every_joint");
  int parent = b.add_floating_base("root_joint", "pelvis", test::random_inertia(rng));
  int n = 0;
  const auto add = [&](JointType type, const Vector3& axis, bool rotated) {
    JointSpec j;
    j.name = "j" + std::to_string(n++);
    j.type = type;
    j.axis = axis;
    j.placement = test::random_transform(rng);
    if (!rotated) j.placement.rotation.setIdentity();
    parent = b.add_joint(parent, j, "link" + std::to_string(n), test::random_inertia(rng));
  };
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      add(JointType::Revolute, sign * Vector3::Unit(k), false);
      add(JointType::Prismatic, sign * Vector3::Unit(k), false);
      add(JointType::Revolute, sign * Vector3::Unit(k), true);
    }
  add(JointType::Revolute, Vector3(0.0, 0.6, 0.8), false);
  add(JointType::Prismatic, Vector3(0.6, 0.0, 0.8), false);
  return b.build();
}

}  // namespace

TEST_CASE("the product with a transform about a coordinate axis equals the general one to 1e-12", "[spatial]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  for (int k = 0; k < 3; ++k)
    for (int trial = 0; trial < 20; ++trial) {
      Transform x = test::random_transform(rng);
      const double theta = angle(rng);
      rotate_about_coordinate_axis(Matrix3::Identity(), k, std::cos(theta), std::sin(theta), x.rotation);
      INFO("axis " << k << ", angle " << theta);
      const Transform parent = test::random_transform(rng);
      Transform product;
      set_product_about_axis(parent, x, k, product);
      const Transform expected = parent * x;
      CHECK(relative_difference(product.rotation, expected.rotation) <= 1e-12);
      CHECK(relative_difference(product.translation, expected.translation) <= 1e-12);
    }
}

TEST_CASE("joint_rotation_axis takes the fast path exactly for identity placements about or along ±e_k", "[model]") {
  const Model model = every_joint_chain();
  CHECK(model.joint_rotation_axis(1) == -1);   // floating base
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < 2; ++s) {
      const int b = 2 + 3 * (2 * k + s);
      CHECK(model.joint_rotation_axis(b) == k);        // revolute about ±e_k, identity placement rotation
      CHECK(model.joint_rotation_axis(b + 1) == 0);    // prismatic: the identity
      CHECK(model.joint_rotation_axis(b + 2) == -1);   // rotated placement
    }
  CHECK(model.joint_rotation_axis(model.nbodies() - 2) == -1);   // revolute about a general axis
  CHECK(model.joint_rotation_axis(model.nbodies() - 1) == 0);    // prismatic along a general axis: no rotation
}

TEST_CASE("the placements of the recursions equal the general product for every joint type and axis",
          "[model][dynamics]") {
  const Model model = every_joint_chain();
  Data data(model);
  std::mt19937 rng(12);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX q = random_configuration(model, rng);
    forward_kinematics(model, data, q);
    for (int b = 1; b < model.nbodies(); ++b) {
      INFO("joint " << model.joint_name(b) << ", trial " << trial);
      const Transform& x = data.joint_transform[b];
      const Transform parent = data.body_placement[model.parent(b)];
      Transform placement;
      compose_body_placement(model, b, parent, x, placement);
      CHECK(relative_difference(placement.rotation, (parent * x).rotation) <= 1e-12);
      CHECK(relative_difference(placement.translation, (parent * x).translation) <= 1e-12);
    }
    // The algorithms on this chain agree with one another: M a + h = RNEA, ABA inverts RNEA.
    const VectorX v = test::random_vector(model.nv(), rng), a = test::random_vector(model.nv(), rng);
    const VectorX tau = rnea(model, data, q, v, a);
    const MatrixX mass = crba(model, data, q);
    const VectorX h = nonlinear_effects(model, data, q, v);
    CHECK(relative_difference(VectorX(mass * a + h), tau) <= 1e-10);
    CHECK(relative_difference(aba(model, data, q, v, tau), a) <= 1e-9);
  }
}
