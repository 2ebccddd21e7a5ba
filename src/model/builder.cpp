// ModelBuilder: grow the tree body by body, merge fixed joints, validate, and put the bodies in depth-first order.
#include "heeltoe/model/builder.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace heeltoe {

namespace {

bool finite(const Transform& t) { return t.rotation.allFinite() && t.translation.allFinite(); }

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// k if the unit vector a is ±e_k exactly, else −1.
int coordinate_axis(const Vector3& a) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k]) == 1.0 && a[(k + 1) % 3] == 0.0 && a[(k + 2) % 3] == 0.0) return k;
  return -1;
}

// Model::joint_rotation_axis: k when placement · X_J(q) is a rotation about e_k for every q, else −1.
int rotation_axis(JointType type, int axis_index, const Transform& placement) {
  if (placement.rotation != Matrix3::Identity()) return -1;
  if (type == JointType::Prismatic) return 0;
  return type == JointType::Revolute ? axis_index : -1;
}

}  // namespace

ModelBuilder::ModelBuilder(std::string model_name, std::string world_name) {
  model_.name_ = std::move(model_name);
  // Body 0: the world.
  model_.parent_.push_back(-1);
  model_.type_.push_back(JointType::Revolute);
  model_.axis_.push_back(Vector3::Zero());
  model_.axis_index_.push_back(-1);
  model_.rotation_axis_.push_back(-1);
  model_.placement_.push_back(Transform());
  model_.inertia_.push_back(Inertia());
  model_.q_index_.push_back(0);
  model_.v_index_.push_back(0);
  model_.subtree_end_.push_back(0);
  model_.joint_name_.push_back("");
  model_.body_name_.push_back(world_name);
  model_.children_.emplace_back();
  model_.frames_.push_back(Frame{world_name, 0, Transform(), FrameKind::Body});
  names_.insert(world_name);
}

void ModelBuilder::check_new_name(const std::string& name, const char* what) const {
  if (name.empty()) throw ModelError("model '" + model_.name_ + "': a " + what + " has an empty name");
  if (names_.count(name))
    throw ModelError("model '" + model_.name_ + "': " + what + " name '" + name + "' is already used");
}

void ModelBuilder::check_placement(const Transform& placement, const std::string& where) const {
  if (!finite(placement)) throw ModelError(where + "origin is not finite");
  if (placement.translation.cwiseAbs().maxCoeff() > kMaxLength)
    throw ModelError(where + "origin " + fmt(placement.translation.cwiseAbs().maxCoeff()) + " m from its parent is " +
                     "beyond the " + fmt(kMaxLength) + " m a model may span");
}

void ModelBuilder::check_inertia(const Inertia& in, const std::string& body) const {
  const std::string where = "model '" + model_.name_ + "', link '" + body + "': ";
  if (!std::isfinite(in.mass) || !in.com.allFinite() || !in.rotational.allFinite())
    throw ModelError(where + "inertial values are not finite");
  if (in.mass < 0.0) throw ModelError(where + "negative mass " + fmt(in.mass));
  // Magnitudes beyond these overflow inside the algorithms (builder.hpp).
  if (in.mass > kMaxMass) throw ModelError(where + "mass " + fmt(in.mass) + " kg is above the limit of " + fmt(kMaxMass));
  if (in.com.cwiseAbs().maxCoeff() > kMaxLength)
    throw ModelError(where + "centre of mass " + fmt(in.com.cwiseAbs().maxCoeff()) + " m from the link frame is " +
                     "beyond the limit of " + fmt(kMaxLength) + " m");
  const Matrix3& i = in.rotational;
  const double largest = i.cwiseAbs().maxCoeff();
  if (largest > kMaxMass * kMaxLength * kMaxLength)
    throw ModelError(where + "inertia entry " + fmt(largest) + " kg m2 is above the limit of " +
                     fmt(kMaxMass * kMaxLength * kMaxLength));
  if (in.mass == 0.0 && largest > 0.0 && !allow_massless_inertia_)
    throw ModelError(where + "zero mass with a nonzero inertia tensor (largest entry " + fmt(largest) +
                     " kg m2): no body has rotational inertia without mass");
  // The tolerance of the checks below: 1e-9 of the link's rotational inertia about its frame's origin (its tensor's
  // size, the mass at the centre included), which covers the rounding of printed decimals (a point mass printed
  // with ixz = 1.4e-20) and refuses any tensor that is wrong by more than that.
  const double tol = 1e-9 * (largest + in.mass * in.com.squaredNorm());
  if ((i - i.transpose()).cwiseAbs().maxCoeff() > tol) throw ModelError(where + "inertia tensor is not symmetric");
  // Principal moments must be ≥ 0 and satisfy the triangle inequality I1 + I2 ≥ I3 (any rigid body does).
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(0.5 * (i + i.transpose()));
  const Vector3 p = eig.eigenvalues();
  if (p.minCoeff() < -tol)
    throw ModelError(where + "inertia tensor is not positive semidefinite (principal moment " + fmt(p.minCoeff()) +
                     ")");
  if (p[0] + p[1] < p[2] - tol)
    throw ModelError(where + "inertia tensor violates the triangle inequality (principal moments " + fmt(p[0]) +
                     ", " + fmt(p[1]) + ", " + fmt(p[2]) + ")");
}

int ModelBuilder::add_joint(int parent, const JointSpec& j, const std::string& body_name, const Inertia& inertia) {
  const std::string where = "model '" + model_.name_ + "', joint '" + j.name + "': ";
  if (parent < 0 || parent >= model_.nbodies())
    throw ModelError(where + "parent body index " + std::to_string(parent) + " does not exist");
  check_new_name(j.name, "joint");
  check_new_name(body_name, "link");
  if (j.name == body_name) throw ModelError(where + "the joint and its link have the same name");
  check_inertia(inertia, body_name);
  check_placement(j.placement, where);
  Vector3 axis = j.axis;
  if (j.type != JointType::Floating) {
    const double n = axis.norm();
    if (!std::isfinite(n) || n < 1e-12) throw ModelError(where + "axis is zero or not finite");
    axis /= n;
  }
  if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower > j.upper)
    throw ModelError(where + "lower limit " + fmt(j.lower) + " exceeds upper limit " + fmt(j.upper));
  if (!(j.damping >= 0.0) || !(j.damping <= kMaxDamping))
    throw ModelError(where + "damping " + fmt(j.damping) + " is negative, not finite or above the limit of " +
                     fmt(kMaxDamping));

  Model& m = model_;
  const int b = m.nbodies();
  m.parent_.push_back(parent);
  m.type_.push_back(j.type);
  m.axis_.push_back(axis);
  m.axis_index_.push_back(j.type == JointType::Floating ? -1 : coordinate_axis(axis));
  m.rotation_axis_.push_back(rotation_axis(j.type, m.axis_index_.back(), j.placement));
  m.placement_.push_back(j.placement);
  m.inertia_.push_back(inertia);
  m.q_index_.push_back(m.nq_);
  m.v_index_.push_back(m.nv_);
  m.subtree_end_.push_back(b);
  m.joint_name_.push_back(j.name);
  m.body_name_.push_back(body_name);
  m.children_.emplace_back();
  m.children_[parent].push_back(b);
  const int nq = heeltoe::joint_nq(j.type), nv = heeltoe::joint_nv(j.type);
  // Limits per coordinate: a floating base has none.
  const double inf = std::numeric_limits<double>::infinity();
  lower_.insert(lower_.end(), nq, nq == 1 ? j.lower : -inf);
  upper_.insert(upper_.end(), nq, nq == 1 ? j.upper : inf);
  damping_.insert(damping_.end(), nv, j.damping);
  velocity_limit_.insert(velocity_limit_.end(), nv, j.velocity_limit);
  effort_limit_.insert(effort_limit_.end(), nv, j.effort_limit);
  m.nq_ += nq;
  m.nv_ += nv;
  m.frames_.push_back(Frame{j.name, b, Transform(), FrameKind::Joint});
  m.frames_.push_back(Frame{body_name, b, Transform(), FrameKind::Body});
  names_.insert(j.name);
  names_.insert(body_name);
  return b;
}

int ModelBuilder::add_fixed(int parent, const std::string& joint_name, const Transform& placement,
                            const std::string& child_name, const Inertia& child_inertia) {
  const std::string where = "model '" + model_.name_ + "', fixed joint '" + joint_name + "': ";
  if (parent < 0 || parent >= model_.nbodies())
    throw ModelError(where + "parent body index " + std::to_string(parent) + " does not exist");
  check_new_name(joint_name, "joint");
  check_new_name(child_name, "link");
  check_inertia(child_inertia, child_name);
  check_placement(placement, where);
  // Merge the child's inertia into the parent body (the world absorbs whatever is fixed to it).
  if (parent != 0) model_.inertia_[parent] = model_.inertia_[parent] + child_inertia.transformed(placement);
  model_.frames_.push_back(Frame{joint_name, parent, placement, FrameKind::Fixed});
  model_.frames_.push_back(Frame{child_name, parent, placement, FrameKind::Fixed});
  names_.insert(joint_name);
  names_.insert(child_name);
  return model_.nframes() - 1;
}

int ModelBuilder::add_frame(int body, const std::string& name, const Transform& placement) {
  if (body < 0 || body >= model_.nbodies())
    throw ModelError("model '" + model_.name_ + "', frame '" + name + "': body index " + std::to_string(body) +
                     " does not exist");
  check_new_name(name, "frame");
  check_placement(placement, "model '" + model_.name_ + "', frame '" + name + "': ");
  model_.frames_.push_back(Frame{name, body, placement, FrameKind::Point});
  names_.insert(name);
  return model_.nframes() - 1;
}

int ModelBuilder::add_planar_base(const std::string& prefix, const std::string& body_name, const Inertia& inertia) {
  JointSpec jx;
  jx.name = prefix + "_x";
  jx.type = JointType::Prismatic;
  jx.axis = Vector3::UnitX();
  JointSpec jz = jx;
  jz.name = prefix + "_z";
  jz.axis = Vector3::UnitZ();
  JointSpec jp;
  jp.name = prefix + "_pitch";
  jp.type = JointType::Revolute;
  jp.axis = Vector3::UnitY();
  const int bx = add_joint(world, jx, prefix + "_x_link", Inertia());
  const int bz = add_joint(bx, jz, prefix + "_z_link", Inertia());
  return add_joint(bz, jp, body_name, inertia);
}

int ModelBuilder::add_floating_base(const std::string& joint_name, const std::string& body_name,
                                    const Inertia& inertia) {
  JointSpec j;
  j.name = joint_name;
  j.type = JointType::Floating;
  return add_joint(world, j, body_name, inertia);
}

int ModelBuilder::body_index(const std::string& body_name) const {
  for (int b = 0; b < model_.nbodies(); ++b)
    if (model_.body_name_[b] == body_name) return b;
  throw ModelError("model '" + model_.name_ + "': no link named '" + body_name + "'");
}

Model ModelBuilder::build() const {
  const Model& src = model_;
  const int nb = src.nbodies();
  // Depth-first order from the world, children in the order they were added (an explicit stack: no recursion).
  std::vector<int> order, stack = {0};
  order.reserve(nb);
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    order.push_back(b);
    const std::vector<int>& children = src.children_[b];
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  std::vector<int> new_index(nb);
  for (int i = 0; i < nb; ++i) new_index[order[i]] = i;

  // Replay the bodies in that order.
  ModelBuilder out(src.name_, src.body_name_[0]);
  out.allow_massless_inertia_ = allow_massless_inertia_;
  out.model_.gravity_ = src.gravity_;
  out.model_.frames_.clear();
  for (int i = 1; i < nb; ++i) {
    const int b = order[i];
    JointSpec j;
    j.name = src.joint_name_[b];
    j.type = src.type_[b];
    j.axis = src.axis_[b];
    j.placement = src.placement_[b];
    const int iq = src.q_index_[b], iv = src.v_index_[b];
    if (j.type != JointType::Floating) {
      j.lower = lower_[iq];
      j.upper = upper_[iq];
    }
    j.damping = damping_[iv];
    j.velocity_limit = velocity_limit_[iv];
    j.effort_limit = effort_limit_[iv];
    // Inertias were validated (and fixed children merged) when added; copy them as they are.
    out.add_joint(new_index[src.parent_[b]], j, src.body_name_[b], Inertia());
    out.model_.inertia_.back() = src.inertia_[b];
  }
  // Frames keep their order; only body indices change.
  Model m = out.model_;
  const auto vector = [](const std::vector<double>& x) {
    return VectorX(Eigen::Map<const VectorX>(x.data(), static_cast<Eigen::Index>(x.size())));
  };
  m.lower_ = vector(out.lower_);
  m.upper_ = vector(out.upper_);
  m.damping_ = vector(out.damping_);
  m.velocity_limit_ = vector(out.velocity_limit_);
  m.effort_limit_ = vector(out.effort_limit_);
  m.frames_ = src.frames_;
  for (Frame& f : m.frames_) f.body = new_index[f.body];
  // Subtree ranges and total mass.
  for (int b = m.nbodies() - 1; b >= 1; --b) {
    m.subtree_end_[b] = std::max(m.subtree_end_[b], b);
    const int p = m.parent_[b];
    if (p > 0) m.subtree_end_[p] = std::max(m.subtree_end_[p], m.subtree_end_[b]);
  }
  m.subtree_end_[0] = m.nbodies() - 1;
  m.total_mass_ = 0.0;
  for (int b = 1; b < m.nbodies(); ++b) m.total_mass_ += m.inertia_[b].mass;
  m.origin_inertia_.clear();
  for (const Inertia& in : m.inertia_) m.origin_inertia_.emplace_back(in);
  return m;
}

}  // namespace heeltoe
