// The impact map where its enumeration finds no admissible set (contact/impact_fallback.hpp): the two runs of the
// 16-DOF toe biped that ended in "no admissible post-impact contact set" (docs/toe_walking.md) now pass through
// their impacts, and the impulse-level Coulomb solve agrees with the enumeration where the enumeration succeeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../src/contact/impact_fallback.hpp"
#include "contact_test_models.hpp"
#include "heeltoe/heeltoe.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/impact.hpp"
#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/control/contact_tracking.hpp"
#include "heeltoe/control/stance_pd.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/planning/gait_ik.hpp"
#include "heeltoe/planning/toe_biped_stance.hpp"
#include "heeltoe/planning/zmp_preview.hpp"
#include "toe_biped_test_model.hpp"

using namespace heeltoe;
using test::hernandez;
using test::event_log;
using test::toe_biped_standing_gains;

TEST_CASE("the toe biped pushed at 10 cm/s forward and 5 cm/s left runs 1 s through its corner impacts",
          "[hybrid][spatial][impact][toe_biped]") {
  const Model model = hernandez();
  ToeBipedFeet feet = toe_biped_feet(model);
  const Ground ground(0.0, 0.6);
  VectorX q = toe_biped_standing(model, ToeBipedStance{}), v = VectorX::Zero(model.nv());
  Data data(model);
  ContactModes stand = feet.set.all_off();
  for (int c : {feet.rear[0], feet.rear[1]}) stand[c] = ContactState::sticking_at(Vector3::Zero());
  anchor_sticking_contacts(model, data, feet.set, stand, q, ground);
  project_to_constraints(model, data, feet.set, stand, ground, q, v);
  StancePdController controller(model, feet.set, {feet.rear[0], feet.rear[1]}, toe_biped_standing_gains(model, q), q);
  v.segment<3>(3) = Vector3(0.10, 0.05, 0.0);
  forward_kinematics(model, data, q);
  project_to_constraints(model, data, feet.set, stand, ground, q, v);
  IntegratorOptions io;
  io.kind = IntegratorKind::FixedStep;
  io.sample_interval = 0.01;
  ContactSimulator sim(model, feet.set, ground, {}, controller,
                       ContactSimulatorOptions::from(io, DriftControl::critically_damped(20.0), false));
  const std::vector<double> x0 = sim.start(0.0, q, v, stand);
  const SimulationResult result = simulate(sim, 0.0, x0, 1.0, io);
  INFO(result.message);
  INFO(event_log(sim));
  CHECK(result.message.find("SolverError") == std::string::npos);
  CHECK(result.message.find("no admissible") == std::string::npos);
  // It may fall (physics), but no event adds energy: impacts dissipate, releases and mode changes keep it.
  for (const ContactEvent& e : sim.events())
    if (e.passage_steps == 0) CHECK(e.energy_after <= e.energy_before + 1e-9 * std::abs(e.energy_before));
}

namespace {

// The 7 cm weight shift (ZMP 2 s centred, 1.5 s at y = 7 cm, 0.5 cm inside the left rear sole's centre line, then
// back), run to `end` with the tracking controller's wrench limits on or off: its events and how it ended.
struct ShiftRun {
  SimulationResult result;
  std::vector<ContactEvent> events;
  std::string log;
};
ShiftRun seven_cm_shift(bool with_limits, double end) {
  const Model model = hernandez();
  ToeBipedFeet feet = toe_biped_feet(model);
  const Ground ground(0.0, 0.6);
  const ToeBipedStance stance;
  VectorX q0 = toe_biped_standing(model, stance), v0 = VectorX::Zero(model.nv());
  Data data(model);
  const double dt = 0.005;
  const std::vector<VectorX> reference = test::weight_shift_reference(model, q0, stance.toe_up, 0.07, dt).reference;
  const MotionReference motion(model, 0.0, dt, reference);
  PdGains gains{VectorX::Constant(model.nv(), 400.0), VectorX::Constant(model.nv(), 40.0)};
  const DriftControl drift = DriftControl::critically_damped(20.0);
  ContactTrackingController controller(model, feet.set, ground, motion, gains, drift);
  SoleWrenchLimits limits;
  limits.active = with_limits;
  controller.set_wrench_limits(limits);
  ContactModes stand = feet.set.all_off();
  for (int c : {feet.rear[0], feet.rear[1]}) stand[c] = ContactState::sticking_at(Vector3::Zero());
  anchor_sticking_contacts(model, data, feet.set, stand, q0, ground);
  project_to_constraints(model, data, feet.set, stand, ground, q0, v0);
  IntegratorOptions io;
  io.kind = IntegratorKind::FixedStep;
  io.sample_interval = dt;
  ContactSimulator sim(model, feet.set, ground, {}, controller, ContactSimulatorOptions::from(io, drift, false));
  const std::vector<double> x0 = sim.start(0.0, q0, v0, stand);
  ShiftRun run;
  run.result = simulate(sim, 0.0, x0, end, io);
  run.events = sim.events();
  run.log = event_log(sim);
  return run;
}

}  // namespace

TEST_CASE("the toe biped's 7 cm weight shift passes through the right foot's slip and tip at t = 2.015 s",
          "[hybrid][spatial][impact][toe_biped]") {
  // The plain split (no wrench limits) asks the unloading right foot for a wrench outside its sole: it slips and
  // tips, and the impact map's enumeration finds no admissible set there (its direct solve answers).
  const ShiftRun run = seven_cm_shift(false, 2.02);
  INFO(run.result.message);
  INFO(run.log);
  CHECK(run.result.message.find("no admissible") == std::string::npos);
  CHECK(run.result.message.find("SolverError") == std::string::npos);
  CHECK(!run.events.empty());   // the right foot did slip and tip
  for (const ContactEvent& e : run.events)
    if (e.passage_steps == 0) CHECK(e.energy_after <= e.energy_before + 1e-9 * std::abs(e.energy_before));
}

TEST_CASE("with the wrench limits the toe biped's 7 cm weight shift runs without a slip or a tip",
          "[hybrid][spatial][control][toe_biped]") {
  // The same shift, the split's sole wrenches clamped into their admissible sets (control/sole_wrench_limits.hpp):
  // the unloading foot is never asked for more than its sole can give, and the whole shift runs without an event.
  const ShiftRun run = seven_cm_shift(true, 5.5);
  INFO(run.result.message);
  INFO(run.log);
  REQUIRE(run.result.completed());
  CHECK(run.events.empty());
}

TEST_CASE("the pushed toe biped's impact at t = 18.3 ms, where no enumerated assignment is admissible: plastic, "
          "dissipative, the impulses in their cones", "[contact][spatial][impact][toe_biped]") {
  // The state at the throw (t = 0.0182558784485 s of the pushed run above, before this map had its direct solve):
  // the right foot on its corner 2, the left on its left edge, both sticking; the right foot's corner 1 closes.
  const Model model = hernandez();
  const ToeBipedFeet feet = toe_biped_feet(model);
  const Ground ground(0.0, 0.6);
  const std::vector<double> qs = {0.0015289418336071328, 0.00065461141724912678, 0.60245135800548966, -0.00029806693962029269, 0.001738512776986754, 0.00042634459324823314, 0.9999983534785003, 0.0022243606912121239, 0.0006253142576544199, -0.33601901785534521, 0.67022520613285819, -0.33768105861251235, -0.0030747794514185398, 0.0009637017984187317, 0.034196116248375819, 0.0010025856449409818, 0.0001215581599229013, -0.33548193785975039, 0.66997800763805471, -0.33742112749457798, -0.0037172300798468615, 0.00071477153440169109, 0.034633196191221689};
  const std::vector<double> vs = {-0.0086996259045680098, 0.15895804625526716, 0.024212706442848436, 0.06222089734818647, 0.022974158289395637, 0.0036206695393348038, 0.064259706353623366, 0.035550970456099035, -0.036474475749037415, -0.044528861871905995, -0.07778428549470548, -0.088723807399735108, 0.043107936728931942, -0.018932648295759406, -0.011658318614015107, -0.0040026588091553522, -0.0052894019883590803, -0.060373570369188424, -0.083991398832657077, -0.16360011634465865, 0.032117175657910307, -0.016225271694768239};
  const VectorX q = Eigen::Map<const VectorX>(qs.data(), model.nq());
  VectorX v = Eigen::Map<const VectorX>(vs.data(), model.nv());
  REQUIRE(static_cast<int>(qs.size()) == model.nq());
  REQUIRE(static_cast<int>(vs.size()) == model.nv());
  const ContactSet& set = feet.set;
  ContactModes before = set.all_off();
  before[set.index("right_rear.corner2")] = ContactState::sticking_at(Vector3::Zero());
  before[set.index("left_rear.left")] = ContactState::sticking_at(Vector3::Zero());
  Data data(model);
  VectorX q_anchor = q;
  anchor_sticking_contacts(model, data, set, before, q_anchor, ground);
  ImpactMap impact(model, set);
  const ImpactResult& r = impact.apply(data, q, v, before, {set.index("right_rear.corner1")}, ground);
  INFO(set.describe(r.modes) << ", residual " << r.velocity_residual);
  CHECK(r.kinetic_energy_after <= r.kinetic_energy_before);
  CHECK(r.velocity_residual < 1e-10);
  int kept = 0;
  for (int i = 0; i < set.size(); ++i) {
    if (!r.modes[i].active()) continue;
    ++kept;
    const ContactImpulse& p = r.impulses[i];
    INFO(set[i].name << ": Λ_n " << p.normal << ", force " << p.force.transpose());
    CHECK(p.normal >= 0.0);
    CHECK(Vector2(p.force.x(), p.force.y()).norm() <= 0.6 * p.normal * (1.0 + 1e-9) + 1e-15);
  }
  CHECK(kept > 0);
  // After the jump no touching corner of either rear sole goes into the ground.
  forward_kinematics(model, data, q, v);
  for (int sole : {feet.rear[0], feet.rear[1]})
    for (int k : set[sole].corner_contacts) {
      const ContactKinematics kin = contact_kinematics(model, data, set[k], ground);
      if (kin.gap < 1e-7) CHECK(kin.normal_velocity >= -1e-10);
    }
}

namespace {

// The box of models/box with an arm (0.3 m, 1 kg at its end) hinged about y at the top of its side: a floating tree.
Model box_with_arm() {
  const std::string urdf = R"(<robot name="box_arm">
  <link name="box"><inertial><origin xyz="0 0 0"/><mass value="2.0"/>
    <inertia ixx="0.013333333333333334" ixy="0" ixz="0" iyy="0.04833333333333333" iyz="0" izz="0.04833333333333333"/>
  </inertial></link>
  <link name="bottom"/>
  <joint name="bottom_joint" type="fixed"><parent link="box"/><child link="bottom"/><origin xyz="0 0 -0.1"/></joint>
  <link name="arm"><inertial><origin xyz="0 0 0.3"/><mass value="1.0"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="hinge" type="revolute"><parent link="box"/><child link="arm"/><origin xyz="0.25 0 0.1"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="10"/></joint>
</robot>)";
  Model m = load_urdf_string(urdf, Base::Floating);
  m.set_gravity(Vector3(0.0, 0.0, -9.81));
  return m;
}

}  // namespace

TEST_CASE("the direct Coulomb solve of an impact gives the enumeration's v⁺ on random landings of a box and of a "
          "floating tree", "[contact][spatial][impact]") {
  const bool tree = GENERATE(false, true);
  const double friction = GENERATE(0.0, 0.3, 2.0);
  const Model model = tree ? box_with_arm() : test::floating_box();
  Data data(model);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  ImpactMap impact(model, set);
  detail::CoulombImpact direct(model, set);
  const Ground ground(0.0, friction);
  std::mt19937 rng(tree ? 21 : 17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // A random landing: flat (every other trial) or on its lowest corner, coming down at 1–2 m/s.
    const bool flat = trial % 2 == 0;
    Matrix3 rotation = Eigen::AngleAxisd(M_PI * u(rng), Vector3::UnitZ()).toRotationMatrix();
    if (!flat) rotation = Quaternion(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    double lowest = 1e9;
    for (double x : {-0.25, 0.25})
      for (double y : {-0.1, 0.1}) lowest = std::min(lowest, (rotation * Vector3(x, y, -0.1)).z());
    VectorX q = model.neutral_configuration(), v = VectorX::Zero(model.nv());
    q.head<3>() = Vector3(u(rng), u(rng), -lowest);
    q.segment<4>(3) = Quaternion(rotation).coeffs();
    v.head<3>() = 2.0 * Vector3(u(rng), u(rng), u(rng));
    v.segment<3>(3) = rotation.transpose() * Vector3(u(rng), u(rng), -1.0 - std::abs(u(rng)));
    if (tree) q[7] = u(rng), v[6] = 3.0 * u(rng);
    forward_kinematics(model, data, q);
    std::vector<int> closing;
    std::vector<char> candidate(set.size(), 0);
    if (flat) closing.push_back(sole);
    else
      for (int k : set[sole].corner_contacts)
        if (point_gap(data, set[k].body, set[k].placement.translation, ground) < 1e-12) closing.push_back(k);
    for (int c : closing) candidate[c] = 1;
    // The direct solve on the same candidates, from M's factor at q.
    const std::vector<ContactState> sticking = detail::sticking_states(set, data, ground, set.all_off());
    const std::vector<detail::CandidateGroup> groups = detail::candidate_groups(set, candidate, true, true, sticking);
    const Eigen::LLT<MatrixX> factor(crba(model, data, q));
    forward_kinematics(model, data, q);
    VectorX v_direct(model.nv());
    ContactModes modes = set.all_off();
    REQUIRE(direct.solve(model, data, factor, v, groups, sticking, ground, detail::CoulombImpactOptions(), v_direct,
                         modes));
    VectorX v_enumerated = v;
    const ImpactResult& r = impact.apply(data, q, v_enumerated, set.all_off(), closing, ground);
    INFO("trial " << trial << ", K = " << friction << (tree ? ", tree" : ", box") << ": enumeration "
                  << set.describe(r.modes) << ", direct " << set.describe(modes) << " (" << direct.sweeps()
                  << " sweeps, residual " << direct.residual() << " m/s)");
    // Compared where both model the same friction: a landing on a corner (one point) and a frictionless one. A flat
    // landing with friction differs by design: the enumeration's sole has one cone for its whole force and the
    // spin bound K ρ f_n (sticking), or one û and no friction moment about the normal (sliding), where the direct
    // solve gives each corner its own cone (docs/contact.md, "Impacts in 3-D").
    if (flat && friction > 0.0) continue;
    CHECK((v_direct - v_enumerated).norm() < 1e-8 * (1.0 + v.norm()));
    // The same contact ends active, in the same mode.
    for (int i = 0; i < set.size(); ++i) {
      CHECK(modes[i].active() == r.modes[i].active());
      if (modes[i].active()) CHECK(modes[i].mode == r.modes[i].mode);
    }
    ++compared;
  }
  CHECK(compared >= 20);
}
