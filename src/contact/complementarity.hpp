// Internal: the one complementarity core of the contact layer, used by the acceleration-level mode choice
// (mode_selection.cpp) and by the impact map (impact.cpp).
//
// The contact problem of one instant (Pfeiffer and Glocker, "Multibody Dynamics with Unilateral Contacts", 1996,
// §5.2 and §6.2: the normal and tangential complementarity conditions at acceleration and at impulse level). For
// every candidate contact, with λ_N, λ_T its normal and tangential force (impulse), ġ_N, ġ_T its normal and slip
// velocity and g̈_N, g̈_T their rates:
//
//   normal       λ_N ≥ 0,  g̈_N ≥ 0,  λ_N g̈_N = 0         (a sole: the heel and toe forces F_R, F_F of Eq. 19 each)
//   tangential   |λ_T| ≤ K λ_N;  |λ_T| < K λ_N ⇒ g̈_T = 0;  |λ_T| = K λ_N ⇒ λ_T = −K λ_N sign(g̈_T)
//
// at acceleration level (velocities already consistent: a contact that slips keeps its direction, one that rests
// may start to slip either way), and the same with Λ and the velocities after the jump at impulse level (Eq. 23:
// plastic, so ġ_N⁺ = 0 on kept contacts, and a released contact separates: ġ_N⁺ ≥ 0). The problem is solved by
// enumeration of the modes (off, sticking, sliding ±; a sole with its heel and toe as alternatives): a walking robot
// has at most a few candidates, enumeration gives every solution (the tie-break and the simulator's look-ahead need
// them all, where Lemke's method finds one), and a mode assignment is one linear solve. Every assignment is solved
// with its own rows (ConstrainedDynamics, or the impact's Schur system), and judged by complementarity_violation.
//
// Tie-break, the same at both levels: the most active rows, then the most sticking contacts, then the smallest cost
// (acceleration level: the fewest changes from the proposed modes; impulse level: the least kinetic energy after).
#pragma once

#include <functional>
#include <vector>

#include "constraint_rows.hpp"

namespace heeltoe::detail {

// Slacks on the inequalities: forces (N; N s at impulse level), velocities (m/s), accelerations (m/s²).
struct ComplementarityTolerances {
  double force = 1e-9;
  double velocity = 1e-9;
  double acceleration = 1e-9;
  double gap = 1e-9;   // a released contact within this of the ground must not go into it (m)
};

// The motion of one candidate contact at the level: gaps, velocities (after the jump at impulse level) and, at
// acceleration level, accelerations, of the contact point (a sole: its origin) and of a sole's heel and toe.
struct ContactMotion {
  double gap = 0.0, heel_gap = 0.0, toe_gap = 0.0;                           // m
  double slip = 0.0, slip_rate = 0.0;                                        // ẋ, ẍ of the point
  double normal = 0.0, normal_rate = 0.0;                                    // ż, z̈ of the point
  double heel_normal = 0.0, heel_normal_rate = 0.0;                          // ż, z̈ of a sole's heel
  double toe_normal = 0.0, toe_normal_rate = 0.0;                            // … and toe
  // Spatial contacts: the tangential parts (world) of the point's velocity and acceleration, the sole's spin ω·n,
  // and the gap, normal velocity and its rate of each corner of a spatial sole.
  Vector3 slip_vector = Vector3::Zero(), slip_vector_rate = Vector3::Zero();
  double spin = 0.0;
  std::vector<double> corner_gap, corner_normal, corner_normal_rate;
};

// How far contact `contact`'s force (impulse) and motion are from the admissible set of its state (0: admissible),
// summed in newtons (N s at impulse level): forces as they are, velocities times `weight` (m g per m/s),
// accelerations times `mass`. One function for both levels: at impulse level the motion is the one after the jump
// and its rates are zero (a frictionless impact passes slip = 0: no direction to keep). A released point whose sole
// is active passes heel_held; a released sole whose heel (toe) point is active passes heel_held (toe_held).
double complementarity_violation(const Contact& contact, const ContactState& state,
                                 const ContactForce& force, const ContactMotion& motion, bool heel_held,
                                 bool toe_held, const ComplementarityTolerances& tolerances, double weight,
                                 double mass);

// The same for a spatial contact. Active: it pushes (λ_n ≥ 0; a sole: its centre of pressure inside the polygon,
// sole_wrench_margins); sticking: no slip (|ġ_T| and, a sole, its spin within the velocity slack) and the wrench in
// the cone and the yaw bound; sliding: the slip (at rest: its rate) a non-negative multiple of û. Released: neither
// the point nor (a sole) a corner not `held` goes into the ground. `rotation` is the sole frame's world rotation.
double spatial_complementarity_violation(const Contact& contact, const ContactState& state, const ContactForce& force,
                                         const ContactMotion& motion, const Matrix3& rotation,
                                         const std::vector<char>& held, const ComplementarityTolerances& tolerances,
                                         double weight, double mass);

// The motion of spatial contact `c` from the placements and twists of the last forward kinematics (and its
// accelerations when `with_rates`: forward_kinematics(q, v, q̈)); at impulse level, the motion after the jump.
ContactMotion spatial_motion(const Data& data, const Contact& c, const Ground& ground, bool with_rates);
// The same into `out`, whose corner lists keep their capacity (no allocation once they have held a sole's corners).
void spatial_motion(const Data& data, const Contact& c, const Ground& ground, bool with_rates, ContactMotion& out);

// Which of a contact's ends are held by an active partner in `modes`: for a point, entry 0 (its sole is active);
// for a sole, one entry per heel/toe (sagittal) or corner (spatial).
std::vector<char> held_partners(const ContactSet& contacts, int contact, const ContactModes& modes);
// The same into `out` (no allocation once it has held a sole's corners).
void held_partners(const ContactSet& contacts, int contact, const ContactModes& modes, std::vector<char>& out);

// Chooses û for the spatial sliding contacts of `modes` whose slip is zero (the enumeration's open direction) so
// that Pfeiffer and Glocker's sliding law λ_T = −μ λ_N w/|w| holds (1996, §5.2), w the contact's tangential motion
// that `motion` returns for the assignment (the slip acceleration at acceleration level, the slip velocity after
// the jump at impulse level). First the fixed point û = w(û)/|w(û)| from a frictionless trial (û = 0), to 1e-12 within
// `iterations` steps; where it does not settle and one direction is open, the roots of (û × w(û))·n with û·w > 0
// over the angle of û in the tangent basis `bases[i]` (columns t₁, t₂, n): 72 brackets, bisection to 1e-14 rad.
// Returns false when neither finds a direction (no sliding solution in that assignment, or several open directions
// that the fixed point does not settle).
using SlipMotion = std::function<bool(const ContactModes&, std::vector<Vector3>&)>;
// Its scratch (the open contacts, the modes at the start, the motions w): a caller that resolves many assignments
// passes one, which keeps its capacity (no allocation once sized).
struct SlipScratch {
  std::vector<int> open;
  ContactModes start;
  std::vector<Vector3> motion;
};
bool resolve_slip_directions(ContactModes& modes, const ContactSet& contacts, const std::vector<Matrix3>& bases,
                             const SlipMotion& motion, int iterations = 100, SlipScratch* scratch = nullptr);

// One admissible assignment and its rank.
struct RankedAssignment {
  ContactModes modes;
  int rows = 0;
  int sticking = 0;
  double cost = 0.0;
  int solution = -1;   // the caller's index of its own solve of this assignment (set by `evaluate`)
};

// True if a ranks before b (the tie-break above).
bool ranks_before(const RankedAssignment& a, const RankedAssignment& b);

// Enumerates every assignment of the groups' options (each group: its members off, then one member in one state),
// over `base` for the contacts outside the groups. `evaluate` solves one (its modes set) and returns whether it is
// admissible, filling rows, sticking and cost. Returns the admissible assignments, best first; `tried` counts them
// all.
std::vector<RankedAssignment> enumerate_assignments(const ContactModes& base,
                                                    const std::vector<CandidateGroup>& groups,
                                                    const std::function<bool(RankedAssignment&)>& evaluate,
                                                    int& tried);

}  // namespace heeltoe::detail
