// The contact simulator's controller interface: a user's controller through the library sees only the contacts
// committed at the last event, its hooks run once at the start and once per committed event, and its torque acts.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "heeltoe/hybrid/controller.hpp"
#include "heeltoe/scenarios/walk_run.hpp"
#include "shipped_scenario.hpp"

namespace {

// Records what it is shown; applies a constant torque on one coordinate.
class RecordingController final : public heeltoe::Controller {
 public:
  explicit RecordingController(int coordinate, double torque) : coordinate_(coordinate), torque_(torque) {}
  void torque(double, heeltoe::ConstVectorRef, heeltoe::ConstVectorRef, const heeltoe::ContactSensors& sensors,
              heeltoe::Data&, Eigen::Ref<heeltoe::VectorX> tau) override {
    ++torque_calls;
    // Before the start hook (the initial choice) the sensors report the scenario's proposal, the same at every call;
    // afterwards the last committed modes. Never a trial mode.
    if (starts == 0 && proposal.empty()) proposal = sensors.committed;
    if (!same(sensors.committed, starts == 0 ? proposal : last_committed)) ++saw_uncommitted;
    tau.setZero();
    if (coordinate_ >= 0) tau[coordinate_] = torque_;
  }
  void start(double, heeltoe::ConstVectorRef, heeltoe::ConstVectorRef, const heeltoe::ContactSensors& s) override {
    ++starts;
    last_committed = s.committed;
  }
  void on_event(double t, heeltoe::ConstVectorRef, heeltoe::ConstVectorRef, const heeltoe::ContactSensors& s) override {
    event_times.push_back(t);
    last_committed = s.committed;
  }
  static bool same(const heeltoe::ContactModes& a, const heeltoe::ContactModes& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!a[i].same_mode(b[i])) return false;
    return true;
  }
  int starts = 0;
  long torque_calls = 0, saw_uncommitted = 0;
  std::vector<double> event_times;
  heeltoe::ContactModes last_committed, proposal;

 private:
  int coordinate_;
  double torque_;
};

}  // namespace

TEST_CASE("a user's controller sees only committed contacts, and its hooks run at the start and at each event",
          "[hybrid][controller]") {
  const heeltoe::WalkScenario s = test::quiet_scenario("rod_drop.scn");
  RecordingController recorder(-1, 0.0);
  heeltoe::WalkRunOptions options;
  options.controller = &recorder;
  const heeltoe::WalkRunResult run = heeltoe::run_walk(s, options);
  REQUIRE(run.succeeded);
  CHECK(recorder.starts == 1);
  CHECK(recorder.torque_calls > 100);
  CHECK(recorder.saw_uncommitted == 0);
  // One hook per event that committed modes (the landing; the turnover stops the run before any choice).
  int committed_events = 0;
  for (const heeltoe::WalkEvent& e : run.events)
    if (e.to != "turnover") ++committed_events;
  REQUIRE(committed_events >= 1);
  CHECK(static_cast<int>(recorder.event_times.size()) == committed_events);
  // τ = 0 from the user's controller gives the scenario's own zero-controller run.
  const heeltoe::WalkRunResult zero = heeltoe::run_walk(s);
  REQUIRE(zero.events.size() == run.events.size());
  for (std::size_t i = 0; i < run.events.size(); ++i) CHECK(zero.events[i].time == run.events[i].time);
}

TEST_CASE("a user's controller's torque acts on the robot", "[hybrid][controller]") {
  // A pitch torque on the falling rod's base spins it: it lands at another instant than the passive rod.
  const heeltoe::WalkScenario s = test::quiet_scenario("rod_drop.scn");
  const heeltoe::WalkRunResult passive = heeltoe::run_walk(s);
  RecordingController spinning(2, 0.5);   // base_pitch, N m
  heeltoe::WalkRunOptions options;
  options.controller = &spinning;
  const heeltoe::WalkRunResult driven = heeltoe::run_walk(s, options);
  REQUIRE(passive.succeeded);
  REQUIRE(driven.succeeded);
  REQUIRE(!passive.events.empty());
  REQUIRE(!driven.events.empty());
  CHECK(std::abs(driven.events.front().time - passive.events.front().time) > 1e-4);
}
