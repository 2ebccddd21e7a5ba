// The 16-DOF toe biped of Hernández-Santos et al. (models/hernandez_biped/) on a 3-D floating base, standing on its
// split soles (docs/toe_walking.md): each foot has a rear sole on the foot link and a toe sole on the toe link, each
// a spatial flat contact of its own. It stands 5 s under PD with contact-consistent gravity compensation
// (control/stance_pd.hpp) on its rear soles, the toes bent up by 2° (their soles 0.03 mm to 2.7 mm above the ground,
// watched by their corner gaps), and again after a push of the waist.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/control/stance_pd.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/planning/toe_biped_stance.hpp"
#include "toe_biped_test_model.hpp"

using namespace heeltoe;
using test::hernandez;
using test::event_log;
using test::toe_biped_standing_gains;

namespace {

constexpr double kGravity = 9.81;

struct Run {
  SimulationResult result;
  std::vector<ContactSample> samples;
};

Run simulate_run(ContactSimulator& sim, const std::vector<double>& x0, double t_end, IntegratorOptions options) {
  Run run;
  options.on_sample = [&](double t, const double* x, SampleKind) { run.samples.push_back(sim.sample(t, x)); };
  run.result = simulate(sim, 0.0, x0, t_end, options);
  return run;
}

// World positions of the contacts' frame origins at q.
std::vector<Vector3> sole_positions(const Model& model, const ContactSet& set, const std::vector<int>& soles,
                                    const VectorX& q) {
  Data data(model);
  forward_kinematics(model, data, q);
  std::vector<Vector3> out;
  for (int c : soles) out.push_back(data.body_placement[set[c].body].act_point(set[c].placement.translation));
  return out;
}

// The margins of every active spatial sole at a sample: lift, edges, friction and spin all strictly positive.
void check_admissible(const Model& model, const ContactSet& set, const Ground& ground, const ContactSample& s,
                      const std::vector<int>& soles) {
  Data data(model);
  forward_kinematics(model, data, s.q);
  for (int c : soles) {
    const Matrix3 rotation = contact_frame_rotation(set[c], data.body_placement[set[c].body], ground);
    const SoleWrenchMargins m = sole_wrench_margins(set[c], rotation, s.forces[c]);
    CHECK(m.lift > 0.0);
    for (int e = 0; e < m.edges; ++e) CHECK(m.edge[e] > 0.0);
    CHECK(m.slip > 0.0);
    CHECK(m.spin > 0.0);
  }
}


}  // namespace

TEST_CASE("the toe biped's split soles: rear and toe soles meet under the toe joint, the toes' soles lie above the "
          "ground when the toe is bent up", "[hybrid][spatial][toe_biped]") {
  const Model model = hernandez();
  const ToeBipedFeet feet = toe_biped_feet(model);
  REQUIRE(feet.set.size() > 4);
  const VectorX q = toe_biped_standing(model, ToeBipedStance{});
  Data data(model);
  forward_kinematics(model, data, q);
  for (const int rear : {feet.rear[0], feet.rear[1]}) {
    const Contact& c = feet.set[rear];
    for (const Vector2& p : c.polygon) {
      const Vector3 w = data.body_placement[c.body].act_point(c.placement.act_point(Vector3(p.x(), p.y(), 0.0)));
      CHECK(std::abs(w.z()) < 1e-12);   // flat on the ground
    }
  }
  for (int side = 0; side < 2; ++side) {
    const Contact& toe = feet.set[feet.toe[side]];
    const Contact& rear = feet.set[feet.rear[side]];
    double lowest = 1e9;
    for (const Vector2& p : toe.polygon) {
      const Vector3 w = data.body_placement[toe.body].act_point(toe.placement.act_point(Vector3(p.x(), p.y(), 0.0)));
      lowest = std::min(lowest, w.z());
    }
    CHECK(lowest > 1e-5);   // 0.04235 (1 − cos 2°) = 2.6e-5 m under the toe joint
    CHECK(lowest < 1e-4);
    // With the toe at 0 the toe sole's heel edge is the rear sole's toe edge.
    VectorX q0 = q;
    q0[model.q_index(side == 0 ? "r_toe" : "l_toe")] = 0.0;
    forward_kinematics(model, data, q0);
    const Vector3 toe_heel = data.body_placement[toe.body].act_point(toe.placement.act_point(
        Vector3(toe.polygon[0].x(), toe.polygon[0].y(), 0.0)));
    const Vector3 rear_toe = data.body_placement[rear.body].act_point(rear.placement.act_point(
        Vector3(rear.polygon[1].x(), rear.polygon[1].y(), 0.0)));
    CHECK((toe_heel - rear_toe).norm() < 1e-12);
    forward_kinematics(model, data, q);
  }
}

TEST_CASE("the toe biped stands 5 s on its rear soles under PD and gravity compensation, and recovers from a push",
          "[hybrid][spatial][simulator][toe_biped]") {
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
  const bool pushed = GENERATE(false, true);
  INFO((pushed ? "pushed" : "at rest"));
  // The push: the waist moving at 3 cm/s forward and 1.5 cm/s to the left (base frame = world at the start).
  if (pushed) {
    v.segment<3>(3) = Vector3(0.03, 0.015, 0.0);
    forward_kinematics(model, data, q);
    project_to_constraints(model, data, feet.set, stand, ground, q, v);
  }
  IntegratorOptions io;
  io.kind = IntegratorKind::FixedStep;
  io.sample_interval = 0.05;
  ContactSimulator sim(model, feet.set, ground, {}, controller,
                       ContactSimulatorOptions::from(io, DriftControl::critically_damped(20.0), false));
  const std::vector<double> x0 = sim.start(0.0, q, v, stand);
  const double duration = 5.0;
  const Run run = simulate_run(sim, x0, duration, io);
  INFO(run.result.message);
  INFO(event_log(sim));
  REQUIRE(run.result.completed());
  CHECK(sim.events().empty());   // no sole lifts, tips, slips or lands: the toes never touch
  REQUIRE(run.samples.back().time == Approx(duration));
  const double weight = model.total_mass() * kGravity;
  const std::vector<int> rear = {feet.rear[0], feet.rear[1]};
  const std::vector<Vector3> soles0 = sole_positions(model, feet.set, rear, q);
  for (const ContactSample& s : run.samples) {
    // The soles where they started (they stick); the weight on them (up to the push's vertical accelerations).
    const std::vector<Vector3> soles = sole_positions(model, feet.set, rear, s.q);
    for (int k = 0; k < 2; ++k) CHECK((soles[k] - soles0[k]).norm() < 1e-9);
    CHECK(!s.forces[feet.toe[0]].active);
    CHECK(!s.forces[feet.toe[1]].active);
    if (!pushed) {
      CHECK((s.q.head<3>() - q.head<3>()).norm() < 1e-9);
      CHECK((s.com - run.samples.front().com).norm() < 1e-9);
      CHECK(std::abs(s.forces[rear[0]].normal + s.forces[rear[1]].normal - weight) < 1e-9 * weight);
    }
    check_admissible(model, feet.set, ground, s, rear);
  }
  // After the push the robot is back at rest at its posture (PD + g converges: Takegaki–Arimoto).
  const ContactSample& last = run.samples.back();
  CHECK((last.q.head<3>() - q.head<3>()).norm() < 1e-4);
  CHECK(last.v.norm() < 1e-3);
  CHECK(std::abs(last.forces[rear[0]].normal + last.forces[rear[1]].normal - weight) < 1e-3 * weight);
}
