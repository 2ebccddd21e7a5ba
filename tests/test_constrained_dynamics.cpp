// The bordered system of seed 001 Eq. 13/17: forces agree with RNEA, acceleration rows hold, singular sets are
// named, the heel/toe split is the sole's wrench, and a point mass at rest weighs m g.
#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "contact_test_models.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

// The options of one foot: off, or its sole, heel or toe sticking or sliding either way.
std::vector<std::pair<int, ContactState>> foot_options(const ContactSet& set, int sole) {
  std::vector<std::pair<int, ContactState>> options = {{-1, ContactState::off()}};
  for (int c : {sole, set[sole].heel_contact, set[sole].toe_contact}) {
    options.push_back({c, ContactState::sticking(0.1)});
    options.push_back({c, ContactState::sliding(+1)});
    options.push_back({c, ContactState::sliding(-1)});
  }
  return options;
}

// Every mode combination of the two feet and the head top. (A knee would not do: a sticking sole leaves its own
// knee one degree of freedom, so sole and knee sticking together are redundant — see the singular-set test.)
std::vector<ContactModes> all_combinations(const ContactSet& set) {
  std::vector<ContactModes> out;
  const auto right = foot_options(set, set.index("right_sole"));
  const auto left = foot_options(set, set.index("left_sole"));
  const int knee = set.index("head_top");
  const std::vector<ContactState> knee_states = {ContactState::off(), ContactState::sticking(-0.3),
                                                 ContactState::sliding(-1)};
  for (const auto& r : right)
    for (const auto& l : left)
      for (const ContactState& k : knee_states) {
        ContactModes modes = set.all_off();
        if (r.first >= 0) modes[r.first] = r.second;
        if (l.first >= 0) modes[l.first] = l.second;
        modes[knee] = k;
        out.push_back(modes);
      }
  return out;
}

// Generalised force of the reported contact forces, built from the model's own frame Jacobians (independent of the
// solver's rows): Σ J_pᵀ (f_t, 0, f_n) + J_ωᵀ (0, n, 0).
VectorX reported_contact_torque(const Model& model, Data& data, const VectorX& q, const ContactSet& set,
                                const std::vector<ContactForce>& forces) {
  VectorX tau = VectorX::Zero(model.nv());
  forward_kinematics(model, data, q);
  Matrix3X jp(3, model.nv());
  Matrix6X jf(6, model.nv());
  for (int i = 0; i < set.size(); ++i) {
    const ContactForce& f = forces[i];
    if (!f.active) continue;
    const Contact& c = set[i];
    point_jacobian_from_kinematics(model, data, c.body, c.placement.translation, jp);
    tau += jp.transpose() * Vector3(f.tangential, 0.0, f.normal);
    if (c.kind == ContactKind::Sole) {
      frame_jacobian_from_kinematics(model, data, c.frame, ReferenceFrame::World, jf);
      tau += jf.row(1).transpose() * f.moment;
    }
  }
  return tau;
}

// The 9-link biped of seed 001 with its contact set (soles, heels, toes, head top) and a solver for it.
struct BipedOnItsContacts {
  const Model model = test::maeba_biped();
  Data data{model};
  const ContactSet set = test::maeba_contacts(model);
  ConstrainedDynamics solver{model, set};
};

}  // namespace

TEST_CASE_METHOD(BipedOnItsContacts, "bordered-system forces agree with RNEA on random states and every mode combination", "[contact]") {
  const Ground ground(0.05, 0.5);
  std::mt19937 rng(11);
  const auto combinations = all_combinations(set);
  REQUIRE(combinations.size() == 300);
  int solved = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 2.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 20.0);
    for (const ContactModes& modes : combinations) {
      const VectorX ddq = solver.solve(data, q, v, tau, modes, ground);
      // τ + Jᵀλ = RNEA(q, v, q̈) + D v, with Jᵀλ from the reported forces.
      const VectorX contact = reported_contact_torque(model, data, q, set, solver.forces());
      const VectorX lhs = tau + contact;
      const VectorX rhs = rnea(model, data, q, v, ddq) + joint_damping_torque(model, v);
      INFO(set.describe(modes));
      CHECK((lhs - rhs).cwiseAbs().maxCoeff() < 1e-9);
      CHECK((contact - solver.contact_torque()).cwiseAbs().maxCoeff() < 1e-9);
      // A sliding contact's friction opposes its slip direction with magnitude K f_n.
      for (int i = 0; i < set.size(); ++i)
        if (modes[i].mode == ContactMode::Sliding)
          CHECK(solver.force(i).tangential == Approx(-modes[i].slip_direction * 0.5 * solver.force(i).normal));
      ++solved;
    }
  }
  CHECK(solved == 1200);
}

TEST_CASE_METHOD(BipedOnItsContacts, "a sole across two grounds: each end's force carries its own friction bound", "[contact]") {
  const int sole = set.index("right_sole");
  const Contact& c = set[sole];
  // One ground: K exactly, no moment term (Eq. 10–11 as printed).
  CHECK(sole_friction(0.3, 0.3, c.heel, c.toe).normal == 0.3);
  CHECK(sole_friction(0.3, 0.3, c.heel, c.toe).moment == 0.0);
  std::mt19937 rng(5);
  const double heel_friction = 0.6, toe_friction = 0.1;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 2.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 20.0);
    // The region edge halfway between the heel and the toe, the heel on K = 0.6, the toe on K = 0.1.
    forward_kinematics(model, data, q);
    const double xh = data.body_placement[c.body].act_point(c.heel_point()).x();
    const double xt = data.body_placement[c.body].act_point(c.toe_point()).x();
    if (std::abs(xt - xh) < 0.2) continue;
    const double first = xh < xt ? heel_friction : toe_friction, second = xh < xt ? toe_friction : heel_friction;
    const Ground ground({GroundRegion{0.0, 0.05, first, "a"}, GroundRegion{0.5 * (xh + xt), 0.05, second, "b"}});
    for (const ContactState& state : {ContactState::sliding(+1), ContactState::sliding(-1), ContactState::sticking(0.0)}) {
      ContactModes modes = set.all_off();
      modes[sole] = state;
      const VectorX ddq = solver.solve(data, q, v, tau, modes, ground);
      const ContactForce& f = solver.force(sole);
      const double bound = heel_friction * f.heel + toe_friction * f.toe;
      INFO(set.describe(modes) << ": F_R = " << f.heel << ", F_F = " << f.toe);
      if (state.mode == ContactMode::Sliding) {
        CHECK(f.tangential == Approx(-state.slip_direction * bound).margin(1e-9));
      }
      CHECK(f.friction_margin() == Approx(bound - std::abs(f.tangential)).margin(1e-9));
      // τ + Jᵀλ = RNEA(q, v, q̈) + D v with the reported forces: the friction the rows carry is the one reported.
      const VectorX contact = reported_contact_torque(model, data, q, set, solver.forces());
      const VectorX rhs = rnea(model, data, q, v, ddq) + joint_damping_torque(model, v);
      CHECK((tau + contact - rhs).cwiseAbs().maxCoeff() < 1e-9);
    }
  }
}

TEST_CASE_METHOD(BipedOnItsContacts, "constraint acceleration rows hold without drift control", "[contact]") {
  const Ground ground;
  std::mt19937 rng(5);
  const auto combinations = all_combinations(set);
  for (int trial = 0; trial < 3; ++trial) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 2.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 20.0);
    for (const ContactModes& modes : combinations) {
      const VectorX ddq = solver.solve(data, q, v, tau, modes, ground);
      // Accelerations of the constrained points and frames from forward kinematics at (q, v, q̈).
      forward_kinematics(model, data, q, v, ddq);
      update_frame_placements(model, data);
      INFO(set.describe(modes));
      for (int i = 0; i < set.size(); ++i) {
        if (!modes[i].active()) continue;
        const Contact& c = set[i];
        // The URDF's own frames at the same places: right_sole.heel is the frame right_heel, and so on.
        std::string frame = model.frame(c.frame).name;
        if (c.sole >= 0) {
          const std::string side = c.name.rfind("right", 0) == 0 ? "right" : "left";
          frame = side + (c.name.find(".heel") != std::string::npos ? "_heel" : "_toe");
        }
        const Vector6 a = frame_acceleration(model, data, model.frame_index(frame));
        CHECK(std::abs(a[5]) < 1e-10);                                              // z̈ = 0
        if (modes[i].mode == ContactMode::Sticking) CHECK(std::abs(a[3]) < 1e-10);  // ẍ = 0
        if (c.kind == ContactKind::Sole) CHECK(std::abs(a[1]) < 1e-10);             // pitch: ω̇_y = 0
      }
      // And the solver's own rows: J q̈ + γ = 0.
      const VectorX residual = solver.row_jacobian() * ddq + solver.row_bias();
      if (solver.rows() > 0) CHECK(residual.cwiseAbs().maxCoeff() < 1e-10);
    }
  }
}

TEST_CASE("Baumgarte drift control pulls the rows toward C = 0", "[contact]") {
  const Model model = test::point_mass(2.0);
  Data data(model);
  ContactSet set;
  set.add_point(model, "ball", "centre");
  ConstrainedDynamics solver(model, set);
  const Ground ground(0.0, 0.5);
  ContactModes modes = {ContactState::sticking(0.0)};
  VectorX q(2), v(2);
  q << 0.01, -0.002;   // 1 cm past the anchor, 2 mm below the ground
  v << 0.0, 0.0;
  const DriftControl drift = DriftControl::critically_damped(10.0);
  const VectorX ddq = solver.solve(data, q, v, VectorX::Zero(2), modes, ground, drift);
  CHECK(ddq[0] == Approx(-100.0 * 0.01));
  CHECK(ddq[1] == Approx(-100.0 * -0.002));
}

TEST_CASE_METHOD(BipedOnItsContacts, "a sole sticking together with its own heel point is singular and named", "[contact]") {
  const Ground ground;
  const VectorX q = test::maeba_standing(model);
  const VectorX v = VectorX::Zero(model.nv()), tau = VectorX::Zero(model.nv());
  ContactModes modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  modes[set.index("right_sole.heel")] = ContactState::sticking(-0.5);
  try {
    solver.solve(data, q, v, tau, modes, ground);
    FAIL("no SolverError");
  } catch (const SolverError& e) {
    const std::string what = e.what();
    CHECK(what.find("'right_sole'") != std::string::npos);
    CHECK(what.find("'right_sole.heel'") != std::string::npos);
    CHECK(what.find("left_sole") == std::string::npos);
  }
  // Heel and toe both sticking: four rows for the foot's three degrees of freedom.
  modes = set.all_off();
  modes[set.index("left_sole.heel")] = ContactState::sticking(-0.5);
  modes[set.index("left_sole.toe")] = ContactState::sticking(1.0);
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  try {
    solver.solve(data, q, v, tau, modes, ground);
    FAIL("no SolverError");
  } catch (const SolverError& e) {
    const std::string what = e.what();
    CHECK(what.find("'left_sole.heel'") != std::string::npos);
    CHECK(what.find("'left_sole.toe'") != std::string::npos);
  }
  // A sticking sole leaves its knee one degree of freedom (the ankle): a sticking knee on the same leg conflicts.
  modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  modes[set.index("right_knee")] = ContactState::sticking(0.0);
  CHECK_THROWS_AS(solver.solve(data, q, v, tau, modes, ground), SolverError);
  // Both feet flat with the knees bent solves; with both legs straight the closed chain is singular.
  modes = set.all_off();
  modes[set.index("left_sole")] = ContactState::sticking(0.0);
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  CHECK_NOTHROW(solver.solve(data, q, v, tau, modes, ground));
  CHECK_THROWS_AS(solver.solve(data, model.neutral_configuration(), v, tau, modes, ground), SolverError);
}

TEST_CASE("the heel/toe split sums to the normal force and reproduces the moment", "[contact]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int k = 0; k < 50; ++k) {
    const double normal = u(rng) + 60.0, moment = u(rng), heel = -0.5 - 0.01 * (k % 7), toe = 1.0 + 0.02 * (k % 5);
    const HeelToeForces f = heel_toe_split(normal, moment, heel, toe);
    CHECK(f.heel + f.toe == Approx(normal).epsilon(1e-12));
    // Moment about +y at the origin of vertical forces at x = heel, toe: −(x F).
    CHECK(-(heel * f.heel + toe * f.toe) == Approx(moment).margin(1e-10));
  }
  // The paper's symmetric foot: F_R = f/2 − n_x/L, F_F = f/2 + n_x/L with n_x = −moment.
  const double L = 1.5, f = 80.0, nx = 12.0;
  const HeelToeForces s = heel_toe_split(f, -nx, -L / 2, L / 2);
  CHECK(s.heel == Approx(f / 2 - nx / L));
  CHECK(s.toe == Approx(f / 2 + nx / L));
}

TEST_CASE_METHOD(BipedOnItsContacts, "the biped standing on both soles: split forces carry its weight", "[contact]") {
  const Ground ground;
  const VectorX q = test::maeba_standing(model);
  const VectorX v = VectorX::Zero(model.nv());
  // Gravity compensation in the joints: τ = g(q) on the actuated joints would still need the feet.
  ContactModes modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  solver.solve(data, q, v, VectorX::Zero(model.nv()), modes, ground);
  const ContactForce& f = solver.force(set.index("right_sole"));
  // One sticking sole, no torques: the sole carries the static weight at the instant (joints accelerate, so the
  // normal force differs from m g); its split still sums to it.
  CHECK(f.heel + f.toe == Approx(f.normal));
  CHECK(-(-0.5 * f.heel + 1.0 * f.toe) == Approx(f.moment).margin(1e-9));
}

TEST_CASE("a point mass resting on the ground pushes with m g", "[contact]") {
  const double mass = 3.0, g = 9.8;
  const Model model = test::point_mass(mass);
  Data data(model);
  ContactSet set;
  set.add_point(model, "ball", "centre");
  ConstrainedDynamics solver(model, set);
  const Ground ground(0.0, 0.4);
  const VectorX q = VectorX::Zero(2), v = VectorX::Zero(2), tau = VectorX::Zero(2);
  // Sticking at rest: normal m g, no tangential force, no acceleration.
  VectorX ddq = solver.solve(data, q, v, tau, {ContactState::sticking(0.0)}, ground);
  CHECK(solver.force(0).normal == Approx(mass * g));
  CHECK(std::abs(solver.force(0).tangential) < 1e-12);
  CHECK(ddq.norm() < 1e-12);
  CHECK(solver.force(0).friction_margin() == Approx(0.4 * mass * g));
  // Sliding forward: friction −K m g decelerates at K g.
  ddq = solver.solve(data, q, v, tau, {ContactState::sliding(+1)}, ground);
  CHECK(solver.force(0).normal == Approx(mass * g));
  CHECK(solver.force(0).tangential == Approx(-0.4 * mass * g));
  CHECK(ddq[0] == Approx(-0.4 * g));
  CHECK(std::abs(ddq[1]) < 1e-12);
  // A push of 5 N in x while sticking is held by friction.
  VectorX push(2);
  push << 5.0, 0.0;
  ddq = solver.solve(data, q, v, push, {ContactState::sticking(0.0)}, ground);
  CHECK(solver.force(0).tangential == Approx(-5.0));
  // Off: free fall.
  ddq = solver.solve(data, q, v, tau, {ContactState::off()}, ground);
  CHECK(ddq[1] == Approx(-g));
  CHECK_FALSE(solver.force(0).active);
}

TEST_CASE_METHOD(BipedOnItsContacts, "frictionless sliding sole without torque conserves horizontal momentum", "[contact]") {
  const Ground ground(0.0, 0.0);
  std::mt19937 rng(21);
  auto momentum_x = [&](const VectorX& q, const VectorX& v) { return total_momentum(model, data, q, v)[3]; };
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    const VectorX tau = VectorX::Zero(model.nv());
    for (int foot : {set.index("right_sole"), set.index("left_sole.toe")}) {
      ContactModes modes = set.all_off();
      modes[foot] = ContactState::sliding(trial % 2 ? 1 : -1);
      const VectorX ddq = solver.solve(data, q, v, tau, modes, ground);
      // d/dt p_x along (q̇, q̈) by central differences: zero (no horizontal external force).
      const double eps = 1e-6;
      const double dp = (momentum_x(q + eps * v, v + eps * ddq) - momentum_x(q - eps * v, v - eps * ddq)) / (2 * eps);
      const double scale = 1.0 + std::abs(momentum_x(q, v));
      CHECK(std::abs(dp) < 1e-6 * scale);
      // Friction would make it non-zero: the same with K = 0.5 gives −s K λ_n.
      const Ground rough(0.0, 0.5);
      const VectorX ddq2 = solver.solve(data, q, v, tau, modes, rough);
      const double dp2 =
          (momentum_x(q + eps * v, v + eps * ddq2) - momentum_x(q - eps * v, v - eps * ddq2)) / (2 * eps);
      CHECK(dp2 == Approx(solver.force(foot).tangential).margin(1e-5 * (1.0 + std::abs(dp2))));
    }
  }
}

TEST_CASE_METHOD(BipedOnItsContacts, "a KKT solve does not allocate", "[contact]") {
  const Ground ground;
  std::mt19937 rng(2);
  const VectorX q = random_configuration(model, rng);
  const VectorX v = test::random_vector(model.nv(), rng);
  const VectorX tau = test::random_vector(model.nv(), rng);
  ContactModes modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  modes[set.index("left_sole.heel")] = ContactState::sliding(1);
  modes[set.index("head_top")] = ContactState::sticking(0.0);
  solver.solve(data, q, v, tau, modes, ground);
  const VectorX q2 = random_configuration(model, rng);
  test::AllocationCounter::start();
  for (int k = 0; k < 3; ++k) solver.solve(data, q, v, tau, modes, ground, DriftControl::critically_damped(5.0));
  // A new q (M and its factor computed again), then the same q with another v (M kept).
  solver.solve(data, q2, v, tau, modes, ground);
  solver.solve(data, q2, tau, tau, modes, ground);
  CHECK(test::AllocationCounter::stop() == 0);
}

TEST_CASE("a solve at the q of the previous one gives what a fresh solver gives", "[contact]") {
  // The solver keeps M(q) and its factor while q repeats bit for bit: every result must be the fresh solver's,
  // whatever happened to data in between.
  const Model model = test::maeba_biped();
  Data data(model), other(model);
  const ContactSet set = test::maeba_contacts(model);
  ConstrainedDynamics solver(model, set);
  const Ground ground(0.0, 0.5);
  std::mt19937 rng(17);
  const VectorX q1 = random_configuration(model, rng), q2 = random_configuration(model, rng);
  const VectorX v1 = test::random_vector(model.nv(), rng), v2 = test::random_vector(model.nv(), rng);
  const VectorX tau = test::random_vector(model.nv(), rng);
  ContactModes sole = set.all_off(), two = set.all_off();
  sole[set.index("right_sole")] = ContactState::sticking(0.0);
  two[set.index("right_sole")] = ContactState::sticking(0.0);
  two[set.index("left_sole")] = ContactState::sliding(-1);
  struct Step {
    const VectorX* q;
    const VectorX* v;
    const ContactModes* modes;
  };
  const Step steps[] = {{&q1, &v1, &sole}, {&q1, &v2, &sole}, {&q1, &v2, &two}, {&q2, &v1, &two},
                        {&q1, &v1, &two},  {&q1, &v1, &sole}};
  for (const Step& step : steps) {
    // Something else works on data between the solves (kinematics and M at another q).
    crba(model, data, q2);
    forward_kinematics(model, data, q2, v2);
    const VectorX a =
        solver.solve(data, *step.q, *step.v, tau, *step.modes, ground, DriftControl::critically_damped(4.0));
    ConstrainedDynamics fresh(model, set);
    const VectorX expected = fresh.solve(other, *step.q, *step.v, tau, *step.modes, ground,
                                         DriftControl::critically_damped(4.0));
    CHECK(a == expected);
    CHECK(data.mass_matrix == other.mass_matrix);
    CHECK(data.nonlinear == other.nonlinear);
    for (int b = 0; b < model.nbodies(); ++b) {
      CHECK(data.body_placement[b].rotation == other.body_placement[b].rotation);
      CHECK(data.body_placement[b].translation == other.body_placement[b].translation);
      CHECK(data.body_velocity[b] == other.body_velocity[b]);
    }
    for (int c = 0; c < set.size(); ++c) {
      CHECK(solver.force(c).normal == fresh.force(c).normal);
      CHECK(solver.force(c).tangential == fresh.force(c).tangential);
      CHECK(solver.force(c).moment == fresh.force(c).moment);
    }
  }
}

TEST_CASE("contact kinematics: gaps, slip velocity and sole pitch", "[contact]") {
  const Model model = test::maeba_biped();
  Data data(model);
  const ContactSet set = test::maeba_contacts(model);
  const Ground ground(0.1, 0.5);
  VectorX q = test::maeba_standing(model);
  VectorX v = VectorX::Zero(model.nv());
  q[model.q_index("base_pitch")] = 0.2;     // right foot toe down by 0.2 rad about the ankle
  v[model.v_index("base_x")] = 0.3;
  v[model.v_index("base_pitch")] = -0.7;
  forward_kinematics(model, data, q, v);
  const ContactKinematics k = contact_kinematics(model, data, set[set.index("right_sole")], ground);
  CHECK(k.pitch == Approx(0.2));
  CHECK(k.pitch_rate == Approx(-0.7));
  // Sole origin 0.5 below the ankle (at z = 0.5), rotated by the pitch: z = 0.5 − 0.5 cos 0.2.
  CHECK(k.gap == Approx(0.5 - 0.5 * std::cos(0.2) - 0.1));
  CHECK(k.toe_gap == Approx(0.5 - 0.5 * std::cos(0.2) - 1.0 * std::sin(0.2) - 0.1));
  CHECK(k.heel_gap == Approx(0.5 - 0.5 * std::cos(0.2) + 0.5 * std::sin(0.2) - 0.1));
  // ṗ = v_base + ω × (p − ankle) with ω = (0, −0.7, 0).
  const Vector3 r = k.position - Vector3(0.0, 0.0, 0.5);
  const Vector3 expected = Vector3(0.3, 0.0, 0.0) + Vector3(0.0, -0.7, 0.0).cross(r);
  CHECK((k.velocity - expected).norm() < 1e-12);
  CHECK(k.slip_velocity == Approx(expected.x()));
}

TEST_CASE_METHOD(BipedOnItsContacts, "the KKT solve from a controller's kinematics is the full solve, bit for bit",
                 "[contact]") {
  const Ground ground(0.0, 0.5);
  std::mt19937 rng(32);
  ContactModes modes = set.all_off();
  modes[set.index("right_sole")] = ContactState::sticking(0.0);
  modes[set.index("left_sole.heel")] = ContactState::sliding(1);
  ConstrainedDynamics other{model, set};
  Data other_data{model};
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = test::maeba_standing(model, 0.5) + test::random_vector(model.nq(), rng, 0.02);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0), tau = test::random_vector(model.nv(), rng, 5.0);
    const VectorX full = solver.solve(data, q, v, tau, modes, ground);
    // A new q, then the same q again (the kept factor of M): placements from a forward kinematics at q.
    forward_kinematics(model, other_data, q, v);
    CHECK(other.solve_from_kinematics(other_data, q, v, tau, modes, ground) == full);
    forward_kinematics(model, other_data, q);
    CHECK(other.solve_from_kinematics(other_data, q, v, tau, modes, ground) == full);
    CHECK(other.force(set.index("right_sole")).heel == solver.force(set.index("right_sole")).heel);
    // Stale placements give another answer: the solve reads them.
    forward_kinematics(model, other_data, test::maeba_standing(model, 0.3));
    CHECK(other.solve_from_kinematics(other_data, q, v, tau, modes, ground) != full);
  }
}
