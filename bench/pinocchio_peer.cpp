// Pinocchio 4.1 header-only, compiled here with the same flags as heeltoe (-O3 -march=native).
#include "pinocchio_peer.hpp"

#include <map>
#include <stdexcept>

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/constrained-dynamics.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/serialization/model.hpp>

namespace bench {

struct PinocchioPeer::Impl {
  pinocchio::Model model;
  std::unique_ptr<pinocchio::Data> data;
  pinocchio::FrameIndex frame = 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian;
  std::vector<pinocchio::RigidConstraintModel, Eigen::aligned_allocator<pinocchio::RigidConstraintModel>> contacts;
  std::vector<pinocchio::RigidConstraintData, Eigen::aligned_allocator<pinocchio::RigidConstraintData>> contact_data;
  pinocchio::ProximalSettings exact{1e-12, 0.0, 1};
};

PinocchioPeer::PinocchioPeer(const std::string& archive, const std::string& frame) : impl_(new Impl) {
  impl_->model.loadFromText(archive);
  impl_->data.reset(new pinocchio::Data(impl_->model));
  if (!impl_->model.existFrame(frame)) throw std::runtime_error(archive + ": no frame named " + frame);
  impl_->frame = impl_->model.getFrameId(frame);
  impl_->jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, impl_->model.nv);
  for (pinocchio::JointIndex i = 1; i < static_cast<pinocchio::JointIndex>(impl_->model.njoints); ++i) {
    const auto& j = impl_->model.joints[i];
    joints_.push_back({impl_->model.names[i], j.shortname(), j.idx_q(), j.nq(), j.idx_v(), j.nv()});
  }
}

PinocchioPeer::~PinocchioPeer() = default;

int PinocchioPeer::nq() const { return impl_->model.nq; }
int PinocchioPeer::nv() const { return impl_->model.nv; }

std::string PinocchioPeer::type_summary() const {
  std::map<std::string, int> count;
  for (const PeerJoint& j : joints_) ++count[j.type];
  std::string s;
  for (const auto& [type, n] : count) s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + type;
  return s;
}

const Eigen::VectorXd& PinocchioPeer::rnea(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                           const Eigen::VectorXd& a) {
  return pinocchio::rnea(impl_->model, *impl_->data, q, v, a);
}

const Eigen::MatrixXd& PinocchioPeer::crba(const Eigen::VectorXd& q) {
  return pinocchio::crba(impl_->model, *impl_->data, q);
}

const Eigen::VectorXd& PinocchioPeer::aba(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                          const Eigen::VectorXd& tau) {
  return pinocchio::aba(impl_->model, *impl_->data, q, v, tau);
}

const Eigen::MatrixXd& PinocchioPeer::crba_world(const Eigen::VectorXd& q) {
  return pinocchio::crba(impl_->model, *impl_->data, q, pinocchio::Convention::WORLD);
}

const Eigen::VectorXd& PinocchioPeer::aba_world(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                const Eigen::VectorXd& tau) {
  return pinocchio::aba(impl_->model, *impl_->data, q, v, tau, pinocchio::Convention::WORLD);
}

void PinocchioPeer::rnea_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  pinocchio::computeRNEADerivatives(impl_->model, *impl_->data, q, v, a);
}
const PinocchioPeer::RowMatrixXd& PinocchioPeer::dtau_dq() const { return impl_->data->dtau_dq; }
const PinocchioPeer::RowMatrixXd& PinocchioPeer::dtau_dv() const { return impl_->data->dtau_dv; }
const Eigen::MatrixXd& PinocchioPeer::mass_upper() const { return impl_->data->M; }

void PinocchioPeer::aba_derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& tau) {
  pinocchio::computeABADerivatives(impl_->model, *impl_->data, q, v, tau);
}
const PinocchioPeer::RowMatrixXd& PinocchioPeer::ddq_dq() const { return impl_->data->ddq_dq; }
const PinocchioPeer::RowMatrixXd& PinocchioPeer::ddq_dv() const { return impl_->data->ddq_dv; }
const PinocchioPeer::RowMatrixXd& PinocchioPeer::minv() const { return impl_->data->Minv; }

const Eigen::Matrix<double, 6, Eigen::Dynamic>& PinocchioPeer::frame_jacobian(const Eigen::VectorXd& q) {
  pinocchio::computeFrameJacobian(impl_->model, *impl_->data, q, impl_->frame, pinocchio::LOCAL_WORLD_ALIGNED,
                                  impl_->jacobian);
  return impl_->jacobian;
}

const Eigen::Matrix<double, 6, Eigen::Dynamic>& PinocchioPeer::frame_jacobian_all_joints(const Eigen::VectorXd& q) {
  pinocchio::computeJointJacobians(impl_->model, *impl_->data, q);
  pinocchio::getFrameJacobian(impl_->model, *impl_->data, impl_->frame, pinocchio::LOCAL_WORLD_ALIGNED,
                              impl_->jacobian);
  return impl_->jacobian;
}

void PinocchioPeer::set_contact_frames(const std::vector<std::string>& frames) {
  impl_->contacts.clear();
  impl_->contact_data.clear();
  for (const std::string& name : frames) {
    if (!impl_->model.existFrame(name)) throw std::runtime_error("no frame named " + name);
    const pinocchio::Frame& f = impl_->model.frames[impl_->model.getFrameId(name)];
    impl_->contacts.emplace_back(pinocchio::CONTACT_6D, impl_->model, f.parentJoint, f.placement, pinocchio::LOCAL);
    impl_->contact_data.emplace_back(impl_->contacts.back());
  }
  pinocchio::initConstraintDynamics(impl_->model, *impl_->data, impl_->contacts, impl_->contact_data);
}

const Eigen::VectorXd& PinocchioPeer::constraint_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                          const Eigen::VectorXd& tau) {
  return pinocchio::constraintDynamics(impl_->model, *impl_->data, q, v, tau, impl_->contacts, impl_->contact_data,
                                       impl_->exact);
}

}  // namespace bench
