// The Pinocchio side of the benchmark, behind a plain interface so that only pinocchio_peer.cpp includes Pinocchio.
//
// That file is one heavy translation unit (header-only Pinocchio, -O3 -march=native: minutes and gigabytes to
// compile); heeltoe's side never includes it, so changing heeltoe recompiles only heeltoe. Vectors are in
// Pinocchio's own conventions (free-flyer v = [linear; angular], continuous joints with nq = 2, 6-D rows
// [linear; angular]); bench_main.cpp maps them to heeltoe's by joint name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bench {

// One joint of the Pinocchio model (the universe excluded), in its tree order.
struct PeerJoint {
  std::string name;
  std::string type;   // Pinocchio's short name, e.g. JointModelRY, JointModelFreeFlyer
  int idx_q, nq, idx_v, nv;
};

class PinocchioPeer {
 public:
  // Pinocchio keeps the derivatives and M⁻¹ row-major.
  using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // Loads a model saved by Pinocchio's Model.saveToText (bench/prepare_models.py) and selects `frame` for the
  // Jacobian calls.
  PinocchioPeer(const std::string& archive, const std::string& frame);
  ~PinocchioPeer();

  int nq() const;
  int nv() const;
  const std::vector<PeerJoint>& joints() const { return joints_; }
  std::string type_summary() const;

  // pinocchio::rnea: τ (nv).
  const Eigen::VectorXd& rnea(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
  // pinocchio::crba (Convention::LOCAL, the default): M, upper triangle only (nv × nv).
  const Eigen::MatrixXd& crba(const Eigen::VectorXd& q);
  // pinocchio::aba (Convention::LOCAL, the default): q̈ (nv).
  const Eigen::VectorXd& aba(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau);
  // The same two in Convention::WORLD (quantities kept in world coordinates; faster on some models and machines).
  const Eigen::MatrixXd& crba_world(const Eigen::VectorXd& q);
  const Eigen::VectorXd& aba_world(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau);
  // pinocchio::computeRNEADerivatives(q, v, a): ∂τ/∂q, ∂τ/∂v and M (upper triangle) in the peer's data, then read
  // with the accessors below (nv × nv each).
  void rnea_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
  const RowMatrixXd& dtau_dq() const;
  const RowMatrixXd& dtau_dv() const;
  const Eigen::MatrixXd& mass_upper() const;
  // pinocchio::computeABADerivatives(q, v, τ): ∂q̈/∂q, ∂q̈/∂v and M⁻¹ (nv × nv each; M⁻¹ as Pinocchio leaves it).
  void aba_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau);
  const RowMatrixXd& ddq_dq() const;
  const RowMatrixXd& ddq_dv() const;
  const RowMatrixXd& minv() const;
  // pinocchio::computeFrameJacobian(q, frame, LOCAL_WORLD_ALIGNED): placements of the frame's supporting joints
  // only, then the 6 × nv Jacobian, rows [linear; angular].
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& frame_jacobian(const Eigen::VectorXd& q);
  // pinocchio::computeJointJacobians(q) then getFrameJacobian(frame, LOCAL_WORLD_ALIGNED): placements of every
  // joint and all nv joint columns in world coordinates, then the frame's 6 × nv Jacobian.
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& frame_jacobian_all_joints(const Eigen::VectorXd& q);
  // One RigidConstraintModel CONTACT_6D (LOCAL) per frame, then initConstraintDynamics.
  void set_contact_frames(const std::vector<std::string>& frames);
  // pinocchio::constraintDynamics(q, v, τ) with those contacts and exact proximal settings (mu = 0, one iteration):
  // q̈ (nv).
  const Eigen::VectorXd& constraint_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                             const Eigen::VectorXd& tau);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<PeerJoint> joints_;
};

}  // namespace bench
