// Before a dynamic run: every joint of the model moves some mass or rotational inertia about its axis. A joint whose
// links beyond it carry none (a massless last link) makes the mass matrix singular, and the run would stop at its
// first step with "the mass matrix is not positive definite" and no joint named; here the joint and its link are.
#pragma once

#include <string>

#include "heeltoe/algorithms/mass_matrix.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/model/data.hpp"
#include "heeltoe/model/model.hpp"

namespace heeltoe::cli {

// Throws ModelError naming `source`, the joint and its link. M_ii (at the neutral configuration) is the inertia the
// joint's subtree presents about its axis; it is zero exactly when that subtree has no mass or inertia to move.
inline void check_every_joint_moves_mass(const Model& model, const std::string& source) {
  Data data(model);
  const MatrixX& mass = crba(model, data, model.neutral_configuration());
  const double largest = mass.diagonal().cwiseAbs().maxCoeff();
  for (int b = 1; b < model.nbodies(); ++b)
    for (int k = 0; k < model.joint_nv(b); ++k) {
      const int i = model.v_index(b) + k;
      if (mass(i, i) > 1e-12 * largest) continue;
      throw ModelError(source + ": joint '" + model.joint_name(b) + "' moves no mass: link '" + model.body_name(b) +
                       "' and the links beyond it have no mass or no inertia about its axis, so its acceleration is "
                       "undetermined (give the link its mass and inertia)");
    }
}

}  // namespace heeltoe::cli
