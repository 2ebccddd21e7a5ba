// Derivatives of the constrained (KKT) dynamics of one contact mode: ∂q̈/∂q, ∂q̈/∂v, ∂q̈/∂τ and the same of the
// row multipliers λ, for the solution of constrained_dynamics.hpp's Eq. 13 / 17 with the mode held.
//
// Differentiating  rnea(q, v, q̈) + D v − Ĵ(q)ᵀλ = τ  and  J(q) q̈ + γ(q, v) + k_v J(q) v + k_p C(q) = 0  along x
// (a tangent direction of q, or v, or τ) gives the same bordered matrix as the forward solve (Carpentier and
// Mansard, RSS 2018, §V; the KKT form of their forward-dynamics derivatives):
//
//   [ M   −Ĵᵀ ] [ ∂q̈ ]   [ ∂τ/∂x − ∂rnea/∂x − D ∂v/∂x + ∂(Ĵᵀλ)/∂x |λ            ]
//   [ J    0  ] [ ∂λ ] = [ −∂(J q̈ + γ)/∂x |q̈ − k_v ∂(J v)/∂x − k_p ∂C/∂x        ]                  (K1)
//
// with ∂rnea/∂q, ∂rnea/∂v from rnea_derivatives at a = q̈ (gravity included), the contact rows' kinematic
// derivatives at fixed (v, q̈) and the contact forces' torque at fixed λ (contact_row_derivatives.hpp, R1–R5), and
// ∂C/∂q: J for the sagittal rows (exact: their pitch is an angle about the fixed world y), the exact gradient of
// each spatial row's residual (R5's table). Every row kind is covered: sagittal points and soles, spatial points,
// soles (six rows sticking, three sliding), lines (edges) and corners, sticking or sliding along a held û.
// Friction coefficients are those of the ground regions under the contacts, constant within a region; the planes
// under the contacts, the slip directions û and the anchors are held. (K1) is solved like the forward system: q̈-part eliminated with the tree-sparse factor
// of M, the m × m operator J M⁻¹ Ĵᵀ factored once by full-pivoting LU.
//
// Tangent-space convention: that of dynamics_derivatives.hpp and docs/conventions.md (∂/∂q along integrate(q, δ);
// for a 3-D floating base δ = (ω, v) in the base frame). Rows of the λ derivatives are the solver's rows, in its
// order (row_contact, row_kind). Workspaces are sized at construction; compute does not allocate.
#pragma once

#include <memory>

#include "heeltoe/contact/constrained_dynamics.hpp"

namespace heeltoe {

namespace detail {
class ContactRowDerivatives;
class BorderedSolve;
struct RowStorage;
}

class ConstrainedDynamicsDerivatives {
 public:
  // The model and the contact set must outlive the object.
  ConstrainedDynamicsDerivatives(const Model& model, const ContactSet& contacts);
  ~ConstrainedDynamicsDerivatives();
  ConstrainedDynamicsDerivatives(const ConstrainedDynamicsDerivatives&) = delete;
  ConstrainedDynamicsDerivatives& operator=(const ConstrainedDynamicsDerivatives&) = delete;

  // Solves the mode's dynamics at (q, v, τ) (ConstrainedDynamics::solve, whose results solver() keeps) and their
  // derivatives (K1). Throws what solve throws (wrong sizes, singular rows).
  void compute(Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau, const ContactModes& modes,
               const Ground& ground, const DriftControl& drift = DriftControl());

  const ConstrainedDynamics& solver() const { return solver_; }
  const VectorX& acceleration() const { return solver_.acceleration(); }   // q̈ (nv)
  int rows() const { return solver_.rows(); }                               // m
  // λ of the rows (m): the normal force, the sticking tangential force or the sole moment (solver's row order).
  Eigen::VectorBlock<const VectorX> multipliers() const { return multipliers_.head(rows()); }
  // ∂q̈/∂q, ∂q̈/∂v, ∂q̈/∂τ (nv × nv).
  const MatrixX& acceleration_dq() const { return acceleration_dq_; }
  const MatrixX& acceleration_dv() const { return acceleration_dv_; }
  const MatrixX& acceleration_dtau() const { return acceleration_dtau_; }
  // ∂λ/∂q, ∂λ/∂v, ∂λ/∂τ (m × nv).
  Eigen::Block<const MatrixX> multipliers_dq() const { return multipliers_dq_.topRows(rows()); }
  Eigen::Block<const MatrixX> multipliers_dv() const { return multipliers_dv_.topRows(rows()); }
  Eigen::Block<const MatrixX> multipliers_dtau() const { return multipliers_dtau_.topRows(rows()); }

 private:
  // The right-hand sides of (K1) for x = q, v, τ.
  void assemble_right_hand_sides(const Data& data, const DriftControl& drift);

  const Model& model_;
  const ContactSet& contacts_;
  ConstrainedDynamics solver_;
  std::unique_ptr<detail::ContactRowDerivatives> kinematics_;   // the rows' kinematic derivatives (R1–R4)
  std::unique_ptr<detail::BorderedSolve> bordered_;            // [M −Ĵᵀ; J 0], factored once per compute
  std::unique_ptr<detail::RowStorage> rows_storage_;           // J, Ĵ and the rows' contacts and kinds
  VectorX multipliers_;                        // (max rows)
  MatrixX acceleration_dq_, acceleration_dv_, acceleration_dtau_;   // (nv × nv)
  MatrixX multipliers_dq_, multipliers_dv_, multipliers_dtau_;      // (max rows × nv)
};

}  // namespace heeltoe
