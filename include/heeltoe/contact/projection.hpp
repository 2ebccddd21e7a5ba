// Constraint residuals and the projection of a state back onto the constraint manifold (used at resets).
//
// The position constraints of the active rows of a mode assignment are C(q) = 0 with, per row:
//   normal      z − h(x) of the point or sole frame origin       (m)
//   tangential  x − anchor_x (sticking only)                      (m)
//   angle       pitch of the sole frame (flat ground: 0)          (rad)
// and the velocity constraints J v = 0. The projection moves q by Newton steps Δq = −M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁻¹ C, the
// smallest correction in the kinetic-energy metric, and then v ← v − M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁻¹ J v, the velocity with
// J v = 0 nearest to v in that metric (for sliding rows, only the normal and angle rows are projected). These are
// reset-time functions: unlike ConstrainedDynamics::solve they allocate.
#pragma once

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

struct ConstraintResidual {
  double position = 0.0;   // max |C_r(q)| over the active rows (m or rad)
  double velocity = 0.0;   // max |J_r v| over the active rows (m/s or rad/s)
};

struct ProjectionOptions {
  double tolerance = 1e-13;   // stop when max |C| is below this (m, rad)
  int max_iterations = 20;    // Newton steps before giving up (SolverError)
};

// Residuals of the active rows of `modes` at (q, v). Runs forward kinematics.
ConstraintResidual constraint_residual(const Model& model, Data& data, const ContactSet& contacts,
                                       const ContactModes& modes, const Ground& ground, ConstVectorRef q,
                                       ConstVectorRef v);
// The same from the placements of a forward_kinematics at q already in `data`.
ConstraintResidual constraint_residual_from_kinematics(const Model& model, const Data& data,
                                                       const ContactSet& contacts, const ContactModes& modes,
                                                       const Ground& ground, ConstVectorRef v);

// Projects q and then v onto the active constraints (in place) and returns the residuals afterwards. Throws
// SolverError naming the contacts if the rows are dependent or Newton does not converge.
ConstraintResidual project_to_constraints(const Model& model, Data& data, const ContactSet& contacts,
                                          const ContactModes& modes, const Ground& ground, Eigen::Ref<VectorX> q,
                                          Eigen::Ref<VectorX> v, const ProjectionOptions& options = {});

// Sets anchor_x of every Sticking contact of `modes` to where the contact is at q (forward kinematics run), so that
// its tangential position residual is zero there; a spatial contact's anchor and (a sole) anchor_yaw in the tangent
// basis of `ground` too. Use when a contact starts sticking.
void anchor_sticking_contacts(const Model& model, Data& data, const ContactSet& contacts, ContactModes& modes,
                              ConstVectorRef q, const Ground& ground = Ground());

}  // namespace heeltoe
