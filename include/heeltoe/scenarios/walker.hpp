// The walking simulator of a scenario: the robot a scenario describes — the 9-link biped of seed 001 or any planar
// robot it lists ([robot] biped = no, docs/results_robots.md) — on the contact simulator (hybrid/
// contact_simulator.hpp), with the controller it names, and seed 001's names rendered at output.
//
// The Walker builds the model (URDF on a planar base, the scenario's gravity, slope and damping), the contact set
// (the biped's soles, then the listed contacts), the turnover points, the controller (τ = 0, the puppet input, the
// puppet input with feedback: control/biped_gait_controller.hpp; or a user's Controller) and the initial state (the
// base from the stance foot or as given, the joints by name). It is a HybridSystem that hands every call to the
// contact simulator and, at each event, renders the paper's names (paper_labels.hpp): the phase of the table in
// walking_phase.hpp (or the active contacts, for another robot), the guard labels, heel strikes, the rear leg.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "heeltoe/control/biped_gait_controller.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "heeltoe/model/data.hpp"
#include "heeltoe/scenarios/paper_labels.hpp"
#include "heeltoe/scenarios/walk_scenario.hpp"

namespace heeltoe {

// One entry of the walker's own event log (richer than the integrator's).
struct WalkEvent {
  double time = 0.0;           // s
  std::string from, to;        // phase names
  std::string condition;       // "F_R < 0", "z6 <= 0", "q_e <= 0", "slip stops", "f_n < 0", … (" & " if several)
  double heel_x = 0.0;         // world x of the heel of the foot the (first) fired guard concerns (m); for
                               // contact landings this is the landing heel position of Fig. 13
  std::string rear_leg;        // the rear (stance) leg after the event
  double energy_before = 0.0;  // kinetic energy before and after the reset (J)
  double energy_after = 0.0;
  bool heel_strike = false;    // the front foot's heel closed from the air (the paper's z6 ≤ 0), from the fired
                               // witnesses' kinds and contacts, not from the label
};

// Everything written in one row of the state CSV (see docs/cli.md for units): the simulator's sample and the
// paper's names of the moment.
struct WalkSample : ContactSample {
  std::string phase, stance;
  // Per contact: a spatial sole's centre of pressure (sole frame x–y, m; 0 when it carries no load or is not one).
  std::vector<Vector2> center_of_pressure;
};

class Walker : public HybridSystem {
 public:
  // Loads the model (URDF on a planar base), builds the contacts and the controller: the scenario's, or `controller`
  // when given (a user's; it must outlive the walker). Throws ModelError or ScenarioError naming what is missing.
  explicit Walker(const WalkScenario& scenario, Controller* controller = nullptr);
  ~Walker() override;

  // The initial state of the scenario, with its contact modes chosen consistent.
  std::vector<double> initial_state();

  // HybridSystem: the contact simulator's, with the paper's names.
  int state_size() const override { return simulator_->state_size(); }
  std::string mode_name() const override { return phase(); }
  void derivative(double t, const double* x, double* xdot) override { simulator_->derivative(t, x, xdot); }
  int guard_count() const override { return simulator_->guard_count(); }
  std::string guard_name(int guard) const override;
  double guard_scale(int guard) const override { return simulator_->guard_scale(guard); }
  void guards(double t, const double* x, double* g) override { simulator_->guards(t, x, g); }
  ResetOutcome reset(double t, double* x, const std::vector<int>& fired) override;
  bool project(double t, double* x) override { return simulator_->project(t, x); }
  ResetOutcome pass_accumulation(double t, double* x) override;
  bool provides_jacobian() const override { return simulator_->provides_jacobian(); }
  void jacobian(double t, const double* x, double* jacobian) override { simulator_->jacobian(t, x, jacobian); }

  // The current phase name and rear leg ("right"/"left"; "none" for a robot that is not the biped).
  std::string phase() const;
  std::string rear_leg_name() const;
  int rear_leg() const { return rear_; }
  const ContactModes& modes() const { return simulator_->modes(); }
  // The biped's gait controller (nullptr for τ = 0 or a user's controller).
  const BipedGaitController* gait_controller() const { return gait_.get(); }
  // Events whose modes no consistent assignment could take, stepped through (Painlevé's rule).
  long painleve_resolutions() const { return simulator_->passages(); }

  // Everything for one CSV row at (t, x) in the current mode (solves the dynamics once).
  WalkSample sample(double t, const double* x);

  const Model& model() const { return *model_; }
  const ContactSet& contacts() const { return contacts_; }
  const ContactSimulator& simulator() const { return *simulator_; }
  const std::vector<WalkEvent>& events() const { return events_; }
  const WalkScenario& scenario() const { return scenario_; }
  // Number of KKT solves so far (right-hand sides, guards, samples).
  long solves() const { return simulator_->solves(); }

  // World x of leg `leg`'s heel (m) at state x (0 for a robot that is not the biped).
  double heel_x(int leg, const double* x) const;
  // Contact indices of leg `leg`'s sole, heel and toe.
  int sole_contact(int leg) const { return feet_.sole[leg]; }
  int heel_contact(int leg) const { return feet_.heel[leg]; }
  int toe_contact(int leg) const { return feet_.toe[leg]; }

 private:
  // The biped's base placed from its stance foot (scenario's stance leg, contact, x, pitch), its stance contact
  // proposed sticking.
  void place_on_stance_foot(VectorX& q, ContactModes& proposed) const;
  // A floating base's q and v from the scenario's pose and world rates.
  void set_floating_base(VectorX& q, VectorX& v) const;
  bool biped() const { return feet_.sole[0] >= 0; }
  // The event just logged by the simulator, in the paper's names (energies, roles after it, heel position).
  void log_event(WalkEvent& event, int leg, const double* x);

  WalkScenario scenario_;
  std::unique_ptr<Model> model_;
  std::unique_ptr<Data> data_;   // the walker's own kinematics (initial placement, heel positions)
  ContactSet contacts_;
  BipedFeet feet_;
  std::unique_ptr<BipedGaitController> gait_;
  ZeroController zero_;
  Controller* controller_ = nullptr;
  std::unique_ptr<ContactSimulator> simulator_;
  int rear_ = 0;
  std::vector<WalkEvent> events_;
};

}  // namespace heeltoe
