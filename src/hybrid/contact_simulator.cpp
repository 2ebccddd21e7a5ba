// The contact simulator's state and right-hand side: its construction, the initial state, the KKT solve behind
// every integrator call, the touching test and the samples.
#include "heeltoe/hybrid/contact_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/algorithms/configuration.hpp"
#include "heeltoe/algorithms/energy.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

ContactSimulatorOptions ContactSimulatorOptions::from(const IntegratorOptions& integrator, const DriftControl& drift,
                                                      bool frictionless_impact) {
  ContactSimulatorOptions o;
  o.drift = drift;
  o.frictionless_impact = frictionless_impact;
  o.event_time_tolerance = integrator.event_time_tolerance;
  o.zeno_window = integrator.zeno_window;
  o.guard_zero_tolerance = integrator.guard_zero_tolerance;
  o.guard_probe_time = integrator.guard_probe_time;
  o.passage_step = integrator.passage_step;
  o.max_passage_time = integrator.max_passage_time;
  return o;
}

ContactSimulator::ContactSimulator(const Model& model, const ContactSet& contacts, const Ground& ground,
                                   std::vector<TurnoverPoint> turnover, Controller& controller,
                                   const ContactSimulatorOptions& options)
    : model_(model),
      contacts_(contacts),
      ground_(ground),
      turnover_(std::move(turnover)),
      controller_(controller),
      options_(options) {
  nq_ = model.nq();
  nv_ = model.nv();
  for (int b = 1; b < model.nbodies(); ++b)
    if (model.joint_type(b) == JointType::Floating) floating_ = true;
  data_ = std::make_unique<Data>(model);
  dynamics_ = std::make_unique<ConstrainedDynamics>(model, contacts);
  impact_ = std::make_unique<ImpactMap>(model, contacts);
  // The feet: each sole with its heel and toe (a spatial sole: with its corners and edges), each point that belongs
  // to no sole.
  for (int c = 0; c < contacts.size(); ++c) {
    const Contact& k = contacts[c];
    if (k.spatial()) spatial_sliding_possible_ = true;
    if (k.kind == ContactKind::Sole) families_.push_back({c, k.heel_contact, k.toe_contact, -1, k.spatial()});
    else if (k.kind == ContactKind::Point && k.sole < 0) families_.push_back({-1, -1, -1, c, k.spatial()});
  }
  q_ = VectorX::Zero(nq_);
  v_ = VectorX::Zero(nv_);
  tau_ = VectorX::Zero(nv_);
  rate_ = VectorX::Zero(nq_);
  solved_x_.assign(state_size(), 0.0);
  probe_ = WitnessProbe(state_size());
  // Every slack and threshold of the events, from the event time tolerance (event_tolerances.hpp).
  tolerances_ = EventTolerances::derive(options.event_time_tolerance, options.zeno_window,
                                        model.total_mass() * model.gravity().norm());
  modes_ = sensed_ = solve_modes_ = contacts.all_off();
  // The analytic Jacobian's workspaces where q̇ = v and every slip direction is held (sagittal contacts).
  if (!floating_ && !spatial_sliding_possible_) {
    derivatives_ = std::make_unique<ConstrainedDynamicsDerivatives>(model, contacts);
    jacobian_data_ = std::make_unique<Data>(model);
    for (VectorX* x : {&jacobian_q_, &jacobian_v_, &jacobian_tau_, &torque_step_}) x->setZero(nv_);
    for (MatrixX* x : {&torque_dq_, &torque_dv_, &acceleration_dx_}) x->setZero(nv_, nv_);
  }
}

ContactSimulator::~ContactSimulator() = default;

std::vector<double> ContactSimulator::start(double t, const VectorX& q, const VectorX& v,
                                            const ContactModes& proposed_modes) {
  contacts_.check(proposed_modes, "ContactSimulator::start");
  check_vector(q, nq_, "q", "ContactSimulator::start");
  check_vector(v, nv_, "v", "ContactSimulator::start");
  solved_ = solved_kinematics_ = false;
  q_ = q;
  v_ = v;
  normalize(model_, q_);
  // The proposal's sticking contacts held where they are, the state on its constraints.
  ContactModes proposed = proposed_modes;
  anchor_sticking_contacts(model_, *data_, contacts_, proposed, q_, ground_);
  modes_ = sensed_ = proposed;
  project_to_constraints(model_, *data_, contacts_, modes_, ground_, q_, v_);
  std::vector<double> x(state_size());
  store_state(x.data());
  solve(t, x.data(), modes_);
  // Every touching contact a candidate of the choice.
  ContactModes chosen;
  if (!choose_modes(t, proposed, touching_contacts(proposed), chosen))
    throw SolverError("no consistent contact modes at the initial state: " +
                      diagnose(t, proposed, touching_contacts(proposed)));
  modes_ = sensed_ = chosen;
  project_to_constraints(model_, *data_, contacts_, modes_, ground_, q_, v_);
  settle_slip_onsets(modes_, q_, v_);
  store_state(x.data());
  controller_.start(t, q_, v_, sensors());
  rebuild_witnesses();
  events_.clear();
  return x;
}

void ContactSimulator::load_state(const double* x) {
  // x = (q, v): nq then nv values.
  for (int i = 0; i < nq_; ++i) q_[i] = x[i];
  for (int i = 0; i < nv_; ++i) v_[i] = x[nq_ + i];
}

void ContactSimulator::store_state(double* x) const {
  for (int i = 0; i < nq_; ++i) x[i] = q_[i];
  for (int i = 0; i < nv_; ++i) x[nq_ + i] = v_[i];
}

void ContactSimulator::advance_configuration(double h) {
  if (floating_) q_ = integrate(model_, q_, v_, h);
  else q_ += h * v_;   // fixed or planar base: q̇ = v
}

void ContactSimulator::solve(double t, const double* x, const ContactModes& modes) {
  load_state(x);
  // τ from the controller, which sees the contacts committed at the last event (its sensors), then q̈ and the
  // contact forces for `modes` (Eq. 13/17).
  controller_.torque(t, q_, v_, sensors(), *data_, tau_);
  // A sliding spatial contact's friction opposes its slip velocity at this state (with_current_slip).
  const ContactModes& solved = spatial_sliding_possible_ ? with_current_slip(modes) : modes;
  // A controller that leaves its forward kinematics at q in data_ spares the solve its placements.
  if (controller_.leaves_kinematics())
    dynamics_->solve_from_kinematics(*data_, q_, v_, tau_, solved, ground_, options_.drift);
  else
    dynamics_->solve(*data_, q_, v_, tau_, solved, ground_, options_.drift);
  ++solves_;
}

void ContactSimulator::solve_once(double t, const double* x, bool kinematics) {
  if (solved_ && (solved_kinematics_ || !kinematics) && std::memcmp(&t, &solved_t_, sizeof t) == 0 &&
      std::memcmp(x, solved_x_.data(), sizeof(double) * solved_x_.size()) == 0)
    return;
  solved_ = solved_kinematics_ = false;
  solve(t, x, modes_);
  solved_t_ = t;
  std::memcpy(solved_x_.data(), x, sizeof(double) * solved_x_.size());
  solved_ = solved_kinematics_ = true;
}

void ContactSimulator::derivative(double t, const double* x, double* xdot) {
  solve_once(t, x, false);
  write_derivative(x, xdot);
}

void ContactSimulator::write_derivative(const double* x, double* xdot) const {
  const VectorX& a = dynamics_->acceleration();
  if (floating_) {
    // q̇ = configuration_rate(q, v): ṗ = R v and the quaternion's rate on the base, v elsewhere.
    configuration_rate(model_, Eigen::Map<const VectorX>(x, nq_), Eigen::Map<const VectorX>(x + nq_, nv_), rate_);
    for (int i = 0; i < nq_; ++i) xdot[i] = rate_[i];
    for (int i = 0; i < nv_; ++i) xdot[nq_ + i] = a[i];
    return;
  }
  for (int i = 0; i < nv_; ++i) {
    xdot[i] = x[nv_ + i];   // q̇ = v (fixed or planar base: nq = nv)
    xdot[nv_ + i] = a[i];
  }
}

bool ContactSimulator::touches_ground(int point, const std::vector<int>& closing) const {
  // A point whose gap witness has just fired touches whatever its normal velocity after the impact: the integrator
  // saw it head into the ground (a separation of rounding size after the impact map's release must not let it sink
  // unguarded).
  const ContactKinematics k = contact_kinematics(model_, *data_, contacts_[point], ground_);
  const bool closed = std::find(closing.begin(), closing.end(), point) != closing.end();
  return k.gap <= tolerances_.touch_gap && (closed || std::abs(k.normal_velocity) <= tolerances_.touch_velocity);
}

std::vector<int> ContactSimulator::touching_contacts(const ContactModes& modes, const std::vector<int>& closing) const {
  // (The sagittal feet read the kinematics the caller left in data_; the spatial ones recompute them.)
  auto touches = [&](int point) { return touches_ground(point, closing); };
  std::vector<int> touching;
  for (const Family& f : families_) {
    if (f.spatial) {
      add_touching_spatial(f, modes, closing, touching);
      continue;
    }
    if (f.point >= 0) {
      if (modes[f.point].active() || touches(f.point)) touching.push_back(f.point);
      continue;
    }
    // A sole: the whole foot when it lies flat (or both its ends touch), else the ends that touch.
    const bool heel = touches(f.heel), toe = touches(f.toe);
    if (modes[f.sole].active() || (heel && toe)) {
      touching.insert(touching.end(), {f.sole, f.heel, f.toe});
    } else {
      if (heel || modes[f.heel].active()) touching.push_back(f.heel);
      if (toe || modes[f.toe].active()) touching.push_back(f.toe);
    }
  }
  return touching;
}

std::string ContactSimulator::diagnose(double t, const ContactModes& proposed, const std::vector<int>& candidates) {
  // The proposed assignment's forces, and the candidates' motion, for the message of a failed selection.
  std::ostringstream out;
  out << "proposed " << contacts_.describe(proposed) << "; candidates";
  for (int c : candidates) out << " " << contacts_[c].name;
  std::vector<double> x(state_size());
  store_state(x.data());
  const VectorX q = q_, v = v_;
  try {
    solve(t, x.data(), proposed);
    out << "; with the proposal:";
    for (int c = 0; c < contacts_.size(); ++c) {
      const ContactKinematics k = contact_kinematics(model_, *data_, contacts_[c], ground_);
      const ContactForce& f = dynamics_->force(c);
      if (f.active) {
        out << " " << contacts_[c].name << " f_n = " << f.normal << " N, f_t = " << f.tangential << " N";
        if (contacts_[c].kind == ContactKind::Sole) out << ", F_R = " << f.heel << " N, F_F = " << f.toe << " N";
        out << ", slip " << k.slip_velocity << " m/s;";
      } else if (std::find(candidates.begin(), candidates.end(), c) != candidates.end()) {
        out << " " << contacts_[c].name << " gap " << k.gap << " m, ż = " << k.normal_velocity << " m/s;";
      }
    }
  } catch (const Error& e) {
    out << "; the proposal's own solve fails: " << e.what();
  }
  q_ = q;
  v_ = v;
  solved_ = solved_kinematics_ = false;
  return out.str();
}

bool ContactSimulator::project(double, double* x) {
  solved_ = solved_kinematics_ = false;
  load_state(x);
  // The quaternion back on the unit sphere (the integrators move it off at second order), then the constraints.
  if (floating_) normalize(model_, q_);
  project_to_constraints(model_, *data_, contacts_, modes_, ground_, q_, v_);
  store_state(x);
  return true;
}

ContactSample ContactSimulator::sample(double t, const double* x) {
  solve_once(t, x, true);
  ContactSample s;
  s.time = t;
  s.q = q_;
  s.v = v_;
  s.forces = dynamics_->forces();
  // One pass of kinematics for the centre of mass, the energies and the residuals.
  forward_kinematics(model_, *data_, q_, v_);
  center_of_mass_velocity_from_kinematics(model_, *data_);
  s.com = data_->com;
  s.com_velocity = data_->com_velocity;
  s.kinetic = kinetic_energy_from_kinematics(model_, *data_);
  s.potential = potential_energy_from_kinematics(model_, *data_);
  s.residual = constraint_residual_from_kinematics(model_, *data_, contacts_, modes_, ground_, v_);
  // The kinematics in data_ are now those of the calls above, no longer those of the solve.
  solved_kinematics_ = false;
  return s;
}

}  // namespace heeltoe
