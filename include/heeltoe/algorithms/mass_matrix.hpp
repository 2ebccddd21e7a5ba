// Composite-rigid-body algorithm (RBDA Table 6.2): the joint-space mass matrix M(q).
#pragma once

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

// M(q) (nv × nv), both triangles filled, in data.mass_matrix. Also leaves placements in data.
const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q);
// The same M from the placements already in `data` (a forward_kinematics or crba at the q wanted), bit for bit.
const MatrixX& crba_from_kinematics(const Model& model, Data& data);

}  // namespace heeltoe
