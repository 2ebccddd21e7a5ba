// The 16-DOF toe biped (models/hernandez_biped) on a floating base under gravity, and the event log of a contact
// simulator's run for a failing check's message: shared by the toe biped's tests.
#pragma once

#include <sstream>
#include <string>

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

}  // namespace heeltoe::test
