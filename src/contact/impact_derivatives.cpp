// Derivatives of the plastic impact of one mode (I1): M and ∂g/∂q, the impact itself by the bordered solve, then
// ∂(M w)/∂q, the rows' velocity derivatives at v⁺ and the impulses' torque, and the bordered matrix on 2 nv columns.
#include "heeltoe/contact/impact_derivatives.hpp"

#include "bordered_solve.hpp"
#include "row_storage.hpp"
#include "contact_row_derivatives.hpp"
#include "heeltoe/algorithms/dynamics_derivatives.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

ImpactDerivatives::ImpactDerivatives(const Model& model, const ContactSet& contacts)
    : model_(model), contacts_(contacts) {
  const int nv = model.nv();
  const int capacity = detail::RowStorage::capacity_for(contacts);
  kinematics_ = std::make_unique<detail::ContactRowDerivatives>(model, capacity);
  bordered_ = std::make_unique<detail::BorderedSolve>(model, capacity);
  rows_storage_ = std::make_unique<detail::RowStorage>(model, contacts);
  contact_impulses_.assign(contacts.size(), ContactForce());
  moment_friction_.assign(contacts.size(), 0.0);
  mass_.setZero(nv, nv);
  gravity_dq_.setZero(nv, nv);
  velocity_after_.setZero(nv);
  jump_.setZero(nv);
  zero_.setZero(nv);
  impulses_.setZero(capacity);
  velocity_dq_.setZero(nv, nv);
  velocity_dv_.setZero(nv, nv);
  impulses_dq_.setZero(capacity, nv);
  impulses_dv_.setZero(capacity, nv);
}

ImpactDerivatives::~ImpactDerivatives() = default;

RowKind ImpactDerivatives::row_kind(int r) const { return rows_storage_->kind[r]; }
int ImpactDerivatives::row_contact(int r) const { return rows_storage_->contact[r]; }

void ImpactDerivatives::compute(Data& data, ConstVectorRef q, ConstVectorRef v_minus, const ContactModes& modes,
                                const Ground& ground) {
  const char* function = "ImpactDerivatives::compute";
  check_vector(q, model_.nq(), "q", function);
  check_vector(v_minus, model_.nv(), "v", function);
  contacts_.check(modes, function);
  // M and ∂g/∂q at rest (rnea_derivatives at v = a = 0 also leaves the placements), then the rows at q.
  const DynamicsDerivatives& id = rnea_derivatives(model_, data, q, zero_, zero_);
  mass_ = id.d_du;
  gravity_dq_ = id.d_dq;
  detail::RowStorage& rows = *rows_storage_;
  const int m = rows_ = rows.assemble(model_, data, contacts_, modes, ground);
  if (!bordered_->factor(mass_, rows.jacobian, rows.force_jacobian, m, 1e-10))
    throw SolverError(std::string(function) + ": the impact rows of model '" + model_.name() +
                      "' are singular in the set [" + contacts_.describe(modes) + "]");
  // The impact (Eq. 23 / 24): v⁺ = v⁻ + x with M x − ĴᵀΛ = 0, J x = −J v⁻.
  jump_.setZero();
  impulses_.head(m).noalias() = rows.jacobian.topRows(m) * v_minus;
  impulses_.head(m) = -impulses_.head(m);
  bordered_->solve(jump_, impulses_);
  velocity_after_ = v_minus + jump_;
  detail::fill_contact_forces(contacts_, modes, m, rows.contact.data(), rows.kind.data(), rows.friction.data(),
                              rows.force.data(), rows.torque.data(), impulses_.data(), contact_impulses_,
                              moment_friction_);
  // ∂(M w)/∂q at w = v⁺ − v⁻, the rows' ∂(J v⁺)/∂q and the impulses' ∂(ĴᵀΛ)/∂q (placements of q in data).
  rnea_derivatives(model_, data, q, zero_, jump_);
  velocity_dq_ = data.rnea_partials.d_dq - gravity_dq_;
  kinematics_->compute_motion(data, velocity_after_, zero_);
  kinematics_->row_derivatives(data, contacts_, modes, ground, m, rows.contact.data(), rows.kind.data());
  kinematics_->torque_derivative(data, contacts_, modes, ground, contact_impulses_, m, rows.contact.data(),
                                 rows.kind.data(), impulses_.data());
  // (I1): x = q and x = v⁻.
  velocity_dq_ = kinematics_->torque_dq - velocity_dq_;
  impulses_dq_.topRows(m) = -kinematics_->velocity_dq.topRows(m);
  velocity_dv_ = mass_;
  impulses_dv_.topRows(m).setZero();
  bordered_->solve(velocity_dq_, impulses_dq_);
  bordered_->solve(velocity_dv_, impulses_dv_);
}

}  // namespace heeltoe
