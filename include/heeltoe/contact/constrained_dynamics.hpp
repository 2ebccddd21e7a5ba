// Constrained forward dynamics with contacts that stick, slide and lift: the bordered system of seed 001 Eq. 13 / 17.
//
// For the active rows of a mode assignment (contact_set.hpp) the solver finds q̈ and the contact multipliers λ of
//
//   [ M(q)   −Ĵᵀ ] [ q̈ ]   [ τ − h(q, q̇) − D q̇                  ]
//   [ J       0  ] [ λ  ] = [ −γ − k_v J q̇ − k_p C(q)  (Baumgarte) ]                               (Eq. 13 / 17)
//
// with h = C q̇ + g (RNEA's nonlinear effects, gravity included), D the model's joint damping, J the rows' Jacobian
// (world z of the point or sole origin; world x when sticking; the sole frame's pitch rate), γ = J̇ q̇ and Ĵᵀ = Jᵀ
// except on the normal row of a sliding contact, whose column is j_cᵀ − s K j_tᵀ (Eq. 10–11: friction K f_n opposing
// the slip direction s). So M q̈ + h + D q̇ = τ + Ĵᵀλ, the sign of the design notes: λ_n > 0 when the ground pushes.
//
// Solution method. M is symmetric positive definite, so the bordered matrix is nonsingular exactly when the m × m
// operator A = J M⁻¹ Ĵᵀ is. The solver eliminates q̈ with a Cholesky factor of M (RBDA §6.5 / §11.1; the tree-sparse
// factor M = Lᵀ L of algorithms/mass_matrix_factor.hpp),
// q̈ = M⁻¹(f + Ĵᵀλ), and solves A λ = c − J M⁻¹ f by full-pivoting LU (A is unsymmetric with sliding friction).
// With spatial contacts the elimination runs on the rows' support paths: a row of a contact on body b is zero outside
// the coordinates of b and its ancestors, and so is U = L⁻ᵀ Jᵀ (and W = L⁻ᵀ Ĵᵀ), so A = Uᵀ W, J M⁻¹ f = Uᵀ (L⁻ᵀ f)
// and q̈ = L⁻¹ (L⁻ᵀ f + W λ) cost one sweep of the tree for f and one per row on its path alone, instead of a
// sweep of the whole tree per row. Sagittal contacts keep the dense columns Y = M⁻¹ Ĵᵀ, A = J Y (the same
// arithmetic as when the shipped scenarios' results were recorded, which stay equal bit for bit).
// A rank below m (redundant rows such as a sole sticking together with its own heel point, or friction that makes
// the rows conflict) throws SolverError naming the contacts involved instead of returning garbage.
//
// Workspaces are sized at construction from the model and the contact set; a solve does not allocate. At most
// kMaxActiveRows rows may be active at once (SolverError beyond).
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/algorithms/mass_matrix_factor.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

// Baumgarte drift control on the constraint rows: C̈ + k_v Ċ + k_p C = 0 instead of C̈ = 0. Zero gains give the
// exact acceleration rows of Eq. 12; the hybrid loop may also (or instead) project with project_to_constraints.
struct DriftControl {
  double velocity_gain = 0.0;   // k_v (1/s)
  double position_gain = 0.0;   // k_p (1/s²)
  // Critically damped correction at `rate` (1/s): k_v = 2 rate, k_p = rate².
  static DriftControl critically_damped(double rate) { return {2.0 * rate, rate * rate}; }
};

// What the ground does to one contact (world axes; zero for an Off contact).
struct ContactForce {
  bool active = false;
  double normal = 0.0;      // λ_n (N): normal force, > 0 when the ground pushes up
  double tangential = 0.0;  // force along world +x (N): the sticking multiplier, or −s K λ_n when sliding
  double moment = 0.0;      // Sole: moment about world +y at the sole frame origin (N m); 0 for points
  double heel = 0.0;        // Sole: heel normal force F_R (N), Eq. 19; 0 for points
  double toe = 0.0;         // Sole: toe normal force F_F (N), Eq. 19; 0 for points
  double friction = 0.0;    // friction ratio K under the contact at this solve; for a sole whose ends stand on
                            // different grounds, the effective (K_h F_R + K_t F_F) / λ_n (sole_friction)
  // The whole force and moment of the ground on the contact, world axes, at the point (a sole: its frame origin).
  // Spatial contacts: `tangential` is |f_t| (N, ≥ 0), `moment`, `heel`, `toe` are 0 (sole_polygon.hpp has the
  // sole's centre of pressure and its margins).
  Vector3 force = Vector3::Zero();    // N
  Vector3 torque = Vector3::Zero();   // N m
  // K λ_n − |λ_t| (N): ≥ 0 while sticking is admissible (the guard for sticking → sliding).
  double friction_margin() const { return friction * normal - (tangential < 0.0 ? -tangential : tangential); }
};

// Heel and toe normal forces equivalent to a sole's normal force and moment (seed 001 Eq. 19, generalised):
// F_R + F_F = normal and −(heel F_R + toe F_F) = moment, with heel < toe the positions along the sole's x axis and
// moment about +y at the sole frame origin. For heel = −L/2, toe = L/2 this is the paper's F_R = f/2 − n_x/L,
// F_F = f/2 + n_x/L with its moment n_x about the paper's x axis (our −y): n_x = −moment.
struct HeelToeForces {
  double heel = 0.0;   // F_R (N)
  double toe = 0.0;    // F_F (N)
};
HeelToeForces heel_toe_split(double normal, double moment, double heel, double toe);

// The Coulomb bound of a flat sole whose heel and toe stand on grounds of friction K_h and K_t: each end's normal
// force carries its own bound, K_h F_R + K_t F_F, which by the split above is a λ_n + b n_y (n_y the sole moment).
// A sliding sole's friction force is −s (a λ_n + b n_y); a sticking one needs |λ_t| ≤ a λ_n + b n_y. With one
// ground under the whole sole, a = K exactly and b = 0 (Eq. 10–11 as printed).
struct SoleFriction {
  double normal = 0.0;   // a
  double moment = 0.0;   // b (1/m)
};
SoleFriction sole_friction(double heel_friction, double toe_friction, double heel, double toe);

// Completes a contact's force from its multipliers (normal, moment) and the coefficients of its friction bound
// a λ_n + b n_y (a = K, b = 0 for a point): the effective friction ratio and, when sliding, the friction force.
void apply_friction_bound(ContactForce& force, const ContactState& state, double a, double b);

// What a constraint row constrains: Normal, Tangential (x; spatial: t₁), Angle (pitch about y); spatial only:
// Tangential2 (t₂), Roll (about t₁), Pitch (about t₂), Yaw (about n).
enum class RowKind { Normal, Tangential, Angle, Tangential2, Roll, Pitch, Yaw };

class ConstrainedDynamics {
 public:
  static constexpr int kMaxActiveRows = 24;
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxActiveRows,
                                  kMaxActiveRows>;
  using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxActiveRows, 1>;

  // The model and the contact set must outlive the solver.
  ConstrainedDynamics(const Model& model, const ContactSet& contacts);

  // Solves Eq. 17 at (q, v) with joint torques tau (nv) for the active contacts of `modes` and returns q̈ (nv).
  // Leaves in `data` the placements and twists at (q, v), the mass matrix and h, so that contact_kinematics and
  // other guards can be read right after. Throws ArgumentError for wrong sizes or modes, SolverError when the
  // active rows are singular (naming the contacts) or more than kMaxActiveRows.
  const VectorX& solve(Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau, const ContactModes& modes,
                       const Ground& ground, const DriftControl& drift = DriftControl());
  // The same, bit for bit, when `data` already holds the placements and joint transforms of a forward_kinematics at
  // q (a controller's, Controller::leaves_kinematics): they are not computed again.
  const VectorX& solve_from_kinematics(Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                                       const ContactModes& modes, const Ground& ground,
                                       const DriftControl& drift = DriftControl());

  // Results of the last solve.
  const VectorX& acceleration() const { return acceleration_; }                 // q̈ (nv)
  const std::vector<ContactForce>& forces() const { return forces_; }           // per contact
  const ContactForce& force(int contact) const { return forces_[contact]; }
  const VectorX& contact_torque() const { return contact_torque_; }             // Ĵᵀλ, friction included (nv)
  const VectorX& damping_torque() const { return damping_torque_; }             // D q̇ (nv)
  int rows() const { return rows_; }                                            // active rows m
  // Row r's Jacobian (1 × nv), its bias γ_r = J̇_r q̇, its contact and its kind.
  Eigen::Block<const MatrixX> row_jacobian() const { return jacobian_.topRows(rows_); }
  Eigen::VectorBlock<const VectorX> row_bias() const { return bias_.head(rows_); }
  int row_contact(int r) const { return row_contact_[r]; }
  RowKind row_kind(int r) const { return row_kind_[r]; }
  // λ of the active rows (m), in row order: what the contact forces are made of (spatial rows: along their force
  // and moment directions).
  Eigen::VectorBlock<const RowVector> row_multipliers() const { return multipliers_.head(rows_); }
  // Smallest over largest |pivot| of the LU of A at the last solve (1 when m = 0): a cheap conditioning estimate.
  double pivot_ratio() const { return pivot_ratio_; }

  // Pivots below tolerance × largest pivot count as zero (rank deficiency). Default 1e-10.
  void set_singular_tolerance(double tolerance) { singular_tolerance_ = tolerance; }
  double singular_tolerance() const { return singular_tolerance_; }

  const Model& model() const { return model_; }
  const ContactSet& contacts() const { return contacts_; }

 private:
  // solve() and solve_from_kinematics(): the placements computed here, or taken from `data`.
  const VectorX& solve_with(bool placements_given, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                            const ContactModes& modes, const Ground& ground, const DriftControl& drift);
  void assemble_rows(const Data& data, ConstVectorRef v, const ContactModes& modes, const Ground& ground,
                     const DriftControl& drift);
  // The Schur complement of M for the m ≥ 1 active rows, leaving A, the multipliers and q̈: with dense columns
  // M⁻¹ Ĵᵀ, or on the rows' support paths (the header's solution method).
  void eliminate_dense(const ContactModes& modes);
  void eliminate_on_support_paths(const ContactModes& modes);
  // A's LU, its pivot ratio and λ = A⁻¹ reduced_rhs_; throws SolverError when A is singular.
  void solve_multipliers(const ContactModes& modes);
  [[noreturn]] void throw_singular(const ContactModes& modes) const;

  const Model& model_;
  const ContactSet& contacts_;
  int rows_ = 0;
  double singular_tolerance_ = 1e-10;
  double pivot_ratio_ = 1.0;
  // Per row (capacity max rows of the set): Jacobian J, force columns Ĵ (as rows), bias γ, right-hand side c,
  // position residual C(q).
  MatrixX jacobian_, force_jacobian_;
  VectorX bias_, rhs_, position_;
  std::vector<int> row_contact_;
  std::vector<RowKind> row_kind_;
  std::vector<double> row_friction_;        // per row: its multiplier's coefficient in the friction bound
  std::vector<Vector3> row_force_, row_torque_;   // per row: the world force and moment of a unit multiplier
  std::vector<double> moment_friction_;     // per contact: b of its bound (scratch of the force computation)
  // Joint-space workspaces.
  MassMatrixFactor mass_factor_;    // M = Lᵀ L with the tree's sparsity (RBDA §6.5)
  bool factored_ = false;           // mass_factor_ holds the factor of factored_mass_ = M(factored_q_)
  VectorX factored_q_;              // (nq)
  MatrixX factored_mass_;           // (nv × nv)
  MatrixX minv_force_jacobian_;     // Y = M⁻¹ Ĵᵀ (nv × max rows; dense elimination)
  // Support-path elimination: per contact, the last velocity coordinate of its body (its path is that coordinate and
  // its ancestors); U = L⁻ᵀ Jᵀ, W = L⁻ᵀ Ĵᵀ (nv × max rows, zero off each row's path); L⁻ᵀ f (nv).
  std::vector<int> contact_last_coordinate_;
  MatrixX support_jacobian_, support_force_jacobian_;
  MatrixX support_jacobian_transposed_;   // Uᵀ (max rows × nv)
  std::vector<int> column_path_;          // per column of U and W: the last coordinate of the path it is filled on
  VectorX half_solved_force_;
  VectorX free_acceleration_;       // M⁻¹ (τ − h − D q̇) (nv)
  VectorX acceleration_, contact_torque_, damping_torque_, generalized_force_;
  Matrix3X point_jacobian_;         // 3 × nv scratch
  Matrix6X frame_jacobian_;         // 6 × nv scratch
  RowMatrix operator_;              // A = J M⁻¹ Ĵᵀ
  RowVector multipliers_, reduced_rhs_;
  Eigen::FullPivLU<RowMatrix> lu_;
  std::vector<ContactForce> forces_;
};

}  // namespace heeltoe
