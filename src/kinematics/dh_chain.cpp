// Standard DH chains: the product of link matrices (Eq. 1–2) and the engine model with the same frames.
#include "heeltoe/kinematics/dh_chain.hpp"

#include <cmath>
#include <sstream>

namespace heeltoe {

namespace {

bool finite_transform(const Transform& t) { return t.rotation.allFinite() && t.translation.allFinite(); }

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

DhChain::DhChain(std::string name, const Transform& base) : name_(std::move(name)) { set_base(base); }

void DhChain::set_base(const Transform& base) {
  if (!finite_transform(base)) throw ModelError("DH chain '" + name_ + "': base transform is not finite");
  base_ = base;
}

void DhChain::add_joint(const DhJoint& j) {
  const std::string where = "DH chain '" + name_ + "', joint " + std::to_string(size() + 1) + " '" + j.name + "': ";
  if (j.name.empty()) throw ModelError(where + "empty joint name");
  if (j.link.empty()) throw ModelError(where + "empty link name");
  for (double x : {j.theta_offset, j.d, j.a, j.alpha})
    if (!std::isfinite(x)) throw ModelError(where + "theta offset, d, a and alpha must be finite");
  if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower > j.upper)
    throw ModelError(where + "lower limit " + fmt(j.lower) + " exceeds upper limit " + fmt(j.upper));
  joints_.push_back(j);
}

void DhChain::add_frame(const std::string& name, int link, const Transform& placement) {
  if (link < 0 || link > size())
    throw ModelError("DH chain '" + name_ + "', frame '" + name + "': link " + std::to_string(link) +
                     " does not exist (the chain has links 0 … " + std::to_string(size()) + ")");
  if (!finite_transform(placement))
    throw ModelError("DH chain '" + name_ + "', frame '" + name + "': placement is not finite");
  frames_.push_back(DhFrame{name, link, placement});
}

std::vector<std::string> DhChain::joint_names() const {
  std::vector<std::string> names;
  for (const DhJoint& j : joints_) names.push_back(j.name);
  return names;
}

std::string DhChain::dh_frame_name(int k) const { return name_ + "_dh" + std::to_string(k); }

// Eq. 2, written out as the paper prints it.
Transform DhChain::dh_transform(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Matrix3 r;
  r << ct, -st * ca, st * sa,
       st, ct * ca, -ct * sa,
       0.0, sa, ca;
  return Transform(r, Vector3(a * ct, a * st, d));
}

Transform DhChain::link_transform(int i, double q_i) const {
  const DhJoint& j = joints_.at(i);
  if (j.prismatic) return dh_transform(j.theta_offset, j.d + q_i, j.a, j.alpha);
  return dh_transform(q_i + j.theta_offset, j.d, j.a, j.alpha);
}

Transform DhChain::constant_transform(int i) const { return link_transform(i, 0.0); }

Transform DhChain::frame_pose(ConstVectorRef q, int k) const {
  check_vector(q, size(), "q", "DhChain::frame_pose");
  if (k < 0 || k > size())
    throw ArgumentError("DhChain::frame_pose of '" + name_ + "': DH frame " + std::to_string(k) +
                        " does not exist (0 … " + std::to_string(size()) + ")");
  // Eq. 1: base · A_1 ⋯ A_k.
  Transform t = base_;
  for (int i = 0; i < k; ++i) t = t * link_transform(i, q[i]);
  return t;
}

Transform DhChain::frame_pose(ConstVectorRef q, const std::string& frame) const {
  for (const DhFrame& f : frames_)
    if (f.name == frame) return frame_pose(q, f.link) * f.placement;
  throw ArgumentError("DhChain::frame_pose of '" + name_ + "': no frame named '" + frame + "'");
}

std::vector<int> DhChain::add_to(ModelBuilder& builder, int parent_body) const {
  std::vector<int> bodies;
  builder.add_frame(parent_body, dh_frame_name(0), base_);
  int parent = parent_body;
  Transform placement = base_;   // DH frame i−1 in the parent body: base, then C_{i-1}
  for (int i = 0; i < size(); ++i) {
    const DhJoint& j = joints_[i];
    const Transform c = constant_transform(i);
    JointSpec spec;
    spec.name = j.name;
    spec.type = j.prismatic ? JointType::Prismatic : JointType::Revolute;
    spec.axis = Vector3::UnitZ();
    spec.placement = placement;
    spec.lower = j.lower;
    spec.upper = j.upper;
    spec.velocity_limit = j.velocity_limit;
    spec.effort_limit = j.effort_limit;
    spec.damping = j.damping;
    // Body i is DH frame i−1 moved by q_i; the link's inertia moves from DH frame i by C_i.
    const int body = builder.add_joint(parent, spec, j.link, j.inertia.transformed(c));
    builder.add_frame(body, dh_frame_name(i + 1), c);
    bodies.push_back(body);
    parent = body;
    placement = c;
  }
  for (const DhFrame& f : frames_) {
    if (f.link == 0) builder.add_frame(parent_body, f.name, base_ * f.placement);
    else builder.add_frame(bodies[f.link - 1], f.name, constant_transform(f.link - 1) * f.placement);
  }
  return bodies;
}

Model DhChain::build(const std::string& model_name, const Vector3& gravity) const {
  ModelBuilder builder(model_name.empty() ? name_ : model_name, name_ + "_base");
  builder.set_gravity(gravity);
  add_to(builder, ModelBuilder::world);
  return builder.build();
}

Model build_model(const DhRobot& robot, bool floating_base) {
  ModelBuilder builder(robot.name, floating_base ? "world" : robot.root);
  builder.set_gravity(robot.gravity);
  if (floating_base) builder.add_floating_base("root_joint", robot.root, robot.root_inertia);
  for (const DhRobot::Attached& a : robot.chains) {
    int parent = 0;
    try {
      parent = builder.body_index(a.parent);
    } catch (const Error&) {
      throw ModelError("DH robot '" + robot.name + "', chain '" + a.chain.name() + "': parent link '" + a.parent +
                       "' is neither the root nor a link of an earlier chain");
    }
    a.chain.add_to(builder, parent);
  }
  return builder.build();
}

}  // namespace heeltoe
