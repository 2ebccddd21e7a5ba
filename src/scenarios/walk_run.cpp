#include "heeltoe/scenarios/walk_run.hpp"

#include <chrono>
#include <memory>
#include <sstream>

#include "heeltoe/io/csv_writer.hpp"
#include "heeltoe/io/output_files.hpp"

namespace heeltoe {

std::vector<std::string> state_columns(const Walker& walker) {
  std::vector<std::string> columns{"t", "phase", "stance"};
  for (const std::string& n : walker.model().q_names()) columns.push_back("q." + n);
  for (const std::string& n : walker.model().v_names()) columns.push_back("v." + n);
  for (const Contact& c : walker.contacts().contacts()) {
    columns.push_back("f." + c.name + ".n");
    if (c.spatial()) {
      // 3-D: the whole force (world axes), and a sole's or edge's centre of pressure (its frame's x–y).
      for (const char* axis : {".fx", ".fy", ".fz"}) columns.push_back("f." + c.name + axis);
      if (c.kind != ContactKind::Point)
        for (const char* axis : {".cop_x", ".cop_y"}) columns.push_back("f." + c.name + axis);
      continue;
    }
    columns.push_back("f." + c.name + ".t");
    if (c.kind == ContactKind::Sole) {
      columns.push_back("f." + c.name + ".heel");
      columns.push_back("f." + c.name + ".toe");
    }
  }
  const bool spatial = walker.scenario().base == Base::Floating;
  for (const char* c : spatial ? std::vector<const char*>{"com.x", "com.y", "com.z", "com.vx", "com.vy", "com.vz"}
                               : std::vector<const char*>{"com.x", "com.z", "com.vx", "com.vz"})
    columns.push_back(c);
  for (const char* c : {"energy.kinetic", "energy.potential", "residual.position", "residual.velocity"})
    columns.push_back(c);
  return columns;
}

void state_row_numbers(const Walker& walker, const WalkSample& s, std::vector<double>& numbers) {
  numbers.clear();
  for (int i = 0; i < s.q.size(); ++i) numbers.push_back(s.q[i]);
  for (int i = 0; i < s.v.size(); ++i) numbers.push_back(s.v[i]);
  for (std::size_t c = 0; c < s.forces.size(); ++c) {
    const Contact& contact = walker.contacts()[static_cast<int>(c)];
    const ContactForce& f = s.forces[c];
    numbers.push_back(f.normal);
    if (contact.spatial()) {
      for (int k = 0; k < 3; ++k) numbers.push_back(f.force[k]);
      if (contact.kind != ContactKind::Point)
        for (int k = 0; k < 2; ++k) numbers.push_back(s.center_of_pressure[c][k]);
      continue;
    }
    numbers.push_back(f.tangential);
    if (contact.kind == ContactKind::Sole) {
      numbers.push_back(f.heel);
      numbers.push_back(f.toe);
    }
  }
  // The centre of mass: x, z and their rates in the plane; x, y, z and theirs in 3-D.
  const bool spatial = walker.scenario().base == Base::Floating;
  for (int k = 0; k < 3; ++k)
    if (spatial || k != 1) numbers.push_back(s.com[k]);
  for (int k = 0; k < 3; ++k)
    if (spatial || k != 1) numbers.push_back(s.com_velocity[k]);
  for (double x : {s.kinetic, s.potential, s.residual.position, s.residual.velocity}) numbers.push_back(x);
}

namespace {

// The run's two CSV files, checked and opened before it starts (temporary files until both are complete).
struct WalkOutputs {
  std::unique_ptr<CsvWriter> states, events;
};

WalkOutputs open_outputs(const WalkScenario& scenario, const Walker& walker, bool write_files) {
  const bool write_states = write_files && !scenario.state_csv.empty();
  const bool write_events = write_files && !scenario.events_csv.empty();
  OutputPlan plan;
  plan.input(scenario.source, "the scenario");
  plan.input(scenario.urdf, "[robot] urdf");
  if (write_states) plan.output(scenario.state_csv, "[output] state_csv");
  if (write_events) plan.output(scenario.events_csv, "[output] events_csv");
  plan.check();
  WalkOutputs out;
  if (write_states) out.states = std::make_unique<CsvWriter>(scenario.state_csv, state_columns(walker));
  if (write_events)
    out.events = std::make_unique<CsvWriter>(scenario.events_csv,
                                             std::vector<std::string>{"t", "from", "to", "condition", "heel_x"});
  return out;
}

// One row of the state CSV: t, phase, stance, then its numbers (state_row_numbers).
void write_state_row(CsvWriter& states, const WalkSample& s, const std::vector<double>& numbers) {
  states.number(s.time).text(s.phase).text(s.stance);
  for (double x : numbers) states.number(x);
  states.end_row();
}

// The event CSV: a start row, every event, an end row when the run reached its end time.
void write_event_rows(CsvWriter& events, const WalkScenario& scenario, const WalkRunResult& run) {
  events.number(scenario.start_time).text("start").text(run.phases.front()).text("initial state");
  events.number(run.start_front_heel_x);
  events.end_row();
  for (const WalkEvent& e : run.events) {
    events.number(e.time).text(e.from).text(e.to).text(e.condition).number(e.heel_x);
    events.end_row();
  }
  if (run.simulation.reason == StopReason::EndTime) {
    events.number(run.simulation.time).text(run.phases.back()).text("end").text("end time");
    events.number(run.end_front_heel_x);
    events.end_row();
  }
}

}  // namespace

WalkRunResult run_walk(const WalkScenario& scenario, const WalkRunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  WalkRunResult run;
  Walker walker(scenario, options.controller);
  const std::vector<double> x0 = walker.initial_state();
  run.phases.push_back(walker.phase());
  run.start_front_heel_x = walker.heel_x(1 - walker.rear_leg(), x0.data());
  run.state_columns = state_columns(walker);

  // Outputs (temporary files until the run succeeds: then both appear together, else neither).
  const WalkOutputs outputs = open_outputs(scenario, walker, options.write_files);
  CsvWriter* const states = outputs.states.get();
  CsvWriter* const events = outputs.events.get();

  // Progress about once per wall second, at samples and events.
  auto last_progress = wall_start;
  const auto report_progress = [&](double t) {
    if (!options.progress) return;
    const auto now = Clock::now();
    if (now - last_progress < std::chrono::seconds(1)) return;
    last_progress = now;
    std::ostringstream line;
    line << "t = " << t << " s of " << scenario.end_time << " s, phase " << walker.phase() << ", "
         << walker.events().size() << " events";
    options.progress(line.str());
  };

  // Samples: one CSV row each, residual maxima.
  IntegratorOptions integrator = scenario.integrator;
  std::vector<double> numbers;
  integrator.on_sample = [&](double t, const double* x, SampleKind) {
    const WalkSample s = walker.sample(t, x);
    run.max_position_residual = std::max(run.max_position_residual, s.residual.position);
    run.max_velocity_residual = std::max(run.max_velocity_residual, s.residual.velocity);
    if (options.on_sample) options.on_sample(s);
    state_row_numbers(walker, s, numbers);
    if (options.on_state_row) options.on_state_row(s, numbers);
    if (states) write_state_row(*states, s, numbers);
    report_progress(t);
  };
  integrator.interrupt = options.interrupt;
  integrator.on_event = [&](const Event& e) {
    run.phases.push_back(walker.phase());
    report_progress(e.time);
  };

  run.simulation = simulate(walker, scenario.start_time, x0, scenario.end_time, integrator);
  run.events = walker.events();
  run.solves = walker.solves();
  run.passages = walker.painleve_resolutions();
  const StopReason reason = run.simulation.reason;
  run.turned_over = reason == StopReason::SystemStop && !walker.events().empty() &&
                    walker.events().back().to == "turnover";
  if (run.turned_over) {
    run.turnover = run.simulation.message;
    run.phases.back() = "turnover";
  }
  run.succeeded = reason == StopReason::EndTime || run.turned_over;
  run.end_front_heel_x = walker.heel_x(1 - walker.rear_leg(), run.simulation.state.data());
  std::string rear = "";
  for (const WalkEvent& e : run.events) {
    if (e.heel_strike) ++run.heel_strikes;
    if (!rear.empty() && e.rear_leg != rear && e.to != "turnover") ++run.steps;
    rear = e.rear_leg;
  }
  if (run.succeeded && states) run.state_rows = states->rows();
  if (run.succeeded && events) write_event_rows(*events, scenario, run);
  // Both files appear together, only when the run succeeded (else the writers remove their temporaries).
  if (run.succeeded) {
    std::vector<CsvWriter*> written;
    for (CsvWriter* w : {states, events})
      if (w) written.push_back(w);
    commit_together(written);
  }
  run.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return run;
}

}  // namespace heeltoe
