// jcalc: how each joint type moves (RBDA Table 4.1). The one switch over joint types that the algorithms share.
//
// Every joint's motion subspace S is constant in the child (body) coordinates, so the joint bias c_J = Ṡ q̇ is zero:
// S = [axis; 0] for revolute, [0; axis] for prismatic, the 6×6 identity for a floating base (v = (ω, v)).
#pragma once

#include "heeltoe/model/model.hpp"
#include "heeltoe/spatial/axis_rotation.hpp"

namespace heeltoe {

// out = P · Rot_k(θ) for a rotation about coordinate axis k, given c = cos θ and s = sin θ: only columns
// i = k+1 and j = k+2 (mod 3) of P change, col_i = c P_i + s P_j and col_j = c P_j − s P_i (12 products, not 27).
inline void rotate_about_coordinate_axis(const Matrix3& p, int k, double c, double s, Matrix3& out) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  out.col(k) = p.col(k);
  out.col(i) = c * p.col(i) + s * p.col(j);
  out.col(j) = c * p.col(j) - s * p.col(i);
}

// out = body b in its parent body for any joint type: joint placement · X_J(q_b) (RBDA Table 4.1). Out of line.
void joint_transform_any(const Model& model, int b, const double* qb, Transform& out);

// The same, written into `out` (no temporary), with the common case inline: a revolute joint about ±e_k is a
// rotation by ±q about e_k.
inline void joint_transform(const Model& model, int b, const double* qb, Transform& out) {
  const int k = model.joint_axis_index(b);
  if (model.joint_type(b) != JointType::Revolute || k < 0) return joint_transform_any(model, b, qb, out);
  const Transform& placement = model.joint_placement(b);
  const double s = model.joint_axis(b)[k] * std::sin(qb[0]), c = std::cos(qb[0]);
  rotate_about_coordinate_axis(placement.rotation, k, c, s, out.rotation);
  out.translation = placement.translation;
}

inline Transform joint_transform(const Model& model, int b, const double* qb) {
  Transform out;
  joint_transform(model, b, qb, out);
  return out;
}

// The body's world placement from its parent's and its joint transform x: out = parent · x (Transform::set_product),
// with 12 products instead of 27 for the rotation when x turns about a coordinate axis (Model::joint_rotation_axis):
// the same numbers.
inline void compose_body_placement(const Model& model, int b, const Transform& parent, const Transform& x,
                                   Transform& out) {
  const int k = model.joint_rotation_axis(b);
  if (k >= 0) set_product_about_axis(parent, x, k, out);
  else out.set_product(parent, x);
}

// For a 1-DOF joint whose S is ±e_r, a single coordinate of the 6-D vector (axis ±e_k: r = k for revolute, 3 + k
// for prismatic): r, with the sign joint_axis(b)[k]. Otherwise (any other axis, a floating base) −1.
inline int joint_motion_index(const Model& model, int b) {
  const int k = model.joint_axis_index(b);
  if (k < 0) return -1;
  return model.joint_type(b) == JointType::Prismatic ? 3 + k : k;
}

// S q̇ (6): the joint's contribution to the body twist, body coordinates.
inline Vector6 joint_motion(const Model& model, int b, const double* vb) {
  Vector6 m = Vector6::Zero();
  switch (model.joint_type(b)) {
    case JointType::Revolute: m.head<3>() = model.joint_axis(b) * vb[0]; break;
    case JointType::Prismatic: m.tail<3>() = model.joint_axis(b) * vb[0]; break;
    case JointType::Floating: m = Eigen::Map<const Vector6>(vb); break;
  }
  return m;
}

// Column k of S (6), body coordinates.
inline Vector6 joint_motion_column(const Model& model, int b, int k) {
  Vector6 s = Vector6::Zero();
  switch (model.joint_type(b)) {
    case JointType::Revolute: s.head<3>() = model.joint_axis(b); break;
    case JointType::Prismatic: s.tail<3>() = model.joint_axis(b); break;
    case JointType::Floating: s[k] = 1.0; break;
  }
  return s;
}

// Column k of S moved by the transform (R, p) of body b (e.g. its world placement): act_motion(R, p, column k of S).
// For a joint about or along ±e_k, R's column k itself: the same numbers as the general product without its
// multiplications by zero.
inline Vector6 joint_motion_column_moved(const Model& model, int b, int k, const Matrix3& r, const Vector3& p) {
  const int axis = model.joint_axis_index(b);
  Vector6 out;
  if (axis >= 0 && model.joint_type(b) == JointType::Revolute) {
    out.head<3>() = model.joint_axis(b)[axis] * r.col(axis);
    out.tail<3>() = p.cross(out.head<3>());
  } else if (axis >= 0 && model.joint_type(b) == JointType::Prismatic) {
    out.head<3>().setZero();
    out.tail<3>() = model.joint_axis(b)[axis] * r.col(axis);
  } else {
    out = act_motion(r, p, joint_motion_column(model, b, k));
  }
  return out;
}

// Sᵀ f for 1-DOF joints (the joint force a spatial force f exerts); for a floating base, component k of f.
inline double joint_force(const Model& model, int b, const Vector6& f, int k = 0) {
  switch (model.joint_type(b)) {
    case JointType::Revolute: return model.joint_axis(b).dot(f.head<3>());
    case JointType::Prismatic: return model.joint_axis(b).dot(f.tail<3>());
    case JointType::Floating: return f[k];
  }
  return 0.0;
}

}  // namespace heeltoe
