// No heap allocation inside the algorithms once Data exists. Counted with test::AllocationCounter
// (allocation_counter.hpp): Eigen allocates with std::malloc, never with operator new, and libstdc++'s operator new
// calls malloc too, so the count is taken at malloc, around one algorithm call at a time.
#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "heeltoe/contact/constrained_dynamics_derivatives.hpp"
#include "heeltoe/contact/impact.hpp"
#include "heeltoe/contact/impact_derivatives.hpp"
#include "contact_test_models.hpp"
#include "test_models.hpp"

using namespace heeltoe;
using test::allocations_in;

TEST_CASE("the allocation counter sees heap allocations inside the library", "[allocations]") {
  // Without a counter the zero counts below would prove nothing.
  REQUIRE(test::AllocationCounter::available());
  // integrate returns a new VectorX (an Eigen allocation in libheeltoe); joint_damping_torque too.
  const Model model = test::branching_tree(Base::Floating);
  const VectorX q = model.neutral_configuration(), v = VectorX::Ones(model.nv());
  CHECK(allocations_in([&] { integrate(model, q, v); }) >= 1);
  CHECK(allocations_in([&] { joint_damping_torque(model, v); }) >= 1);
  // And through operator new.
  CHECK(allocations_in([] { delete new volatile int(3); }) >= 1);
}

TEST_CASE("algorithms do not allocate once Data exists", "[allocations]") {
  REQUIRE(test::AllocationCounter::available());
  // Both trees: arbitrary joint axes, and axes along ±x, ±y, ±z (the algorithms' cheap paths).
  for (bool aligned : {false, true})
  for (Base base : test::all_bases) {
    const Model model = aligned ? test::axis_aligned_tree(base) : test::branching_tree(base);
    Data data(model);
    std::mt19937 rng(91);
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 2.0);
    const VectorX a = test::random_vector(model.nv(), rng, 2.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 2.0);
    Matrix6X frame_jac(6, model.nv());
    Matrix3X point_jac(3, model.nv());
    const int frame = model.frame_index("toe"), body = model.frame(frame).body;
    const Vector3 point(0.1, -0.2, 0.05);
    INFO(test::base_name(base) << " base, " << (aligned ? "axis-aligned" : "arbitrary") << " joint axes");
    CHECK(allocations_in([&] { rnea(model, data, q, v, a); }) == 0);
    CHECK(allocations_in([&] { crba(model, data, q); }) == 0);
    CHECK(allocations_in([&] { aba(model, data, q, v, tau); }) == 0);
    CHECK(allocations_in([&] { rnea_derivatives(model, data, q, v, a); }) == 0);
    CHECK(allocations_in([&] { aba_derivatives(model, data, q, v, tau); }) == 0);
    CHECK(allocations_in([&] { nonlinear_effects(model, data, q, v); }) == 0);
    CHECK(allocations_in([&] { gravity(model, data, q); }) == 0);
    CHECK(allocations_in([&] { gravity_from_kinematics(model, data); }) == 0);
    CHECK(allocations_in([&] { nonlinear_effects_from_kinematics(model, data, v); }) == 0);
    CHECK(allocations_in([&] { forward_kinematics(model, data, q); }) == 0);
    CHECK(allocations_in([&] { forward_kinematics(model, data, q, v); }) == 0);
    CHECK(allocations_in([&] { forward_kinematics(model, data, q, v, a); }) == 0);
    CHECK(allocations_in([&] { update_frame_placements(model, data); }) == 0);
    CHECK(allocations_in([&] { frame_placement(model, data, frame); }) == 0);
    CHECK(allocations_in([&] { frame_velocity(model, data, frame); }) == 0);
    CHECK(allocations_in([&] { frame_acceleration(model, data, frame); }) == 0);
    for (ReferenceFrame reference : {ReferenceFrame::World, ReferenceFrame::Local}) {
      CHECK(allocations_in([&] { frame_jacobian_from_kinematics(model, data, frame, reference, frame_jac); }) == 0);
      CHECK(allocations_in([&] { frame_jacobian(model, data, q, frame, reference); }) == 0);
    }
    CHECK(allocations_in([&] { point_jacobian_from_kinematics(model, data, body, point, point_jac); }) == 0);
    CHECK(allocations_in([&] { point_jacobian(model, data, q, body, point); }) == 0);
    forward_kinematics(model, data, q, v);
    CHECK(allocations_in([&] { point_bias_acceleration(model, data, v, body, point); }) == 0);
    CHECK(allocations_in([&] { frame_bias_acceleration(model, data, v, frame); }) == 0);
    CHECK(allocations_in([&] { center_of_mass(model, data, q); }) == 0);
    CHECK(allocations_in([&] { center_of_mass_velocity(model, data, q, v); }) == 0);
    CHECK(allocations_in([&] { center_of_mass_jacobian(model, data, q); }) == 0);
    CHECK(allocations_in([&] { kinetic_energy(model, data, q, v); }) == 0);
    CHECK(allocations_in([&] { potential_energy(model, data, q); }) == 0);
    CHECK(allocations_in([&] { total_momentum(model, data, q, v); }) == 0);
  }
}

// The 3-D rows' derivatives (a sliding sole and a sliding edge, a sticking spatial point, drift on, an incline).
TEST_CASE("3-D KKT and impact derivatives allocate nothing once built",
          "[allocations][constrained_dynamics_derivatives][spatial]") {
  REQUIRE(test::AllocationCounter::available());
  const Model model = test::branching_tree(Base::Floating);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "foot_sole", "foot", -0.1, 0.2, -0.05, 0.05);
  const int hand = set.add_point(model, "hand", "forearm", ContactSpace::Spatial);
  const int edge = set.index("foot_sole.toe");
  std::mt19937 rng(3);
  const VectorX q = random_configuration(model, rng);
  const VectorX v = test::random_vector(model.nv(), rng), tau = test::random_vector(model.nv(), rng, 3.0);
  const Ground ground = Ground::inclined(0.1, 0.3, 0.5);
  const DriftControl drift = DriftControl::critically_damped(10.0);
  Data data(model);
  ConstrainedDynamicsDerivatives d(model, set);
  ImpactDerivatives impact(model, set);
  for (int member : {sole, edge}) {
    ContactModes modes = set.all_off();
    modes[member] = ContactState::sliding_along(ground.plane_under(Vector3::Zero()).tangent2());
    modes[hand] = ContactState::sticking_at(Vector3::Zero());
    d.compute(data, q, v, tau, modes, ground, drift);
    impact.compute(data, q, v, modes, ground);
    CHECK(allocations_in([&] { d.compute(data, q, v, tau, modes, ground, drift); }) == 0);
    CHECK(allocations_in([&] { impact.compute(data, q, v, modes, ground); }) == 0);
  }
}

// The impact map's trials: each assignment solves Eq. 23/24 and is judged in workspaces sized with the map, so a
// warm apply allocates for its set-up (candidate groups, the result) and its admissible assignments, not per
// assignment tried. The planar biped, its right sole sticking: the left sole lands, then with one and two knees as
// further candidates (each multiplies the assignments by four and adds one group's set-up); the box landing flat.
TEST_CASE("the impact map allocates nothing per assignment tried", "[allocations][impact]") {
  REQUIRE(test::AllocationCounter::available());
  const Model model = test::maeba_biped();
  Data data(model);
  const ContactSet set = test::maeba_contacts(model);
  ImpactMap impact(model, set);
  const Ground ground(0.0, 0.5);
  const VectorX q = test::maeba_standing(model, 0.35);
  std::mt19937 rng(5);
  VectorX v0 = test::random_vector(model.nv(), rng, 1.5);
  v0.head<3>().setZero();
  ContactModes before = set.all_off();
  before[set.index("right_sole")] = ContactState::sticking(0.0);
  std::vector<int> closing{set.index("left_sole")};
  std::vector<int> counts, tried;
  for (const char* extra : {"", "right_knee", "left_knee"}) {
    if (*extra) closing.push_back(set.index(extra));
    VectorX v = v0;
    impact.apply(data, q, v, before, closing, ground);
    v = v0;
    counts.push_back(allocations_in([&] { impact.apply(data, q, v, before, closing, ground); }));
    tried.push_back(impact.result().assignments_tried);
    INFO(closing.size() << " closing: " << counts.back() << " allocations, " << tried.back() << " assignments");
    CHECK(counts.back() < tried.back());
  }
  INFO("allocations " << counts[0] << ", " << counts[1] << ", " << counts[2] << " for " << tried[0] << ", "
                      << tried[1] << ", " << tried[2] << " assignments");
  CHECK(counts[2] - counts[1] < (tried[2] - tried[1]) / 10);
  // The box landing flat: its sole, corners and edges (19 assignments), slip directions resolved in 3-D.
  const Model box = test::floating_box();
  Data box_data(box);
  ContactSet box_set;
  const int sole = box_set.add_sole_rectangle(box, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  ImpactMap box_impact(box, box_set);
  VectorX box_q = box.neutral_configuration();
  box_q[2] = 0.1;
  VectorX box_v0(6);
  box_v0 << 0.3, -0.2, 0.1, 0.5, 0.2, -1.0;
  VectorX box_v = box_v0;
  box_impact.apply(box_data, box_q, box_v, box_set.all_off(), {sole}, ground);
  box_v = box_v0;
  const std::vector<int> landing{sole};
  const int box_count =
      allocations_in([&] { box_impact.apply(box_data, box_q, box_v, box_set.all_off(), landing, ground); });
  // Before the workspaces, 42 946: every solve of the slip directions' searches allocated its rows, its corner
  // motions and its scratch; now the set-up's (about 70, as for the biped).
  INFO("box: " << box_count << " allocations, " << box_impact.result().assignments_tried << " assignments");
  CHECK(box_count < 100);
}
