// Walking scenarios (files, text) and runs: run_walk with the samples kept in memory as NumPy arrays.
#include <chrono>
#include <optional>

#include <nanobind/stl/function.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "heeltoe/scenarios/walk_run.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "python_controller.hpp"
#include "walk_recording.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace heeltoe::python {

namespace {

// One run's result and its samples: the C++ result, the numeric state table and the phase and stance columns.
struct WalkRun {
  WalkRunResult result;
  nb::object states;                       // rows × numeric columns (float64), or None when not recorded
  std::vector<std::string> numeric_columns;
  std::vector<std::string> phase, stance;  // per state row
  std::vector<double> last_state;          // the last sample's numeric columns
  double start_time = 0.0;                 // the scenario's start (s): the event table's first row
  long controller_calls = 0;               // calls of a Python controller (torque and hooks)
};

// Ctrl-C while a run is in C++: about every 50 ms of wall time the run takes the GIL and lets Python run its signal
// handlers. One that raises (KeyboardInterrupt) stops the run (StopReason::Interrupted: nothing is written), and its
// exception is raised again once run_walk has returned and the GIL is back.
class SignalCheck {
 public:
  bool operator()() {
    if (raised_) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return false;
    next_ = now + std::chrono::milliseconds(50);
    nb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() == 0) return false;
    PyErr_Fetch(&type_, &value_, &traceback_);
    raised_ = true;
    return true;
  }
  // With the GIL held: the handler's exception, raised as a Python exception, if one stopped the run.
  void raise_if_raised() {
    if (!raised_) return;
    raised_ = false;
    PyErr_Restore(type_, value_, traceback_);
    throw nb::python_error();
  }

 private:
  std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now();
  bool raised_ = false;
  PyObject *type_ = nullptr, *value_ = nullptr, *traceback_ = nullptr;
};

// A scenario read from text with the file reader (the same messages); a relative [robot] urdf is taken relative to
// `folder` when one is given, as load_walk_scenario takes it relative to the file's folder.
WalkScenario scenario_from_text(const std::string& text, const std::string& source, const std::string& folder) {
  WalkScenario s = read_walk_scenario(KeyValueFile::parse(text, source));
  if (!folder.empty() && !s.urdf.empty() && s.urdf[0] != '/') s.urdf = folder + "/" + s.urdf;
  return s;
}

WalkRun run(const WalkScenario& scenario, bool record, bool write_files, std::function<void(std::string)> progress,
            nb::object controller) {
  WalkRun out;
  std::optional<PythonController> user;
  if (!controller.is_none()) user.emplace(controller);
  out.start_time = scenario.start_time;
  WalkRecording recording(record);
  WalkRunOptions options;
  options.write_files = write_files;
  options.on_state_row = [&recording](const WalkSample& s, const std::vector<double>& numbers) {
    recording.add(s, numbers);
  };
  if (progress)
    options.progress = [&progress](const std::string& line) {
      nb::gil_scoped_acquire gil;
      progress(line);
    };
  if (user) options.controller = &*user;
  SignalCheck signals;
  options.interrupt = [&signals]() { return signals(); };
  try {
    nb::gil_scoped_release release;
    out.result = run_walk(scenario, options);
  } catch (const Error&) {
    if (user) user->raise_if_failed();   // what the controller raised, rather than the run's report of it
    throw;
  }
  signals.raise_if_raised();
  if (user) {
    user->raise_if_failed();
    out.controller_calls = user->calls();
  }
  out.last_state = recording.last_row(out.result.state_columns);
  if (record) {
    const size_t rows = recording.rows();
    std::vector<double> table = recording.numeric_table(out.result.state_columns, out.numeric_columns);
    const size_t cols = out.numeric_columns.size();
    out.states = nb::cast(owned_array(std::move(table), rows, cols));
    out.phase = std::move(recording.phase());
    out.stance = std::move(recording.stance());
  } else {
    out.states = nb::none();
    for (size_t c = 0; c < out.result.state_columns.size(); ++c)
      if (c != 1 && c != 2) out.numeric_columns.push_back(out.result.state_columns[c]);
  }
  return out;
}

void bind_scenario(nb::module_& m) {
  nb::enum_<ControllerKind>(m, "ControllerKind")
      .value("Zero", ControllerKind::Zero)
      .value("Puppet", ControllerKind::Puppet)
      .value("Feedback", ControllerKind::Feedback);
  nb::enum_<IntegratorKind>(m, "IntegratorKind").value("Cvode", IntegratorKind::Cvode).value("FixedStep",
                                                                                              IntegratorKind::FixedStep);
  nb::class_<IntegratorOptions>(m, "IntegratorOptions", "The scenario's [run] integrator settings.")
      .def_rw("kind", &IntegratorOptions::kind)
      .def_rw("rtol", &IntegratorOptions::rtol)
      .def_rw("atol", &IntegratorOptions::atol)
      .def_rw("max_step", &IntegratorOptions::max_step)
      .def_rw("fixed_step", &IntegratorOptions::fixed_step)
      .def_rw("sample_interval", &IntegratorOptions::sample_interval);
  nb::class_<WalkScenario>(m, "WalkScenario",
                           "Everything one walking run needs (docs/scenarios.md). Read one with load_scenario or "
                           "scenario_from_dict; the fields below may be changed before a run.")
      .def_ro("source", &WalkScenario::source)
      .def_rw("name", &WalkScenario::name)
      .def_rw("description", &WalkScenario::description)
      .def_rw("urdf", &WalkScenario::urdf)
      .def_rw("controller", &WalkScenario::controller)
      .def_rw("start_time", &WalkScenario::start_time, "s")
      .def_rw("end_time", &WalkScenario::end_time, "s")
      .def_rw("integrator", &WalkScenario::integrator)
      .def_rw("state_csv", &WalkScenario::state_csv, "written only by run_walk(write_files=True)")
      .def_rw("events_csv", &WalkScenario::events_csv);
  m.def("load_walk_scenario", &load_walk_scenario, "path"_a,
        "Reads a scenario file; raises ScenarioError 'file:line: [section] key: ...'.");
  m.def("scenario_from_text", &scenario_from_text, "text"_a, "source"_a = "<text>", "folder"_a = "",
        "Reads a scenario from its text with the file reader (the same messages, naming `source`).");
}

void bind_run(nb::module_& m) {
  nb::class_<WalkEvent>(m, "WalkEvent", "One entry of a run's event log.")
      .def_ro("time", &WalkEvent::time, "s")
      .def_ro("from_phase", &WalkEvent::from)
      .def_ro("to_phase", &WalkEvent::to)
      .def_ro("condition", &WalkEvent::condition)
      .def_ro("heel_x", &WalkEvent::heel_x, "m")
      .def_ro("rear_leg", &WalkEvent::rear_leg)
      .def_ro("energy_before", &WalkEvent::energy_before, "J")
      .def_ro("energy_after", &WalkEvent::energy_after, "J")
      .def_ro("heel_strike", &WalkEvent::heel_strike);
  nb::class_<WalkRun>(m, "WalkRun", "A walking run: its result, its events and (recorded) its states.")
      .def_prop_ro("succeeded", [](const WalkRun& r) { return r.result.succeeded; },
                   "ended at its end time or by a turnover")
      .def_prop_ro("turned_over", [](const WalkRun& r) { return r.result.turned_over; })
      .def_prop_ro("turnover", [](const WalkRun& r) { return r.result.turnover; })
      .def_prop_ro("stop_reason", [](const WalkRun& r) { return std::string(to_string(r.result.simulation.reason)); })
      .def_prop_ro("message", [](const WalkRun& r) { return r.result.simulation.message; })
      .def_ro("start_time", &WalkRun::start_time, "the scenario's start (s)")
      .def_prop_ro("end_time", [](const WalkRun& r) { return r.result.simulation.time; }, "time reached (s)")
      .def_prop_ro("integrator_steps", [](const WalkRun& r) { return r.result.simulation.stats.steps; })
      .def_prop_ro("heel_strikes", [](const WalkRun& r) { return r.result.heel_strikes; })
      .def_prop_ro("steps", [](const WalkRun& r) { return r.result.steps; }, "swaps of the rear and front roles")
      .def_prop_ro("max_position_residual", [](const WalkRun& r) { return r.result.max_position_residual; })
      .def_prop_ro("max_velocity_residual", [](const WalkRun& r) { return r.result.max_velocity_residual; })
      .def_prop_ro("wall_seconds", [](const WalkRun& r) { return r.result.wall_seconds; })
      .def_prop_ro("solves", [](const WalkRun& r) { return r.result.solves; }, "KKT solves")
      .def_prop_ro("passages", [](const WalkRun& r) { return r.result.passages; })
      .def_prop_ro("phases", [](const WalkRun& r) { return r.result.phases; })
      .def_prop_ro("events", [](const WalkRun& r) { return r.result.events; })
      .def_prop_ro("start_front_heel_x", [](const WalkRun& r) { return r.result.start_front_heel_x; })
      .def_prop_ro("end_front_heel_x", [](const WalkRun& r) { return r.result.end_front_heel_x; })
      .def_prop_ro("state_columns", [](const WalkRun& r) { return r.result.state_columns; },
                   "the state CSV's columns (docs/cli.md)")
      .def_prop_ro("numeric_columns", [](const WalkRun& r) { return r.numeric_columns; },
                   "the columns of `states` and `last_state`: state_columns without phase and stance")
      .def_ro("states", &WalkRun::states, "rows × numeric_columns (float64), None unless recorded")
      .def_ro("phase", &WalkRun::phase, "the phase of each state row")
      .def_ro("stance", &WalkRun::stance, "the stance leg of each state row")
      .def_ro("last_state", &WalkRun::last_state, "the last sample's numeric columns")
      .def_ro("controller_calls", &WalkRun::controller_calls, "calls of the Python controller, if one was given");
  m.def("run_walk", &run, "scenario"_a, "record"_a = true, "write_files"_a = false, "progress"_a = nb::none(),
        "controller"_a = nb::none(),
        "Runs a walking scenario (the GIL is released while it runs). record: keep every sample as `states`; "
        "write_files: also write the scenario's CSV files; controller: a callable torque(t, q, v, sensors) -> τ "
        "(nv), or an object with torque and optionally start and on_event (same arguments), instead of the "
        "scenario's controller. A failed run is reported in the result (succeeded = False); a bad scenario or "
        "model, or anything the controller raises, raises.");
}

}  // namespace

void bind_scenarios(nb::module_& m) {
  bind_scenario(m);
  bind_run(m);
}

}  // namespace heeltoe::python
