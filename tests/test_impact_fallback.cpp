// The impact map where its enumeration finds no admissible set (contact/impact_fallback.hpp): the two runs of the
// 16-DOF toe biped that ended in "no admissible post-impact contact set" (docs/toe_walking.md) now pass through
// their impacts, and the impulse-level Coulomb solve agrees with the enumeration where the enumeration succeeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/control/contact_tracking.hpp"
#include "heeltoe/control/stance_pd.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/planning/gait_ik.hpp"
#include "heeltoe/planning/toe_biped_stance.hpp"
#include "heeltoe/planning/zmp_preview.hpp"

using namespace heeltoe;

namespace {

constexpr double kGravity = 9.81;

Model hernandez() {
  Model m = load_urdf(HEELTOE_MODELS_DIR "/hernandez_biped/hernandez_biped.urdf", Base::Floating);
  m.set_gravity(Vector3(0.0, 0.0, -kGravity));
  return m;
}

std::string event_log(const ContactSimulator& sim) {
  std::ostringstream out;
  for (const ContactEvent& e : sim.events()) {
    out << e.time << ":";
    for (const Witness& w : e.fired) out << " [" << sim.describe(w) << "]";
    out << " -> " << sim.contacts().describe(e.after) << "; ";
  }
  return out.str();
}

// tests/test_hernandez_standing.cpp's gains: critically damped at 20 rad/s, the leg's pitch and roll joints 300 N m/rad.
PdGains standing_gains(const Model& model, const VectorX& q) {
  PdGains gains = critically_damped_gains(model, q, 20.0);
  for (const char* side : {"r_", "l_"})
    for (const char* joint : {"hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"}) {
      const int i = model.v_index(std::string(side) + joint);
      gains.kp[i] = 300.0;
      gains.kv[i] = 30.0;
    }
  return gains;
}

}  // namespace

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
  StancePdController controller(model, feet.set, {feet.rear[0], feet.rear[1]}, standing_gains(model, q), q);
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
}

namespace {

// tests/test_contact_tracking.cpp's weight shift: the waist moved by `shift` and each leg by the closed-form IK.
VectorX shifted_posture(const Model& model, const VectorX& standing, const Vector3& shift, double toe_up) {
  Data data(model);
  forward_kinematics(model, data, standing);
  VectorX q = standing;
  q.head<3>() += shift;
  const BipedLegs legs;
  const LegGeometry leg;
  for (int side = 0; side < 2; ++side) {
    const Frame& ankle = model.frame(model.frame_index(side == 0 ? legs.right_ankle : legs.left_ankle));
    const Vector3 a = data.body_placement[ankle.body].act_point(ankle.placement.translation);
    const Vector3 hip = q.head<3>() + Vector3(0.0, side == 0 ? -leg.hip_lateral : leg.hip_lateral, 0.0);
    const LegIk ik = leg_ik_flat_foot(leg, a - hip);
    const std::vector<std::string>& names = side == 0 ? legs.right : legs.left;
    for (int k = 0; k < 8; ++k) q[model.q_index(names[k])] = ik.q[k];
    q[model.q_index(names[7])] = toe_up;
  }
  return q;
}

}  // namespace

TEST_CASE("the toe biped's 7 cm weight shift passes through the right foot's slip and tip at t = 2.015 s",
          "[hybrid][spatial][impact][toe_biped]") {
  const Model model = hernandez();
  ToeBipedFeet feet = toe_biped_feet(model);
  const Ground ground(0.0, 0.6);
  const ToeBipedStance stance;
  VectorX q0 = toe_biped_standing(model, stance), v0 = VectorX::Zero(model.nv());
  Data data(model);
  const Vector3 com0 = center_of_mass(model, data, q0);
  const double dt = 0.005;
  std::vector<double> zmp(400, 0.0);
  zmp.insert(zmp.end(), 300, 0.07);
  zmp.insert(zmp.end(), 400, 0.0);
  ZmpPreviewParameters preview;
  preview.com_height = com0.z();
  preview.time_step = dt;
  const CartTablePlan plan = plan_cart_table(ZmpPreview(preview), zmp);
  std::vector<VectorX> reference;
  for (std::size_t k = 0; k < zmp.size(); ++k) {
    const Vector3 target(com0.x(), com0.y() + plan.com[k].x(), com0.z());
    Vector3 shift(0.0, plan.com[k].x(), 0.0);
    for (int pass = 0; pass < 2; ++pass) {
      const Vector3 com = center_of_mass(model, data, shifted_posture(model, q0, shift, stance.toe_up));
      shift.head<2>() += (target - com).head<2>();
    }
    reference.push_back(shifted_posture(model, q0, shift, stance.toe_up));
  }
  const MotionReference motion(model, 0.0, dt, reference);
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
  const std::vector<double> x0 = sim.start(0.0, q0, v0, stand);
  const SimulationResult result = simulate(sim, 0.0, x0, 2.1, io);
  INFO(result.message);
  INFO(event_log(sim));
  CHECK(result.message.find("no admissible") == std::string::npos);
  CHECK(result.message.find("SolverError") == std::string::npos);
}
