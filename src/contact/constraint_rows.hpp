// Internal: the constraint rows of a mode assignment, assembled with allocation (reset-time users: projection,
// impact map, mode selection). ConstrainedDynamics assembles the same rows into its own fixed workspaces.
#pragma once

#include <string>
#include <vector>

#include "heeltoe/contact/constrained_dynamics.hpp"

namespace heeltoe::detail {

struct ConstraintRows {
  MatrixX jacobian;                 // J (m × nv)
  MatrixX force_jacobian;           // Ĵ (m × nv): J with −s K j_t added to sliding normal rows
  VectorX position;                 // C(q) (m): gap, x − anchor, pitch
  std::vector<int> contact;         // per row
  std::vector<RowKind> kind;        // per row
  std::vector<double> friction;     // per row: its multiplier's coefficient in the friction bound (normal: K or
                                    // a, tangential: 0, sole angle: b; sole_friction)
  int size() const { return static_cast<int>(contact.size()); }
};

// Rows of the active contacts of `modes` from the placements of the last forward_kinematics(q).
ConstraintRows constraint_rows(const Model& model, const Data& data, const ContactSet& contacts,
                               const ContactModes& modes, const Ground& ground);

// Names of the contacts owning the rows in the support of the left null space of A (m × m), for error messages.
std::string dependent_contacts(const MatrixX& a, const std::vector<int>& row_contact, const ContactSet& contacts,
                               double tolerance);

// The coefficients of an active contact's friction bound at its body's placement `body`: the ground's K under a
// point (b = 0); under a sole, each end's own ground (sole_friction).
SoleFriction contact_friction(const Contact& contact, const Transform& body, const Ground& ground);

// Contact forces (or impulses) per contact from the first `rows` row multipliers: normal, tangential (sliding:
// −s (a λ_n + b n_y)), moment, and the heel/toe split of soles. `forces` and `moment_friction` (scratch) have one
// entry per contact; no allocation (ConstrainedDynamics::solve uses it on its workspaces).
void fill_contact_forces(const ContactSet& contacts, const ContactModes& modes, int rows, const int* row_contact,
                         const RowKind* row_kind, const double* row_friction, const double* multipliers,
                         std::vector<ContactForce>& forces, std::vector<double>& moment_friction);

// The same into a new vector (reset-time users).
std::vector<ContactForce> contact_forces(const ContactSet& contacts, const ContactModes& modes,
                                         const std::vector<int>& row_contact, const std::vector<RowKind>& row_kind,
                                         const std::vector<double>& row_friction, const VectorX& multipliers);

// Classical world acceleration of a point fixed on `body` at `point`, from the last forward_kinematics(q, v, a).
Vector3 point_acceleration(const Data& data, int body, const Vector3& point);

// Candidate contacts grouped for enumeration: a sole with its heel and toe points (one of them active at most), or a
// lone point. Each option makes some contacts active in given states; the first option of every group is "all off".
struct ModeOption {
  std::vector<std::pair<int, ContactState>> active;
};
struct CandidateGroup {
  std::vector<int> members;          // the contacts of the group
  std::vector<ModeOption> options;
};
// Expands the candidate mask (a candidate sole brings its heel and toe; a candidate heel and toe bring their sole)
// and lists every group's options: Off, Sticking (if `sticking`), Sliding + and − (if `sliding`). Sticking states
// carry anchor_x = anchors[i].
std::vector<CandidateGroup> candidate_groups(const ContactSet& contacts, std::vector<char> candidate, bool sticking,
                                             bool sliding, const std::vector<double>& anchors);

// World x of every contact (point or sole origin) from the placements of the last forward kinematics.
std::vector<double> contact_positions_x(const ContactSet& contacts, const Data& data);

}  // namespace heeltoe::detail
