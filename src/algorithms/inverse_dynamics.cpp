// Recursive Newton–Euler algorithm (RBDA Table 5.1), with gravity as a uniform acceleration of the world.
#include "heeltoe/algorithms/inverse_dynamics.hpp"

#include "heeltoe/model/joint_calc.hpp"

namespace heeltoe {

namespace {

// τ = RNEA(q, v, a) into `tau`; v or a may be null (taken as zero). q null: the joint transforms and placements in
// data are current (a forward_kinematics or crba at q has just run) and are used as they are; then, without v, the
// twists in data are left as they are too.
void newton_euler(const Model& model, Data& data, const double* q, const double* v, const double* a,
                  VectorX& tau) {
  const Vector3& g = model.gravity();
  data.body_gravity[0] = g;
  // Forward pass: placements, twists, accelerations and body forces (RBDA Eq. 5.7–5.9).
  for (int b = 1; b < model.nbodies(); ++b) {
    const int p = model.parent(b), iv = model.v_index(b);
    Transform& x = data.joint_transform[b];
    // Gravity in body coordinates: carried down the tree by the joint rotations when q is given (no world
    // placements needed), else from the world placements in data.
    Vector3 g_body;
    if (q) {
      joint_transform(model, b, q + model.q_index(b), x);
      g_body.noalias() = x.rotation.transpose() * data.body_gravity[p];
      data.body_gravity[b] = g_body;
    } else {
      g_body.noalias() = data.body_placement[b].rotation.transpose() * g;
    }
    const Inertia& inertia = model.body_inertia(b);
    // Twist and acceleration as locals, stored once (RBDA Eq. 5.7–5.8 with c_J = 0). Without v and a (gravity
    // alone) every body's acceleration is zero: the parent's is not carried down.
    Vector6 vb = Vector6::Zero();
    Vector6 ab = v || a ? x.act_motion_inverse(data.body_acceleration[p]) : Vector6::Zero();
    if (v) {
      const Vector6 sv = joint_motion(model, b, v + iv);
      vb = x.act_motion_inverse(data.body_velocity[p]) + sv;
      ab += cross_motion(vb, sv);
    }
    if (a) ab += joint_motion(model, b, a + iv);
    if (q || v) data.body_velocity[b] = vb;
    data.body_acceleration[b] = ab;
    // f = I (a − a_g) + v ×* I v, with the gravity field a_g = (0, g) seen in body coordinates.
    ab.tail<3>() -= g_body;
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

const VectorX& nonlinear_effects_from_kinematics(const Model& model, Data& data, ConstVectorRef v) {
  check_vector(v, model.nv(), "v", "nonlinear_effects_from_kinematics");
  newton_euler(model, data, nullptr, v.data(), nullptr, data.nonlinear);
  return data.nonlinear;
}

const VectorX& gravity_from_kinematics(const Model& model, Data& data) {
  newton_euler(model, data, nullptr, nullptr, nullptr, data.gravity_torque);
  return data.gravity_torque;
}

VectorX joint_damping_torque(const Model& model, ConstVectorRef v) {
  check_vector(v, model.nv(), "v", "joint_damping_torque");
  return model.damping().cwiseProduct(v);
}

}  // namespace heeltoe
