// Model: the kinematic tree of a robot, built once by ModelBuilder (or a loader) and read-only afterwards.
//
// Body 0 is the world. Every other body b = 1 … nbodies()−1 hangs from its parent body parent(b) < b by joint b, so
// bodies and joints share one index, in the depth-first order of the tree. A fixed joint does not create a body: its
// child's inertia is merged into the parent body and its frame kept as a named Frame. Every body and joint is also a
// frame, so look-ups by name work for links, joints and points alike.
#pragma once

#include <string>
#include <vector>

#include "heeltoe/core/error.hpp"
#include "heeltoe/model/joint.hpp"
#include "heeltoe/spatial/inertia.hpp"

namespace heeltoe {

enum class FrameKind { Body, Joint, Fixed, Point };

// A named frame rigidly attached to a body.
struct Frame {
  std::string name;
  int body = 0;               // the body it moves with
  Transform placement;        // the frame in that body's coordinates
  FrameKind kind = FrameKind::Point;
};

class ModelBuilder;

class Model {
 public:
  const std::string& name() const { return name_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int nbodies() const { return static_cast<int>(parent_.size()); }   // including the world (body 0)
  int njoints() const { return nbodies() - 1; }                       // moving joints (fixed ones are merged)

  // Per body b (index 0 is the world and carries nothing).
  int parent(int b) const { return parent_[b]; }
  JointType joint_type(int b) const { return type_[b]; }
  const Vector3& joint_axis(int b) const { return axis_[b]; }
  // The coordinate axis k (0, 1, 2) that a 1-DOF joint's axis lies along, axis = ±e_k exactly, or −1 for any other
  // axis (and for a floating base). Lets the algorithms take the cheap path for the usual x/y/z joints.
  int joint_axis_index(int b) const { return axis_index_[b]; }
  // The coordinate axis k that the rotation of the joint transform (placement · X_J(q)) always turns about, or −1:
  // k = joint_axis_index(b) for a revolute joint about ±e_k whose placement has the identity rotation exactly, 0
  // for a prismatic joint whose placement has the identity rotation (its rotation is the identity, a turn by 0).
  // Lets the recursions apply the joint transform as a rotation about e_k (spatial/axis_rotation.hpp).
  int joint_rotation_axis(int b) const { return rotation_axis_[b]; }
  const Transform& joint_placement(int b) const { return placement_[b]; }  // joint frame in the parent body
  const Inertia& body_inertia(int b) const { return inertia_[b]; }         // merged inertia, body coordinates
  const OriginInertia& body_origin_inertia(int b) const { return origin_inertia_[b]; }  // the same about the origin
  int q_index(int b) const { return q_index_[b]; }
  int v_index(int b) const { return v_index_[b]; }
  int joint_nq(int b) const { return heeltoe::joint_nq(type_[b]); }
  int joint_nv(int b) const { return heeltoe::joint_nv(type_[b]); }
  const std::string& joint_name(int b) const { return joint_name_[b]; }
  const std::string& body_name(int b) const { return body_name_[b]; }
  const std::vector<int>& children(int b) const { return children_[b]; }
  // Last body of the subtree rooted at b: the subtree is the index range [b, subtree_end(b)].
  int subtree_end(int b) const { return subtree_end_[b]; }

  // Per velocity coordinate (nv): viscous damping, limits.
  const VectorX& damping() const { return damping_; }
  const VectorX& velocity_limit() const { return velocity_limit_; }
  const VectorX& effort_limit() const { return effort_limit_; }
  // Per position coordinate (nq): limits (infinite where none, and on the quaternion of a floating base).
  const VectorX& lower_limit() const { return lower_; }
  const VectorX& upper_limit() const { return upper_; }

  // Names of the moving joints in tree order, and their coordinates.
  std::vector<std::string> joint_names() const;
  int joint_index(const std::string& joint) const;   // body index of a moving joint; throws if unknown
  int q_index(const std::string& joint) const;
  int v_index(const std::string& joint) const;
  // Names of each coordinate: "joint" for 1-DOF joints, "joint.x" … "joint.qw" / "joint.wx" … "joint.vz" for a
  // floating base.
  std::vector<std::string> q_names() const;
  std::vector<std::string> v_names() const;

  // Frames: every body, every joint, every fixed link and every point added by name.
  int nframes() const { return static_cast<int>(frames_.size()); }
  const Frame& frame(int f) const { return frames_[f]; }
  int frame_index(const std::string& name) const;    // throws ModelError naming the frame if unknown
  bool has_frame(const std::string& name) const;

  // Gravity acceleration in the world frame (m/s², default (0, 0, −9.81)).
  const Vector3& gravity() const { return gravity_; }
  void set_gravity(const Vector3& g) { gravity_ = g; }
  double total_mass() const { return total_mass_; }

  // A configuration at the joints' zero: identity quaternion for floating bases.
  VectorX neutral_configuration() const;

 private:
  friend class ModelBuilder;
  std::string name_;
  int nq_ = 0, nv_ = 0;
  std::vector<int> parent_;
  std::vector<JointType> type_;
  std::vector<Vector3> axis_;
  std::vector<int> axis_index_;
  std::vector<int> rotation_axis_;
  std::vector<Transform> placement_;
  std::vector<Inertia> inertia_;
  std::vector<OriginInertia> origin_inertia_;
  std::vector<int> q_index_, v_index_, subtree_end_;
  std::vector<std::string> joint_name_, body_name_;
  std::vector<std::vector<int>> children_;
  VectorX damping_, velocity_limit_, effort_limit_, lower_, upper_;
  std::vector<Frame> frames_;
  Vector3 gravity_ = Vector3(0.0, 0.0, -9.81);
  double total_mass_ = 0.0;
};

// λ(i) for every velocity coordinate i (nv): the previous coordinate of the same joint, else the last coordinate of
// the parent joint; −1 for the first coordinate of a joint hanging from the world. Coordinate i's ancestors in the
// tree are λ(i), λ(λ(i)), … (the sparsity of M, RBDA §6.5).
std::vector<int> coordinate_parents(const Model& model);

}  // namespace heeltoe
