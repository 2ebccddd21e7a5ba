// Projection onto the constraint manifold: positions to |C| < 1e-12, velocities to J v = 0, in the kinetic metric.
#include <catch2/catch.hpp>

#include "contact_test_models.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/projection.hpp"
#include "test_models.hpp"

using namespace heeltoe;

TEST_CASE("projection puts a perturbed biped state back on its contacts", "[contact]") {
  const Model model = test::maeba_biped();
  Data data(model);
  const ContactSet set = test::maeba_contacts(model);
  const Ground ground(0.02, 0.5);
  std::mt19937 rng(4);
  const int right = set.index("right_sole"), left_heel = set.index("left_sole.heel");
  for (int trial = 0; trial < 20; ++trial) {
    VectorX q = test::maeba_standing(model, 0.5);
    q += test::random_vector(model.nq(), rng, 0.02);
    VectorX v = test::random_vector(model.nv(), rng, 1.0);
    ContactModes modes = set.all_off();
    modes[right] = ContactState::sticking(0.01);
    modes[left_heel] = ContactState::sliding(trial % 2 ? 1 : -1);
    const ConstraintResidual start = constraint_residual(model, data, set, modes, ground, q, v);
    CHECK(start.position > 1e-4);
    const double t_before = kinetic_energy(model, data, q, v);
    const ConstraintResidual end = project_to_constraints(model, data, set, modes, ground, q, v);
    CHECK(end.position < 1e-12);
    CHECK(end.velocity < 1e-12);
    // Independent check through contact_kinematics.
    forward_kinematics(model, data, q, v);
    const ContactKinematics sole = contact_kinematics(model, data, set[right], ground);
    const ContactKinematics heel = contact_kinematics(model, data, set[left_heel], ground);
    CHECK(std::abs(sole.gap) < 1e-12);
    CHECK(std::abs(sole.pitch) < 1e-12);
    CHECK(std::abs(sole.position.x() - 0.01) < 1e-12);
    CHECK(std::abs(heel.gap) < 1e-12);
    CHECK(std::abs(sole.normal_velocity) < 1e-12);
    CHECK(std::abs(sole.slip_velocity) < 1e-12);
    CHECK(std::abs(sole.pitch_rate) < 1e-12);
    CHECK(std::abs(heel.normal_velocity) < 1e-12);
    // The velocity projection is M-orthogonal: it removes kinetic energy, never adds it.
    CHECK(kinetic_energy(model, data, q, v) <= t_before);
    CHECK(constraint_residual(model, data, set, modes, ground, q, v).position < 1e-12);
  }
}

TEST_CASE("anchoring sticking contacts zeroes their tangential residual", "[contact]") {
  const Model model = test::maeba_biped();
  Data data(model);
  const ContactSet set = test::maeba_contacts(model);
  const Ground ground;
  VectorX q = test::maeba_standing(model);
  q[model.q_index("base_x")] = 0.37;
  ContactModes modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  CHECK(constraint_residual(model, data, set, modes, ground, q, VectorX::Zero(model.nv())).position ==
        Approx(0.37));
  anchor_sticking_contacts(model, data, set, modes, q);
  CHECK(modes[set.index("right_sole")].anchor_x == Approx(0.37));
  CHECK(constraint_residual(model, data, set, modes, ground, q, VectorX::Zero(model.nv())).position < 1e-12);
}

TEST_CASE("projection names redundant contacts", "[contact]") {
  const Model model = test::maeba_biped();
  Data data(model);
  const ContactSet set = test::maeba_contacts(model);
  VectorX q = test::maeba_standing(model);
  VectorX v = VectorX::Zero(model.nv());
  q[model.q_index("base_z")] += 0.01;
  ContactModes modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  modes[set.index("right_sole.toe")] = ContactState::sticking(1.0);
  try {
    project_to_constraints(model, data, set, modes, Ground(), q, v);
    FAIL("no SolverError");
  } catch (const SolverError& e) {
    CHECK(std::string(e.what()).find("right_sole.toe") != std::string::npos);
  }
}

TEST_CASE("the constraint residual from kinematics already in Data is the full call's, bit for bit", "[contact]") {
  const Model model = test::maeba_biped();
  Data data(model);
  const ContactSet set = test::maeba_contacts(model);
  const Ground ground(0.02, 0.5);
  std::mt19937 rng(23);
  ContactModes modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.01);
  modes[set.index("left_sole.heel")] = ContactState::sliding(1);
  const VectorX q = test::maeba_standing(model, 0.5) + test::random_vector(model.nq(), rng, 0.02);
  const VectorX v = test::random_vector(model.nv(), rng, 1.0);
  const ConstraintResidual full = constraint_residual(model, data, set, modes, ground, q, v);
  forward_kinematics(model, data, test::maeba_standing(model, 0.5));
  CHECK(constraint_residual_from_kinematics(model, data, set, modes, ground, v).position != full.position);
  forward_kinematics(model, data, q);
  const ConstraintResidual reused = constraint_residual_from_kinematics(model, data, set, modes, ground, v);
  CHECK(reused.position == full.position);
  CHECK(reused.velocity == full.velocity);
  CHECK_THROWS_WITH(constraint_residual_from_kinematics(model, data, set, modes, ground, VectorX::Zero(2)),
                    Catch::Contains("constraint_residual_from_kinematics: v has size 2"));
}
