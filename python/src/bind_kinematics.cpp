// DH chains and DH files, and the leg's inverse kinematics (closed forms of Eq. 6–22, numerical IK).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "heeltoe/io/dh_file.hpp"
#include "heeltoe/kinematics/dh_chain.hpp"
#include "heeltoe/kinematics/leg_ik.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace heeltoe::python {

namespace {

void bind_inertia(nb::module_& m) {
  nb::class_<Inertia>(m, "Inertia", "A rigid body's inertia: mass, centre of mass, rotational inertia about it.")
      .def(nb::init<>())
      .def(nb::init<double, const Vector3&, const Matrix3&>(), "mass"_a, "com"_a, "rotational"_a)
      .def_rw("mass", &Inertia::mass, "kg")
      .def_rw("com", &Inertia::com, "centre of mass in body coordinates (m, 3)")
      .def_rw("rotational", &Inertia::rotational, "about the centre of mass, body axes (kg m², 3 × 3)")
      .def("matrix", &Inertia::matrix, "The 6 × 6 spatial inertia about the body origin.");
}

void bind_dh(nb::module_& m) {
  nb::class_<DhJoint>(m, "DhJoint", "One row of a standard DH table: Rz(θ) Tz(d) Tx(a) Rx(α), and its link.")
      .def(nb::init<>())
      .def_rw("name", &DhJoint::name)
      .def_rw("link", &DhJoint::link)
      .def_rw("prismatic", &DhJoint::prismatic)
      .def_rw("theta_offset", &DhJoint::theta_offset, "rad")
      .def_rw("d", &DhJoint::d, "m")
      .def_rw("a", &DhJoint::a, "m")
      .def_rw("alpha", &DhJoint::alpha, "rad")
      .def_rw("lower", &DhJoint::lower)
      .def_rw("upper", &DhJoint::upper)
      .def_rw("damping", &DhJoint::damping)
      .def_rw("inertia", &DhJoint::inertia, "in DH frame i");
  nb::class_<DhChain>(m, "DhChain", "A standard DH chain: its own product of link matrices, and an engine Model.")
      .def(nb::init<std::string, const Transform&>(), "name"_a = "chain", "base"_a = Transform())
      .def_prop_ro("name", &DhChain::name)
      .def_prop_ro("size", &DhChain::size)
      .def("add_joint", &DhChain::add_joint, "joint"_a, "Appends a row; raises ModelError for a non-finite value.")
      .def("add_frame", &DhChain::add_frame, "name"_a, "link"_a, "placement"_a)
      .def_prop_ro("joints", &DhChain::joints)
      .def_prop_ro("joint_names", &DhChain::joint_names)
      .def("dh_frame_name", &DhChain::dh_frame_name, "k"_a)
      .def_static("dh_transform", &DhChain::dh_transform, "theta"_a, "d"_a, "a"_a, "alpha"_a, "Eq. 2.")
      .def("frame_pose", [](const DhChain& c, VectorArg q, int k) { return c.frame_pose(q.get("q", "frame_pose"), k); },
           "q"_a, "k"_a, "DH frame k in the parent body: base · A_1 ⋯ A_k (Eq. 1).")
      .def("build", &DhChain::build, "model_name"_a = "", "gravity"_a = Vector3(0.0, 0.0, -9.81),
           "A fixed-base Model of this chain alone.");
  nb::class_<DhRobot>(m, "DhRobot", "A robot of DH chains hung from a root link.")
      .def_ro("name", &DhRobot::name)
      .def_ro("root", &DhRobot::root)
      .def_prop_ro("chains", [](const DhRobot& r) {
        std::vector<DhChain> chains;
        for (const auto& a : r.chains) chains.push_back(a.chain);
        return chains;
      });
  m.def("build_model", &build_model, "robot"_a, "floating_base"_a = false, "The engine Model of a DH robot.");
  m.def("load_dh_file", [](const std::string& path) { return load_dh_file(path); }, "path"_a,
        "Reads a DH description file (models/hernandez_biped/hernandez_biped.dh's format).");
  m.def("load_dh_constants", [](const std::string& path) {
          std::map<std::string, double> constants;
          load_dh_file(path, &constants);
          return constants;
        }, "path"_a, "The `set` constants of a DH file (for LegGeometry.from_dh_constants).");
}

void bind_closed_form_ik(nb::module_& m) {
  nb::class_<LegGeometry>(m, "LegGeometry", "The leg dimensions of the closed forms (m).")
      .def(nb::init<>())
      .def_rw("hip_lateral", &LegGeometry::hip_lateral)
      .def_rw("hip_forward", &LegGeometry::hip_forward)
      .def_rw("hip_drop", &LegGeometry::hip_drop)
      .def_rw("thigh", &LegGeometry::thigh)
      .def_rw("shank", &LegGeometry::shank)
      .def_rw("foot_forward", &LegGeometry::foot_forward)
      .def_rw("foot_down", &LegGeometry::foot_down)
      .def_static("from_dh_constants", &LegGeometry::from_dh_constants, "constants"_a)
      .def("foot_length", &LegGeometry::foot_length);
  nb::class_<IkFlags>(m, "IkFlags")
      .def_ro("reachable", &IkFlags::reachable)
      .def_ro("within_limits", &IkFlags::within_limits)
      .def_ro("message", &IkFlags::message);
  nb::class_<SagittalIk>(m, "SagittalIk")
      .def_ro("hip_pitch", &SagittalIk::hip_pitch)
      .def_ro("knee", &SagittalIk::knee)
      .def_ro("ankle_pitch", &SagittalIk::ankle_pitch)
      .def_ro("toe", &SagittalIk::toe)
      .def_ro("shank_inclination", &SagittalIk::shank_inclination)
      .def_ro("foot_pitch", &SagittalIk::foot_pitch)
      .def_ro("flags", &SagittalIk::flags);
  nb::class_<FrontalIk>(m, "FrontalIk")
      .def_ro("hip_roll", &FrontalIk::hip_roll)
      .def_ro("ankle_roll", &FrontalIk::ankle_roll)
      .def_ro("flags", &FrontalIk::flags);
  nb::class_<LegIk>(m, "LegIk")
      .def_ro("q", &LegIk::q, "the 8 joint angles in chain order (rad)")
      .def_ro("flags", &LegIk::flags);
  m.def("sagittal_ik", &sagittal_ik, "leg"_a, "hip"_a, "ankle"_a, "foot_pitch"_a = 0.0,
        "Eq. 6–14: hip pitch axis point and ankle point (x, z), foot pitch (rad).");
  m.def("sagittal_ik_toe", &sagittal_ik_toe, "leg"_a, "hip"_a, "ankle"_a, "toe_joint"_a, "Eq. 13 form.");
  m.def("frontal_ik", &frontal_ik, "lateral_offset"_a, "height"_a, "Eq. 19–22: hip and ankle roll (rad).");
  m.def("leg_ik_flat_foot", &leg_ik_flat_foot, "leg"_a, "ankle"_a,
        "Both planes: the ankle centre relative to the hip centre, waist coordinates.");
}

void bind_numerical_ik(nb::module_& m) {
  nb::class_<NumericalIkOptions>(m, "NumericalIkOptions")
      .def(nb::init<>())
      .def_rw("max_iterations", &NumericalIkOptions::max_iterations)
      .def_rw("tolerance", &NumericalIkOptions::tolerance)
      .def_rw("position_only", &NumericalIkOptions::position_only)
      .def_rw("task_rows", &NumericalIkOptions::task_rows)
      .def_rw("use_rest_posture", &NumericalIkOptions::use_rest_posture)
      .def_rw("max_step", &NumericalIkOptions::max_step);
  nb::class_<NumericalIkResult>(m, "NumericalIkResult")
      .def_ro("q", &NumericalIkResult::q)
      .def_ro("converged", &NumericalIkResult::converged)
      .def_ro("iterations", &NumericalIkResult::iterations)
      .def_ro("error", &NumericalIkResult::error)
      .def_ro("joints_at_limits", &NumericalIkResult::joints_at_limits)
      .def_ro("message", &NumericalIkResult::message);
  nb::class_<NumericalIk>(m, "NumericalIk", "Damped least-squares IK of one frame over a subset of joints.")
      .def(nb::init<const Model&, const std::string&, const std::vector<std::string>&>(), "model"_a, "frame"_a,
           "joints"_a, nb::keep_alive<1, 2>())
      .def("solve", [](NumericalIk& ik, const Transform& target, VectorArg q_start, const NumericalIkOptions& o) {
             return ik.solve(target, q_start.get("q_start", "NumericalIk.solve"), o);
           }, "target"_a, "q_start"_a, "options"_a = NumericalIkOptions(), nb::rv_policy::copy,
           "Solves for the world pose `target` from q_start (nq).");
}

}  // namespace

void bind_kinematics(nb::module_& m) {
  bind_inertia(m);
  bind_dh(m);
  bind_closed_form_ik(m);
  bind_numerical_ik(m);
}

}  // namespace heeltoe::python
