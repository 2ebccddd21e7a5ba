// The parts of the heeltoe module, one per layer of the library they bind (module.cpp calls them in this order).
#pragma once

#include <nanobind/nanobind.h>

namespace heeltoe::python {

void bind_errors(nanobind::module_& m);        // heeltoe::Error and its family as Python exceptions
void bind_model(nanobind::module_& m);         // Transform, Model, Data, load_urdf
void bind_algorithms(nanobind::module_& m);    // rnea, crba, aba, Jacobians, centre of mass, energies, derivatives
void bind_kinematics(nanobind::module_& m);    // DH chains, the leg's closed-form and numerical IK
void bind_contact(nanobind::module_& m);       // ground, contact set, constrained dynamics
void bind_controller(nanobind::module_& m);    // what a controller written in Python senses
void bind_scenarios(nanobind::module_& m);     // walking scenarios and runs, with a controller in Python

}  // namespace heeltoe::python
