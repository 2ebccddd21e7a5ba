// Kinetic and potential energy and the total spatial momentum of the robot.
#pragma once

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

// T = ½ vᵀ M v = Σ ½ v_bᵀ I_b v_b (J).
double kinetic_energy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);
// V = −Σ m_b g·c_b (J): zero at world height 0 for gravity (0, 0, −g), rising with height.
double potential_energy(const Model& model, Data& data, ConstVectorRef q);
// The same two from the placements and twists in `data` (a forward_kinematics(q, v) at the state, or q alone for V),
// without computing them again.
double kinetic_energy_from_kinematics(const Model& model, const Data& data);
double potential_energy_from_kinematics(const Model& model, const Data& data);
// Total spatial momentum [angular about the world origin; linear] in world coordinates (6).
Vector6 total_momentum(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

}  // namespace heeltoe
