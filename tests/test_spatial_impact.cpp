// Spatial impacts (impact.hpp with 3-D contacts): a floating box landing flat or on a corner, on random states.
// Plastic: |J v⁺| < 1e-10 on the kept rows, kinetic energy never rises, the impulses push and lie in the cone; a
// frictionless impact on a corner keeps the angular momentum about the corner and the tangential momentum (its
// impulse is normal and acts at the corner). And the acceleration-level mode choice against an independent solver:
// on frictionless point contacts, its forces equal projected Gauss–Seidel's solution of the same LCP.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/impact.hpp"
#include "heeltoe/contact/mode_selection.hpp"

using namespace heeltoe;

namespace {

Model floating_box() {
  Model m = load_urdf(std::string(HEELTOE_MODELS_DIR) + "/box/box.urdf", Base::Floating);
  m.set_gravity(Vector3(0.0, 0.0, -9.81));
  return m;
}

// A random rotation and a velocity with the box coming down (v = (ω, v) in the base frame).
struct Fall {
  VectorX q, v;
};

// The box placed so that its lowest corner (or, flat, its underside) touches z = 0.
Fall falling_box(const Model& model, std::mt19937& rng, bool flat) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix3 r = Eigen::AngleAxisd(M_PI * u(rng), Vector3::UnitZ()).toRotationMatrix();
  if (!flat) r = Quaternion(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
  double lowest = 1e9;
  for (double x : {-0.25, 0.25})
    for (double y : {-0.1, 0.1}) lowest = std::min(lowest, (r * Vector3(x, y, -0.1)).z());
  Fall f;
  f.q = model.neutral_configuration();
  f.q.head<3>() = Vector3(u(rng), u(rng), -lowest);
  f.q.segment<4>(3) = Quaternion(r).coeffs();
  f.v.resize(6);
  const Vector3 world_velocity(u(rng), u(rng), -1.0 - std::abs(u(rng)));
  f.v.head<3>() = 2.0 * Vector3(u(rng), u(rng), u(rng));
  f.v.tail<3>() = r.transpose() * world_velocity;
  return f;
}

}  // namespace

TEST_CASE("spatial impacts on random states: plastic, energy never rises, impulses admissible", "[contact][spatial][impact]") {
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  ImpactMap impact(model, set);
  std::mt19937 rng(11);
  const double friction = GENERATE(0.0, 0.3, 2.0);
  const Ground ground(0.0, friction);
  int flat_kept = 0, corner_kept = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const bool flat = trial % 2 == 0;
    Fall fall = falling_box(model, rng, flat);
    // Closing: the sole when flat, else every corner at the ground.
    std::vector<int> closing;
    forward_kinematics(model, data, fall.q);
    if (flat) {
      closing.push_back(sole);
    } else {
      for (int k : set[sole].corner_contacts)
        if (point_gap(data, set[k].body, set[k].placement.translation, ground) < 1e-12) closing.push_back(k);
    }
    VectorX v = fall.v;
    const ImpactResult& r = impact.apply(data, fall.q, v, set.all_off(), closing, ground);
    INFO("trial " << trial << ", K = " << friction << ": " << set.describe(r.modes));
    CHECK(r.kinetic_energy_after <= r.kinetic_energy_before * (1.0 + 1e-12));
    CHECK(r.velocity_residual < 1e-10);
    for (int i = 0; i < set.size(); ++i) {
      if (!r.modes[i].active()) continue;
      const ContactImpulse& p = r.impulses[i];
      CHECK(p.normal >= -1e-9);
      const double tangential = Vector2(p.force.x(), p.force.y()).norm();
      CHECK(tangential <= friction * p.normal + 1e-9);
      if (r.modes[i].mode == ContactMode::Sliding && friction > 0.0)
        CHECK(std::abs(tangential - friction * p.normal) < 1e-9 * (1.0 + p.normal));
    }
    // After the jump: no corner at the ground goes into it.
    forward_kinematics(model, data, fall.q, v);
    for (int k : set[sole].corner_contacts) {
      const ContactKinematics kin = contact_kinematics(model, data, set[k], ground);
      if (kin.gap < 1e-12) CHECK(kin.normal_velocity >= -1e-9);
    }
    (flat ? flat_kept : corner_kept) += r.modes[sole].active() || !r.released.empty() ? 1 : 0;
  }
  CHECK(flat_kept > 0);
}

TEST_CASE("a frictionless spatial impact on a corner keeps the angular momentum about the corner",
          "[contact][spatial][impact]") {
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  ImpactMap impact(model, set);
  std::mt19937 rng(5);
  const Ground ground(0.0, 0.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Fall fall = falling_box(model, rng, false);
    forward_kinematics(model, data, fall.q);
    int corner = -1;
    for (int k : set[sole].corner_contacts)
      if (point_gap(data, set[k].body, set[k].placement.translation, ground) < 1e-12) corner = k;
    REQUIRE(corner >= 0);
    const Vector3 p = data.body_placement[set[corner].body].act_point(set[corner].placement.translation);
    const Vector6 before = total_momentum(model, data, fall.q, fall.v);
    VectorX v = fall.v;
    impact.apply(data, fall.q, v, set.all_off(), {corner}, ground);
    const Vector6 after = total_momentum(model, data, fall.q, v);
    // About the corner: L_p = L_O − p × P; the impulse (0, 0, Λ) at p changes neither L_p nor P_x, P_y.
    const Vector3 lp_before = before.head<3>() - p.cross(Vector3(before.tail<3>()));
    const Vector3 lp_after = after.head<3>() - p.cross(Vector3(after.tail<3>()));
    CHECK((lp_after - lp_before).norm() < 1e-12 * (1.0 + lp_before.norm()));
    CHECK(std::abs(after[3] - before[3]) < 1e-12);
    CHECK(std::abs(after[4] - before[4]) < 1e-12);
  }
}

TEST_CASE("the mode choice on frictionless spatial points equals projected Gauss–Seidel on the same LCP",
          "[contact][spatial][complementarity]") {
  // Three corners of a tilted box's underside touching an incline... here: three points of a body at rest on flat
  // ground, pushed by random torques. The LCP A λ + b = g̈ ≥ 0, λ ≥ 0, λᵀg̈ = 0 (A = J M⁻¹ Jᵀ, b = J M⁻¹ f + γ) solved
  // by projected Gauss–Seidel (Moreau; Jean's NSCD) to 1e-14, independently of the enumeration.
  const Model model = floating_box();
  Data data(model);
  ContactSet set;
  const int a = set.add_point(model, "a", model.frame(model.frame_index("bottom")).body, Vector3(-0.25, -0.1, -0.1), ContactSpace::Spatial);
  const int b = set.add_point(model, "b", set[a].body, Vector3(0.25, -0.1, -0.1), ContactSpace::Spatial);
  const int c = set.add_point(model, "c", set[a].body, Vector3(0.0, 0.1, -0.1), ContactSpace::Spatial);
  ConstrainedDynamics solver(model, set);
  const Ground ground(0.0, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorX q = model.neutral_configuration();
  q[2] = 0.1;
  const VectorX v = VectorX::Zero(6);
  for (int trial = 0; trial < 30; ++trial) {
    VectorX tau(6);
    for (int j = 0; j < 6; ++j) tau[j] = 15.0 * u(rng);
    const ModeSelection choice = select_consistent_modes(solver, data, q, v, tau, set.all_off(), {a, b, c}, ground);
    REQUIRE(choice.found);
    // The LCP's data from the all-sliding rows (frictionless: rows = normals).
    ContactModes all = set.all_off();
    for (int i : {a, b, c}) all[i] = ContactState::sliding_along(Vector3::UnitX());
    solver.solve(data, q, v, tau, all, ground);
    const MatrixX j = solver.row_jacobian();
    const MatrixX mass = crba(model, data, q);
    const VectorX free = mass.llt().solve(tau - nonlinear_effects(model, data, q, v));
    const MatrixX op = j * mass.llt().solve(j.transpose());
    const VectorX bias = j * free + solver.row_bias();
    VectorX lambda = VectorX::Zero(3);
    for (int sweep = 0; sweep < 20000; ++sweep)
      for (int r = 0; r < 3; ++r) lambda[r] = std::max(0.0, lambda[r] - (op.row(r).dot(lambda) + bias[r]) / op(r, r));
    solver.solve(data, q, v, tau, choice.modes, ground);
    int r = 0;
    for (int i : {a, b, c}) {
      INFO("trial " << trial << ": " << set.describe(choice.modes));
      CHECK(std::abs(solver.force(i).normal - lambda[r++]) < 1e-9 * (1.0 + lambda.cwiseAbs().maxCoeff()));
    }
  }
}
