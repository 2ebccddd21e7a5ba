// Data: size every workspace array once from the model.
#include "heeltoe/model/data.hpp"

namespace heeltoe {

Data::Data(const Model& model) {
  const int nb = model.nbodies(), nv = model.nv();
  joint_transform.assign(nb, Transform());
  body_placement.assign(nb, Transform());
  frame_placement.assign(model.nframes(), Transform());
  support_path.assign(nb, 0);
  body_velocity.assign(nb, Vector6::Zero());
  body_acceleration.assign(nb, Vector6::Zero());
  body_force.assign(nb, Vector6::Zero());
  body_gravity.assign(nb, Vector3::Zero());
  tau = VectorX::Zero(nv);
  nonlinear = VectorX::Zero(nv);
  gravity_torque = VectorX::Zero(nv);
  ddq = VectorX::Zero(nv);
  mass_matrix = MatrixX::Zero(nv, nv);
  composite_inertia.assign(nb, OriginInertia());
  crba_force.setZero(6, nv);
  articulated_inertia.assign(nb, Matrix6::Zero());
  bias_force.assign(nb, Vector6::Zero());
  velocity_product.assign(nb, Vector6::Zero());
  aba_u = Matrix6X::Zero(6, nv);
  aba_dinv.assign(nb, Matrix6::Zero());
  aba_u_force = VectorX::Zero(nv);
  joint_motion_world = Matrix6X::Zero(6, nv);
  jacobian = Matrix6X::Zero(6, nv);
  point_jacobian = Matrix3X::Zero(3, nv);
  com_jacobian = Matrix3X::Zero(3, nv);
  subtree_mass.assign(nb, 0.0);
  subtree_first_moment.assign(nb, Vector3::Zero());
  for (DynamicsDerivatives* d : {&rnea_partials, &aba_partials}) {
    d->d_dq = MatrixX::Zero(nv, nv);
    d->d_dv = MatrixX::Zero(nv, nv);
    d->d_du = MatrixX::Zero(nv, nv);
  }
  derivatives.velocity.assign(nb, Vector6::Zero());
  derivatives.acceleration.assign(nb, Vector6::Zero());
  derivatives.force.assign(nb, Vector6::Zero());
  derivatives.momentum.assign(nb, Vector6::Zero());
  derivatives.velocity_product.assign(nb, Vector6::Zero());
  derivatives.bias_force.assign(nb, Vector6::Zero());
  derivatives.inertia.assign(nb, OriginInertia());
  derivatives.coriolis.assign(nb, Matrix6::Zero());
  derivatives.motion = Matrix6X::Zero(6, nv);
  derivatives.psi_u.setZero(12, nv);
  derivatives.nu_s.setZero(12, nv);
  derivatives.p_q.setZero(12, nv);
  derivatives.g_e.setZero(12, nv);
  coordinate_parent = coordinate_parents(model);
  mass_factor = RowMatrixX::Zero(nv, nv);
  scratch_v = VectorX::Zero(nv);
}

}  // namespace heeltoe
