// The ground, the contact set and its modes, and the constrained dynamics of Eq. 13 / 17.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/core/error.hpp"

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
      .def_rw("name", &GroundRegion::name)
      .def_rw("normal", &GroundRegion::normal, "unit normal of the region's plane (world, n_z > 0; +z: flat)");
  nb::class_<GroundPlane>(m, "GroundPlane", "A region's plane: tangents t1, t2 and normal n (world), offset n·p.")
      .def_ro("basis", &GroundPlane::basis, "columns t1, t2, n (3 × 3)")
      .def_ro("offset", &GroundPlane::offset, "m")
      .def("normal", &GroundPlane::normal)
      .def("tangent1", &GroundPlane::tangent1)
      .def("tangent2", &GroundPlane::tangent2)
      .def("distance", &GroundPlane::distance, "p"_a, "signed distance of world point p above the plane (m)");
  nb::class_<Ground>(m, "Ground", "Piecewise-plane ground along x, a friction ratio per region (flat, or inclined in 3-D).")
      .def(nb::init<>())
      .def(nb::init<double, double>(), "height"_a, "friction"_a)
      .def(nb::init<std::vector<GroundRegion>>(), "regions"_a)
      .def_static("inclined", &Ground::inclined, "slope"_a, "heading"_a, "friction"_a, "height"_a = 0.0,
                  "One plane through (0, 0, height) rising at `slope` (rad) toward the world heading `heading` "
                  "(rad about +z from +x).")
      .def("region_index", &Ground::region_index, "x"_a)
      .def("height", &Ground::height, "x"_a)
      .def("friction", &Ground::friction, "x"_a)
      .def("plane", &Ground::plane, "region"_a, nb::rv_policy::copy)
      .def("plane_under", &Ground::plane_under, "p"_a, nb::rv_policy::copy)
      .def("distance", &Ground::distance, "p"_a, "signed distance of world point p above the ground under it (m)")
      .def_prop_ro("regions", &Ground::regions);
}

void bind_contacts(nb::module_& m) {
  nb::enum_<ContactKind>(m, "ContactKind")
      .value("Point", ContactKind::Point)
      .value("Sole", ContactKind::Sole)
      .value("Line", ContactKind::Line);
  nb::enum_<ContactSpace>(m, "ContactSpace", "Sagittal (world z normal, x tangent, pitch) or Spatial (3-D).")
      .value("Sagittal", ContactSpace::Sagittal)
      .value("Spatial", ContactSpace::Spatial);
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
      .def_ro("toe", &Contact::toe)
      .def_ro("sole", &Contact::sole, "a point: the sole it is the heel or toe of (−1: none)")
      .def_ro("heel_contact", &Contact::heel_contact)
      .def_ro("toe_contact", &Contact::toe_contact)
      .def_ro("space", &Contact::space)
      .def("spatial", &Contact::spatial)
      .def_prop_ro("polygon",
                   [](const Contact& c) {
                     MatrixX vertices(static_cast<Eigen::Index>(c.polygon.size()), 2);
                     for (std::size_t k = 0; k < c.polygon.size(); ++k)
                       vertices.row(static_cast<Eigen::Index>(k)) = c.polygon[k].transpose();
                     return vertices;
                   },
                   "a spatial sole's vertices in its frame's x–y plane (k × 2, m, counter-clockwise)")
      .def_ro("edge_names", &Contact::edge_names)
      .def_ro("corner_contacts", &Contact::corner_contacts)
      .def_ro("edge_contacts", &Contact::edge_contacts)
      .def_ro("centroid", &Contact::centroid, "a spatial sole's area centroid (m, sole coordinates)")
      .def_ro("torsion_radius", &Contact::torsion_radius, "ρ: the yaw-moment bound is K ρ f_n (m)");
  nb::class_<ContactState>(m, "ContactState", "The mode of one contact: plain data.")
      .def(nb::init<>())
      .def_rw("mode", &ContactState::mode)
      .def_rw("slip_direction", &ContactState::slip_direction, "Sliding: +1 toward +x, −1 toward −x")
      .def_rw("anchor_x", &ContactState::anchor_x, "Sticking: world x where it is held (m)")
      .def_static("off", &ContactState::off)
      .def_static("sticking", &ContactState::sticking, "anchor_x"_a)
      .def_static("sliding", &ContactState::sliding, "direction"_a)
      .def_rw("slip", &ContactState::slip, "spatial Sliding: the unit slip direction û (world; zero: not chosen yet)")
      .def_rw("anchor", &ContactState::anchor, "spatial Sticking: world position where it is held (m)")
      .def_rw("anchor_yaw", &ContactState::anchor_yaw, "spatial Sticking: the sole's yaw in the tangent basis (rad)")
      .def_static("sticking_at", &ContactState::sticking_at, "anchor"_a, "yaw"_a = 0.0)
      .def_static("sliding_along", &ContactState::sliding_along, "direction"_a)
      .def("same_mode", &ContactState::same_mode, "other"_a)
      .def("active", &ContactState::active);
  nb::class_<ContactSet>(m, "ContactSet", "Contacts against the ground; modes select their constraint rows.")
      .def(nb::init<>())
      .def("add_point",
           [](ContactSet& set, const Model& model, const std::string& name, const std::string& frame,
              ContactSpace space) { return set.add_point(model, name, frame, space); },
           "model"_a, "name"_a, "frame"_a, "space"_a = ContactSpace::Sagittal,
           "A point contact at a model frame's origin; returns its index.")
      .def("add_sole_polygon",
           [](ContactSet& set, const Model& model, const std::string& name, const std::string& frame,
              const MatrixX& vertices, const std::vector<std::string>& edge_names) {
             if (vertices.cols() != 2)
               throw ArgumentError("ContactSet.add_sole_polygon: vertices has " + std::to_string(vertices.cols()) +
                                   " columns, expected 2 (x, y in the sole frame)");
             std::vector<Vector2> v;
             for (Eigen::Index k = 0; k < vertices.rows(); ++k) v.push_back(vertices.row(k).transpose());
             return set.add_sole_polygon(model, name, frame, v, edge_names);
           },
           "model"_a, "name"_a, "frame"_a, "vertices"_a, "edge_names"_a = std::vector<std::string>(),
           "A spatial flat sole: the convex polygon `vertices` (k × 2, sole frame x–y, m, counter-clockwise), its "
           "edges as line contacts and its corners as spatial points ('<name>.corner<k>'); returns its index.")
      .def("add_sole_rectangle", &ContactSet::add_sole_rectangle, "model"_a, "name"_a, "frame"_a, "heel"_a, "toe"_a,
           "right"_a, "left"_a,
           "A rectangular spatial sole, x from heel to toe and y from right to left (m); edges 'heel', 'right', "
           "'toe', 'left'.")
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
      .def_ro("tangential", &ContactForce::tangential, "sagittal: N along world +x; spatial: |f_t| (N, ≥ 0)")
      .def_ro("moment", &ContactForce::moment, "sole: about world +y at the sole origin (N m)")
      .def_ro("heel", &ContactForce::heel, "sole: heel normal force F_R (N)")
      .def_ro("toe", &ContactForce::toe, "sole: toe normal force F_F (N)")
      .def_ro("friction", &ContactForce::friction)
      .def_ro("force", &ContactForce::force, "the whole force on the contact (world axes, N); spatial contacts")
      .def_ro("torque", &ContactForce::torque, "its moment at the point or sole origin (world axes, N m)")
      .def("friction_margin", &ContactForce::friction_margin);
  nb::class_<SoleWrenchMargins>(m, "SoleWrenchMargins",
                                "A flat spatial sole's admissible-wrench margins (each ≥ 0 while admissible).")
      .def_ro("lift", &SoleWrenchMargins::lift, "f_n (N)")
      .def_prop_ro("edge",
                   [](const SoleWrenchMargins& w) {
                     return std::vector<double>(w.edge.begin(), w.edge.begin() + w.edges);
                   },
                   "f_n (ν_k · p − h_k) per edge (N m): the centre of pressure inside the polygon")
      .def_ro("slip", &SoleWrenchMargins::slip, "K f_n − |f_t| (N)")
      .def_ro("spin", &SoleWrenchMargins::spin, "K ρ f_n − |τ_n,p| (N m)")
      .def_ro("center_of_pressure", &SoleWrenchMargins::center_of_pressure, "p (m, sole coordinates)")
      .def("weakest_edge", &SoleWrenchMargins::weakest_edge);
  m.def("sole_wrench_margins", &sole_wrench_margins, "sole"_a, "rotation"_a, "force"_a,
        "The margins of a spatial sole (or line) contact under its force, `rotation` its frame's world rotation "
        "(contact_frame_rotation).");
  m.def("contact_frame_rotation", &contact_frame_rotation, "contact"_a, "body"_a, "ground"_a,
        "The rotation sole_wrench_margins takes for a sole or line contact on a body at world placement `body`.");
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
