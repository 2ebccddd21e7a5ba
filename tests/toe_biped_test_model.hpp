// The 16-DOF toe biped (models/hernandez_biped) on a floating base under gravity, and the event log of a contact
// simulator's run for a failing check's message, the standing gains, a lateral weight shift's whole-body
// reference: shared by the toe biped's tests.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/io/urdf.hpp"
#include "heeltoe/planning/gait_ik.hpp"
#include "heeltoe/planning/zmp_preview.hpp"

namespace heeltoe::test {

// The robot on a floating base, gravity 9.81 m/s² along −z.
inline heeltoe::Model hernandez() {
  heeltoe::Model m = heeltoe::load_urdf(HEELTOE_MODELS_DIR "/hernandez_biped/hernandez_biped.urdf",
                                        heeltoe::Base::Floating);
  m.set_gravity(heeltoe::Vector3(0.0, 0.0, -9.81));
  return m;
}

// Every committed event: its time, the witnesses that fired and the modes after it.
inline std::string event_log(const heeltoe::ContactSimulator& sim) {
  std::ostringstream out;
  for (const heeltoe::ContactEvent& e : sim.events()) {
    out << e.time << ":";
    for (const heeltoe::Witness& w : e.fired) out << " [" << sim.describe(w) << "]";
    out << " -> " << sim.contacts().describe(e.after) << "; ";
  }
  return out.str();
}

// Gains: critically damped about each joint's own inertia in the tree (ω = 20 rad/s), but the hip, knee and ankle
// pitch and roll joints stiffer than the robot tipping over its ankles (m g h = 9.3 kg × 9.81 × 0.55 m ≈ 50 N m/rad):
// 300 N m/rad and 30 N m s/rad.
inline heeltoe::PdGains toe_biped_standing_gains(const heeltoe::Model& model, const heeltoe::VectorX& q) {
  heeltoe::PdGains gains = heeltoe::critically_damped_gains(model, q, 20.0);
  for (const char* side : {"r_", "l_"})
    for (const char* joint : {"hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"}) {
      const int i = model.v_index(std::string(side) + joint);
      gains.kp[i] = 300.0;
      gains.kv[i] = 30.0;
    }
  return gains;
}

// The standing posture with the waist moved by `shift` (world, the waist level) and each leg's joints by the
// closed-form IK that keeps its ankle where it stands, the toes at `toe_up`.
inline heeltoe::VectorX shifted_posture(const heeltoe::Model& model, const heeltoe::VectorX& standing,
                                        const heeltoe::Vector3& shift, double toe_up) {
  using namespace heeltoe;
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

// A lateral weight shift's reference every `dt`: the ZMP 2 s centred (a lead-in longer than the 1.6 s preview, so
// that the plan starts at rest), 1.5 s at y = `zmp_y` (m, + to the left), 2 s centred again; the CoM by preview
// control of the cart-table at the CoM's height; the waist moved with the CoM (two corrections of the waist for the
// legs' share of the CoM), the legs by shifted_posture.
struct WeightShift {
  std::vector<double> zmp;                   // the ZMP reference (lateral, m, from the start's CoM)
  heeltoe::CartTablePlan plan;               // the cart-table's CoM and ZMP (lateral)
  heeltoe::Vector3 com0;                     // the start's CoM (m)
  std::vector<heeltoe::VectorX> reference;   // the configurations, every dt
};
inline WeightShift weight_shift_reference(const heeltoe::Model& model, const heeltoe::VectorX& q0, double toe_up,
                                          double zmp_y, double dt) {
  using namespace heeltoe;
  Data data(model);
  WeightShift shift_plan;
  const Vector3 com0 = shift_plan.com0 = center_of_mass(model, data, q0);
  std::vector<double> zmp(static_cast<std::size_t>(std::lround(2.0 / dt)), 0.0);
  zmp.insert(zmp.end(), static_cast<std::size_t>(std::lround(1.5 / dt)), zmp_y);
  zmp.insert(zmp.end(), static_cast<std::size_t>(std::lround(2.0 / dt)), 0.0);
  ZmpPreviewParameters preview;
  preview.com_height = com0.z();
  preview.time_step = dt;
  const CartTablePlan plan = shift_plan.plan = plan_cart_table(ZmpPreview(preview), zmp);
  std::vector<VectorX>& reference = shift_plan.reference;
  for (std::size_t k = 0; k < zmp.size(); ++k) {
    const Vector3 target(com0.x(), com0.y() + plan.com[k].x(), com0.z());
    Vector3 shift(0.0, plan.com[k].x(), 0.0);
    for (int pass = 0; pass < 2; ++pass) {
      const Vector3 com = center_of_mass(model, data, shifted_posture(model, q0, shift, toe_up));
      shift.head<2>() += (target - com).head<2>();
    }
    reference.push_back(shifted_posture(model, q0, shift, toe_up));
  }
  shift_plan.zmp = zmp;
  return shift_plan;
}

}  // namespace heeltoe::test
