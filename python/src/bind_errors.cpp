// heeltoe::Error and its family as Python exceptions carrying the C++ message. ArgumentError is also a ValueError
// and the others RuntimeErrors, so that code catching the built-in kinds still catches them.
#include "bindings.hpp"
#include "heeltoe/core/error.hpp"

namespace nb = nanobind;

namespace heeltoe::python {

void bind_errors(nb::module_& m) {
  // The base first: translators are tried from the last registered one back, so the derived ones win.
  static nb::exception<Error> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "Base of every error heeltoe raises; the message names the file, element or argument at fault.";
  static nb::exception<ModelError> model_error(m, "ModelError", error.ptr());
  model_error.doc() = "A model description (URDF, DH table) that no rigid-body tree can have.";
  static nb::exception<ScenarioError> scenario_error(m, "ScenarioError", error.ptr());
  scenario_error.doc() = "A scenario that cannot be read or holds a bad value (file:line: [section] key: ...).";
  static nb::exception<SolverError> solver_error(m, "SolverError", error.ptr());
  solver_error.doc() = "A linear system that is singular or a simulation that cannot go on.";
  // ArgumentError: a heeltoe.Error and a ValueError.
  nb::object bases = nb::make_tuple(error, nb::handle(PyExc_ValueError));
  PyObject* argument_type = PyErr_NewExceptionWithDoc(
      "heeltoe._heeltoe.ArgumentError",
      "An argument of the wrong shape or size, not finite, or naming what the model does not have.", bases.ptr(),
      nullptr);
  m.attr("ArgumentError") = nb::steal(argument_type);
  nb::register_exception_translator(
      [](const std::exception_ptr& p, void* type) {
        try {
          std::rethrow_exception(p);
        } catch (const ArgumentError& e) {
          PyErr_SetString(static_cast<PyObject*>(type), e.what());
        }
      },
      argument_type);
}

}  // namespace heeltoe::python
