// The ground, the contact set and its modes, and the constrained dynamics of Eq. 13 / 17.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace heeltoe::python {

namespace {

void bind_ground(nb::module_& m) {
  nb::class_<GroundRegion>(m, "GroundRegion", "One flat stretch of ground from x_begin on.")
      .def(nb::init<>())
      .def("__init__", [](GroundRegion* r, double x_begin, double height, double friction, const std::string& name) {
             new (r) GroundRegion{x_begin, height, friction, name};
           }, "x_begin"_a, "height"_a = 0.0, "friction"_a = 0.5, "name"_a = "")
      .def_rw("x_begin", &GroundRegion::x_begin, "m")
      .def_rw("height", &GroundRegion::height, "m")
      .def_rw("friction", &GroundRegion::friction, "friction ratio K")
      .def_rw("name", &GroundRegion::name);
  nb::class_<Ground>(m, "Ground", "Piecewise-flat ground z = h(x), a friction ratio per region.")
      .def(nb::init<>())
      .def(nb::init<double, double>(), "height"_a, "friction"_a)
      .def(nb::init<std::vector<GroundRegion>>(), "regions"_a)
      .def("region_index", &Ground::region_index, "x"_a)
      .def("height", &Ground::height, "x"_a)
      .def("friction", &Ground::friction, "x"_a)
      .def_prop_ro("regions", &Ground::regions);
}

void bind_contacts(nb::module_& m) {
  nb::enum_<ContactKind>(m, "ContactKind").value("Point", ContactKind::Point).value("Sole", ContactKind::Sole);
  nb::enum_<ContactMode>(m, "ContactMode")
      .value("Off", ContactMode::Off)
      .value("Sliding", ContactMode::Sliding)
      .value("Sticking", ContactMode::Sticking);
  nb::class_<Contact>(m, "Contact", "A point or a flat sole, fixed for a whole run.")
      .def_ro("name", &Contact::name)
      .def_ro("kind", &Contact::kind)
      .def_ro("frame", &Contact::frame)
      .def_ro("body", &Contact::body)
      .def_ro("placement", &Contact::placement)
      .def_ro("heel", &Contact::heel)
      .def_ro("toe", &Contact::toe);
  nb::class_<ContactState>(m, "ContactState", "The mode of one contact: plain data.")
      .def(nb::init<>())
      .def_rw("mode", &ContactState::mode)
      .def_rw("slip_direction", &ContactState::slip_direction, "Sliding: +1 toward +x, −1 toward −x")
      .def_rw("anchor_x", &ContactState::anchor_x, "Sticking: world x where it is held (m)")
      .def_static("off", &ContactState::off)
      .def_static("sticking", &ContactState::sticking, "anchor_x"_a)
      .def_static("sliding", &ContactState::sliding, "direction"_a)
      .def("active", &ContactState::active);
  nb::class_<ContactSet>(m, "ContactSet", "Contacts against the ground; modes select their constraint rows.")
      .def(nb::init<>())
      .def("add_point",
           [](ContactSet& set, const Model& model, const std::string& name, const std::string& frame) {
             return set.add_point(model, name, frame);
           },
           "model"_a, "name"_a, "frame"_a, "A point contact at a model frame's origin; returns its index.")
      .def("add_sole",
           [](ContactSet& set, const Model& model, const std::string& name, const std::string& frame, double heel,
              double toe) { return set.add_sole(model, name, frame, heel, toe); },
           "model"_a, "name"_a, "frame"_a, "heel"_a, "toe"_a,
           "A flat sole (and its points '<name>.heel', '<name>.toe'); returns the sole's index.")
      .def_prop_ro("size", &ContactSet::size)
      .def("__len__", &ContactSet::size)
      .def_prop_ro("contacts", &ContactSet::contacts)
      .def("index", &ContactSet::index, "name"_a, "Raises ArgumentError naming an unknown contact.")
      .def("has", &ContactSet::has, "name"_a)
      .def("rows", &ContactSet::rows, "contact"_a, "mode"_a)
      .def("max_rows", &ContactSet::max_rows)
      .def("all_off", &ContactSet::all_off)
      .def("describe", &ContactSet::describe, "modes"_a);
}

void bind_forces(nb::module_& m) {
  nb::class_<DriftControl>(m, "DriftControl", "Baumgarte drift control: C̈ + k_v Ċ + k_p C = 0.")
      .def(nb::init<>())
      .def_rw("velocity_gain", &DriftControl::velocity_gain)
      .def_rw("position_gain", &DriftControl::position_gain)
      .def_static("critically_damped", &DriftControl::critically_damped, "rate"_a);
  nb::class_<ContactForce>(m, "ContactForce", "What the ground does to one contact (world axes).")
      .def_ro("active", &ContactForce::active)
      .def_ro("normal", &ContactForce::normal, "N, > 0 pushing up")
      .def_ro("tangential", &ContactForce::tangential, "N along world +x")
      .def_ro("moment", &ContactForce::moment, "sole: about world +y at the sole origin (N m)")
      .def_ro("heel", &ContactForce::heel, "sole: heel normal force F_R (N)")
      .def_ro("toe", &ContactForce::toe, "sole: toe normal force F_F (N)")
      .def_ro("friction", &ContactForce::friction)
      .def("friction_margin", &ContactForce::friction_margin);
}

void bind_constrained_dynamics(nb::module_& m) {
  nb::class_<ConstrainedDynamics>(m, "ConstrainedDynamics",
                                  "q̈ and the contact forces of M q̈ + h + D q̇ = τ + Ĵᵀλ for the active rows of a "
                                  "mode assignment (Eq. 13 / 17).")
      .def(nb::init<const Model&, const ContactSet&>(), "model"_a, "contacts"_a, nb::keep_alive<1, 2>(),
           nb::keep_alive<1, 3>())
      .def("solve",
           [](ConstrainedDynamics& solver, Data& data, VectorArg q, VectorArg v, VectorArg tau,
              const ContactModes& modes, const Ground& ground, const DriftControl& drift) {
             check_data(solver.model(), data, "ConstrainedDynamics.solve");
             const char* f = "ConstrainedDynamics.solve";
             return VectorX(solver.solve(data, q.get("q", f), v.get("v", f), tau.get("tau", f), modes, ground, drift));
           },
           "data"_a, "q"_a, "v"_a, "tau"_a, "modes"_a, "ground"_a, "drift"_a = DriftControl(),
           "Solves for q̈ (nv). Raises SolverError naming the contacts when the active "
           "rows are singular.")
      .def_prop_ro("forces", &ConstrainedDynamics::forces, "per contact, from the last solve")
      .def_prop_ro("rows", &ConstrainedDynamics::rows, "active rows m")
      .def_prop_ro("row_jacobian", [](const ConstrainedDynamics& s) { return MatrixX(s.row_jacobian()); },
                   "the active rows' Jacobian (m × nv)")
      .def_prop_ro("contact_torque", &ConstrainedDynamics::contact_torque, "Ĵᵀλ (nv)")
      .def_prop_ro("pivot_ratio", &ConstrainedDynamics::pivot_ratio);
}

}  // namespace

void bind_contact(nb::module_& m) {
  bind_ground(m);
  bind_contacts(m);
  bind_forces(m);
  bind_constrained_dynamics(m);
}

}  // namespace heeltoe::python
