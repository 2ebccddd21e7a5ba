// Forward kinematics (RBDA §4.4 and Table 5.1's forward pass without dynamics).
#include "heeltoe/algorithms/kinematics.hpp"

#include "heeltoe/model/joint_calc.hpp"

namespace heeltoe {

namespace {

// Placements of every body: parent placement composed with the joint transform.
void placements(const Model& model, Data& data, ConstVectorRef q) {
  for (int b = 1; b < model.nbodies(); ++b) {
    joint_transform(model, b, q.data() + model.q_index(b), data.joint_transform[b]);
    compose_body_placement(model, b, data.body_placement[model.parent(b)], data.joint_transform[b],
                           data.body_placement[b]);
  }
}

}  // namespace

void support_path_kinematics(const Model& model, Data& data, ConstVectorRef q, int body) {
  check_vector(q, model.nq(), "q", "support_path_kinematics");
  check_index(body, model.nbodies(), "body", "support_path_kinematics");
  // The path from `body` up to the root, then its placements root first (the arithmetic of placements()).
  int* path = data.support_path.data();
  int n = 0;
  for (int b = body; b > 0; b = model.parent(b)) path[n++] = b;
  while (n > 0) {
    const int b = path[--n];
    joint_transform(model, b, q.data() + model.q_index(b), data.joint_transform[b]);
    compose_body_placement(model, b, data.body_placement[model.parent(b)], data.joint_transform[b],
                           data.body_placement[b]);
  }
}

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q) {
  check_vector(q, model.nq(), "q", "forward_kinematics");
  placements(model, data, q);
}

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  check_vector(q, model.nq(), "q", "forward_kinematics");
  check_vector(v, model.nv(), "v", "forward_kinematics");
  placements(model, data, q);
  // Twists: v_b = bX_parent v_parent + S q̇ (RBDA Eq. 5.7 forward pass).
  for (int b = 1; b < model.nbodies(); ++b) {
    data.body_velocity[b] = data.joint_transform[b].act_motion_inverse(data.body_velocity[model.parent(b)]) +
                            joint_motion(model, b, v.data() + model.v_index(b));
  }
}

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) {
  check_vector(a, model.nv(), "a", "forward_kinematics");
  forward_kinematics(model, data, q, v);
  // Accelerations: a_b = bX_parent a_parent + S q̈ + v_b × S q̇ (RBDA Eq. 5.8, c_J = 0).
  for (int b = 1; b < model.nbodies(); ++b) {
    const Vector6 sv = joint_motion(model, b, v.data() + model.v_index(b));
    data.body_acceleration[b] = data.joint_transform[b].act_motion_inverse(data.body_acceleration[model.parent(b)]) +
                                joint_motion(model, b, a.data() + model.v_index(b)) +
                                cross_motion(data.body_velocity[b], sv);
  }
}

void update_frame_placements(const Model& model, Data& data) {
  for (int f = 0; f < model.nframes(); ++f) {
    const Frame& frame = model.frame(f);
    data.frame_placement[f] = data.body_placement[frame.body] * frame.placement;
  }
}

Transform frame_placement(const Model& model, Data& data, ConstVectorRef q, const std::string& frame) {
  const int f = model.frame_index(frame);
  check_vector(q, model.nq(), "q", "frame_placement");
  forward_kinematics(model, data, q);
  return frame_placement(model, data, f);
}

Transform frame_placement(const Model& model, const Data& data, int f) {
  check_index(f, model.nframes(), "frame", "frame_placement");
  const Frame& frame = model.frame(f);
  return data.body_placement[frame.body] * frame.placement;
}

Vector6 frame_velocity(const Model& model, const Data& data, int f) {
  check_index(f, model.nframes(), "frame", "frame_velocity");
  const Frame& frame = model.frame(f);
  const Matrix3& r = data.body_placement[frame.body].rotation;
  const Vector6& vb = data.body_velocity[frame.body];
  const Vector3& p = frame.placement.translation;
  // Velocity of the frame's origin: v + ω × p (body coordinates), then rotated to world axes.
  return spatial(r * vb.head<3>(), r * (vb.tail<3>() + vb.head<3>().cross(p)));
}

Vector6 frame_acceleration(const Model& model, const Data& data, int f) {
  check_index(f, model.nframes(), "frame", "frame_acceleration");
  const Frame& frame = model.frame(f);
  const Matrix3& r = data.body_placement[frame.body].rotation;
  const Vector6& vb = data.body_velocity[frame.body];
  const Vector6& ab = data.body_acceleration[frame.body];
  const Vector3& p = frame.placement.translation;
  const Vector3 w = vb.head<3>();
  // Classical acceleration of a body point: a + ω̇ × p + ω × (v + ω × p) (spatial to classical, RBDA §2.11).
  const Vector3 point_velocity = vb.tail<3>() + w.cross(p);
  return spatial(r * ab.head<3>(), r * (ab.tail<3>() + ab.head<3>().cross(p) + w.cross(point_velocity)));
}

}  // namespace heeltoe
