// A user's controller written in Python, behind the simulator's Controller interface (hybrid/controller.hpp):
// torque(t, q, v, sensors) -> τ (nv values), and optionally the hooks start and on_event with the same arguments.
// Each call takes the GIL (run_walk releases it while the run goes on); q and v are handed over as new arrays and
// `sensors` as a ContactSensors view that is valid during the call only. Anything the Python code raises, and a τ
// of the wrong size or not finite, stops the run; run_walk then raises it (docs/python.md, "A controller in Python").
#pragma once

#include <optional>
#include <string>

#include <nanobind/nanobind.h>

#include "heeltoe/hybrid/controller.hpp"

namespace heeltoe::python {

// What a Python controller sees of the contacts: the set and the modes committed at the last event.
struct SensorsView {
  const ContactSensors* sensors = nullptr;   // null once the call has returned
  const ContactSensors& get() const;         // ArgumentError when used after its call
};

class PythonController final : public Controller {
 public:
  // `controller`: a callable torque(t, q, v, sensors), or an object with a torque method (and start, on_event).
  explicit PythonController(nanobind::object controller);
  ~PythonController() override;

  void torque(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors, Data& workspace,
              Eigen::Ref<VectorX> tau) override;
  void start(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) override;
  void on_event(double t, ConstVectorRef q, ConstVectorRef v, const ContactSensors& sensors) override;

  // After the run, with the GIL: raises what the Python code raised (or the ArgumentError of a bad τ), if anything.
  void raise_if_failed();
  long calls() const { return calls_; }

 private:
  // Calls `function` with (t, q, v, sensors) under the GIL; a Python exception is kept and turned into an Error.
  nanobind::object call(const nanobind::object& function, double t, ConstVectorRef q, ConstVectorRef v,
                        const ContactSensors& sensors);
  [[noreturn]] void stop(const std::string& why);

  nanobind::object torque_, start_, on_event_;
  std::optional<nanobind::python_error> python_error_;
  std::string argument_error_;
  long calls_ = 0;
};

}  // namespace heeltoe::python
