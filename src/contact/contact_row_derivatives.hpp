// Internal: the q- and v-derivatives of the contact rows' kinematics and of the contact forces' generalised torque,
// for the derivatives of the KKT dynamics and of the impact map (constrained_dynamics_derivatives.hpp,
// impact_derivatives.hpp).
//
// Frame W: world axes at the world origin. S_j is coordinate j's motion column in W, V_b, A_b the twist and the
// spatial acceleration of body b (without gravity), B(j) the body of coordinate j's joint and λ(j) = parent(B(j)).
// Moving q_j along the tangent displaces the subtree of B(j) rigidly by the twist S_j (the convention of
// dynamics_derivatives.hpp); v and q̈ are held. For a body b that j supports, with ΔV = V_b − V_λ(j):
//   (R1) ∂V_b/∂q_j = S_j × ΔV
//   (R2) ∂A_b/∂q_j = S_j × (A_b − A_λ(j)) − (S_j × V_λ(j)) × ΔV          (Jacobi identity on the transported sum)
//   (R3) ∂V_b/∂v_j = S_j,  ∂A_b/∂v_j = V_B(j) × S_j + S_j × ΔV           (Ṡ_k = V_B(k) × S_k)
// A point p of b moves by ∂p/∂q_j = S_j at p (linear part of S_j at p: s_v + s_ω × p); its velocity is
// v_p = V_v + V_ω × p and its classical acceleration a_p = A_v + A_ω × p + V_ω × v_p (RBDA §2.11), whose
// derivatives follow by the product rule. A contact's world force f and moment n at p give τ_k = S_kᵀ F with
// F = (n + p × f; f) for k on the support path of b, so at fixed (f, n)
//   (R4) ∂τ_k/∂q_j = [B(k) in the subtree of B(j)] (S_j × S_k)ᵀ F + S_k,ωᵀ ((∂p/∂q_j) × f).
// A row reads r = a·(point quantity) + b·(angular quantity) with world directions a, b (contact_set.hpp's tables):
// sagittal rows a = z (Normal), x (Tangential), b = y (Angle); spatial rows a = n, t₁, t₂ and b = t₁, t₂, n of the
// ground plane under the contact, held with the mode. One direction depends on q: a line's b = n × e, e the edge
// direction (the sole's x axis x_s projected on the plane), so its rows add (∂b/∂q_j)·(ω or α); with P = I − n nᵀ,
//   (R5) ∂e/∂q_j = E s_j,ω,  E = (I − e eᵀ) P [−x_s]× / |P x_s|,   ∂b/∂q_j = [n]× E s_j,ω,
// and its force column's moment direction b + K ((e × û)·n) n moves by ([n]× E + K n (û × n)ᵀ E) s_j,ω, which the
// contact torque's derivative adds at fixed multipliers. The position residuals' derivatives (Baumgarte's k_p term)
// are exact for the spatial rows: ∂C/∂q_j = a·(∂p/∂q_j) + c·s_j,ω with c = z_s × (t × n) for a sole's roll and pitch
// (C = t·(n × z_s)), n × x_s for a line's (C = −n·x_s), x_s × (c₁ t₂ − c₂ t₁)/(c₁² + c₂²) for the yaw
// (C = atan2(c₂, c₁), c_k = t_k·x_s); sagittal rows keep ∂C/∂q = J (docs/conventions.md).
#pragma once

#include <vector>

#include "heeltoe/contact/constrained_dynamics.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe::detail {

// Motion columns, twists and accelerations in W, and each contact row's derivatives (sized once, no allocation).
class ContactRowDerivatives {
 public:
  ContactRowDerivatives(const Model& model, int max_rows);

  // S, V and A in W from the body placements of the last forward_kinematics(q) and from (v, a) (R1–R3 need them).
  void compute_motion(const Data& data, ConstVectorRef v, ConstVectorRef a);

  // For the first `rows` rows (their contact and kind; the modes and the ground give a spatial row's directions),
  // row by row: ∂(J q̇)/∂q into velocity_dq, ∂(J q̈ + γ)/∂q and ∂(J q̈ + γ)/∂v into acceleration_dq and
  // acceleration_dv, ∂C/∂q into position_dq (each rows × nv), after compute_motion.
  void row_derivatives(const Data& data, const ContactSet& contacts, const ContactModes& modes, const Ground& ground,
                       int rows, const int* row_contact, const RowKind* row_kind);

  // ∂(Σ_i J_iᵀ F_i)/∂q at fixed multipliers (R4; a line's moving moment direction, R5), the generalised torque of
  // every active contact's force, into torque_dq (nv × nv), after compute_motion. `multipliers` are the first
  // `rows` rows' λ.
  void torque_derivative(const Data& data, const ContactSet& contacts, const ContactModes& modes,
                         const Ground& ground, const std::vector<ContactForce>& forces, int rows,
                         const int* row_contact, const RowKind* row_kind, const double* multipliers);

  MatrixX velocity_dq, acceleration_dq, acceleration_dv, position_dq;   // (max rows × nv)
  MatrixX torque_dq;                                       // (nv × nv)

 private:
  // The coordinates supporting body b, root first, into path_; returns their count.
  int support_path(int b);

  const Model& model_;
  Matrix6X motion_;                  // S_j in W (6 × nv)
  std::vector<Vector6> velocity_;    // V_b in W (per body)
  std::vector<Vector6> acceleration_;  // A_b in W, without gravity (per body)
  std::vector<int> coordinate_body_;   // B(j) (nv)
  std::vector<int> path_;              // scratch (nv)
};

}  // namespace heeltoe::detail
