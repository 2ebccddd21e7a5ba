// The 16-DOF toe biped (models/hernandez_biped) on a floating base under gravity, and the event log of a contact
// simulator's run for a failing check's message, the standing gains: shared by the toe biped's tests.
#pragma once

#include <sstream>
#include <string>

#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/io/urdf.hpp"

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

}  // namespace heeltoe::test
