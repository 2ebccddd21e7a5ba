// Spatial contacts (the 3-D rows of contact_set.hpp, their KKT solve and mode choice): a box on an inclined plane
// of any heading, against the closed form of Coulomb friction; the slip direction turning with the slip.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/mode_selection.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "allocation_counter.hpp"

#include "contact_test_models.hpp"

using namespace heeltoe;

namespace {

constexpr double kGravity = 9.81;

Model floating_box() { return test::floating_box(kGravity); }

// The box resting flat on the plane of `ground` with its underside centred at the plane's point under the world
// origin, turned by `yaw` about the plane's normal: q (nq).
VectorX resting_box(const Model& model, const Ground& ground, double yaw) {
  const GroundPlane& plane = ground.plane(0);
  const Matrix3 rotation = plane.basis * Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  const Vector3 bottom = plane.offset * plane.normal();     // on the plane
  VectorX q = model.neutral_configuration();
  q.head<3>() = bottom + rotation * Vector3(0.0, 0.0, 0.1);   // the box's centre, 0.1 m above its underside
  q.segment<4>(3) = Quaternion(rotation).coeffs();
  return q;
}

// World linear acceleration of the box's centre at rest or in pure translation (ω = 0): R v̇ (v = (ω, v) base frame).
Vector3 centre_acceleration(const VectorX& q, const VectorX& ddq) {
  const Quaternion r(q[6], q[3], q[4], q[5]);
  return r.toRotationMatrix() * ddq.segment<3>(3);
}

}  // namespace

TEST_CASE("a box on an incline of any heading: sticks when K > tan θ, else slides down the fall line at "
          "g (sin θ − K cos θ)", "[contact][spatial]") {
  // Meriam and Kraige, Engineering Mechanics: Dynamics, §3/4: a block on an incline of angle θ, friction ratio K.
  const double theta = GENERATE(10.0, 25.0, 40.0) * M_PI / 180.0;
  const double heading = GENERATE(0.0, 0.7, 2.0, -2.6);
  const double ratio = GENERATE(0.5, 0.9, 1.1, 2.0);   // K / tan θ
  const double yaw = 0.4 * heading - 0.3;             // the box turned on the plane, not along the fall line
  const double k = ratio * std::tan(theta);
  INFO("θ = " << theta << ", heading " << heading << ", K = " << k);
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground = Ground::inclined(theta, heading, k);
  const VectorX q = resting_box(model, ground, yaw), v = VectorX::Zero(model.nv()), tau = v;
  ConstrainedDynamics solver(model, set);
  const ModeSelection choice = select_consistent_modes(solver, data, q, v, tau, set.all_off(), {sole}, ground);
  REQUIRE(choice.found);
  const ContactState& state = choice.modes[sole];
  for (int i = 0; i < set.size(); ++i)
    if (i != sole) CHECK_FALSE(choice.modes[i].active());
  const VectorX ddq = solver.solve(data, q, v, tau, choice.modes, ground);
  const ContactForce& f = solver.force(sole);
  const double mass = model.total_mass(), g = kGravity;
  // Down the fall line: gravity's tangential part.
  const Vector3 n = ground.plane(0).normal();
  const Vector3 fall = (Vector3(0.0, 0.0, -1.0) - Vector3(0.0, 0.0, -1.0).dot(n) * n).normalized();
  CHECK(std::abs(fall.z() + std::sin(theta)) < 1e-12);
  CHECK(std::abs(f.normal - mass * g * std::cos(theta)) < 1e-9 * mass * g);
  if (ratio > 1.0) {
    CHECK(state.mode == ContactMode::Sticking);
    CHECK(ddq.cwiseAbs().maxCoeff() < 1e-9);
    CHECK(std::abs(f.tangential - mass * g * std::sin(theta)) < 1e-9 * mass * g);
  } else {
    REQUIRE(state.mode == ContactMode::Sliding);
    CHECK((state.slip - fall).norm() < 1e-9);
    const Vector3 expected = g * (std::sin(theta) - k * std::cos(theta)) * fall;
    CHECK((centre_acceleration(q, ddq) - expected).norm() < 1e-9);
    CHECK(ddq.head<3>().norm() < 1e-9);   // no rotation: the friction at the centre of pressure has no yaw moment
    CHECK(std::abs(f.tangential - k * f.normal) < 1e-9 * mass * g);
    CHECK((f.force - f.force.dot(n) * n + k * f.normal * fall).norm() < 1e-9 * mass * g);
  }
  // The wrench inside its admissible set: the centre of pressure inside the sole, margins positive.
  const Matrix3 rotation = ground.plane(0).basis * Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  const SoleWrenchMargins margins = sole_wrench_margins(set[sole], rotation, f);
  CHECK(margins.lift > 0.0);
  for (int e = 0; e < margins.edges; ++e) CHECK(margins.edge[e] > 0.0);
  CHECK(margins.slip >= -1e-9);
}

TEST_CASE("a box sliding across an incline: friction opposes the slip velocity, not the fall line",
          "[contact][spatial]") {
  // With slip velocity along h (horizontal, across the fall line): a = g sin θ d − K g cos θ h.
  const double theta = 0.3, heading = GENERATE(0.0, 1.1, -2.2), k = 0.4;
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground = Ground::inclined(theta, heading, k);
  const VectorX q = resting_box(model, ground, 0.2);
  const Vector3 n = ground.plane(0).normal();
  const Vector3 fall = (-Vector3::UnitZ() + n.z() * n).normalized(), across = n.cross(fall);
  // Base velocity (ω, v) in the base frame for a world velocity of 0.7 m/s along `across`.
  const Quaternion r(q[6], q[3], q[4], q[5]);
  VectorX v = VectorX::Zero(model.nv());
  v.segment<3>(3) = r.toRotationMatrix().transpose() * (0.7 * across);
  ContactModes modes = set.all_off();
  modes[sole] = ContactState::sliding_along(across);
  ConstrainedDynamics solver(model, set);
  const VectorX ddq = solver.solve(data, q, v, VectorX::Zero(model.nv()), modes, ground);
  const Vector3 expected = kGravity * std::sin(theta) * fall - k * kGravity * std::cos(theta) * across;
  CHECK((centre_acceleration(q, ddq) - expected).norm() < 1e-9);
  // The mode choice at this state keeps sliding along the slip velocity.
  const ModeSelection choice = select_consistent_modes(solver, data, q, v, VectorX::Zero(model.nv()), set.all_off(),
                                                       {sole}, ground);
  REQUIRE(choice.found);
  CHECK(choice.modes[sole].mode == ContactMode::Sliding);
  CHECK((choice.modes[sole].slip - across).norm() < 1e-12);
}

TEST_CASE("a spatial contact's rows: sticking holds the frame, forces balance the equation of motion",
          "[contact][spatial]") {
  // On random states of the floating box with a sticking sole or point: J q̈ + γ = 0 (the contact frame's classical
  // acceleration vanishes), and M q̈ + h = τ + Ĵᵀλ with Ĵᵀλ the frame Jacobian's transpose times the reported wrench.
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const int corner = set[sole].corner_contacts[2];
  ConstrainedDynamics solver(model, set);
  const Ground ground = Ground::inclined(0.2, 0.5, 0.8);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    VectorX q = random_configuration(model, rng), v(model.nv()), tau(model.nv());
    for (int j = 0; j < model.nv(); ++j) v[j] = u(rng), tau[j] = 3.0 * u(rng);
    const int which = trial % 2 ? sole : corner;
    ContactModes modes = set.all_off();
    forward_kinematics(model, data, q);
    modes[which] = ContactState::sticking_at(Vector3::Zero());
    const VectorX ddq = solver.solve(data, q, v, tau, modes, ground);
    // The rows' accelerations vanish.
    CHECK((solver.row_jacobian() * ddq + solver.row_bias()).cwiseAbs().maxCoeff() < 1e-9);
    // The wrench reproduces the contact torque: Jᵀ [τ; f] of the world-aligned frame Jacobian at the contact.
    const ContactForce& f = solver.force(which);
    Matrix6X jac(6, model.nv());
    const Contact& c = set[which];
    if (c.kind == ContactKind::Sole) {
      frame_jacobian_from_kinematics(model, data, c.frame, ReferenceFrame::World, jac);
    } else {
      jac.setZero();
      Matrix3X pj(3, model.nv());
      point_jacobian_from_kinematics(model, data, c.body, c.placement.translation, pj);
      jac.bottomRows<3>() = pj;
    }
    Vector6 wrench;
    wrench << f.torque, f.force;
    CHECK((jac.transpose() * wrench - solver.contact_torque()).cwiseAbs().maxCoeff() <
          1e-9 * (1.0 + wrench.cwiseAbs().maxCoeff()));
    const VectorX residual = rnea(model, data, q, v, ddq) + model.damping().cwiseProduct(v) - tau -
                             solver.contact_torque();
    CHECK(residual.cwiseAbs().maxCoeff() < 1e-9 * (1.0 + tau.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("a spatial KKT solve on a branching tree: both block rows of Eq. 17 hold, sticking and sliding",
          "[contact][spatial]") {
  // The floating 16-joint biped with a sole on each foot (two branches below one base) and a toe point, on an
  // incline: the solve eliminates q̈ on each row's support path. Its result must satisfy both block rows of the
  // bordered system, M q̈ + h + D q̇ = τ + Ĵᵀλ (Ĵᵀλ the reported contact torque) and J q̈ + γ = 0, and its
  // wrenches must give that torque through the feet's frame Jacobians: sticking and sliding soles (Ĵ ≠ J), a sole
  // with a point of the other foot.
  Model model = load_urdf(std::string(HEELTOE_MODELS_DIR) + "/hernandez_biped/hernandez_biped.urdf", Base::Floating);
  model.set_gravity(Vector3(0.0, 0.0, -kGravity));
  Data data(model);
  ContactSet set;
  const int right = set.add_sole_rectangle(model, "right", "r_sole", -0.08, 0.12, -0.05, 0.05);
  const int left = set.add_sole_rectangle(model, "left", "l_sole", -0.08, 0.12, -0.05, 0.05);
  const int toe = set.add_point(model, "toe", "l_toe_sole", ContactSpace::Spatial);
  ConstrainedDynamics solver(model, set);
  const Ground ground = Ground::inclined(0.15, 0.7, 0.6);
  const ContactState stick = ContactState::sticking_at(Vector3::Zero());
  const ContactState slide_1 = ContactState::sliding_along(ground.plane(0).tangent1());
  const ContactState slide_2 = ContactState::sliding_along(ground.plane(0).tangent2());
  std::vector<ContactModes> cases(4, set.all_off());
  cases[0][right] = stick, cases[0][left] = stick;
  cases[1][right] = stick, cases[1][left] = slide_1;
  cases[2][right] = slide_2, cases[2][left] = slide_1;
  cases[3][right] = stick, cases[3][toe] = slide_2;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 16; ++trial) {
    const ContactModes& modes = cases[trial % cases.size()];
    INFO("trial " << trial << ": " << set.describe(modes));
    const VectorX q = random_configuration(model, rng);
    const int nv = model.nv();
    VectorX v(nv), tau(nv);
    for (int j = 0; j < nv; ++j) v[j] = u(rng), tau[j] = 5.0 * u(rng);
    const VectorX ddq = solver.solve(data, q, v, tau, modes, ground);
    REQUIRE(solver.rows() >= 6);
    // The wrenches through the frame (or point) Jacobians at the contacts: Σ Jᵀ [τ; f] = Ĵᵀλ.
    VectorX torque = VectorX::Zero(nv);
    for (int i = 0; i < set.size(); ++i) {
      if (!modes[i].active()) continue;
      const Contact& c = set[i];
      Matrix6X jac = Matrix6X::Zero(6, nv);
      if (c.kind == ContactKind::Sole) {
        frame_jacobian_from_kinematics(model, data, c.frame, ReferenceFrame::World, jac);
      } else {
        Matrix3X pj(3, nv);
        point_jacobian_from_kinematics(model, data, c.body, c.placement.translation, pj);
        jac.bottomRows<3>() = pj;
      }
      Vector6 wrench;
      wrench << solver.force(i).torque, solver.force(i).force;
      torque += jac.transpose() * wrench;
    }
    const double scale = 1.0 + solver.contact_torque().cwiseAbs().maxCoeff() + tau.cwiseAbs().maxCoeff();
    CHECK((torque - solver.contact_torque()).cwiseAbs().maxCoeff() < 1e-9 * scale);
    // Both block rows, with M, h from CRBA and RNEA afresh.
    const VectorX residual = crba(model, data, q) * ddq + rnea(model, data, q, v, VectorX::Zero(nv)) +
                             model.damping().cwiseProduct(v) - tau - solver.contact_torque();
    CHECK(residual.cwiseAbs().maxCoeff() < 1e-9 * scale);
    CHECK((solver.row_jacobian() * ddq + solver.row_bias()).cwiseAbs().maxCoeff() < 1e-9 * (1.0 + ddq.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("a spatial KKT solve does not allocate", "[contact][spatial][allocations]") {
  // Sticking and sliding soles and points on an incline, with drift control: the rows go into the solver's workspaces.
  REQUIRE(test::AllocationCounter::available());
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground = Ground::inclined(0.2, 1.0, 0.5);
  ConstrainedDynamics solver(model, set);
  const VectorX q = resting_box(model, ground, 0.1), v = VectorX::Constant(model.nv(), 0.1), tau = v;
  ContactModes sticking = set.all_off(), sliding = set.all_off(), corner = set.all_off();
  sticking[sole] = ContactState::sticking_at(Vector3::Zero());
  sliding[sole] = ContactState::sliding_along(ground.plane(0).tangent1());
  corner[set[sole].corner_contacts[0]] = ContactState::sticking_at(Vector3::Zero());
  solver.solve(data, q, v, tau, sticking, ground);
  test::AllocationCounter::start();
  for (const ContactModes* modes : {&sticking, &sliding, &corner})
    solver.solve(data, q, v, tau, *modes, ground, DriftControl::critically_damped(5.0));
  CHECK(test::AllocationCounter::stop() == 0);
}

TEST_CASE("a box on one edge pivots about it: α = −m g d / (I_x + m r²)", "[contact][spatial]") {
  // The box tilted by φ about its bottom right edge (y = −0.1, z = −0.1, along x), which rests on flat ground with
  // K = 2, turned by ψ about z: the mode choice holds the edge (a line contact, 5 rows; the two corners together
  // would be redundant) and the box turns about it like a hinge, d the horizontal offset of its centre from the edge.
  const double phi = GENERATE(0.3, 0.9), psi = GENERATE(0.0, 1.2);
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const int edge = set.index("bottom.right");
  const Ground ground(0.0, 2.0);
  const Matrix3 r = Eigen::AngleAxisd(psi, Vector3::UnitZ()).toRotationMatrix() *
                    Eigen::AngleAxisd(phi, Vector3::UnitX()).toRotationMatrix();
  VectorX q = model.neutral_configuration();
  q.head<3>() = -r * Vector3(0.0, -0.1, -0.1);   // the edge's line through the world origin's height 0
  q.segment<4>(3) = Quaternion(r).coeffs();
  const VectorX v = VectorX::Zero(model.nv());
  ConstrainedDynamics solver(model, set);
  const ModeSelection choice = select_consistent_modes(solver, data, q, v, v, set.all_off(), {edge}, ground);
  REQUIRE(choice.found);
  INFO(set.describe(choice.modes));
  CHECK(choice.modes[edge].mode == ContactMode::Sticking);
  CHECK_FALSE(choice.modes[sole].active());
  const VectorX ddq = solver.solve(data, q, v, v, choice.modes, ground);
  const double mass = 2.0, g = 9.81, d = 0.1 * (std::cos(phi) - std::sin(phi));
  const double inertia = 0.013333333333333334 + mass * 0.02;
  const Vector3 expected = -mass * g * d / inertia * (r.col(0));
  CHECK((r * ddq.head<3>() - expected).norm() < 1e-9);
  // The edge's normal force carries the weight less what the pivoting centre sheds; its centre of pressure lies
  // at the box's middle, inside the edge.
  const SoleWrenchMargins m = sole_wrench_margins(set[edge], contact_frame_rotation(set[edge], data.body_placement[set[edge].body], ground),
                                                  solver.force(edge));
  CHECK(m.lift > 0.0);
  CHECK(std::abs(m.edge[0] - m.edge[1]) < 1e-9 * m.lift);
  CHECK(std::abs(m.center_of_pressure.x()) < 1e-9);
}

TEST_CASE("spatial drift: projection puts a perturbed sole back flat at its anchor, J v = 0", "[contact][spatial]") {
  // A box sticking on an incline, anchored, then moved off its constraints (position, tilt, yaw) and given a random
  // velocity: project_to_constraints brings every spatial row's C(q) below 1e-12 and J v to rounding.
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground = Ground::inclined(0.25, -0.8, 0.7);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX rest = resting_box(model, ground, u(rng));
    ContactModes modes = set.all_off();
    modes[sole] = ContactState::sticking_at(Vector3::Zero());
    anchor_sticking_contacts(model, data, set, modes, rest, ground);
    CHECK(constraint_residual(model, data, set, modes, ground, rest, VectorX::Zero(6)).position < 1e-14);
    VectorX step(6), v(6);
    for (int j = 0; j < 6; ++j) step[j] = 0.02 * u(rng), v[j] = u(rng);
    VectorX q = integrate(model, rest, step);
    CHECK(constraint_residual(model, data, set, modes, ground, q, v).position > 1e-3);
    const ConstraintResidual r = project_to_constraints(model, data, set, modes, ground, q, v);
    CHECK(r.position < 1e-12);
    CHECK(r.velocity < 1e-12);
    CHECK((q - rest).cwiseAbs().maxCoeff() < 1e-10);   // six rows fix all six coordinates: back where it was
  }
}

TEST_CASE("a sole's alternatives: its edges and corners (spatial), its heel and toe (sagittal)", "[contact][spatial]") {
  const Model model = floating_box();
  ContactSet set;
  const int point = set.add_point(model, "tip", "bottom", ContactSpace::Spatial);
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const std::vector<int> family = set.with_alternatives(sole);
  // The sole first, then its four edges and four corners, each once.
  REQUIRE(family.size() == 9);
  CHECK(family.front() == sole);
  for (const char* name : {"heel", "right", "toe", "left"})
    CHECK(std::count(family.begin(), family.end(), set.index(std::string("bottom.") + name)) == 1);
  for (int k = 0; k < 4; ++k)
    CHECK(std::count(family.begin(), family.end(), set.index("bottom.corner" + std::to_string(k))) == 1);
  CHECK(set.with_alternatives(point) == std::vector<int>{point});
  // A corner or an edge stands for nothing else.
  CHECK(set.with_alternatives(set.index("bottom.toe")) == std::vector<int>{set.index("bottom.toe")});
  // A sagittal sole: its heel and toe points.
  const Model walker = test::maeba_biped();
  const ContactSet planar = test::maeba_contacts(walker);
  const int flat = planar.index("right_sole");
  CHECK(planar.with_alternatives(flat) ==
        std::vector<int>{flat, planar.index("right_sole.heel"), planar.index("right_sole.toe")});
  CHECK_THROWS_WITH(set.with_alternatives(set.size()), Catch::Contains("contact index 10 is not in the set (10 contacts)"));
}
