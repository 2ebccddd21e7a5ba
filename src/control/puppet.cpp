// The puppet input (seed 001 Eq. 25–27): Jacobian-transpose torques of a knee force and a head force.
#include "heeltoe/control/puppet.hpp"

#include <cmath>

#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/model/joint_calc.hpp"

namespace heeltoe {

std::vector<PuppetController::JointSign> path_joint_signs(const Model& model, int from, int to) {
  // Ancestor joints of each end (a body's own joint included); the common ones do not move one end relative to
  // the other.
  std::vector<int> from_chain(model.nbodies(), 0), to_chain(model.nbodies(), 0);
  for (int b = from; b > 0; b = model.parent(b)) from_chain[b] = 1;
  for (int b = to; b > 0; b = model.parent(b)) to_chain[b] = 1;
  std::vector<PuppetController::JointSign> path;
  for (int b = 1; b < model.nbodies(); ++b) {
    if (to_chain[b] && !from_chain[b]) path.push_back({b, +1});
    if (from_chain[b] && !to_chain[b]) path.push_back({b, -1});
  }
  return path;
}

PuppetController::PuppetController(const Model& model, const PuppetParameters& parameters,
                                   const BipedLayout& layout)
    : model_(model), parameters_(parameters) {
  if (!(parameters.period > 0.0) || !std::isfinite(parameters.period))
    throw ArgumentError("PuppetController: period " + std::to_string(parameters.period) + " must be positive");
  if (!parameters.knee_force_amplitude.allFinite() || !parameters.head_force.allFinite())
    throw ArgumentError("PuppetController: the knee force amplitude and the head force must be finite");
  for (int support = 0; support < 2; ++support) {
    const int foot = model.frame(model.frame_index(layout.legs[support].sole)).body;
    knee_frame_[support] = model.frame_index(layout.legs[1 - support].knee_frame);
    head_frame_[support] = model.frame_index(layout.head_frame);
    // Keep the path joints the paper names for each force (role numbers → this leg's joint names).
    auto select = [&](const std::vector<int>& numbers, int frame) {
      std::vector<int> wanted(model.nbodies(), 0);
      for (int number : numbers) {
        const std::string name = layout.paper_joint(number, support);
        if (!name.empty()) wanted[model.joint_index(name)] = 1;
      }
      std::vector<JointSign> out;
      for (const JointSign& j : path_joint_signs(model, foot, model.frame(frame).body))
        if (wanted[j.body]) out.push_back(j);
      return out;
    };
    knee_joints_[support] = select(parameters.knee_force_joints, knee_frame_[support]);
    head_joints_[support] = select(parameters.head_force_joints, head_frame_[support]);
  }
}

Vector3 PuppetController::knee_force(double t, double phase_origin) const {
  // Eq. 26.
  return parameters_.knee_force_amplitude * std::cos(2.0 * M_PI * (t - phase_origin) / parameters_.period);
}

void PuppetController::add_force(const Data& data, const std::vector<JointSign>& joints, int frame,
                                 const Vector3& force, Eigen::Ref<VectorX> tau) const {
  const Frame& f = model_.frame(frame);
  const Vector3 p = data.body_placement[f.body].act_point(f.placement.translation);
  for (const JointSign& j : joints) {
    // σ_j times the point's velocity per unit joint rate: v_O + ω × p of the joint's world motion subspace.
    const Vector6 s = data.body_placement[j.body].act_motion(joint_motion_column(model_, j.body, 0));
    const Vector3 column = s.tail<3>() + s.head<3>().cross(p);
    tau[model_.v_index(j.body)] += j.sign * column.dot(force);
  }
}

void PuppetController::torque(Data& data, ConstVectorRef q, double t, double phase_origin, int support,
                              Eigen::Ref<VectorX> tau, bool knee_force) const {
  check_vector(q, model_.nq(), "q", "PuppetController::torque");
  if (tau.size() != model_.nv())
    throw ArgumentError("PuppetController::torque: tau has size " + std::to_string(tau.size()) + ", expected " +
                        std::to_string(model_.nv()));
  if (support != 0 && support != 1)
    throw ArgumentError("PuppetController::torque: support leg " + std::to_string(support) + " is not 0 or 1");
  forward_kinematics(model_, data, q);
  torque_from_kinematics(data, t, phase_origin, support, tau, knee_force);
}

void PuppetController::torque_from_kinematics(const Data& data, double t, double phase_origin, int support,
                                              Eigen::Ref<VectorX> tau, bool knee_force) const {
  if (tau.size() != model_.nv())
    throw ArgumentError("PuppetController::torque: tau has size " + std::to_string(tau.size()) + ", expected " +
                        std::to_string(model_.nv()));
  if (support != 0 && support != 1)
    throw ArgumentError("PuppetController::torque: support leg " + std::to_string(support) + " is not 0 or 1");
  tau.setZero();
  // Eq. 25: τ = J_Kᵀ f_K + J_Hᵀ f_H.
  if (knee_force) add_force(data, knee_joints_[support], knee_frame_[support], this->knee_force(t, phase_origin), tau);
  add_force(data, head_joints_[support], head_frame_[support], parameters_.head_force, tau);
}

}  // namespace heeltoe
