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

// Forward pass, velocities: placements, S, v, v × S q̇, and each body's own I, H = I v and Bc in C; per coordinate
// u and [ν; S] (D1, D2). Nothing here depends on the joint accelerations.
void forward_velocities(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  DerivativeWorkspace& w = data.derivatives;
  const int nb = model.nbodies();
  for (int b = 1; b < nb; ++b) {
    joint_transform(model, b, q.data() + model.q_index(b), data.joint_transform[b]);
    compose_body_placement(model, b, data.body_placement[model.parent(b)], data.joint_transform[b],
                           data.body_placement[b]);
  }
  const Vector3 origin = nb > 1 ? data.body_placement[1].translation : Vector3::Zero();
  w.velocity[0].setZero();
  for (int b = 1; b < nb; ++b) {
    const int p = model.parent(b), iv = model.v_index(b), nvb = model.joint_nv(b);
    const Matrix3& rotation = data.body_placement[b].rotation;
    const Vector3 position = data.body_placement[b].translation - origin;
    const Vector6& vp = w.velocity[p];
    // v = v_λ + S q̇ (RBDA Eq. 5.7 in a fixed frame), and v × S q̇, the velocity term of Eq. 5.8 (Ṡ = v × S).
    Vector6 sv = Vector6::Zero();
    for (int k = 0; k < nvb; ++k) {
      const Vector6 s = joint_motion_column_moved(model, b, k, rotation, position);
      w.motion.col(iv + k) = s;
      sv += s * v[iv + k];
    }
    const Vector6 vb = vp + sv;
    w.velocity[b] = vb;
    w.velocity_product[b] = cross_motion(vb, sv);
    // Per coordinate: u = S × v_λ (D1), ν = (v_λ + v) × S (D2).
    const Vector6 vsum = vp + vb;
    for (int k = 0; k < nvb; ++k) {
      const Vector6 s = w.motion.col(iv + k);
      w.psi_u.col(iv + k).tail<6>() = cross_motion(s, vp);
      w.nu_s.col(iv + k) << cross_motion(vsum, s), s;
    }
    // The body's own terms, summed over subtrees in the backward pass.
    OriginInertia& inertia = w.inertia[b];
    model.body_origin_inertia(b).transform_to(rotation, position, inertia);
    w.momentum[b] = inertia.momentum(vb);
    set_coriolis(inertia, vb, w.coriolis[b]);
  }
}

// Forward pass, accelerations for joint accelerations a (null: a = 0): a = a_λ + S q̈ + v × S q̇ (RBDA Eq. 5.8 in
// a fixed frame), each body's own F = I a + v ×* I v, and per coordinate ψ = S × a_λ − u × v_λ (D1).
void forward_accelerations(const Model& model, Data& data, const double* a) {
  DerivativeWorkspace& w = data.derivatives;
  w.acceleration[0] << Vector3::Zero(), -model.gravity();
  for (int b = 1; b < model.nbodies(); ++b) {
    const int p = model.parent(b), iv = model.v_index(b), nvb = model.joint_nv(b);
    const Vector6& vp = w.velocity[p];
    const Vector6& ap = w.acceleration[p];
    Vector6 sa = Vector6::Zero();
    if (a)
      for (int k = 0; k < nvb; ++k) sa += w.motion.col(iv + k) * a[iv + k];
    w.acceleration[b] = ap + sa + w.velocity_product[b];
    for (int k = 0; k < nvb; ++k) {
      const Vector6 s = w.motion.col(iv + k);
      const Vector6 u = w.psi_u.col(iv + k).tail<6>();
      w.psi_u.col(iv + k).head<6>() = cross_motion(s, ap) - cross_motion(u, vp);
    }
    w.force[b] = w.inertia[b].momentum(w.acceleration[b]) + cross_force(w.velocity[b], w.momentum[b]);
  }
}

// M(q) and the bias h(q, v) = τ at q̈ = 0 from the forward passes at a = 0 (RBDA Eq. 6.26 in the common frame, as
// crba): composite inertias Ic in data.composite_inertia and subtree forces in w.bias_force, P = Ic S into the top
// rows of w.p_q, M = Pᵀ S into rnea_partials.d_du (both triangles; the same sums as backward_pass's), h into `h`.
void mass_matrix_and_bias(const Model& model, Data& data, VectorX& h) {
  DerivativeWorkspace& w = data.derivatives;
  MatrixX& mass = data.rnea_partials.d_du;
  const Eigen::Index stride = w.p_q.cols();
  for (int b = 1; b < model.nbodies(); ++b) {
    data.composite_inertia[b] = w.inertia[b];
    w.bias_force[b] = w.force[b];
  }
  for (int b = model.nbodies() - 1; b >= 1; --b) {
    const int iv = model.v_index(b), nvb = model.joint_nv(b);
    const int last = model.subtree_end(b);
    const int n = model.v_index(last) + model.joint_nv(last) - iv;
    const OriginInertia& ic = data.composite_inertia[b];
    for (int k = 0; k < nvb; ++k) {
      const int c = iv + k;
      const Vector6 s = w.motion.col(c);
      w.p_q.col(c).head<6>() = ic.momentum(s);
      h[c] = s.dot(w.bias_force[b]);
    }
    for (int k = 0; k < nvb; ++k) {
      const int c = iv + k;
      const double* pq = w.p_q.data() + iv;
      const double* s = w.nu_s.col(c).data() + 6;
      double* du = mass.col(c).data() + iv;
      for (int j = 0; j < n; ++j) {
        double p_s = 0.0;
        for (int r = 0; r < 6; ++r) p_s += pq[r * stride + j] * s[r];
        du[j] = p_s;
      }
      for (int j = iv + nvb; j < iv + n; ++j) mass(c, j) = mass(j, c);
    }
    const int p = model.parent(b);
    if (p > 0) {
      data.composite_inertia[p] += ic;
      w.bias_force[p] += w.bias_force[b];
    }
  }
}

// Column c of ∂τ/∂q, ∂τ/∂v and M against rows first … first + n − 1 (D5, D6, D7): −[P; Q]ᵀ[ψ; u], [P; Q]ᵀ[ν; S]
// and Pᵀ S, in one loop over the rows of [P; Q] (row-major, contiguous over coordinates) that the compiler
// vectorises, instead of three dynamic-size matrix–vector products, whose set-up costs more than their arithmetic.
void subtree_columns(const DerivativeWorkspace& w, int c, int first, int n, DynamicsDerivatives& d) {
  const Eigen::Index stride = w.p_q.cols();
  const double* pq = w.p_q.data() + first;
  const double* psi_u = w.psi_u.col(c).data();
  const double* nu_s = w.nu_s.col(c).data();
  double* dq = d.d_dq.col(c).data() + first;
  double* dv = d.d_dv.col(c).data() + first;
  double* du = d.d_du.col(c).data() + first;
  for (int j = 0; j < n; ++j) {
    double p_psi = 0.0, p_nu = 0.0, p_s = 0.0, q_u = 0.0, q_s = 0.0;
    for (int r = 0; r < 6; ++r) {
      const double p = pq[r * stride + j], q = pq[(6 + r) * stride + j];
      p_psi += p * psi_u[r];
      p_nu += p * nu_s[r];
      p_s += p * nu_s[6 + r];
      q_u += q * psi_u[6 + r];
      q_s += q * nu_s[6 + r];
    }
    dq[j] = -(p_psi + q_u);
    dv[j] = p_nu + q_s;
    du[j] = p_s;
  }
}

// Row c of ∂τ/∂q and ∂τ/∂v against the n strict descendants' columns first … (D4, D6): Sᵀ G and Sᵀ E, in one loop
// over the rows of [G; E]; and row c of M from its column (the other triangle).
void subtree_rows(const DerivativeWorkspace& w, int c, int first, int n, DynamicsDerivatives& d) {
  const Eigen::Index stride = w.g_e.cols(), rows = d.d_dq.rows();
  const double* ge = w.g_e.data() + first;
  const double* s = w.motion.col(c).data();
  double* dq = d.d_dq.data() + c + first * rows;
  double* dv = d.d_dv.data() + c + first * rows;
  for (int j = 0; j < n; ++j) {
    double s_g = 0.0, s_e = 0.0;
    for (int r = 0; r < 6; ++r) {
      s_g += s[r] * ge[r * stride + j];
      s_e += s[r] * ge[(6 + r) * stride + j];
    }
    dq[j * rows] = s_g;
    dv[j * rows] = s_e;
  }
  for (int j = first; j < first + n; ++j) d.d_du(c, j) = d.d_du(j, c);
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
      // Column c against the subtree's rows (D5, D6, D7); row c against the strict descendants' columns (D4, D6),
      // and M's other triangle.
      subtree_columns(w, c, iv, n, d);
      subtree_rows(w, c, iv + nvb, n - nvb, d);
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

// out −= a b in tiles of at most 64 × 64 of out, so that Eigen's matrix product keeps its packing buffers on the
// stack (below EIGEN_STACK_ALLOCATION_LIMIT) for any size: no heap allocation.
template <class A, class B, class Out>
void subtract_product(const A& a, const B& b, Out out) {
  constexpr Eigen::Index tile = 64;
  for (Eigen::Index c = 0; c < out.cols(); c += tile)
    for (Eigen::Index r = 0; r < out.rows(); r += tile) {
      const Eigen::Index rows = std::min(tile, out.rows() - r), cols = std::min(tile, out.cols() - c);
      out.block(r, c, rows, cols).noalias() -= a.middleRows(r, rows) * b.middleCols(c, cols);
    }
}

// out = −M⁻¹ D for a D with the tree's sparsity (D_kj = 0 unless k and j are on one branch: ∂τ/∂q, ∂τ/∂v). When the
// world carries several subtrees (a fixed base with several branches: fixed Talos' two legs and upper body, 6 + 6 +
// 32 coordinates), M, M⁻¹ and D are block diagonal over them and only the diagonal blocks are multiplied; the rest
// of out stays zero from Data's construction. Otherwise (a floating or planar base, a chain) one dense product:
// skipping the zeros of D below the base cost more in extra products than it saved (docs/benchmarks.md).
void multiply_negated_by_blocks(const Model& model, const MatrixX& minv, const MatrixX& d, MatrixX& out) {
  if (model.children(0).size() < 2) {
    out.setZero();
    subtract_product(minv, d, out.leftCols(out.cols()));
    return;
  }
  for (int c : model.children(0)) {
    const int e = model.subtree_end(c);
    const Eigen::Index s = model.v_index(c), m = model.v_index(e) + model.joint_nv(e) - s;
    out.block(s, s, m, m).setZero();
    subtract_product(minv.block(s, s, m, m), d.block(s, s, m, m), out.block(s, s, m, m));
  }
}

}  // namespace

const DynamicsDerivatives& rnea_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                            ConstVectorRef a) {
  check_vector(q, model.nq(), "q", "rnea_derivatives");
  check_vector(v, model.nv(), "v", "rnea_derivatives");
  check_vector(a, model.nv(), "a", "rnea_derivatives");
  // Entries between coordinates on different branches are zero from Data's construction and never written.
  forward_velocities(model, data, q, v);
  forward_accelerations(model, data, a.data());
  backward_pass(model, data);
  return data.rnea_partials;
}

const DynamicsDerivatives& aba_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                           ConstVectorRef tau) {
  check_vector(q, model.nq(), "q", "aba_derivatives");
  check_vector(v, model.nv(), "v", "aba_derivatives");
  check_vector(tau, model.nv(), "tau", "aba_derivatives");
  // q̈ = M⁻¹ (τ − h) from the forward passes at a = 0 (M, h and the sparse factor, which M⁻¹ needs below), then
  // the accelerations at q̈ and the derivatives of inverse dynamics there (D8): one pass over the tree's kinematics
  // instead of aba's three and the derivatives' own.
  forward_velocities(model, data, q, v);
  forward_accelerations(model, data, nullptr);
  VectorX& ddq = data.ddq;
  mass_matrix_and_bias(model, data, data.scratch_v);
  if (!factor_mass_matrix(data.coordinate_parent, data.rnea_partials.d_du, data.mass_factor)) {
    aba(model, data, q, v, tau);   // names the joint whose bodies carry no mass or inertia, when one does
    throw SolverError("aba_derivatives: the mass matrix is not positive definite");
  }
  ddq = tau - data.scratch_v;
  solve_with_mass_factor(data.coordinate_parent, data.mass_factor, ddq.data());
  forward_accelerations(model, data, ddq.data());
  backward_pass(model, data);
  const DynamicsDerivatives& id = data.rnea_partials;
  DynamicsDerivatives& fd = data.aba_partials;
  invert_with_mass_factor(data.coordinate_parent, data.mass_factor, fd.d_du);
  multiply_negated_by_blocks(model, fd.d_du, id.d_dq, fd.d_dq);
  multiply_negated_by_blocks(model, fd.d_du, id.d_dv, fd.d_dv);
  return fd;
}

}  // namespace heeltoe
