// Derivatives of RNEA and ABA in the recursive form of Carpentier and Mansard (RSS 2018): quantities in one fixed
// frame, a forward pass for velocities and accelerations, a backward pass for subtree sums, then 6-D dot products
// along each support path.
//
// Derivation (numbers (D1)–(D8) are cited beside the code). Everything is in crba's frame C (world axes, origin at
// body 1's origin), where S_j is joint j's motion subspace column, v_i, a_i the twist and the acceleration of body i
// (a_0 = −a_g: gravity as an upward acceleration of the world), I_i its inertia, f_i = I_i a_i + v_i ×* I_i v_i its
// net force and τ_k = S_kᵀ F_k with F_k = Σ f_i over the subtree of k. λ is the parent body of joint j's body.
//  (D1) Moving q_j along δ displaces the subtree of j rigidly by the twist S_j: every quantity of the subtree is
//       transported, ∂x = S_j × x (motions) or S_j ×* x (forces), except v_λ and a_λ, which do not move. f_i is an
//       equivariant function of its arguments, so ∂f_i/∂q_j = S_j ×* f_i − (∂f_i/∂v_λ)(S_j × v_λ) − I_i (S_j × a_λ);
//       with ∂a_i/∂v_λ [x] = x × (v_i − v_λ) this sums over a subtree m of j to
//       Σ ∂f_i/∂q_j = S_j ×* F_m − Ic_m ψ_j − u_j ×* H_m − Bc_m u_j,
//       u_j = S_j × v_λ, ψ_j = S_j × a_λ − u_j × v_λ, Ic_m = Σ I_i, H_m = Σ I_i v_i, Bc_m = Σ (v_i ×* I_i − I_i v_i×).
//  (D2) ∂v_i/∂v_j = S_j and ∂a_i/∂v_j = ν_j + S_j × v_i with ν_j = (v_λ + v_j) × S_j (v_j: the twist of joint j's
//       body), so Σ ∂f_i/∂v_j = Bc_m S_j + Ic_m ν_j + S_j ×* H_m over a subtree m of j.
//  (D3) Bc = Σ (X + Xᵀ) with X = v ×* I, because (v×)ᵀ = −v×* and I is symmetric: Bc is symmetric.
//  (D4) Row k of a strict ancestor joint of j (S_k does not move): ∂τ_k/∂q_j = S_kᵀ G_j,
//       G_j = S_j ×* F_j − Ic_j ψ_j − u_j ×* H_j − Bc_j u_j (sums over j's subtree).
//  (D5) Row k in the subtree of j, j's own coordinates included (S_k moves, and ∂S_kᵀ F_k cancels S_kᵀ (S_j ×* F_k)):
//       ∂τ_k/∂q_j = −(P_k · ψ_j + Q_k · u_j), P_k = Ic_k S_k, Q_k = Bc_k S_k − S_k ×* H_k.
//  (D6) ∂τ_k/∂v_j = S_kᵀ E_j for k a strict ancestor, E_j = Bc_j S_j + Ic_j ν_j + S_j ×* H_j = Q_j + 2 S_j ×* H_j +
//       Ic_j ν_j, and ∂τ_k/∂v_j = Q_k · S_j + P_k · ν_j for k in the subtree of j.
//  (D7) ∂τ/∂a = M with M_kj = P_k · S_j (CRBA, RBDA Eq. 6.26 in a common frame): P is CRBA's F.
//  (D8) rnea(q, v, aba(q, v, τ)) = τ gives ∂q̈/∂q = −M⁻¹ ∂τ/∂q and ∂q̈/∂v = −M⁻¹ ∂τ/∂v at a = q̈, ∂q̈/∂τ = M⁻¹.
// These are the paper's results (its ∂v/∂q, ∂a/∂q and the backward accumulation of RNEA's derivatives) written as
// sums over subtrees; the grouping into P, Q, G, E is heeltoe's, and so are the names.
#include "heeltoe/algorithms/dynamics_derivatives.hpp"

#include "heeltoe/algorithms/forward_dynamics.hpp"
#include "heeltoe/algorithms/mass_matrix_factor.hpp"
#include "heeltoe/model/joint_calc.hpp"

namespace heeltoe {

namespace {

// X + Xᵀ for X = v ×* I, I the 6×6 matrix of `inertia` (D3), blockwise: v ×* = [ω× v×; 0 ω×] and
// I = [I_O h×; −h× m1], so X = [ω× I_O − v× h×, ω× h× + m v×; −ω× h×, m ω×].
void set_coriolis(const OriginInertia& inertia, const Vector6& v, Matrix6& out) {
  const Matrix3 wx = skew(v.head<3>()), vx = skew(v.tail<3>()), hx = skew(inertia.first_moment);
  Matrix3 x11, x12, x21;
  x11.noalias() = wx * inertia.rotational;
  x11.noalias() -= vx * hx;
  x12.noalias() = wx * hx;
  x12 += inertia.mass * vx;
  x21.noalias() = -wx * hx;
  out.topLeftCorner<3, 3>() = x11 + x11.transpose();
  out.topRightCorner<3, 3>() = x12 + x21.transpose();
  out.bottomLeftCorner<3, 3>() = out.topRightCorner<3, 3>().transpose();
  out.bottomRightCorner<3, 3>().setZero();   // m (ω× + ω×ᵀ) = 0
}

// Forward pass: placements, S, v, a, and each body's own I, H = I v, F = I a + v ×* I v and Bc in C; per coordinate
// [ψ; u] and [ν; S] (D1, D2).
void forward_pass(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) {
  DerivativeWorkspace& w = data.derivatives;
  const int nb = model.nbodies();
  for (int b = 1; b < nb; ++b) {
    joint_transform(model, b, q.data() + model.q_index(b), data.joint_transform[b]);
    data.body_placement[b].set_product(data.body_placement[model.parent(b)], data.joint_transform[b]);
  }
  const Vector3 origin = nb > 1 ? data.body_placement[1].translation : Vector3::Zero();
  w.velocity[0].setZero();
  w.acceleration[0] << Vector3::Zero(), -model.gravity();
  for (int b = 1; b < nb; ++b) {
    const int p = model.parent(b), iv = model.v_index(b), nvb = model.joint_nv(b);
    const Matrix3& rotation = data.body_placement[b].rotation;
    const Vector3 position = data.body_placement[b].translation - origin;
    const Vector6& vp = w.velocity[p];
    const Vector6& ap = w.acceleration[p];
    // v = v_λ + S q̇, a = a_λ + S q̈ + v × S q̇ (RBDA Eq. 5.7–5.8 in a fixed frame, Ṡ = v × S).
    Vector6 sv = Vector6::Zero(), sa = Vector6::Zero();
    for (int k = 0; k < nvb; ++k) {
      const Vector6 s = joint_motion_column_moved(model, b, k, rotation, position);
      w.motion.col(iv + k) = s;
      sv += s * v[iv + k];
      sa += s * a[iv + k];
    }
    const Vector6 vb = vp + sv;
    w.velocity[b] = vb;
    w.acceleration[b] = ap + sa + cross_motion(vb, sv);
    // Per coordinate: u = S × v_λ, ψ = S × a_λ − u × v_λ (D1), ν = (v_λ + v) × S (D2).
    const Vector6 vsum = vp + vb;
    for (int k = 0; k < nvb; ++k) {
      const Vector6 s = w.motion.col(iv + k);
      const Vector6 u = cross_motion(s, vp);
      w.psi_u.col(iv + k) << cross_motion(s, ap) - cross_motion(u, vp), u;
      w.nu_s.col(iv + k) << cross_motion(vsum, s), s;
    }
    // The body's own terms, summed over subtrees in the backward pass.
    OriginInertia& inertia = w.inertia[b];
    model.body_origin_inertia(b).transform_to(rotation, position, inertia);
    const Vector6 h = inertia.momentum(vb);
    w.momentum[b] = h;
    w.force[b] = inertia.momentum(w.acceleration[b]) + cross_force(vb, h);
    set_coriolis(inertia, vb, w.coriolis[b]);
  }
}

// Backward pass: subtree sums, then per coordinate c of body b, P, Q, G, E (D4–D6) and the entries of b's
// coordinates against its whole subtree (D4–D7).
void backward_pass(const Model& model, Data& data) {
  DerivativeWorkspace& w = data.derivatives;
  DynamicsDerivatives& d = data.rnea_partials;
  for (int b = model.nbodies() - 1; b >= 1; --b) {
    const int iv = model.v_index(b), nvb = model.joint_nv(b);
    const int last = model.subtree_end(b);
    const int n = model.v_index(last) + model.joint_nv(last) - iv;   // coordinates of the subtree, b's first
    const OriginInertia& ic = w.inertia[b];
    const Matrix6& bc = w.coriolis[b];
    const Vector6& hc = w.momentum[b];
    const Vector6& fc = w.force[b];
    for (int k = 0; k < nvb; ++k) {
      const int c = iv + k;
      const Vector6 s = w.motion.col(c);
      const Vector6 u = w.psi_u.col(c).tail<6>();
      const Vector6 s_h = cross_force(s, hc);
      Vector6 q_col = bc * s - s_h;
      w.p_q.col(c) << ic.momentum(s), q_col;
      Vector6 g_col = cross_force(s, fc) - ic.momentum(w.psi_u.col(c).head<6>()) - cross_force(u, hc);
      g_col.noalias() -= bc * u;
      w.g_e.col(c) << g_col, q_col + 2.0 * s_h + ic.momentum(w.nu_s.col(c).head<6>());
      data.tau[c] = s.dot(fc);
    }
    for (int k = 0; k < nvb; ++k) {
      const int c = iv + k;
      const auto pq = w.p_q.middleCols(iv, n);
      // Column c against the subtree's rows (D5, D6, D7).
      d.d_dq.col(c).segment(iv, n).noalias() = pq.transpose() * (-w.psi_u.col(c));
      d.d_dv.col(c).segment(iv, n).noalias() = pq.transpose() * w.nu_s.col(c);
      d.d_du.col(c).segment(iv, n).noalias() = pq.topRows<6>().transpose() * w.motion.col(c);
      // Row c against the strict descendants' columns (D4, D6), and M's other triangle.
      const int first = iv + nvb, m = n - nvb;
      if (m == 0) continue;
      const auto ge = w.g_e.middleCols(first, m);
      d.d_dq.row(c).segment(first, m).noalias() = w.motion.col(c).transpose() * ge.topRows<6>();
      d.d_dv.row(c).segment(first, m).noalias() = w.motion.col(c).transpose() * ge.bottomRows<6>();
      d.d_du.row(c).segment(first, m) = d.d_du.col(c).segment(first, m).transpose();
    }
    // Hand the subtree sums to the parent: all in C, no transform.
    const int p = model.parent(b);
    if (p > 0) {
      w.inertia[p] += ic;
      w.coriolis[p] += bc;
      w.momentum[p] += hc;
      w.force[p] += fc;
    }
  }
}

// out = −a b (n × n each) in tiles of at most 64 × 64, so that Eigen's matrix product keeps its packing buffers on
// the stack (below EIGEN_STACK_ALLOCATION_LIMIT) for any n: no heap allocation.
void multiply_negated(const MatrixX& a, const MatrixX& b, MatrixX& out) {
  constexpr Eigen::Index tile = 64;
  const Eigen::Index n = a.rows();
  for (Eigen::Index c = 0; c < n; c += tile)
    for (Eigen::Index r = 0; r < n; r += tile) {
      const Eigen::Index rows = std::min(tile, n - r), cols = std::min(tile, n - c);
      auto block = out.block(r, c, rows, cols);
      block.setZero();
      block.noalias() -= a.middleRows(r, rows) * b.middleCols(c, cols);
    }
}

}  // namespace

const DynamicsDerivatives& rnea_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                            ConstVectorRef a) {
  check_vector(q, model.nq(), "q", "rnea_derivatives");
  check_vector(v, model.nv(), "v", "rnea_derivatives");
  check_vector(a, model.nv(), "a", "rnea_derivatives");
  // Entries between coordinates on different branches are zero from Data's construction and never written.
  forward_pass(model, data, q, v, a);
  backward_pass(model, data);
  return data.rnea_partials;
}

const DynamicsDerivatives& aba_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                           ConstVectorRef tau) {
  check_vector(tau, model.nv(), "tau", "aba_derivatives");
  // q̈ (aba checks q and v), then the derivatives of inverse dynamics at a = q̈ (D8).
  const VectorX& ddq = aba(model, data, q, v, tau);
  const DynamicsDerivatives& id = rnea_derivatives(model, data, q, v, ddq);
  if (!factor_mass_matrix(data.coordinate_parent, id.d_du, data.mass_factor))
    throw SolverError("aba_derivatives: the mass matrix is not positive definite");
  // ∂q̈/∂τ = M⁻¹ from the sparse factor (invert_with_mass_factor), then ∂q̈/∂q = −M⁻¹ ∂τ/∂q and
  // ∂q̈/∂v = −M⁻¹ ∂τ/∂v as blocked matrix products: the sweeps on 2 nv dense right-hand sides cost O(nv Σ dᵢ)
  // vector updates, O(nv³) on a chain, at a fraction of a matrix product's throughput.
  DynamicsDerivatives& fd = data.aba_partials;
  invert_with_mass_factor(data.coordinate_parent, data.mass_factor, fd.d_du);
  multiply_negated(fd.d_du, id.d_dq, fd.d_dq);
  multiply_negated(fd.d_du, id.d_dv, fd.d_dv);
  return fd;
}

}  // namespace heeltoe
