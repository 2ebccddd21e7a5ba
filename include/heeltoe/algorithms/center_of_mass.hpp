// Centre of mass of the whole robot, its velocity and its Jacobian.
#pragma once

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

// World position of the centre of mass (3), also in data.com.
const Vector3& center_of_mass(const Model& model, Data& data, ConstVectorRef q);
// Position and velocity (data.com, data.com_velocity); returns the velocity.
const Vector3& center_of_mass_velocity(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);
// The same from the placements and twists of a forward_kinematics(q, v) already in `data`.
const Vector3& center_of_mass_velocity_from_kinematics(const Model& model, Data& data);
// J_com (3 × nv): ċ = J_com v, in data.com_jacobian (data.com also set).
const Matrix3X& center_of_mass_jacobian(const Model& model, Data& data, ConstVectorRef q);

}  // namespace heeltoe
