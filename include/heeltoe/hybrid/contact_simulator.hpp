// The contact simulator: any robot on its contacts against a ground, as a HybridSystem for the event integrators
// (integrator.hpp). It knows nothing of a particular robot, gait or paper: a scenario gives it a model, a contact
// set, a ground, the points whose touching the ground is a turnover, and a Controller (controller.hpp); names such
// as a paper's phase labels are rendered by whoever reads its typed events (scenarios/walker.hpp for seed 001).
//
// State x = (q, v), nq + nv values, over the whole robot (no coordinate appears or disappears: contacts add
// constraint rows); on a fixed or planar base nq = nv and q̇ = v, on a 3-D floating base q holds the base position
// and unit quaternion and q̇ = configuration_rate(q, v) (the quaternion is put back on the unit sphere by project()
// and at every reset, the passage steps move q by integrate()). The discrete state is plain data: the ContactModes
// of the set, and the controller's own state behind its hooks. The contacts are grouped in feet: a sole with its
// heel and toe points; a spatial sole with its corners and edges (the contact set's group); or a lone point.
//
// Right-hand side: τ from the controller, which sees the contacts committed at the last event, then q̈ from the
// bordered KKT system of seed 001 Eq. 13/17 (ConstrainedDynamics) with Baumgarte drift control; a sliding spatial
// contact's friction −K f_n û takes û from its slip velocity at the state (it turns as the slip turns; the
// committed mode keeps the direction of the last event: src/hybrid/slip_direction.hpp). It tests no threshold and
// does not allocate.
//
// Witnesses of a mode (contact_witness.hpp), generated from the modes, each > 0 while the mode holds (Falling):
//   a point in the air: its gap (a foot in the air watches heel and toe; a foot on one end, the other end);
//   an active sole: its heel and toe forces F_R, F_F (Eq. 19); an active point: its normal force;
//   a sticking contact: its friction margin K λ_n − |λ_t|; a sliding one: its slip speed s ẋ, and the distance to
//   the next ground region it slides toward (a sole: of its heel and of its toe, whose grounds set its friction);
//   a turnover point: its height above the ground plane under it.
// Spatial feet: a sole in the air watches its corners' gaps (on an edge or a corner: those it does not hold); an
// active spatial sole or line its lift f_n, its centre of pressure against each edge (each end), its friction
// margin and spin bound (sticking) or its slip v_t · û₀ and slip turn (sliding), and its region's boundaries in x;
// an active spatial point its lift and friction margin, or slip and slip turn.
// Resets (reset(), contact_reset.cpp; docs/hybrid.md, "Resets"): the root state onto the old mode's constraints; a
// turnover stops the run; a region edge or a slip turn alone changes no mode (a turn re-anchors û₀ and calls the
// controller's hook); closing contacts go through the impact map (Eq.
// 20–24) or land at rest; the modes of the touching contacts are the first admissible assignment of the
// complementarity core whose witnesses hold under the look-ahead (witness_probe.hpp); where none holds, Painlevé's
// rule steps through the instant by Moreau's time-stepping (ResetOutcome::time_advanced); then the controller's
// event hook; the event is logged, typed (ContactEvent). Accumulating impacts (the integrator's Zeno test) are
// stepped through the same way (pass_accumulation).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/constrained_dynamics_derivatives.hpp"
#include "heeltoe/contact/impact.hpp"
#include "heeltoe/contact/mode_selection.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/hybrid/contact_witness.hpp"
#include "heeltoe/hybrid/controller.hpp"
#include "heeltoe/hybrid/event_tolerances.hpp"
#include "heeltoe/hybrid/hybrid_system.hpp"
#include "heeltoe/hybrid/integrator.hpp"
#include "heeltoe/hybrid/witness_probe.hpp"

namespace heeltoe {

// A body point whose reaching the ground ends the run (a knee, a hip, the head).
struct TurnoverPoint {
  std::string frame;               // the model frame it was made from (named in the stop reason)
  int body = 0;
  Vector3 point = Vector3::Zero(); // body coordinates
};

struct ContactSimulatorOptions {
  DriftControl drift;                  // Baumgarte gains of the constraint rows
  bool frictionless_impact = false;    // landings by seed 001's Eq. 23 as printed (no friction impulse)
  // From the integrator's options (IntegratorOptions): the event time tolerance and the Zeno window (the tolerance
  // policy's inputs, event_tolerances.hpp), the witnesses' dead band after a reset, the look-ahead's length, and
  // Painlevé's rule's step and longest passage.
  double event_time_tolerance = 1e-9;
  double zeno_window = 1e-3;
  double guard_zero_tolerance = 1e-9;
  double guard_probe_time = 1e-5;
  double passage_step = 1e-4;
  double max_passage_time = 0.1;
  static ContactSimulatorOptions from(const IntegratorOptions& integrator, const DriftControl& drift,
                                      bool frictionless_impact);
};

// One event, typed: what fired, the modes before and after, the kinetic energy across the reset.
struct ContactEvent {
  double time = 0.0;                 // s (the root; a passage resumes time_advanced later)
  std::vector<Witness> fired;
  ContactModes before, after;
  double energy_before = 0.0, energy_after = 0.0;   // J
  bool turnover = false;             // the run stops here
  int passage_steps = 0;             // Painlevé's rule: Moreau steps taken (0: none was needed)
  double time_advanced = 0.0;        // s
};

// Everything about the robot at one instant, in the current mode (one KKT solve).
struct ContactSample {
  double time = 0.0;
  VectorX q, v;                         // (nq), (nv)
  std::vector<ContactForce> forces;     // per contact of the set
  Vector3 com = Vector3::Zero(), com_velocity = Vector3::Zero();
  double kinetic = 0.0, potential = 0.0;
  ConstraintResidual residual;
};

class ContactSimulator : public HybridSystem {
 public:
  // The model, contacts and controller must outlive the simulator. Any base: fixed, planar (nq = nv, q̇ = v) or a
  // 3-D floating base (q holds its position and unit quaternion, q̇ = configuration_rate(q, v)).
  ContactSimulator(const Model& model, const ContactSet& contacts, const Ground& ground,
                   std::vector<TurnoverPoint> turnover, Controller& controller,
                   const ContactSimulatorOptions& options);
  ~ContactSimulator() override;

  // The initial state at (t, q, v): projected onto the `proposed` modes (their sticking anchors set), the modes of
  // every touching contact chosen consistent, the controller's start hook called. Throws SolverError describing the
  // proposal's forces when no mode is consistent.
  std::vector<double> start(double t, const VectorX& q, const VectorX& v, const ContactModes& proposed);

  // HybridSystem.
  int state_size() const override { return nq_ + nv_; }
  std::string mode_name() const override { return contacts_.describe(modes_); }
  void derivative(double t, const double* x, double* xdot) override;
  int guard_count() const override { return static_cast<int>(witnesses_.size()); }
  std::string guard_name(int guard) const override { return describe(witnesses_.at(guard)); }
  // Force witnesses are scaled by the policy's force rate (1e3 weights per second): with the default tolerance 1e-9
  // their dead band is 1e-6 of the robot's weight (event_tolerances.hpp).
  double guard_scale(int guard) const override { return scale_of(witnesses_.at(guard)); }
  void guards(double t, const double* x, double* g) override;
  ResetOutcome reset(double t, double* x, const std::vector<int>& fired) override;
  bool project(double t, double* x) override;
  // The KKT derivatives of the current mode (contact/constrained_dynamics_derivatives.hpp) with the controller's
  // ∂τ/∂(q, v) by central differences (src/hybrid/contact_jacobian.cpp): for models whose q̇ = v (fixed and planar
  // bases); a 3-D floating base (quaternion coordinates, slip directions that follow the slip) has none.
  bool provides_jacobian() const override { return derivatives_ != nullptr; }
  void jacobian(double t, const double* x, double* jacobian) override;
  // Accumulating impacts: Moreau's time-stepping through them (as Painlevé's rule), counted as a passage.
  ResetOutcome pass_accumulation(double t, double* x) override;

  // "right_sole.heel gap", "left_sole F_R", "turnover: head", …
  std::string describe(const Witness& witness) const;
  const Witness& witness(int guard) const { return witnesses_.at(guard); }
  const std::vector<Witness>& witnesses() const { return witnesses_; }
  const ContactModes& modes() const { return modes_; }
  const std::vector<ContactEvent>& events() const { return events_; }
  // Everything at (t, x) in the current mode.
  ContactSample sample(double t, const double* x);

  const Model& model() const { return model_; }
  const ContactSet& contacts() const { return contacts_; }
  const Ground& ground() const { return ground_; }
  const std::vector<TurnoverPoint>& turnover_points() const { return turnover_; }
  long solves() const { return solves_; }            // KKT solves so far (right-hand sides, guards, samples)
  long passages() const { return passages_; }        // instants stepped through by Painlevé's rule

 private:
  // A foot: a sole with its heel and toe points, or a lone point.
  struct Family {
    int sole = -1, heel = -1, toe = -1;
    int point = -1;
    bool spatial = false;   // a spatial sole (with its corners and edges: the contact set's group) or point
  };

  void load_state(const double* x);
  void store_state(double* x) const;
  // q ← q ⊕ h v (the passage steps): q += h v on a fixed or planar base, integrate() on a floating one.
  void advance_configuration(double h);
  ContactSensors sensors() const { return {contacts_, sensed_}; }
  // τ and the KKT solve at (t, x) for `modes` (data then holds kinematics at (q, v)); the controller sees the
  // committed contacts. Changes no mode: the workspaces only.
  void solve(double t, const double* x, const ContactModes& modes);
  // The same for the integrators' calls in the current mode, skipped when the last of them solved at the same
  // (t, x) bit for bit and nothing has changed since (CVODE asks for the guards at an output time, then the sample
  // there). kinematics: the caller also reads data_ (guards).
  void solve_once(double t, const double* x, bool kinematics);
  void write_derivative(const double* x, double* xdot) const;
  // Witnesses (contact_witnesses.cpp).
  std::vector<Witness> make_witnesses(const ContactModes& modes) const;
  void add_region_edges(int c, const ContactState& state, std::vector<Witness>& witnesses) const;
  double scale_of(const Witness& witness) const { return witness.is_force() ? tolerances_.force_rate : 1.0; }
  void witness_values(const std::vector<Witness>& witnesses, const ContactModes& modes, double* g) const;
  // Spatial contacts' witnesses (spatial_witnesses.cpp): a foot's (the gaps of its corners not held; the active
  // member's force, centre-of-pressure, friction, spin or slip witnesses), their values and names.
  void add_spatial_witnesses(const Family& family, const ContactModes& modes, std::vector<Witness>& witnesses) const;
  void add_active_spatial_witnesses(int c, const ContactState& state, std::vector<Witness>& witnesses) const;
  double spatial_witness_value(const Witness& witness, const ContactModes& modes) const;
  std::string describe_spatial(const Witness& witness) const;
  // The touching members of a spatial foot (its active member, its corners at the ground: candidate_groups closes
  // them into edges and the sole).
  void add_touching_spatial(const Family& family, const ContactModes& modes, const std::vector<int>& closing,
                            std::vector<int>& touching) const;
  // Whether a point contact touches the ground at the kinematics of data_: within the touch gap and not moving along
  // the normal faster than the touch velocity, or a `closing` point (its gap witness fired) whatever its velocity.
  bool touches_ground(int point, const std::vector<int>& closing) const;
  // Sliding in 3-D (spatial_witnesses.cpp): `modes` with each sliding spatial contact's û turned to the slip
  // direction at the state of data_ (solve_modes_; no allocation), and the re-anchoring of a turned slip.
  const ContactModes& with_current_slip(const ContactModes& modes);
  void reanchor_slip(int contact);
  // After a projection onto `modes` at a reset: the leftover slip of each spatial contact that starts sliding from
  // rest projected away (slip_direction.hpp; below the velocity slack of tolerances_).
  void settle_slip_onsets(const ContactModes& modes, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v);
  void rebuild_witnesses();
  // Contacts of the feet that touch the ground at the current data (the `closing` points whose gap witness fired
  // count whatever their velocity).
  std::vector<int> touching_contacts(const ContactModes& modes, const std::vector<int>& closing = {}) const;
  // The mode choice (contact_reset.cpp): every admissible assignment, best first; whether one holds under the
  // look-ahead; the first that does.
  ModeSelection select_modes(double t, const ContactModes& proposed, const std::vector<int>& candidates);
  bool holds(double t, const ContactModes& trial);
  bool choose_modes(double t, const ContactModes& proposed, const std::vector<int>& candidates, ContactModes& chosen);
  // After an event that is not a region edge alone: the impact map or a resting landing for the closing contacts,
  // then the choice, with Painlevé's rule where none holds; sets modes_, projects. t moves by a passage. Returns the
  // Moreau steps taken (0: none).
  int choose_after_event(double& t, const std::vector<int>& closing);
  // The rows a resting landing projects onto: `modes` with each closing contact's normal row added. A closing corner
  // of a spatial sole joins what of its sole is already down: with the corners of its active edge or corner, three
  // corners make the sole flat and an edge's two ends the edge (never a corner's rows beside its own sole's or
  // edge's, which would be redundant).
  ContactModes resting_landing(const ContactModes& modes, const std::vector<int>& closing) const;
  int pass_through(double& t, const ContactModes& proposed, ContactModes& chosen);
  std::string diagnose(double t, const ContactModes& proposed, const std::vector<int>& candidates);

  const Model& model_;
  const ContactSet& contacts_;
  Ground ground_;
  std::vector<TurnoverPoint> turnover_;
  Controller& controller_;
  ContactSimulatorOptions options_;
  std::unique_ptr<Data> data_;
  std::unique_ptr<ConstrainedDynamics> dynamics_;
  std::unique_ptr<ImpactMap> impact_;
  std::unique_ptr<ConstrainedDynamicsDerivatives> derivatives_;   // the Jacobian's (none on a 3-D floating base)
  std::unique_ptr<Data> jacobian_data_;                            // its workspace and the controller's there
  VectorX jacobian_q_, jacobian_v_, jacobian_tau_, torque_step_;   // (nv each)
  MatrixX torque_dq_, torque_dv_, acceleration_dx_;                // ∂τ/∂q, ∂τ/∂v, ∂q̈/∂τ · ∂τ/∂x (nv × nv)
  std::vector<Family> families_;
  int nq_ = 0, nv_ = 0;
  bool floating_ = false;   // a 3-D floating base: q̇ = configuration_rate(q, v), the quaternion kept unit

  // The discrete state and what the controller's sensors report: the contacts committed at the last event.
  ContactModes modes_;
  ContactModes sensed_;
  ContactModes solve_modes_;   // workspace of with_current_slip (one state per contact)
  bool spatial_sliding_possible_ = false;   // the set has spatial contacts
  std::vector<Witness> witnesses_;

  // Workspaces (sized once), and the last solve of solve_once: its (t, x), whether its results and kinematics are
  // still current (cleared by reset, project and start; the kinematics also by sample).
  VectorX q_, v_, tau_;
  mutable VectorX rate_;   // q̇ (nq): the floating base's configuration rate
  double solved_t_ = 0.0;
  std::vector<double> solved_x_;
  bool solved_ = false, solved_kinematics_ = false;
  // The slacks and thresholds of every event (event_tolerances.hpp). Contact points closer to the ground than
  // touch_gap, and moving along its normal slower than touch_velocity, touch it (a point that separates is leaving;
  // one that approaches is an impact, by its gap witness).
  EventTolerances tolerances_;
  long solves_ = 0;
  long passages_ = 0;
  WitnessProbe probe_{1};
  std::vector<ContactEvent> events_;
};

}  // namespace heeltoe
