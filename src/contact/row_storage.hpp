// Internal: storage for the row builder (assemble_constraint_rows) sized once, for the derivative classes that build
// a mode's rows J and Ĵ themselves (constrained_dynamics_derivatives.hpp, impact_derivatives.hpp).
#pragma once

#include <algorithm>
#include <vector>

#include "constraint_rows.hpp"

namespace heeltoe::detail {

struct RowStorage {
  MatrixX jacobian, force_jacobian;   // J, Ĵ (capacity × nv)
  VectorX bias, position;             // γ (unused here), C(q) (capacity)
  std::vector<int> contact;           // per row
  std::vector<RowKind> kind;          // per row
  std::vector<double> friction;       // per row
  std::vector<Vector3> force, torque; // per row: its world force and torque directions (constraint_rows.hpp)
  Matrix3X point_jacobian;            // scratch (3 × nv)
  Matrix6X frame_jacobian;            // scratch (6 × nv)

  // Capacity: the contact set's most rows, at most ConstrainedDynamics::kMaxActiveRows (at least 1).
  static int capacity_for(const ContactSet& contacts) {
    return std::max(1, std::min<int>(ConstrainedDynamics::kMaxActiveRows, contacts.max_rows()));
  }

  RowStorage(const Model& model, const ContactSet& contacts) {
    const int nv = model.nv(), capacity = capacity_for(contacts);
    jacobian.setZero(capacity, nv);
    force_jacobian.setZero(capacity, nv);
    bias.setZero(capacity);
    position.setZero(capacity);
    contact.assign(capacity, -1);
    kind.assign(capacity, RowKind::Normal);
    friction.assign(capacity, 0.0);
    force.assign(capacity, Vector3::Zero());
    torque.assign(capacity, Vector3::Zero());
    point_jacobian.setZero(3, nv);
    frame_jacobian.setZero(6, nv);
  }

  // The rows of the active contacts of `modes` at the placements in data, without their biases; returns m.
  int assemble(const Model& model, const Data& data, const ContactSet& contacts, const ContactModes& modes,
               const Ground& ground) {
    return assemble_constraint_rows(model, data, VectorX(), false, contacts, modes, ground,
                                    {jacobian, force_jacobian, bias, position, contact.data(), kind.data(),
                                     friction.data(), force.data(), torque.data(), point_jacobian, frame_jacobian});
  }
};

}  // namespace heeltoe::detail
