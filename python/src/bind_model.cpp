// Transform, Frame, Model, Data and the URDF loader.
#include <sstream>

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "heeltoe/io/urdf.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace heeltoe::python {

namespace {

void bind_transform(nb::module_& m) {
  nb::class_<Transform>(m, "Transform",
                        "A rigid transform aXb: the pose of frame b in frame a (x_a = rotation x_b + translation).")
      .def(nb::init<>())
      .def(nb::init<const Matrix3&, const Vector3&>(), "rotation"_a, "translation"_a)
      .def_rw("rotation", &Transform::rotation, "aRb, b's axes in a's coordinates (3 × 3)")
      .def_rw("translation", &Transform::translation, "b's origin in a's coordinates (m, 3)")
      .def_static("from_rpy", &Transform::from_rpy, "rpy"_a, "translation"_a,
                  "Roll-pitch-yaw as in URDF: R = Rz(yaw) Ry(pitch) Rx(roll).")
      .def("__mul__", &Transform::operator*, "aXb * bXc = aXc")
      .def("inverse", &Transform::inverse)
      .def("act_point", &Transform::act_point, "x"_a, "Point coordinates b → a.")
      .def("homogeneous",
           [](const Transform& t) {
             Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
             h.topLeftCorner<3, 3>() = t.rotation;
             h.topRightCorner<3, 1>() = t.translation;
             return h;
           },
           "The 4 × 4 homogeneous matrix.")
      .def("__repr__", [](const Transform& t) {
        std::ostringstream s;
        s << "Transform(translation=[" << t.translation.transpose() << "])";
        return s.str();
      });
}

void bind_frames(nb::module_& m) {
  nb::enum_<FrameKind>(m, "FrameKind")
      .value("Body", FrameKind::Body)
      .value("Joint", FrameKind::Joint)
      .value("Fixed", FrameKind::Fixed)
      .value("Point", FrameKind::Point);
  nb::class_<Frame>(m, "Frame", "A named frame rigidly attached to a body.")
      .def_ro("name", &Frame::name)
      .def_ro("body", &Frame::body, "the body it moves with")
      .def_ro("placement", &Frame::placement, "the frame in that body's coordinates")
      .def_ro("kind", &Frame::kind)
      .def("__repr__", [](const Frame& f) { return "Frame('" + f.name + "', body " + std::to_string(f.body) + ")"; });
}

void bind_model_class(nb::module_& m) {
  nb::class_<Model>(m, "Model",
                    "The kinematic tree of a robot, read-only once built. Body 0 is the world; joints and bodies "
                    "share one index in depth-first order.")
      .def_prop_ro("name", &Model::name)
      .def_prop_ro("nq", &Model::nq, "size of a configuration q")
      .def_prop_ro("nv", &Model::nv, "size of a velocity v")
      .def_prop_ro("nbodies", &Model::nbodies, "bodies, the world included")
      .def_prop_ro("njoints", &Model::njoints, "moving joints")
      .def_prop_ro("joint_names", &Model::joint_names, "the moving joints in tree order")
      .def_prop_ro("q_names", &Model::q_names, "the name of every coordinate of q")
      .def_prop_ro("v_names", &Model::v_names, "the name of every coordinate of v")
      .def("q_index", nb::overload_cast<const std::string&>(&Model::q_index, nb::const_), "joint"_a,
           "Index of the joint's first coordinate in q; raises ModelError naming an unknown joint.")
      .def("v_index", nb::overload_cast<const std::string&>(&Model::v_index, nb::const_), "joint"_a,
           "Index of the joint's first coordinate in v.")
      .def("joint_index", &Model::joint_index, "joint"_a, "Body index of a moving joint.")
      .def("parent", &Model::parent, "body"_a)
      .def("body_name", &Model::body_name, "body"_a)
      .def("joint_name", &Model::joint_name, "body"_a)
      .def_prop_ro("nframes", &Model::nframes)
      .def_prop_ro("frames",
                   [](const Model& model) {
                     std::vector<Frame> frames;
                     for (int f = 0; f < model.nframes(); ++f) frames.push_back(model.frame(f));
                     return frames;
                   },
                   "every frame: bodies, joints, fixed links, points")
      .def("frame_index", &Model::frame_index, "name"_a, "Raises ModelError naming an unknown frame.")
      .def("has_frame", &Model::has_frame, "name"_a)
      .def_prop_rw("gravity", &Model::gravity, &Model::set_gravity, "world gravity acceleration (m/s², 3)")
      .def_prop_ro("total_mass", &Model::total_mass, "kg")
      .def_prop_ro("damping", &Model::damping, "viscous damping per velocity coordinate (nv)")
      .def_prop_ro("lower_limit", &Model::lower_limit, "(nq)")
      .def_prop_ro("upper_limit", &Model::upper_limit, "(nq)")
      .def_prop_ro("velocity_limit", &Model::velocity_limit, "(nv)")
      .def_prop_ro("effort_limit", &Model::effort_limit, "(nv)")
      .def("neutral_configuration", &Model::neutral_configuration,
           "q at the joints' zero, identity quaternion for a floating base (nq)")
      .def("__repr__", [](const Model& model) {
        return "Model('" + model.name() + "', nq=" + std::to_string(model.nq()) + ", nv=" + std::to_string(model.nv()) +
               ")";
      });
}

// Data's workspaces as read-only views owned by the Data object.
template <class Getter>
void workspace(nb::class_<Data>& c, const char* name, Getter get, const char* doc) {
  c.def_prop_ro(name, [get](nb::handle self) { return get(nb::cast<const Data&>(self), self); }, doc);
}

void bind_data(nb::module_& m) {
  nb::class_<Data> c(m, "Data",
                     "Every workspace of the algorithms, sized once for one model. Its arrays (tau, mass_matrix, …) "
                     "are read-only views of the workspaces (no copy), overwritten by the next call.");
  c.def(nb::init<const Model&>(), "model"_a);
  workspace(c, "tau", [](const Data& d, nb::handle s) { return view(d.tau, s); }, "rnea: τ (nv)");
  workspace(c, "nonlinear", [](const Data& d, nb::handle s) { return view(d.nonlinear, s); },
            "nonlinear_effects: h(q, v) (nv)");
  workspace(c, "gravity_torque", [](const Data& d, nb::handle s) { return view(d.gravity_torque, s); },
            "gravity: g(q) (nv)");
  workspace(c, "ddq", [](const Data& d, nb::handle s) { return view(d.ddq, s); }, "aba: q̈ (nv)");
  workspace(c, "mass_matrix", [](const Data& d, nb::handle s) { return matrix_view(d.mass_matrix, s); },
            "crba: M(q) (nv × nv)");
  workspace(c, "jacobian", [](const Data& d, nb::handle s) { return matrix_view(d.jacobian, s); },
            "the last frame Jacobian (6 × nv)");
  workspace(c, "com", [](const Data& d, nb::handle s) { return vector_view(d.com.data(), 3, s); },
            "centre of mass (m, 3)");
  workspace(c, "com_jacobian", [](const Data& d, nb::handle s) { return matrix_view(d.com_jacobian, s); },
            "centre-of-mass Jacobian (3 × nv)");
}

void bind_urdf(nb::module_& m) {
  nb::enum_<Base>(m, "Base", "How the URDF's root link is held.")
      .value("Fixed", Base::Fixed, "the root link is the world")
      .value("Planar", Base::Planar, "joints base_x, base_z, base_pitch carry the root link")
      .value("Floating", Base::Floating, "a joint root_joint: q = (x y z qx qy qz qw), v = (ω, v) in the root frame");
  auto load = [](const std::string& path, Base base, bool mimic_as_independent, bool massless_inertia_as_written) {
    UrdfOptions options;
    options.mimic_as_independent = mimic_as_independent;
    options.massless_inertia_as_written = massless_inertia_as_written;
    return load_urdf(path, base, options);
  };
  m.def("load_urdf", load, "path"_a, "base"_a = Base::Fixed, "mimic_as_independent"_a = false,
        "massless_inertia_as_written"_a = false,
        "Loads a URDF file. Raises ModelError naming the file and the element at fault.");
  m.def(
      "load_urdf_string",
      [](const std::string& xml, Base base, const std::string& source, bool mimic, bool massless) {
        UrdfOptions options;
        options.mimic_as_independent = mimic;
        options.massless_inertia_as_written = massless;
        return load_urdf_string(xml, base, source, options);
      },
      "xml"_a, "base"_a = Base::Fixed, "source"_a = "<string>", "mimic_as_independent"_a = false,
      "massless_inertia_as_written"_a = false, "Loads a URDF document held in a string.");
}

}  // namespace

void bind_model(nb::module_& m) {
  bind_transform(m);
  bind_frames(m);
  bind_model_class(m);
  bind_data(m);
  bind_urdf(m);
}

}  // namespace heeltoe::python
