// Recursive Newton–Euler algorithm (RBDA Table 5.1), with gravity as a uniform acceleration of the world.
#include "heeltoe/algorithms/inverse_dynamics.hpp"

#include "heeltoe/model/joint_calc.hpp"

namespace heeltoe {

namespace {

// τ = RNEA(q, v, a) into `tau`; v or a may be null (taken as zero).
void newton_euler(const Model& model, Data& data, const double* q, const double* v, const double* a,
                  VectorX& tau) {
  const Vector3& g = model.gravity();
  // Forward pass: placements, twists, accelerations and body forces (RBDA Eq. 5.7–5.9).
  for (int b = 1; b < model.nbodies(); ++b) {
    const int p = model.parent(b), iv = model.v_index(b);
    Transform& x = data.joint_transform[b];
    joint_transform(model, b, q + model.q_index(b), x);
    data.body_placement[b].set_product(data.body_placement[p], x);
    const Inertia& inertia = model.body_inertia(b);
    // Twist and acceleration as locals, stored once (RBDA Eq. 5.7–5.8 with c_J = 0).
    Vector6 vb = Vector6::Zero();
    Vector6 ab = x.act_motion_inverse(data.body_acceleration[p]);
    if (v) {
      const Vector6 sv = joint_motion(model, b, v + iv);
      vb = x.act_motion_inverse(data.body_velocity[p]) + sv;
      ab += cross_motion(vb, sv);
    }
    if (a) ab += joint_motion(model, b, a + iv);
    data.body_velocity[b] = vb;
    data.body_acceleration[b] = ab;
    // f = I (a − a_g) + v ×* I v, with the gravity field a_g = (0, g) seen in body coordinates.
    ab.tail<3>().noalias() -= data.body_placement[b].rotation.transpose() * g;
    Vector6 f = inertia.momentum(ab);
    if (v) f += cross_force(vb, inertia.momentum(vb));
    data.body_force[b] = f;
  }
  // Backward pass: τ_b = Sᵀ f_b, f_parent += parentX_b* f_b (RBDA Eq. 5.10–5.11).
  for (int b = model.nbodies() - 1; b >= 1; --b) {
    const int iv = model.v_index(b);
    for (int k = 0; k < model.joint_nv(b); ++k) tau[iv + k] = joint_force(model, b, data.body_force[b], k);
    const int p = model.parent(b);
    if (p > 0) data.body_force[p] += data.joint_transform[b].act_force(data.body_force[b]);
  }
}

}  // namespace

const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) {
  check_vector(q, model.nq(), "q", "rnea");
  check_vector(v, model.nv(), "v", "rnea");
  check_vector(a, model.nv(), "a", "rnea");
  newton_euler(model, data, q.data(), v.data(), a.data(), data.tau);
  return data.tau;
}

const VectorX& nonlinear_effects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  check_vector(q, model.nq(), "q", "nonlinear_effects");
  check_vector(v, model.nv(), "v", "nonlinear_effects");
  newton_euler(model, data, q.data(), v.data(), nullptr, data.nonlinear);
  return data.nonlinear;
}

const VectorX& gravity(const Model& model, Data& data, ConstVectorRef q) {
  check_vector(q, model.nq(), "q", "gravity");
  newton_euler(model, data, q.data(), nullptr, nullptr, data.gravity_torque);
  return data.gravity_torque;
}

const VectorX& gravity_from_kinematics(const Model& model, Data& data) {
  const int nb = model.nbodies();
  const Vector3& g = model.gravity();
  // Moments about body 1's origin (close to the robot, wherever it walks), world axes.
  const Vector3 origin = nb > 1 ? data.body_placement[1].translation : Vector3::Zero();
  data.subtree_mass[0] = 0.0;
  data.subtree_first_moment[0].setZero();
  for (int b = 1; b < nb; ++b) {
    const Inertia& in = model.body_inertia(b);
    data.subtree_mass[b] = in.mass;
    data.subtree_first_moment[b] = in.mass * (data.body_placement[b].act_point(in.com) - origin);
  }
  // Leaves to root: the subtree of b is complete when b is reached (parent < child); g_b = −S_bᵀ f_b with the
  // subtree's gravity wrench f_b = [Σ m c × g; (Σ m) g] and S_b in world axes about the origin.
  VectorX& tau = data.gravity_torque;
  for (int b = nb - 1; b >= 1; --b) {
    const Transform& placement = data.body_placement[b];
    const Vector3 moment = data.subtree_first_moment[b].cross(g), force = data.subtree_mass[b] * g;
    const int iv = model.v_index(b);
    for (int k = 0; k < model.joint_nv(b); ++k) {
      const Vector6 s = act_motion(placement.rotation, placement.translation - origin, joint_motion_column(model, b, k));
      tau[iv + k] = -(s.head<3>().dot(moment) + s.tail<3>().dot(force));
    }
    const int p = model.parent(b);
    data.subtree_mass[p] += data.subtree_mass[b];
    data.subtree_first_moment[p] += data.subtree_first_moment[b];
  }
  return tau;
}

VectorX joint_damping_torque(const Model& model, ConstVectorRef v) {
  check_vector(v, model.nv(), "v", "joint_damping_torque");
  return model.damping().cwiseProduct(v);
}

}  // namespace heeltoe
