// URDF loader: urdfdom parses, heeltoe walks the link tree depth-first and feeds ModelBuilder.
#include "heeltoe/io/urdf.hpp"

#include <urdf_parser/urdf_parser.h>

#include <map>

#include "heeltoe/io/text_file.hpp"
#include "heeltoe/model/builder.hpp"
#include "urdf_document.hpp"

namespace heeltoe {

namespace {

// A link's inertia in its own frame: the inertial origin gives the centre of mass and the tensor's axes.
Inertia link_inertia(const urdf::Link& link) {
  if (!link.inertial) return Inertia();
  const urdf::Inertial& in = *link.inertial;
  const Transform origin = detail::to_transform(in.origin);
  Matrix3 tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return Inertia(in.mass, origin.translation, origin.rotation * tensor * origin.rotation.transpose());
}

// Where a link ended up: the body it moves with and its frame in that body.
struct LinkPlace {
  int body;
  Transform placement;
};

class UrdfTreeWalker {
 public:
  UrdfTreeWalker(const urdf::ModelInterface& urdf, const std::string& source, Base base, const UrdfOptions& options,
                 UrdfReport* report)
      : urdf_(urdf), source_(source), base_(base), options_(options), report_(report) {}

  Model build() {
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) fail("the tree has no root link");
    const std::string world_name =
        base_ == Base::Fixed ? root->name : (root->name == "world" ? "universe" : "world");
    ModelBuilder builder(urdf_.getName(), world_name);
    builder.allow_massless_inertia(options_.massless_inertia_as_written);
    builder_ = &builder;
    // The root link: the world itself, or the body carried by the chosen base.
    switch (base_) {
      case Base::Fixed: places_[root->name] = {ModelBuilder::world, Transform()}; break;
      case Base::Planar:
        places_[root->name] = {builder.add_planar_base("base", root->name, link_inertia(*root)), Transform()};
        break;
      case Base::Floating:
        places_[root->name] = {builder.add_floating_base("root_joint", root->name, link_inertia(*root)), Transform()};
        break;
    }
    visit(*root);
    // A link that the walk from the root never reached hangs on a loop of joints detached from the tree.
    std::vector<urdf::LinkSharedPtr> links;
    urdf_.getLinks(links);
    for (const urdf::LinkSharedPtr& link : links)
      if (report_ && link->inertial && link->inertial->mass == 0.0 && !link_inertia(*link).rotational.isZero(0.0))
        report_->massless_inertia.push_back(link->name);
    for (const urdf::LinkSharedPtr& link : links)
      if (!places_.count(link->name))
        fail("link '" + link->name + "' is not connected to the root link '" + root->name +
             "' (its joints form a loop): a URDF must be a tree");
    return builder.build();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError("URDF '" + source_ + "': " + what); }

  // Depth-first from the root, each link's child joints in document order, on an explicit stack (a chain of 100 000
  // links would overflow the call stack by recursion).
  void visit(const urdf::Link& root) {
    struct Pending {
      const urdf::Link* link;
      std::size_t next_joint;
    };
    std::vector<Pending> stack = {{&root, 0}};
    while (!stack.empty()) {
      Pending& top = stack.back();
      if (top.next_joint == top.link->child_joints.size()) {
        stack.pop_back();
        continue;
      }
      const urdf::Joint& joint = *top.link->child_joints[top.next_joint++];
      const urdf::Link* child = add_child(*top.link, joint);
      stack.push_back({child, 0});
    }
  }

  // Adds the joint below `link` and its child link; returns the child.
  const urdf::Link* add_child(const urdf::Link& link, const urdf::Joint& joint) {
    const LinkPlace parent = places_.at(link.name);
    const urdf::LinkConstSharedPtr child = urdf_.getLink(joint.child_link_name);
    if (!child) fail("joint '" + joint.name + "' names a missing child link '" + joint.child_link_name + "'");
    // A link reached a second time has two parent joints: the joints close a loop.
    if (places_.count(child->name))
      fail("link '" + child->name + "' is the child of more than one joint (joint '" + joint.name +
           "' closes a loop): a URDF must be a tree");
    check_mimic(joint);
    const Transform placement = parent.placement * detail::to_transform(joint.parent_to_joint_origin_transform);
    try {
      add(joint, *child, parent.body, placement);
    } catch (const ModelError& e) {
      // The builder's messages get the file's name; ours already have it.
      const std::string what = e.what();
      if (what.rfind("URDF '", 0) == 0) throw;
      fail(what);
    }
    return child.get();
  }

  // A <mimic> joint: heeltoe has no coupled coordinates, so it is refused unless the caller asked for independent
  // ones; a mimic of a joint that does not exist is refused either way.
  void check_mimic(const urdf::Joint& joint) {
    if (!joint.mimic) return;
    const std::string& target = joint.mimic->joint_name;
    if (!urdf_.getJoint(target))
      fail("joint '" + joint.name + "' mimics joint '" + target + "', which does not exist");
    if (!options_.mimic_as_independent)
      fail("joint '" + joint.name + "' mimics joint '" + target + "' (<mimic>), and heeltoe has no coupled joints: " +
           "load with UrdfOptions::mimic_as_independent (heeltoe demo --mimic-independent) to make it an " +
           "independent coordinate");
    if (report_) report_->independent_mimics.push_back(joint.name + " (mimics " + target + ")");
  }

  void add(const urdf::Joint& joint, const urdf::Link& child, int parent_body, const Transform& placement) {
    JointSpec spec;
    spec.name = joint.name;
    spec.placement = placement;
    spec.axis = Vector3(joint.axis.x, joint.axis.y, joint.axis.z);
    switch (joint.type) {
      case urdf::Joint::FIXED:
        builder_->add_fixed(parent_body, joint.name, placement, child.name, link_inertia(child));
        places_[child.name] = {parent_body, placement};
        return;
      case urdf::Joint::REVOLUTE: spec.type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: spec.type = JointType::Revolute; break;
      case urdf::Joint::PRISMATIC: spec.type = JointType::Prismatic; break;
      case urdf::Joint::FLOATING:
        fail("joint '" + joint.name + "' has type 'floating', which heeltoe supports only as the base (Base::Floating)");
      case urdf::Joint::PLANAR:
        fail("joint '" + joint.name + "' has type 'planar', which heeltoe does not support inside the tree");
      default: fail("joint '" + joint.name + "' has an unknown type");
    }
    // Continuous joints have no position limits, whatever their <limit> tag says.
    if (joint.limits) {
      if (joint.type != urdf::Joint::CONTINUOUS) {
        spec.lower = joint.limits->lower;
        spec.upper = joint.limits->upper;
      }
      if (joint.limits->velocity > 0.0) spec.velocity_limit = joint.limits->velocity;
      if (joint.limits->effort > 0.0) spec.effort_limit = joint.limits->effort;
    }
    if (joint.dynamics) spec.damping = joint.dynamics->damping;
    const int body = builder_->add_joint(parent_body, spec, child.name, link_inertia(child));
    places_[child.name] = {body, Transform()};
  }

  const urdf::ModelInterface& urdf_;
  std::string source_;
  Base base_;
  UrdfOptions options_;
  UrdfReport* report_;
  ModelBuilder* builder_ = nullptr;
  std::map<std::string, LinkPlace> places_;
};

// Names joint types that urdfdom does not know, for a clearer message than its own.
std::string unknown_joint_types(const std::string& xml) {
  static const char* known[] = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
  std::string found;
  for (size_t pos = xml.find("<joint"); pos != std::string::npos; pos = xml.find("<joint", pos + 1)) {
    const size_t end = xml.find('>', pos);
    if (end == std::string::npos) break;   // an unclosed tag: urdfdom's message says so (and no quadratic scan)
    const std::string tag = xml.substr(pos, end - pos);
    const size_t t = tag.find("type=");
    const size_t n = tag.find("name=");
    if (t == std::string::npos || t + 6 >= tag.size()) continue;
    const char quote = tag[t + 5];
    const std::string type = tag.substr(t + 6, tag.find(quote, t + 6) - (t + 6));
    bool ok = false;
    for (const char* k : known) ok = ok || type == k;
    if (ok) continue;
    std::string name = "?";
    if (n != std::string::npos && n + 6 < tag.size()) name = tag.substr(n + 6, tag.find(tag[n + 5], n + 6) - (n + 6));
    found += (found.empty() ? "" : ", ") + std::string("joint '") + name + "' has unknown type '" + type + "'";
  }
  return found;
}

}  // namespace

Model load_urdf_string(const std::string& xml, Base base, const std::string& source, const UrdfOptions& options,
                       UrdfReport* report) {
  const detail::UrdfDocument document(xml, source);
  const urdf::ModelInterfaceSharedPtr& urdf = document.model;
  // urdfdom 3.0 reports some broken elements (a <mass> that is not a number) as errors yet returns a model with
  // them dropped: treat every reported error as a failure rather than load a link without its mass.
  if (urdf && !document.errors.empty()) throw ModelError("URDF '" + source + "': " + document.errors);
  if (!urdf) {
    const std::string unknown = unknown_joint_types(xml);
    throw ModelError("URDF '" + source + "': " +
                     (!unknown.empty() ? unknown
                                       : "failed to parse" + (document.log.empty() ? std::string() : ": " + document.log)));
  }
  if (report) *report = UrdfReport();
  return UrdfTreeWalker(*urdf, source, base, options, report).build();
}

Model load_urdf(const std::string& path, Base base, const UrdfOptions& options, UrdfReport* report) {
  std::string text, why;
  if (!read_text_file(path, kUrdfFileLimit, "a URDF file", text, why)) throw ModelError("URDF '" + path + "': " + why);
  return load_urdf_string(text, base, path, options, report);
}

}  // namespace heeltoe
