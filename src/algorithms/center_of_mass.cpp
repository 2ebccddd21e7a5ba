// Centre of mass, its velocity and its Jacobian from subtree masses and first moments.
#include "heeltoe/algorithms/center_of_mass.hpp"

#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/model/joint_calc.hpp"

namespace heeltoe {

namespace {

// Subtree mass and world first moment Σ m c of every body (leaves to root), and the robot's centre of mass.
void subtree_moments(const Model& model, Data& data) {
  for (int b = 0; b < model.nbodies(); ++b) {
    const Inertia& in = model.body_inertia(b);
    data.subtree_mass[b] = b == 0 ? 0.0 : in.mass;
    data.subtree_first_moment[b] = b == 0 ? Vector3::Zero() : Vector3(in.mass * data.body_placement[b].act_point(in.com));
  }
  for (int b = model.nbodies() - 1; b >= 1; --b) {
    data.subtree_mass[model.parent(b)] += data.subtree_mass[b];
    data.subtree_first_moment[model.parent(b)] += data.subtree_first_moment[b];
  }
  if (data.subtree_mass[0] <= 0.0) throw ArgumentError("center_of_mass: the model has no mass");
  data.com = data.subtree_first_moment[0] / data.subtree_mass[0];
}

}  // namespace

const Vector3& center_of_mass(const Model& model, Data& data, ConstVectorRef q) {
  check_vector(q, model.nq(), "q", "center_of_mass");
  forward_kinematics(model, data, q);
  subtree_moments(model, data);
  return data.com;
}

const Vector3& center_of_mass_velocity(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  check_vector(q, model.nq(), "q", "center_of_mass_velocity");
  check_vector(v, model.nv(), "v", "center_of_mass_velocity");
  forward_kinematics(model, data, q, v);
  return center_of_mass_velocity_from_kinematics(model, data);
}

const Vector3& center_of_mass_velocity_from_kinematics(const Model& model, Data& data) {
  subtree_moments(model, data);
  // ċ = Σ m_b ċ_b / M, each body's centre moving with its twist.
  Vector3 momentum = Vector3::Zero();
  for (int b = 1; b < model.nbodies(); ++b) {
    const Inertia& in = model.body_inertia(b);
    const Vector6& vb = data.body_velocity[b];
    momentum += in.mass * (data.body_placement[b].rotation * (vb.tail<3>() + vb.head<3>().cross(in.com)));
  }
  data.com_velocity = momentum / data.subtree_mass[0];
  return data.com_velocity;
}

const Matrix3X& center_of_mass_jacobian(const Model& model, Data& data, ConstVectorRef q) {
  check_vector(q, model.nq(), "q", "center_of_mass_jacobian");
  forward_kinematics(model, data, q);
  subtree_moments(model, data);
  // Column of joint j: the subtree it carries moves with S_j = [ω; v_O]: Σ m (v_O + ω × c) = m_sub v_O + ω × Σ m c.
  const double total = data.subtree_mass[0];
  for (int j = 1; j < model.nbodies(); ++j) {
    const int jv = model.v_index(j);
    for (int k = 0; k < model.joint_nv(j); ++k) {
      const Vector6 s = data.body_placement[j].act_motion(joint_motion_column(model, j, k));
      data.com_jacobian.col(jv + k) =
          (data.subtree_mass[j] * s.tail<3>() + s.head<3>().cross(data.subtree_first_moment[j])) / total;
    }
  }
  return data.com_jacobian;
}

}  // namespace heeltoe
