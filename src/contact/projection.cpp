// Constraint residuals and the kinetic-metric projection of (q, v) onto the active constraints.
#include "heeltoe/contact/projection.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "constraint_rows.hpp"
#include "heeltoe/algorithms/configuration.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/algorithms/mass_matrix.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

// Δ = −M⁻¹Jᵀ (J M⁻¹ Jᵀ)⁻¹ e: the smallest correction in the metric M with J Δ = −e.
VectorX metric_correction(const MatrixX& mass, const detail::ConstraintRows& rows, const VectorX& error,
                          const ContactSet& contacts, const ContactModes& modes, const char* function) {
  const Eigen::LLT<MatrixX> llt(mass);
  if (llt.info() != Eigen::Success) throw SolverError(std::string(function) + ": the mass matrix is not positive definite");
  const MatrixX minv_jt = llt.solve(rows.jacobian.transpose());
  const MatrixX a = rows.jacobian * minv_jt;
  Eigen::FullPivLU<MatrixX> lu(a);
  lu.setThreshold(1e-10);
  if (lu.rank() < a.rows())
    throw SolverError(std::string(function) + ": the active constraint rows are singular: redundant contacts " +
                      detail::dependent_contacts(a, rows.contact, contacts, 1e-10) + " in the set [" +
                      contacts.describe(modes) + "]");
  return -(minv_jt * lu.solve(error));
}

}  // namespace

ConstraintResidual constraint_residual(const Model& model, Data& data, const ContactSet& contacts,
                                       const ContactModes& modes, const Ground& ground, ConstVectorRef q,
                                       ConstVectorRef v) {
  check_vector(q, model.nq(), "q", "constraint_residual");
  check_vector(v, model.nv(), "v", "constraint_residual");
  contacts.check(modes, "constraint_residual");
  forward_kinematics(model, data, q);
  return constraint_residual_from_kinematics(model, data, contacts, modes, ground, v);
}

ConstraintResidual constraint_residual_from_kinematics(const Model& model, const Data& data,
                                                       const ContactSet& contacts, const ContactModes& modes,
                                                       const Ground& ground, ConstVectorRef v) {
  check_vector(v, model.nv(), "v", "constraint_residual_from_kinematics");
  contacts.check(modes, "constraint_residual_from_kinematics");
  const detail::ConstraintRows rows = detail::constraint_rows(model, data, contacts, modes, ground);
  ConstraintResidual r;
  if (rows.size() == 0) return r;
  r.position = rows.position.cwiseAbs().maxCoeff();
  r.velocity = (rows.jacobian * v).cwiseAbs().maxCoeff();
  return r;
}

ConstraintResidual project_to_constraints(const Model& model, Data& data, const ContactSet& contacts,
                                          const ContactModes& modes, const Ground& ground, Eigen::Ref<VectorX> q,
                                          Eigen::Ref<VectorX> v, const ProjectionOptions& options) {
  const char* function = "project_to_constraints";
  check_vector(q, model.nq(), "q", function);
  check_vector(v, model.nv(), "v", function);
  contacts.check(modes, function);
  // Positions: Newton steps in the kinetic metric until max |C| < tolerance.
  double residual = 0.0;
  for (int it = 0;; ++it) {
    forward_kinematics(model, data, q);
    const detail::ConstraintRows rows = detail::constraint_rows(model, data, contacts, modes, ground);
    if (rows.size() == 0) return ConstraintResidual();
    residual = rows.position.cwiseAbs().maxCoeff();
    if (residual <= options.tolerance) break;
    if (it >= options.max_iterations)
      throw SolverError(std::string(function) + ": no convergence after " + std::to_string(it) +
                        " Newton steps (max |C| = " + std::to_string(residual) + ") for [" +
                        contacts.describe(modes) + "]");
    const VectorX step = metric_correction(crba(model, data, q), rows, rows.position, contacts, modes, function);
    q = integrate(model, q, step);
  }
  // Velocities: remove the component that violates J v = 0, again in the kinetic metric.
  forward_kinematics(model, data, q);
  const detail::ConstraintRows rows = detail::constraint_rows(model, data, contacts, modes, ground);
  const MatrixX mass = crba(model, data, q);
  v += metric_correction(mass, rows, rows.jacobian * v, contacts, modes, function);
  ConstraintResidual r;
  r.position = residual;
  r.velocity = (rows.jacobian * v).cwiseAbs().maxCoeff();
  return r;
}

void anchor_sticking_contacts(const Model& model, Data& data, const ContactSet& contacts, ContactModes& modes,
                              ConstVectorRef q, const Ground& ground) {
  contacts.check(modes, "anchor_sticking_contacts");
  forward_kinematics(model, data, q);
  for (int i = 0; i < contacts.size(); ++i) {
    if (modes[i].mode != ContactMode::Sticking) continue;
    const Transform& body = data.body_placement[contacts[i].body];
    const Vector3 p = body.act_point(contacts[i].placement.translation);
    modes[i].anchor_x = p.x();
    if (!contacts[i].spatial()) continue;
    modes[i].anchor = p;
    modes[i].anchor_yaw = detail::yaw_in_plane(body.rotation * contacts[i].placement.rotation, ground.plane_under(p));
  }
}

}  // namespace heeltoe
