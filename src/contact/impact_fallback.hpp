// Internal: the impact map's fallback (impact.cpp), where the enumeration of post-impact assignments finds none
// admissible. It solves the impulse-level Coulomb problem of the candidates directly, on their touching points.
//
// A plastic impact with Coulomb friction always has a solution (Stewart and Trinkle 1996; Anitescu and Potra 1997;
// Acary and Brogliato 2008, ch. 13): with the touching points' rows J (per point k: n, t₁, t₂ of the plane under it),
// the Delassus operator W = J M⁻¹ Jᵀ and u = J v⁻ + W Λ the points' velocities after the jump,
//
//   Λ_n,k ≥ 0,  u_n,k ≥ 0,  Λ_n,k u_n,k = 0                                        (plastic, unilateral)
//   |Λ_t,k| ≤ K Λ_n,k;  u_t,k ≠ 0 ⇒ Λ_t,k = −K Λ_n,k u_t,k / |u_t,k|               (Coulomb, max. dissipation)
//
// i.e. the fixed point Λ_k = P_k(Λ_k − ρ_k u_k) of the staggered projection P_k (Λ_n onto [0, ∞), then Λ_t onto the
// disk of radius K Λ_n), exact for any ρ_k > 0 (Alart and Curnier 1991; Jean 1999). It is found by projected
// block Gauss–Seidel over the points (Moreau, Jean: NSCD), each block iterated with ρ_k = 1 / λ_max(W_kk).
// A flat sole is its corners here: their impulses span its wrench set (the centre of pressure inside the
// polygon, the cone at each corner, and a yaw moment within what the corners' friction can carry).
//
// The post-impact modes are read from the solution, per candidate group: which touching corners push (none: off;
// one: that corner; the two ends of an edge: the edge; otherwise the sole), and whether they stick (all their slip
// velocities below the tolerance) or slide (û opposite the group's friction impulse).
#pragma once

#include <Eigen/Cholesky>
#include <vector>

#include "constraint_rows.hpp"
#include "heeltoe/contact/impact.hpp"

namespace heeltoe::detail {

struct CoulombImpactOptions {
  double tolerance = 1e-12;   // fixed-point residual max_k |Λ_k − P_k(Λ_k − ρ_k u_k)| / ρ_k (m/s)
  double gap = 1e-7;          // a candidate's point within this of the ground takes part (m)
  int max_sweeps = 200000;    // Gauss–Seidel sweeps over all points
  double slip = 1e-9;         // a pushing point slipping slower than this sticks (m/s)
};

class CoulombImpact {
 public:
  // Sized for every spatial point of `contacts` (a sole's and an edge's corners are point contacts of the set).
  CoulombImpact(const Model& model, const ContactSet& contacts);

  // Solves the problem above for the touching points of the candidate groups' members, from the placements of the
  // last forward_kinematics(q) in `data`, M's factor at q and v⁻. Writes v⁺ and, into `modes` (all contacts), the
  // post-impact modes read from the solution (states from the groups' options: anchors of sticking contacts; a
  // sliding one's û). Returns false if a candidate is not spatial (the planar contacts keep their own enumeration);
  // throws SolverError naming the residual if the iteration does not converge.
  bool solve(const Model& model, const Data& data, const Eigen::LLT<MatrixX>& mass_factor, const VectorX& v_minus,
             const std::vector<CandidateGroup>& groups, const std::vector<ContactState>& sticking_states,
             const Ground& ground, const CoulombImpactOptions& options, VectorX& v_plus, ContactModes& modes);

  // The map's result from the last solve where the modes' own solve is not admissible (a sole or an edge that slides
  // while it spins, which no sliding mode's single û models): `modes`, each pushing point's impulse summed on the
  // contact that carries it (force, moment about its origin), and the largest normal velocity of a carried point
  // (and slip of a sticking one) as the velocity residual. Energies, releases and counts are the map's.
  void fill_result(const Data& data, const ContactModes& modes, ImpactResult& result) const;

  double residual() const { return residual_; }   // at the end of the last solve (m/s)
  int sweeps() const { return sweeps_; }
  int points() const { return points_; }
  // Point k's contact index and impulse (n, t₁, t₂ components, N s) in the last solve.
  int point_contact(int k) const { return point_contact_[k]; }
  Vector3 point_impulse(int k) const { return impulse_.segment<3>(3 * k); }

 private:
  bool collect_points(const Model& model, const Data& data, const std::vector<CandidateGroup>& groups,
                      const Ground& ground, double gap);
  void iterate(const CoulombImpactOptions& options);
  void read_modes(const std::vector<CandidateGroup>& groups, const std::vector<ContactState>& sticking_states,
                  double slip, ContactModes& modes);

  const ContactSet& contacts_;
  int points_ = 0, sweeps_ = 0;
  double residual_ = 0.0;
  std::vector<int> point_contact_, point_group_;   // per point: its contact, its candidate group
  std::vector<double> point_friction_;             // per point: K under it
  std::vector<Matrix3> point_basis_;               // per point: t₁, t₂, n of the plane under it
  std::vector<int> pushing_;                       // one group's pushing points (scratch)
  std::vector<char> taken_;                        // per contact (scratch)
  MatrixX jacobian_;                               // J (3 × points, nv): n, t₁, t₂ rows per point
  MatrixX minv_jacobian_t_;                        // M⁻¹ Jᵀ (nv × 3 points)
  MatrixX delassus_;                               // W = J M⁻¹ Jᵀ
  VectorX free_velocity_, impulse_, velocity_;     // J v⁻, Λ, u (3 points)
  std::vector<double> step_;                       // per point: ρ_k
  Matrix3X point_jacobian_;                        // scratch (3 × nv)
};

}  // namespace heeltoe::detail
