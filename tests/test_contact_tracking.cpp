// Contact-consistent inverse dynamics and tracking on the toe biped (control/contact_inverse_dynamics.hpp,
// control/contact_tracking.hpp, docs/toe_walking.md): the torques reproduce the desired acceleration (projected onto
// the contacts) through the simulator's own KKT solve on random states, without allocating; and the robot shifts its
// weight toward its left foot and back along a CoM planned by ZMP preview, on both rear soles, without an event.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "heeltoe/heeltoe.hpp"
#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/control/contact_tracking.hpp"
#include "heeltoe/control/sole_wrench_limits.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/planning/gait_ik.hpp"
#include "heeltoe/planning/toe_biped_stance.hpp"
#include "heeltoe/planning/zmp_preview.hpp"
#include "toe_biped_test_model.hpp"

using namespace heeltoe;
using test::hernandez;
using test::event_log;

namespace {

constexpr double kGravity = 9.81;

}  // namespace

TEST_CASE("contact inverse dynamics: the simulator's KKT solve of its torques returns the projected acceleration, "
          "on random states, without allocating", "[control][contact_tracking][toe_biped]") {
  const Model model = hernandez();
  const ToeBipedFeet feet = toe_biped_feet(model);
  const Ground ground(0.0, 0.6);
  ContactInverseDynamics id(model, feet.set);
  ConstrainedDynamics forward(model, feet.set);
  Data data(model), check(model);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Double support on the rear soles; one rear sole; a rear sole and the other foot's toe sole (heel off).
  const std::vector<std::vector<int>> stances = {
      {feet.rear[0], feet.rear[1]}, {feet.rear[0]}, {feet.rear[1], feet.toe[0]}};
  int clamped = 0, unclamped = 0;
  for (const std::vector<int>& stance : stances)
    for (int trial = 0; trial < 5; ++trial) {
      VectorX q = toe_biped_standing(model, ToeBipedStance{}), v(model.nv()), desired(model.nv());
      for (int i = 7; i < model.nq(); ++i) q[i] += 0.2 * normal(rng);
      // Gentle asked accelerations in the first two trials (the wrenches stay inside the limits), large after.
      const double ask = trial < 2 ? 0.1 : 3.0;
      for (int i = 0; i < model.nv(); ++i) v[i] = 0.5 * normal(rng), desired[i] = ask * normal(rng);
      ContactModes modes = feet.set.all_off();
      for (int c : stance) modes[c] = ContactState::sticking_at(Vector3::Zero());
      // The soles flat on the ground (the wrench limits read a flat sole's frame).
      anchor_sticking_contacts(model, data, feet.set, modes, q, ground);
      project_to_constraints(model, data, feet.set, modes, ground, q, v);
      const VectorX tau = id.torque(data, q, v, desired, modes, ground);
      CHECK(tau.head<6>().norm() == 0.0);
      const VectorX& qdd = forward.solve(check, q, v, tau, modes, ground);
      const double scale = 1.0 + id.acceleration().norm();
      INFO("stance of " << stance.size() << " soles, trial " << trial);
      CHECK((qdd - id.acceleration()).norm() < 1e-9 * scale);
      // The KKT solve returns the controller's wrenches, and its acceleration keeps the contacts.
      CHECK((forward.row_multipliers() - id.multipliers()).norm() < 1e-8 * (1.0 + id.multipliers().norm()));
      CHECK((forward.row_jacobian() * qdd + forward.row_bias()).norm() < 1e-9 * scale);
      if (!id.clamped()) {
        // Unclamped: the acceleration is the nearest to q̈_d that keeps the contacts.
        ++unclamped;
        const VectorX change = id.acceleration() - desired;
        const Eigen::MatrixXd j = forward.row_jacobian();
        const Eigen::MatrixXd null_space = Eigen::FullPivLU<Eigen::MatrixXd>(j).kernel();
        CHECK((null_space.transpose() * change).norm() < 1e-9 * (1.0 + desired.norm()));
      } else {
        // Clamped: every sole's wrench is admissible with the limits' margins (its centre of pressure 1 cm inside
        // every edge, 0.8 of the cone and of the yaw bound), and the base's acceleration is no longer the asked one.
        ++clamped;
        forward_kinematics(model, check, q);
        for (int c : stance) {
          const Contact& sole = feet.set[c];
          const ContactForce& f = forward.force(c);
          const SoleWrenchMargins m = sole_wrench_margins(
              sole, contact_frame_rotation(sole, check.body_placement[sole.body], ground), f);
          const double tolerance = 1e-8 * (1.0 + f.normal);
          CHECK(m.lift >= -tolerance);
          for (int k = 0; k < m.edges; ++k) CHECK(m.edge[k] >= 0.01 * f.normal - tolerance);
          CHECK(m.slip >= 0.2 * 0.6 * f.normal - tolerance);
          CHECK(m.spin >= 0.2 * 0.6 * sole.torsion_radius * f.normal - tolerance);
        }
      }
      if (trial == 0) {
        REQUIRE(test::AllocationCounter::available());
        CHECK(test::allocations_in([&] { id.torque(data, q, v, desired, modes, ground); }) == 0);
      }
    }
  // Large asked accelerations (3 rad/s² or m/s² per coordinate) need wrenches outside the soles' sets.
  CHECK(clamped > 0);
  CHECK(unclamped > 0);
}

TEST_CASE("the toe biped shifts its weight toward its left foot and back along a CoM planned by ZMP preview, on "
          "its rear soles, without an event", "[hybrid][spatial][simulator][contact_tracking][toe_biped]") {
  const Model model = hernandez();
  ToeBipedFeet feet = toe_biped_feet(model);
  const Ground ground(0.0, 0.6);
  const ToeBipedStance stance;
  VectorX q0 = toe_biped_standing(model, stance), v0 = VectorX::Zero(model.nv());
  Data data(model);
  // The ZMP 2 s centred, 1.5 s at 4 cm to the left (the left rear sole's centre line is at 7.5 cm), 2 s centred.
  const double dt = 0.005;
  const test::WeightShift shift = test::weight_shift_reference(model, q0, stance.toe_up, 0.04, dt);
  const std::vector<double>& zmp = shift.zmp;
  const CartTablePlan& plan = shift.plan;
  const Vector3 com0 = shift.com0;
  const std::vector<VectorX>& reference = shift.reference;
  const MotionReference motion(model, 0.0, dt, reference);
  // Computed torque at 20 rad/s, critically damped, on every coordinate.
  PdGains gains{VectorX::Constant(model.nv(), 400.0), VectorX::Constant(model.nv(), 40.0)};
  const DriftControl drift = DriftControl::critically_damped(20.0);
  ContactTrackingController controller(model, feet.set, ground, motion, gains, drift);
  ContactModes stand = feet.set.all_off();
  for (int c : {feet.rear[0], feet.rear[1]}) stand[c] = ContactState::sticking_at(Vector3::Zero());
  anchor_sticking_contacts(model, data, feet.set, stand, q0, ground);
  project_to_constraints(model, data, feet.set, stand, ground, q0, v0);
  IntegratorOptions io;
  io.kind = IntegratorKind::FixedStep;
  io.sample_interval = dt;
  ContactSimulator sim(model, feet.set, ground, {}, controller, ContactSimulatorOptions::from(io, drift, false));
  std::vector<ContactSample> samples;
  io.on_sample = [&](double t, const double* x, SampleKind) { samples.push_back(sim.sample(t, x)); };
  const std::vector<double> x0 = sim.start(0.0, q0, v0, stand);
  const SimulationResult result = simulate(sim, 0.0, x0, motion.end(), io);
  INFO(result.message);
  INFO(event_log(sim));
  REQUIRE(result.completed());
  CHECK(sim.events().empty());
  // The CoM follows the plan; the ZMP of the contact forces follows the cart-table's; the soles stay admissible.
  double com_error = 0.0, zmp_error = 0.0, right_load_min = 1e9;
  const double weight = model.total_mass() * kGravity;
  for (const ContactSample& s : samples) {
    const int k = std::min<int>(static_cast<int>(std::lround(s.time / dt)), static_cast<int>(zmp.size()) - 1);
    com_error = std::max(com_error, std::abs(s.com.y() - com0.y() - plan.com[k].x()));
    forward_kinematics(model, data, s.q);
    Vector3 force = Vector3::Zero(), moment = Vector3::Zero();
    for (int c : {feet.rear[0], feet.rear[1]}) {
      const Vector3 origin = data.body_placement[feet.set[c].body].act_point(feet.set[c].placement.translation);
      force += s.forces[c].force;
      moment += origin.cross(s.forces[c].force) + s.forces[c].torque;
      const Matrix3 rotation = contact_frame_rotation(feet.set[c], data.body_placement[feet.set[c].body], ground);
      const SoleWrenchMargins m = sole_wrench_margins(feet.set[c], rotation, s.forces[c]);
      CHECK(m.lift > 0.0);
      for (int e = 0; e < m.edges; ++e) CHECK(m.edge[e] > 0.0);
      CHECK(m.slip > 0.0);
    }
    zmp_error = std::max(zmp_error, std::abs(moment.x() / force.z() - com0.y() - plan.zmp[k]));
    right_load_min = std::min(right_load_min, s.forces[feet.rear[0]].normal / weight);
  }
  INFO("CoM error " << com_error << " m, ZMP error " << zmp_error << " m, right foot's smallest load "
                    << right_load_min << " of the weight");
  // Measured: 2.9 mm and 1.09 cm (the robot is not a cart-table: its legs move and its waist carries 32 % of the
  // mass; the ZMP error is largest when the plan's ZMP jumps).
  CHECK(com_error < 5e-3);
  CHECK(zmp_error < 2e-2);
  CHECK(right_load_min < 0.3);   // the weight did move onto the left foot
  CHECK(std::abs(samples.back().com.y() - com0.y()) < 2e-3);
}

TEST_CASE("a sole wrench clamped into its limits: the centre of pressure onto the shrunk sole, friction and yaw "
          "scaled, a pulling loaded sole let go", "[control][contact_tracking]") {
  const Model model = hernandez();
  const ToeBipedFeet feet = toe_biped_feet(model);
  const Contact& sole = feet.set[feet.rear[0]];   // x from −0.05 to 0.151, y from −0.04 to 0.04
  const Matrix3 flat = Matrix3::Identity();
  const SoleWrenchLimits limits;                  // 1 cm, 0.8
  const double K = 0.6, fn = 100.0;
  // Inside the limits: untouched.
  Vector3 force(5.0, -3.0, fn), torque(fn * 0.01, -fn * 0.02, 0.1);
  const Vector3 f0 = force, t0 = torque;
  CHECK_FALSE(clamp_sole_wrench(sole, flat, K, limits, 0.0, force, torque));
  CHECK(force == f0);
  CHECK(torque == t0);
  // The centre of pressure 3 cm beyond the toe edge, inside across: onto the toe edge less 1 cm, y kept.
  torque = Vector3(fn * 0.02, -fn * 0.181, 0.0);
  CHECK(clamp_sole_wrench(sole, flat, K, limits, 0.0, force, torque));
  CHECK(-torque.y() / fn == Approx(0.141).margin(1e-12));
  CHECK(torque.x() / fn == Approx(0.02).margin(1e-12));
  CHECK(force.z() == fn);
  // Friction beyond the cone: scaled to 0.8 K f_n, its direction kept.
  force = Vector3(60.0, 80.0, fn);
  torque.setZero();
  CHECK(clamp_sole_wrench(sole, flat, K, limits, 0.0, force, torque));
  CHECK(force.head<2>().norm() == Approx(0.8 * K * fn).epsilon(1e-12));
  CHECK(force.y() / force.x() == Approx(80.0 / 60.0).epsilon(1e-12));
  // Yaw about the centre of pressure beyond 0.8 K ρ f_n: clipped.
  force = Vector3(0.0, 0.0, fn);
  torque = Vector3(0.0, 0.0, 10.0);
  CHECK(clamp_sole_wrench(sole, flat, K, limits, 0.0, force, torque));
  CHECK(torque.z() == Approx(0.8 * K * sole.torsion_radius * fn).epsilon(1e-12));
  // A loaded sole asked to pull carries nothing; one being released keeps its pull.
  force = Vector3(1.0, 0.0, -5.0);
  torque = Vector3(0.1, 0.2, 0.0);
  CHECK(clamp_sole_wrench(sole, flat, K, limits, 0.0, force, torque));
  CHECK(force.norm() + torque.norm() == 0.0);
  force = Vector3(0.0, 0.0, -5.0);
  CHECK_FALSE(clamp_sole_wrench(sole, flat, K, limits, -INFINITY, force, torque));
  CHECK(force.z() == -5.0);
  // A loaded sole with a floor: raised to it.
  force = Vector3(0.0, 0.0, 1.0);
  torque.setZero();
  CHECK(clamp_sole_wrench(sole, flat, K, limits, 4.0, force, torque));
  CHECK(force.z() == 4.0);
}
