// Derivatives of the plastic impact map of one post-impact contact mode (impact.hpp's Eq. 23 / 24 with the active
// set given): v⁺ and the row impulses Λ of
//
//   M(q) (v⁺ − v⁻) = Ĵ(q)ᵀ Λ,   J(q) v⁺ = 0,
//
// and ∂v⁺/∂q, ∂v⁺/∂v⁻, ∂Λ/∂q, ∂Λ/∂v⁻. Differentiating along x (a tangent direction of q, or v⁻) gives the
// bordered matrix of the impact again (Carpentier and Mansard's impulse derivatives in KKT form):
//
//   [ M   −Ĵᵀ ] [ ∂v⁺ ]   [ M ∂v⁻/∂x − ∂(M w)/∂q|_w + ∂(ĴᵀΛ)/∂q|_Λ ]
//   [ J    0  ] [ ∂Λ  ] = [ −∂(J v⁺)/∂q|_v⁺                          ]                              (I1)
//
// with w = v⁺ − v⁻ held, ∂(M w)/∂q = ∂rnea/∂q(q, 0, w) − ∂g/∂q (two rnea_derivatives calls), and the rows' and the
// impulses' kinematic derivatives of contact_row_derivatives.hpp (R1, R4; an edge's turning rotation row, R5). The
// q-terms vanish in the directions where q is not an argument (x = v⁻). Every row kind: sagittal and spatial points,
// soles, edges and corners, sliding ones along their held direction.
//
// Which mode follows an impact is ImpactMap's choice; these are the derivatives of the map within that choice (the
// choice is locally constant away from its switching surfaces). A frictionless impact is the same with a ground of
// zero friction (ImpactOptions::friction = false). The tangent space is that of dynamics_derivatives.hpp. Workspaces
// are sized at construction; compute does not allocate.
#pragma once

#include <memory>

#include "heeltoe/contact/constrained_dynamics.hpp"

namespace heeltoe {

namespace detail {
class ContactRowDerivatives;
class BorderedSolve;
struct RowStorage;
}

class ImpactDerivatives {
 public:
  // The model and the contact set must outlive the object.
  ImpactDerivatives(const Model& model, const ContactSet& contacts);
  ~ImpactDerivatives();
  ImpactDerivatives(const ImpactDerivatives&) = delete;
  ImpactDerivatives& operator=(const ImpactDerivatives&) = delete;

  // The impact at configuration q of velocities v⁻ (nv) into the active rows of `modes` and its derivatives (I1).
  // Throws ArgumentError for wrong sizes or modes, SolverError when the rows are singular.
  void compute(Data& data, ConstVectorRef q, ConstVectorRef v_minus, const ContactModes& modes, const Ground& ground);

  int rows() const { return rows_; }                                            // m
  const VectorX& velocity_after() const { return velocity_after_; }             // v⁺ (nv)
  // Row impulses Λ (m): normal, sticking tangential, sole moment, in the row builder's order (as ConstrainedDynamics).
  Eigen::VectorBlock<const VectorX> impulses() const { return impulses_.head(rows_); }
  RowKind row_kind(int r) const;
  int row_contact(int r) const;
  // ∂v⁺/∂q, ∂v⁺/∂v⁻ (nv × nv); ∂Λ/∂q, ∂Λ/∂v⁻ (m × nv).
  const MatrixX& velocity_dq() const { return velocity_dq_; }
  const MatrixX& velocity_dv() const { return velocity_dv_; }
  Eigen::Block<const MatrixX> impulses_dq() const { return impulses_dq_.topRows(rows_); }
  Eigen::Block<const MatrixX> impulses_dv() const { return impulses_dv_.topRows(rows_); }

 private:
  const Model& model_;
  const ContactSet& contacts_;
  std::unique_ptr<detail::ContactRowDerivatives> kinematics_;   // R1, R4
  std::unique_ptr<detail::BorderedSolve> bordered_;             // [M −Ĵᵀ; J 0]
  int rows_ = 0;
  std::unique_ptr<detail::RowStorage> rows_storage_;           // J, Ĵ and the rows' contacts and kinds
  std::vector<ContactForce> contact_impulses_;   // per contact, from Λ
  std::vector<double> moment_friction_;          // scratch of fill_contact_forces (per contact)
  MatrixX mass_, gravity_dq_;                    // M(q), ∂g/∂q (nv × nv)
  VectorX velocity_after_, jump_, zero_;         // v⁺, w = v⁺ − v⁻, 0 (nv)
  VectorX impulses_;                             // Λ (max rows)
  MatrixX velocity_dq_, velocity_dv_;            // (nv × nv)
  MatrixX impulses_dq_, impulses_dv_;            // (max rows × nv)
};

}  // namespace heeltoe
