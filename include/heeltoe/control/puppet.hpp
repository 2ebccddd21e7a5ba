// The puppet input of seed 001 (Eq. 25–27): two forces pulling the lifting knee and the head, turned into joint
// torques through Jacobian transposes.
//
//   τ = J_Kᵀ f_K + J_Hᵀ f_H                                                                           (Eq. 25)
//   f_K = A_K cos(2π (t − T) / P),   A_K = [0, 4.0, 40.0] N (paper axes), P = 2.9 s                   (Eq. 26)
//   f_H = [0, 0.49, 4.8] N (paper axes)                                                               (Eq. 27)
//
// The paper walks along its y axis: its (x, y, z) force components map to our (y, x, z), so A_K = (4.0, 0, 40.0)
// and f_H = (0.49, 0, 4.8) in heeltoe's world axes (x forward, z up).
//
// J_K and J_H are Jacobians "from the supporting foot": the velocity of the swing knee (of the head) relative to the
// support foot, as if that foot were the fixed root. In heeltoe's fixed tree, joint j's column is
// σ_j (S_j of the point), with σ_j = +1 when the joint lies between the support foot and the point going away from
// the support foot in the tree's parent → child direction, −1 when it is crossed child → parent, 0 off the path.
// Each force acts only through the joints the paper names (role numbers of biped.hpp): f_K through joints 0, 1, 2, 3
// and f_H through 0, 1, 2, 6, 7, 8. Joint 0 (the toe pivot) has no actuator and is skipped; joint 6 (the swing
// ankle) is not on the path from the support foot to the head, so its column is zero (see the model README for
// the reading). All of this is data in PuppetParameters.
//
// T (phase origin) restarts every step: it is the time of the last entry into phase IV, when the front foot lands
// flat and becomes the support foot; until the first phase IV it is the start time of the run. At t = T the knee
// force is largest, lifting the knee of the leg that is about to swing.
#pragma once

#include <array>
#include <vector>

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/control/biped.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

struct PuppetParameters {
  double period = 2.9;                                        // P (s), Eq. 26
  Vector3 knee_force_amplitude = Vector3(4.0, 0.0, 40.0);     // A_K (N), world axes
  Vector3 head_force = Vector3(0.49, 0.0, 4.8);               // f_H (N), world axes
  std::vector<int> knee_force_joints = {0, 1, 2, 3};          // paper joint numbers carrying f_K
  std::vector<int> head_force_joints = {0, 1, 2, 6, 7, 8};    // paper joint numbers carrying f_H
  // Seed 001 says f_K acts "until the floating foot attaches to the ground": read literally, f_K stops when the
  // swing foot, having left the ground, touches it again, and starts again with the next step (T). false: Eq. 26
  // as a formula, f_K at every t (the default reading; docs/results_maeba.md compares the two).
  bool knee_force_until_contact = false;
};

class PuppetController {
 public:
  // Resolves the layout's names in the model (ModelError naming the missing joint or frame) and checks the joint
  // numbers (ArgumentError). The model must outlive the controller.
  PuppetController(const Model& model, const PuppetParameters& parameters = PuppetParameters(),
                   const BipedLayout& layout = BipedLayout::maeba());

  // Eq. 25 at time t: joint torques (nv; zero on the base coordinates) with leg `support` (0 or 1) supporting and
  // phase origin T = phase_origin. Runs forward_kinematics(q) on data. Does not allocate.
  // knee_force = false leaves f_K out (the literal reading once the swing foot has attached).
  void torque(Data& data, ConstVectorRef q, double t, double phase_origin, int support, Eigen::Ref<VectorX> tau,
              bool knee_force = true) const;
  // The same from the placements of a forward_kinematics already run on data at q (a caller that needs the
  // kinematics anyway, such as the walking feedback controller). Does not allocate.
  void torque_from_kinematics(const Data& data, double t, double phase_origin, int support,
                              Eigen::Ref<VectorX> tau, bool knee_force = true) const;

  // f_K(t) of Eq. 26 (N, world axes).
  Vector3 knee_force(double t, double phase_origin) const;
  const PuppetParameters& parameters() const { return parameters_; }

  // One joint of a path from the support foot, with its sign σ_j.
  struct JointSign {
    int body = 0;     // joint (body) index
    int sign = 0;     // σ_j
  };

 private:
  // Adds Σ σ_j (S_j at the frame's origin)ᵀ f to tau over `joints`, from the placements of the last forward
  // kinematics: the Jacobian-transpose map "from the support foot" of Eq. 25.
  void add_force(const Data& data, const std::vector<JointSign>& joints, int frame, const Vector3& force,
                 Eigen::Ref<VectorX> tau) const;

  const Model& model_;
  PuppetParameters parameters_;
  std::array<int, 2> knee_frame_{}, head_frame_{};             // per support leg: the swing knee frame, the head
  std::array<std::vector<JointSign>, 2> knee_joints_, head_joints_;
};

// Signs σ_j of the joints on the path from body `from` to body `to` (σ = +1 crossing parent → child, −1 child →
// parent); joints off the path are absent.
std::vector<PuppetController::JointSign> path_joint_signs(const Model& model, int from, int to);

}  // namespace heeltoe
