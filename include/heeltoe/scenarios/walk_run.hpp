// One walking run from a scenario to its CSV files: the Walker on the scenario's integrator, samples into the state
// CSV, events into the event CSV (columns in docs/cli.md). Both files are checked before the run (OutputPlan: regular
// files, neither the scenario nor its URDF, not one file for both) and opened as temporary files, then renamed into
// place together only when the run ends as a simulation should (its end time, or a turnover); any other stop leaves
// no output and is reported as a failure.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "heeltoe/hybrid/integrator.hpp"
#include "heeltoe/scenarios/walk_scenario.hpp"
#include "heeltoe/scenarios/walker.hpp"

namespace heeltoe {

struct WalkRunOptions {
  bool write_files = true;                                  // write scenario.state_csv / events_csv (if non-empty)
  std::function<void(const std::string& line)> progress;    // called about once per wall second (long runs)
  std::function<void(const WalkSample& sample)> on_sample;  // every sample (tests)
  // Every sample with its state CSV row's numbers (state_row_numbers), written or not (the Python package keeps them).
  std::function<void(const WalkSample& sample, const std::vector<double>& numbers)> on_state_row;
  Controller* controller = nullptr;   // a user's controller instead of the scenario's (it must outlive the run)
  // Polled thousands of times per second (IntegratorOptions::interrupt): true stops the run as Interrupted, which
  // writes nothing, like any failed run.
  std::function<bool()> interrupt;
};

struct WalkRunResult {
  SimulationResult simulation;     // stop reason, message, integrator statistics
  std::vector<WalkEvent> events;   // the walker's event log
  std::vector<std::string> phases; // the phase sequence: the initial phase, then the to-phase of every event
  bool succeeded = false;          // ended at the end time or by a turnover
  bool turned_over = false;
  std::string turnover;            // the turnover reason, if any
  int heel_strikes = 0;            // events where the front heel lands from the air (WalkEvent::heel_strike)
  int steps = 0;                   // swaps of the rear and front roles (IV → I and any other exchange)
  double max_position_residual = 0.0;   // max |C(q)| over all samples (m or rad)
  double max_velocity_residual = 0.0;   // max |J v| over all samples
  long state_rows = 0;
  double wall_seconds = 0.0;       // the whole run, CSV writing included
  long solves = 0;                 // KKT solves
  long passages = 0;               // instants with no consistent contact mode, stepped through (Painlevé's rule)
  // For callers that keep the samples themselves (WalkRunOptions::on_sample, the Python package): the state CSV's
  // columns, and the world x of the front heel at the start and at the end (m), the event CSV's first and last
  // heel_x.
  std::vector<std::string> state_columns;
  double start_front_heel_x = 0.0;
  double end_front_heel_x = 0.0;
};

// Runs the scenario. Throws for a bad scenario or model (before any output is written); a failed run is reported
// in the result (succeeded = false) and writes nothing.
WalkRunResult run_walk(const WalkScenario& scenario, const WalkRunOptions& options = {});

// The state CSV's column names for a walker (docs/cli.md).
std::vector<std::string> state_columns(const Walker& walker);
// The numbers of one sample's state CSV row after t, phase and stance, in state_columns' order: q, v, each
// contact's forces (sagittal: n, t, and a sole's heel, toe; spatial: n, fx, fy, fz, and a sole's or edge's cop_x,
// cop_y), the centre of mass and its velocity (x, z; in 3-D x, y, z), the energies and residuals.
void state_row_numbers(const Walker& walker, const WalkSample& sample, std::vector<double>& numbers);

}  // namespace heeltoe
