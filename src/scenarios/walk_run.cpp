#include "heeltoe/scenarios/walk_run.hpp"

#include <chrono>
#include <memory>
#include <sstream>

#include "heeltoe/io/csv_writer.hpp"

namespace heeltoe {

std::vector<std::string> state_columns(const Walker& walker) {
  std::vector<std::string> columns{"t", "phase", "stance"};
  for (const std::string& n : walker.model().q_names()) columns.push_back("q." + n);
  for (const std::string& n : walker.model().v_names()) columns.push_back("v." + n);
  for (const Contact& c : walker.contacts().contacts()) {
    columns.push_back("f." + c.name + ".n");
    columns.push_back("f." + c.name + ".t");
    if (c.kind == ContactKind::Sole) {
      columns.push_back("f." + c.name + ".heel");
      columns.push_back("f." + c.name + ".toe");
    }
  }
  for (const char* c : {"com.x", "com.z", "com.vx", "com.vz", "energy.kinetic", "energy.potential",
                        "residual.position", "residual.velocity"})
    columns.push_back(c);
  return columns;
}

namespace {

// The event CSV: a start row, every event, an end row when the run reached its end time.
void write_event_csv(const WalkScenario& scenario, const WalkRunResult& run) {
  CsvWriter events(scenario.events_csv, {"t", "from", "to", "condition", "heel_x"});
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
  events.commit();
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

  // Outputs (temporary files until the run succeeds).
  std::unique_ptr<CsvWriter> states;
  if (options.write_files && !scenario.state_csv.empty())
    states = std::make_unique<CsvWriter>(scenario.state_csv, run.state_columns);

  // Samples: one CSV row each, residual maxima, progress about once per wall second.
  auto last_progress = wall_start;
  IntegratorOptions integrator = scenario.integrator;
  integrator.on_sample = [&](double t, const double* x, SampleKind) {
    const WalkSample s = walker.sample(t, x);
    run.max_position_residual = std::max(run.max_position_residual, s.residual.position);
    run.max_velocity_residual = std::max(run.max_velocity_residual, s.residual.velocity);
    if (options.on_sample) options.on_sample(s);
    if (states) {
      states->number(s.time).text(s.phase).text(s.stance);
      for (int i = 0; i < s.q.size(); ++i) states->number(s.q[i]);
      for (int i = 0; i < s.v.size(); ++i) states->number(s.v[i]);
      for (std::size_t c = 0; c < s.forces.size(); ++c) {
        states->number(s.forces[c].normal).number(s.forces[c].tangential);
        if (walker.contacts()[static_cast<int>(c)].kind == ContactKind::Sole)
          states->number(s.forces[c].heel).number(s.forces[c].toe);
      }
      states->number(s.com.x()).number(s.com.z()).number(s.com_velocity.x()).number(s.com_velocity.z());
      states->number(s.kinetic).number(s.potential).number(s.residual.position).number(s.residual.velocity);
      states->end_row();
    }
    if (options.progress) {
      const auto now = Clock::now();
      if (now - last_progress > std::chrono::seconds(1)) {
        last_progress = now;
        std::ostringstream line;
        line << "t = " << t << " s of " << scenario.end_time << " s, phase " << s.phase << ", "
             << walker.events().size() << " events";
        options.progress(line.str());
      }
    }
  };
  integrator.on_event = [&](const Event&) { run.phases.push_back(walker.phase()); };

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
  if (run.succeeded && states) {
    run.state_rows = states->rows();
    states->commit();
  }
  if (run.succeeded && options.write_files && !scenario.events_csv.empty()) write_event_csv(scenario, run);
  run.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return run;
}

}  // namespace heeltoe
