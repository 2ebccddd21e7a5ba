// The algorithms: f(model, data, q, v, ...) as in C++. Each returns a new array holding its result (as Pinocchio's
// Python API does), so that f(x) - f(y) means what it says; the workspace it was computed in stays readable without
// a copy as a view, data.tau, data.mass_matrix, … (docs/python.md, "Arrays").
#include <random>

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/variant.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/algorithms/configuration.hpp"
#include "heeltoe/algorithms/dynamics_derivatives.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/algorithms/forward_dynamics.hpp"
#include "heeltoe/algorithms/inverse_dynamics.hpp"
#include "heeltoe/algorithms/jacobian.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/algorithms/mass_matrix.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace heeltoe::python {

namespace {

using FrameRef = std::variant<int, std::string>;

// A frame given by index or by name (ModelError naming an unknown one, ArgumentError for an index out of range).
int frame_of(const Model& model, const FrameRef& frame, const char* function) {
  if (const auto* name = std::get_if<std::string>(&frame)) return model.frame_index(*name);
  const int index = std::get<int>(frame);
  check_index(index, model.nframes(), "frame", function);
  return index;
}

nb::tuple derivative_copies(const DynamicsDerivatives& d) {
  return nb::make_tuple(MatrixX(d.d_dq), MatrixX(d.d_dv), MatrixX(d.d_du));
}

void bind_dynamics(nb::module_& m) {
  m.def("rnea", [](const Model& model, Data& data, VectorArg q, VectorArg v, VectorArg a) {
          check_data(model, data, "rnea");
          return VectorX(rnea(model, data, q.get("q", "rnea"), v.get("v", "rnea"), a.get("a", "rnea")));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "a"_a,
        "Inverse dynamics τ = M(q) a + h(q, v) (nv), also in data.tau. Rigid-body terms only (no damping).");
  m.def("nonlinear_effects", [](const Model& model, Data& data, VectorArg q, VectorArg v) {
          check_data(model, data, "nonlinear_effects");
          const char* f = "nonlinear_effects";
          return VectorX(nonlinear_effects(model, data, q.get("q", f), v.get("v", f)));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "h(q, v) = C v + g (nv) (also in data.nonlinear).");
  m.def("gravity", [](const Model& model, Data& data, VectorArg q) {
          check_data(model, data, "gravity");
          return VectorX(gravity(model, data, q.get("q", "gravity")));
        }, "model"_a, "data"_a, "q"_a, "g(q) (nv) (also in data.gravity_torque).");
  m.def("crba", [](const Model& model, Data& data, VectorArg q) {
          check_data(model, data, "crba");
          return MatrixX(crba(model, data, q.get("q", "crba")));
        }, "model"_a, "data"_a, "q"_a, "The mass matrix M(q) (nv × nv) (also in data.mass_matrix).");
  m.def("aba", [](const Model& model, Data& data, VectorArg q, VectorArg v, VectorArg tau) {
          check_data(model, data, "aba");
          return VectorX(aba(model, data, q.get("q", "aba"), v.get("v", "aba"), tau.get("tau", "aba")));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "tau"_a,
        "Forward dynamics q̈ = M⁻¹(τ − h) (nv) (also in data.ddq). Pass tau − D v for a damped model.");
  m.def("joint_damping_torque", [](const Model& model, VectorArg v) {
          return joint_damping_torque(model, v.get("v", "joint_damping_torque"));
        }, "model"_a, "v"_a, "D v (nv): the viscous joint friction of the model's damping.");
  m.def("rnea_derivatives", [](const Model& model, Data& data, VectorArg q, VectorArg v, VectorArg a) {
          check_data(model, data, "rnea_derivatives");
          const char* f = "rnea_derivatives";
          return derivative_copies(rnea_derivatives(model, data, q.get("q", f), v.get("v", f), a.get("a", f)));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "a"_a,
        "(∂τ/∂q, ∂τ/∂v, ∂τ/∂a = M), each nv × nv; ∂/∂q along the tangent of integrate.");
  m.def("aba_derivatives", [](const Model& model, Data& data, VectorArg q, VectorArg v, VectorArg tau) {
          check_data(model, data, "aba_derivatives");
          const char* f = "aba_derivatives";
          return derivative_copies(aba_derivatives(model, data, q.get("q", f), v.get("v", f), tau.get("tau", f)));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "tau"_a, "(∂q̈/∂q, ∂q̈/∂v, ∂q̈/∂τ = M⁻¹), each nv × nv.");
}

void bind_kinematics_functions(nb::module_& m) {
  m.def("forward_kinematics", [](const Model& model, Data& data, VectorArg q, std::optional<VectorArg> v,
                                 std::optional<VectorArg> a) {
          check_data(model, data, "forward_kinematics");
          const char* f = "forward_kinematics";
          if (a && !v) throw ArgumentError("forward_kinematics: a needs v");
          if (a) forward_kinematics(model, data, q.get("q", f), v->get("v", f), a->get("a", f));
          else if (v) forward_kinematics(model, data, q.get("q", f), v->get("v", f));
          else forward_kinematics(model, data, q.get("q", f));
          update_frame_placements(model, data);
        }, "model"_a, "data"_a, "q"_a, "v"_a = nb::none(), "a"_a = nb::none(),
        "Placements (and twists, accelerations) of every body and frame, for frame_velocity and friends.");
  m.def("frame_placement", [](const Model& model, Data& data, VectorArg q, const FrameRef& frame) {
          check_data(model, data, "frame_placement");
          const int f = frame_of(model, frame, "frame_placement");
          forward_kinematics(model, data, q.get("q", "frame_placement"));
          return frame_placement(model, data, f);
        }, "model"_a, "data"_a, "q"_a, "frame"_a, "World pose of a link, joint or named frame at q.");
  m.def("frame_velocity", [](const Model& model, Data& data, const FrameRef& frame) {
          check_data(model, data, "frame_velocity");
          return Vector6(frame_velocity(model, data, frame_of(model, frame, "frame_velocity")));
        }, "model"_a, "data"_a, "frame"_a, "[ω; ṗ] (6), world-aligned, from the last forward_kinematics(q, v).");
  m.def("frame_acceleration", [](const Model& model, Data& data, const FrameRef& frame) {
          check_data(model, data, "frame_acceleration");
          return Vector6(frame_acceleration(model, data, frame_of(model, frame, "frame_acceleration")));
        }, "model"_a, "data"_a, "frame"_a, "[ω̇; p̈] (6), world-aligned, from the last forward_kinematics(q, v, a).");
  nb::enum_<ReferenceFrame>(m, "ReferenceFrame")
      .value("World", ReferenceFrame::World, "world-aligned axes at the frame's origin")
      .value("Local", ReferenceFrame::Local, "the frame's own axes");
  m.def("frame_jacobian", [](const Model& model, Data& data, VectorArg q, const FrameRef& frame,
                             ReferenceFrame reference) {
          check_data(model, data, "frame_jacobian");
          const int f = frame_of(model, frame, "frame_jacobian");
          return MatrixX(frame_jacobian(model, data, q.get("q", "frame_jacobian"), f, reference));
        }, "model"_a, "data"_a, "q"_a, "frame"_a, "reference"_a = ReferenceFrame::World,
        "Frame Jacobian (6 × nv) mapping v to [ω; ṗ] (also in data.jacobian).");
}

void bind_whole_body(nb::module_& m) {
  m.def("center_of_mass", [](const Model& model, Data& data, VectorArg q) {
          check_data(model, data, "center_of_mass");
          const Vector3& c = center_of_mass(model, data, q.get("q", "center_of_mass"));
          return Vector3(c);
        }, "model"_a, "data"_a, "q"_a, "World centre of mass (m, 3) (also in data.com).");
  m.def("center_of_mass_velocity", [](const Model& model, Data& data, VectorArg q, VectorArg v) {
          check_data(model, data, "center_of_mass_velocity");
          const char* f = "center_of_mass_velocity";
          return Vector3(center_of_mass_velocity(model, data, q.get("q", f), v.get("v", f)));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "World centre-of-mass velocity (m/s, 3).");
  m.def("center_of_mass_jacobian", [](const Model& model, Data& data, VectorArg q) {
          check_data(model, data, "center_of_mass_jacobian");
          return MatrixX(center_of_mass_jacobian(model, data, q.get("q", "center_of_mass_jacobian")));
        }, "model"_a, "data"_a, "q"_a, "J_com (3 × nv) (also in data.com_jacobian).");
  m.def("kinetic_energy", [](const Model& model, Data& data, VectorArg q, VectorArg v) {
          check_data(model, data, "kinetic_energy");
          return kinetic_energy(model, data, q.get("q", "kinetic_energy"), v.get("v", "kinetic_energy"));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "T = ½ vᵀ M v (J).");
  m.def("potential_energy", [](const Model& model, Data& data, VectorArg q) {
          check_data(model, data, "potential_energy");
          return potential_energy(model, data, q.get("q", "potential_energy"));
        }, "model"_a, "data"_a, "q"_a, "V = −Σ m g·c (J), zero at world height 0.");
  m.def("total_momentum", [](const Model& model, Data& data, VectorArg q, VectorArg v) {
          check_data(model, data, "total_momentum");
          return total_momentum(model, data, q.get("q", "total_momentum"), v.get("v", "total_momentum"));
        }, "model"_a, "data"_a, "q"_a, "v"_a, "[angular about the world origin; linear] momentum, world axes (6).");
}

void bind_configuration(nb::module_& m) {
  m.def("integrate", [](const Model& model, VectorArg q, VectorArg v, double dt) {
          return integrate(model, q.get("q", "integrate"), v.get("v", "integrate"), dt);
        }, "model"_a, "q"_a, "v"_a, "dt"_a = 1.0, "q ⊕ v·dt (nq); the SE(3) exponential on a floating base.");
  m.def("difference", [](const Model& model, VectorArg q0, VectorArg q1) {
          return difference(model, q0.get("q0", "difference"), q1.get("q1", "difference"));
        }, "model"_a, "q0"_a, "q1"_a, "q1 ⊖ q0 (nv): the v that integrate takes from q0 to q1 in unit time.");
  m.def("configuration_rate", [](const Model& model, VectorArg q, VectorArg v) {
          return configuration_rate(model, q.get("q", "configuration_rate"), v.get("v", "configuration_rate"));
        }, "model"_a, "q"_a, "v"_a, "q̇ (nq) from v (nv).");
  m.def("random_configuration", [](const Model& model, unsigned seed) {
          std::mt19937 rng(seed);
          return random_configuration(model, rng);
        }, "model"_a, "seed"_a = 0, "A configuration drawn uniformly within finite joint limits (seeded).");
}

}  // namespace

void bind_algorithms(nb::module_& m) {
  bind_dynamics(m);
  bind_kinematics_functions(m);
  bind_whole_body(m);
  bind_configuration(m);
}

}  // namespace heeltoe::python
