// Data: every workspace array the algorithms need, sized once from a Model. Algorithms never allocate.
//
// Per-body arrays are indexed by body (0 = world). Spatial vectors are [angular; linear]. "Body coordinates" means
// the body's own frame (the frame of the joint that carries it).
#pragma once

#include <vector>

#include "heeltoe/model/model.hpp"

namespace heeltoe {

template <class T>
using AlignedVector = std::vector<T, Eigen::aligned_allocator<T>>;
using RowMatrixX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Partial derivatives of one dynamics function (algorithms/dynamics_derivatives.hpp). ∂/∂q is taken along the
// tangent direction δ of q ⊕ δ (integrate), so every matrix is nv × nv.
struct DynamicsDerivatives {
  MatrixX d_dq;   // ∂/∂q (nv × nv)
  MatrixX d_dv;   // ∂/∂v (nv × nv)
  MatrixX d_du;   // ∂/∂ of the third argument: ∂τ/∂a = M for rnea, ∂q̈/∂τ = M⁻¹ for aba (nv × nv)
};

// Workspace of the dynamics derivatives: every spatial quantity in crba's frame C (world axes, origin at body 1's
// origin), sized once.
struct DerivativeWorkspace {
  AlignedVector<Vector6> velocity;       // v_i, C (per body)
  AlignedVector<Vector6> acceleration;   // a_i − a_g (gravity as an upward acceleration of the world), C (per body)
  AlignedVector<Vector6> force;          // F_i = Σ (I a + v ×* I v) over the subtree of i, C (per body)
  AlignedVector<Vector6> momentum;       // H_i = Σ I v over the subtree of i, C (per body)
  AlignedVector<Vector6> velocity_product;   // v_i × S_i q̇_i, the velocity term of a_i, C (per body)
  AlignedVector<Vector6> bias_force;     // aba_derivatives: F_i at q̈ = 0 (the subtree sums of h), C (per body)
  AlignedVector<OriginInertia> inertia;  // Ic_i: composite inertia of the subtree of i, C (per body)
  AlignedVector<Matrix6> coriolis;       // Bc_i = Σ (v ×* I − I v ×) over the subtree of i, symmetric, C (per body)
  Matrix6X motion;                       // S of every joint, C (6 × nv)
  Eigen::Matrix<double, 12, Eigen::Dynamic> psi_u;   // [ψ; u] per coordinate: ψ = S × a_λ − u × v_λ, u = S × v_λ
  Eigen::Matrix<double, 12, Eigen::Dynamic> nu_s;    // [ν; S] per coordinate: ν = (v_λ + v_i) × S (12 × nv)
  // [P; Q] and [G; E] per coordinate (12 × nv, row-major like crba_force): P = Ic S, Q = Bc S − S ×* H,
  // G = S ×* F − Ic ψ − u ×* H − Bc u, E = Q + 2 S ×* H + Ic ν (docs in dynamics_derivatives.cpp).
  Eigen::Matrix<double, 12, Eigen::Dynamic, Eigen::RowMajor> p_q, g_e;
};

class Data {
 public:
  explicit Data(const Model& model);

  // Kinematics (forward_kinematics).
  AlignedVector<Transform> joint_transform;    // body in parent body: placement · X_J(q) (per body)
  AlignedVector<Transform> body_placement;     // body in world (per body)
  AlignedVector<Transform> frame_placement;    // frame in world (per frame), filled by update_frames
  std::vector<int> support_path;               // support_path_kinematics: bodies from a body up to the root (nbodies)
  AlignedVector<Vector6> body_velocity;        // twist of the body, body coordinates (per body)
  AlignedVector<Vector6> body_acceleration;    // spatial acceleration, body coordinates, without gravity
  AlignedVector<Vector6> body_force;           // force transmitted by the joint into the body, body coordinates
  AlignedVector<Vector3> body_gravity;         // rnea, aba: gravity acceleration in body coordinates (per body)

  // Joint-space results (nv unless noted).
  VectorX tau;                 // rnea: joint forces τ = M a + h (nv)
  VectorX nonlinear;           // nonlinear_effects: h(q, v) = C v + g (nv)
  VectorX gravity_torque;      // gravity: g(q) (nv)
  VectorX ddq;                 // aba: joint accelerations (nv)
  MatrixX mass_matrix;         // crba: M(q), both triangles (nv × nv); entries between coordinates on different
                               // branches are zero from construction on and never written

  // CRBA workspace.
  // Inertia of the subtree, world axes about body 1's origin (per body); also written by aba_derivatives.
  AlignedVector<OriginInertia> composite_inertia;
  // F = Ic S of every joint, same frame as composite_inertia (6 × nv); row-major, so that the products with a
  // subtree's block of columns run over contiguous rows.
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor> crba_force;

  // ABA workspace (RBDA Table 7.1).
  AlignedVector<Matrix6> articulated_inertia;  // I^A (per body)
  AlignedVector<Vector6> bias_force;           // p^A (per body)
  AlignedVector<Vector6> velocity_product;     // c = v × S q̇ (per body)
  Matrix6X aba_u;                              // U = I^A S (6 × nv)
  AlignedVector<Matrix6> aba_dinv;             // D⁻¹ = (Sᵀ U)⁻¹, top-left nv_j block used (per body)
  VectorX aba_u_force;                         // u = τ − Sᵀ p^A (nv)

  // Jacobians and centre of mass.
  Matrix6X joint_motion_world;                 // S of every joint in world coordinates about the origin (6 × nv)
  Matrix6X jacobian;                           // last frame Jacobian (6 × nv)
  Matrix3X point_jacobian;                     // last point Jacobian (3 × nv)
  Matrix3X com_jacobian;                       // centre-of-mass Jacobian (3 × nv)
  std::vector<double> subtree_mass;            // kg (per body)
  AlignedVector<Vector3> subtree_first_moment; // Σ m c over the subtree, world coordinates (per body)
  Vector3 com = Vector3::Zero();               // world centre of mass (m)
  Vector3 com_velocity = Vector3::Zero();      // world centre-of-mass velocity (m/s)

  // Dynamics derivatives (rnea_derivatives, aba_derivatives) and their workspace.
  // ∂τ/∂q, ∂τ/∂v, ∂τ/∂a = M at the last rnea_derivatives; as in mass_matrix, entries between coordinates on
  // different branches are zero from construction on and never written.
  DynamicsDerivatives rnea_partials;
  DynamicsDerivatives aba_partials;            // ∂q̈/∂q, ∂q̈/∂v, ∂q̈/∂τ = M⁻¹ at the last aba_derivatives
  DerivativeWorkspace derivatives;
  std::vector<int> coordinate_parent;          // λ(i) of coordinate_parents(model) (nv)
  RowMatrixX mass_factor;                      // L of M = Lᵀ L with the tree's sparsity (nv × nv)

  // Scratch vectors sized nv for algorithms that combine others.
  VectorX scratch_v;
};

}  // namespace heeltoe
