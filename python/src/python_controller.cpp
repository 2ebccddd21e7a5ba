#include "python_controller.hpp"

#include <cmath>

#include <nanobind/eigen/dense.h>

#include "arrays.hpp"
#include "heeltoe/core/error.hpp"

namespace nb = nanobind;

namespace heeltoe::python {

const ContactSensors& SensorsView::get() const {
  if (!sensors) throw ArgumentError("ContactSensors: used after the controller call it was given to");
  return *sensors;
}

PythonController::PythonController(nb::object controller) {
  if (nb::hasattr(controller, "torque")) {
    torque_ = controller.attr("torque");
    if (nb::hasattr(controller, "start")) start_ = controller.attr("start");
    if (nb::hasattr(controller, "on_event")) on_event_ = controller.attr("on_event");
  } else {
    torque_ = controller;
  }
  if (!PyCallable_Check(torque_.ptr()))
    throw ArgumentError("run_walk: controller must be a callable torque(t, q, v, sensors) or have a torque method");
}

PythonController::~PythonController() {
  nb::gil_scoped_acquire gil;
  torque_.reset();
  start_.reset();
  on_event_.reset();
  python_error_.reset();
}

void PythonController::stop(const std::string& why) { throw Error("the Python controller " + why); }

nb::object PythonController::call(const nb::object& function, double t, ConstVectorRef q, ConstVectorRef v,
                                  const ContactSensors& sensors) {
  nb::gil_scoped_acquire gil;
  ++calls_;
  nb::object view = nb::cast(SensorsView{&sensors});
  try {
    nb::object result = function(t, VectorX(q), VectorX(v), view);
    nb::cast<SensorsView&>(view).sensors = nullptr;
    return result;
  } catch (nb::python_error& e) {
    nb::cast<SensorsView&>(view).sensors = nullptr;
    const std::string what = e.what();
    if (!python_error_) python_error_.emplace(std::move(e));
    stop("raised " + what);
  }
}

void PythonController::torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors, Data&,
                              Eigen::Ref<VectorX> tau) {
  nb::gil_scoped_acquire gil;   // first: the Python objects below are released before it is
  nb::object result = call(torque_, t, q, v, sensors);
  VectorArg values;
  if (!nb::try_cast(result, values)) {
    argument_error_ = "controller: torque returned " + std::string(nb::str(nb::type_name(result.type())).c_str()) +
                      ", expected " + std::to_string(tau.size()) + " numbers";
    stop("failed: " + argument_error_);
  }
  try {
    const auto x = values.get("torque's result", "controller");
    if (x.size() != tau.size())
      throw ArgumentError("controller: torque returned " + std::to_string(x.size()) + " values, expected " +
                          std::to_string(tau.size()) + " (nv)");
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i]))
        throw ArgumentError("controller: torque returned a value that is not finite at index " + std::to_string(i) +
                            " (t = " + std::to_string(t) + " s)");
    tau = x;
  } catch (const ArgumentError& e) {
    argument_error_ = e.what();
    stop("failed: " + argument_error_);
  }
}

void PythonController::start(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) {
  if (start_.is_valid()) call(start_, t, q, v, sensors);
}

void PythonController::on_event(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) {
  if (on_event_.is_valid()) call(on_event_, t, q, v, sensors);
}

void PythonController::raise_if_failed() {
  if (python_error_) {
    python_error_->restore();
    python_error_.reset();
    throw nb::python_error();
  }
  if (!argument_error_.empty()) throw ArgumentError(argument_error_);
}

}  // namespace heeltoe::python
