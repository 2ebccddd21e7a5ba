// PD + desired gravity compensation distributed over the stance contacts.
#include "heeltoe/control/stance_pd.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "heeltoe/algorithms/inverse_dynamics.hpp"
#include "heeltoe/algorithms/jacobian.hpp"
#include "heeltoe/algorithms/kinematics.hpp"

namespace heeltoe {

StancePdController::StancePdController(const Model& model, const ContactSet& contacts, const std::vector<int>& stance,
                                       const PdGains& gains, const VectorX& q_desired)
    : model_(model), gains_(gains), q_desired_(q_desired) {
  const char* where = "StancePdController";
  check_vector(q_desired, model.nq(), "q_desired", where);
  const PdGravityController check(model, gains);   // the gains' sizes and signs
  const int nv = model.nv();
  actuated_.assign(nv, 1);
  for (int b = 1; b < model.nbodies(); ++b)
    if (model.joint_type(b) == JointType::Floating)
      for (int k = 0; k < 6; ++k) actuated_[model.v_index(b) + k] = 0;
  // The stance rows at q_d: Jᵀ (nv × m), a sole's frame rows [ω; ṗ], a point's velocity rows.
  Data data(model);
  forward_kinematics(model, data, q_desired);
  int m = 0;
  for (int c : stance) {
    if (c < 0 || c >= contacts.size())
      throw ArgumentError(std::string(where) + ": stance contact index " + std::to_string(c) + " is out of range");
    m += contacts[c].kind == ContactKind::Point ? 3 : 6;
  }
  MatrixX jt = MatrixX::Zero(nv, m);
  int r = 0;
  for (int c : stance) {
    const Contact& k = contacts[c];
    if (k.kind == ContactKind::Point) {
      Matrix3X j(3, nv);
      point_jacobian_from_kinematics(model, data, k.body, k.placement.translation, j);
      jt.middleCols(r, 3) = j.transpose();
      r += 3;
    } else {
      Matrix6X j(6, nv);
      frame_jacobian_from_kinematics(model, data, k.frame, ReferenceFrame::World, j);
      jt.middleCols(r, 6) = j.transpose();
      r += 6;
    }
  }
  // λ_g: the least-norm solution of the unactuated rows of g = Jᵀ λ; then τ_g = g − Jᵀ λ_g.
  const VectorX g = gravity(model, data, q_desired);
  int nu = 0;
  for (char a : actuated_) nu += a ? 0 : 1;
  MatrixX base_rows(nu, m);
  VectorX base_gravity(nu);
  for (int i = 0, u = 0; i < nv; ++i)
    if (!actuated_[i]) {
      base_rows.row(u) = jt.row(i);
      base_gravity[u++] = g[i];
    }
  stance_wrenches_ = VectorX::Zero(m);
  if (nu > 0) {
    const Eigen::FullPivLU<MatrixX> lu(base_rows * base_rows.transpose());
    if (lu.rank() < nu)
      throw ArgumentError(std::string(where) + ": the stance contacts cannot carry the robot's weight (their base rows "
                          "have rank " + std::to_string(lu.rank()) + " < " + std::to_string(nu) + ")");
    stance_wrenches_ = base_rows.transpose() * lu.solve(base_gravity);
  }
  gravity_torque_ = g - jt * stance_wrenches_;
  for (int i = 0; i < nv; ++i)
    if (!actuated_[i]) gravity_torque_[i] = 0.0;
}

void StancePdController::torque(double, ConstVectorRef q, ConstVectorRef v, const ContactSensors&, Data&,
                                Eigen::Ref<VectorX> tau) {
  // τ = Sᵀ [K_p (q_d − q) − K_v v] + τ_g on each 1-DOF joint; the floating base unactuated.
  tau.setZero();
  for (int b = 1; b < model_.nbodies(); ++b) {
    if (model_.joint_type(b) == JointType::Floating) continue;
    const int iq = model_.q_index(b), iv = model_.v_index(b);
    tau[iv] = gains_.kp[iv] * (q_desired_[iq] - q[iq]) - gains_.kv[iv] * v[iv] + gravity_torque_[iv];
  }
}

}  // namespace heeltoe
