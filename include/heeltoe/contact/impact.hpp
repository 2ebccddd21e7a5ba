// Impact maps (seed 001 Eq. 20–24): the velocity jump when a contact closes, with the contacts that would pull released.
//
// At a closing instant the velocities jump so that the new constraints hold (perfectly plastic impact):
//
//   [ M(q)  −Ĵᵀ ] [ v⁺ ]   [ M(q) v⁻ ]
//   [ J      0  ] [ Λ  ] = [ 0       ]                                                           (Eq. 23 / 24)
//
// i.e. M (v⁺ − v⁻) = ĴᵀΛ, J v⁺ = 0 for the rows of the post-impact active set (Ĵ as in constrained_dynamics.hpp:
// a sliding row's column carries the friction impulse −s K Λ_n). Which set is active afterwards is a small linear
// complementarity problem, solved here by enumeration (there are few contacts). An assignment is admissible when
//   - every active contact pushes: Λ_n ≥ 0, and for a sole both heel and toe impulses (Eq. 19 split) ≥ 0;
//   - a sticking contact's impulse is inside the friction cone: |Λ_t| ≤ K Λ_n;
//   - a sliding contact keeps moving the way its friction opposes: s · ẋ⁺ ≥ 0;
//   - every released candidate separates: its normal velocity (a sole: heel and toe normal velocities) ≥ 0;
//   - kinetic energy does not rise: T(v⁺) ≤ T(v⁻).
// Among admissible assignments the map takes the one with the most active rows, then the most sticking contacts,
// then the lowest kinetic energy. If none is admissible among spatial candidates, the impulse-level Coulomb problem
// is solved directly (impact_fallback.hpp: projected Gauss–Seidel on the candidates' touching corners) and its modes
// are read from the solution (docs/contact.md, "Impacts in 3-D"); planar candidates with no admissible assignment
// throw SolverError describing the candidates.
//
// Candidates: every contact active in `before` plus the `closing` ones; a candidate sole brings its heel and toe
// points as alternatives (a flat foot may end on its heel or its toe only), and a heel and a toe of the same sole
// that are both candidates bring their sole (a foot whose second end lands becomes flat). A sole and its own points
// are never active together. Contacts that are not candidates end Off.
#pragma once

#include <memory>
#include <vector>

#include "heeltoe/algorithms/arguments.hpp"
#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

namespace detail {
class ImpactWorkspace;
}

// Impulse of the ground on one contact over the impact (N s; zero if not active after the impact).
struct ContactImpulse {
  double normal = 0.0;      // Λ_n
  double tangential = 0.0;  // along world +x
  double moment = 0.0;      // Sole: about +y at the sole frame origin (N m s)
  double heel = 0.0;        // Sole: heel and toe normal impulses (Eq. 19 split)
  double toe = 0.0;
  Vector3 force = Vector3::Zero();    // the whole impulse, world axes, at the point or sole origin (N s)
  Vector3 torque = Vector3::Zero();   // its moment (N m s)
};

struct ImpactOptions {
  double tolerance = 1e-9;   // slack on the admissibility inequalities (N s, m/s, J)
  bool friction = true;      // false: frictionless impact (Eq. 23 as printed: normal and angle rows only, every kept
                             // contact slides without a friction impulse)
};

struct ImpactResult {
  ContactModes modes;                    // after the impact; new sticking contacts are anchored where they are
  std::vector<ContactImpulse> impulses;  // per contact
  std::vector<int> released;             // candidates (active before, or closing) that ended Off
  double kinetic_energy_before = 0.0;    // J
  double kinetic_energy_after = 0.0;     // J
  double velocity_residual = 0.0;        // max |J v⁺| over the active rows afterwards
  int assignments_tried = 0;
};

class ImpactMap {
 public:
  // The model and the contact set must outlive the map. Its workspaces (one trial's rows, Schur system, v⁺, forces and
  // kinematics) are sized here: a trial assignment solves and is judged without allocating its own arrays.
  ImpactMap(const Model& model, const ContactSet& contacts);
  ~ImpactMap();
  ImpactMap(const ImpactMap&) = delete;
  ImpactMap& operator=(const ImpactMap&) = delete;

  // Replaces v (nv) by v⁺ for the contacts `closing` (indices) at configuration q, given the modes before the
  // impact. Returns the chosen post-impact modes, impulses and energies. Throws SolverError if no admissible
  // planar assignment exists, the direct solve of a spatial one does not converge, or the chosen rows are singular.
  const ImpactResult& apply(Data& data, ConstVectorRef q, Eigen::Ref<VectorX> v, const ContactModes& before,
                            const std::vector<int>& closing, const Ground& ground,
                            const ImpactOptions& options = ImpactOptions());

  const ImpactResult& result() const { return result_; }

 private:
  const Model& model_;
  const ContactSet& contacts_;
  std::unique_ptr<detail::ImpactWorkspace> workspace_;
  ImpactResult result_;
};

}  // namespace heeltoe
