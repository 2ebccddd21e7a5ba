// Composite-rigid-body algorithm (RBDA §6.2–6.3, Table 6.2), in world-aligned coordinates.
//
// Entry H_ij of the mass matrix, for joint j in the subtree of joint i, is S_iᵀ Ic_i S_j, with Ic_i the composite
// inertia of the subtree of body i. Table 6.2 evaluates it in body coordinates and carries F = Ic_j S_j up the tree,
// one joint transform per ancestor. Here every quantity is expressed once in one frame instead, with world axes and
// its origin at the root body (close to the robot, so that the inertias about it stay well conditioned however far
// the robot walks): each body's inertia is transformed once, composites are plain sums, and each entry of H is one
// 6-D dot product S_iᵀ F_j.
#include "heeltoe/algorithms/mass_matrix.hpp"

#include "heeltoe/model/joint_calc.hpp"

namespace heeltoe {

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  check_vector(q, model.nq(), "q", "crba");
  // Placements.
  for (int b = 1; b < model.nbodies(); ++b) {
    joint_transform(model, b, q.data() + model.q_index(b), data.joint_transform[b]);
    compose_body_placement(model, b, data.body_placement[model.parent(b)], data.joint_transform[b],
                           data.body_placement[b]);
  }
  return crba_from_kinematics(model, data);
}

const MatrixX& crba_from_kinematics(const Model& model, Data& data) {
  const int nb = model.nbodies();
  MatrixX& mass = data.mass_matrix;
  auto& force = data.crba_force;
  // Entries between joints on different branches are zero from Data's construction and never written here.
  // Each body's own inertia in the common frame C: world axes, origin at body 1's origin.
  const Vector3 origin = nb > 1 ? data.body_placement[1].translation : Vector3::Zero();
  for (int b = 1; b < nb; ++b) {
    const Transform& placement = data.body_placement[b];
    model.body_origin_inertia(b).transform_to(placement.rotation, placement.translation - origin,
                                               data.composite_inertia[b]);
  }

  // Leaves to root: Ic_b is complete once its children have been added to it.
  for (int b = nb - 1; b >= 1; --b) {
    const int iv = model.v_index(b), nvb = model.joint_nv(b);
    const int last = model.subtree_end(b);
    const int ncols = model.v_index(last) + model.joint_nv(last) - iv;   // velocity coordinates of the subtree
    const Matrix3& rotation = data.body_placement[b].rotation;
    const Vector3 position = data.body_placement[b].translation - origin;
    // S in C, and F = Ic S (RBDA Eq. 6.26 in Table 6.2).
    Vector6 s[6];
    for (int k = 0; k < nvb; ++k) {
      s[k] = joint_motion_column_moved(model, b, k, rotation, position);
      force.col(iv + k) = data.composite_inertia[b].momentum(s[k]);
    }
    // Columns of H against the whole subtree (its F columns are all in C): H_jb = F_jᵀ S_b (RBDA Eq. 6.26). Eigen's
    // product, whose order of sums the shipped scenarios' results depend on (docs/benchmarks.md, 2026-12-17).
    for (int k = 0; k < nvb; ++k)
      mass.col(iv + k).segment(iv, ncols).noalias() = force.middleCols(iv, ncols).transpose() * s[k];
    // The other triangle.
    for (int k = 0; k < nvb; ++k)
      for (int j = iv + k + 1; j < iv + ncols; ++j) mass(iv + k, j) = mass(j, iv + k);
    // Ic_parent = Ic_parent + Ic_b: both in C, no transform (RBDA Eq. 6.25 in a common frame).
    const int p = model.parent(b);
    if (p > 0) data.composite_inertia[p] += data.composite_inertia[b];
  }
  return mass;
}

}  // namespace heeltoe
