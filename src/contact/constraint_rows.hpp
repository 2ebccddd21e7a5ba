// Internal: the constraint rows of a mode assignment. One row builder (assemble_constraint_rows) writes them into
// buffers sized once: ConstrainedDynamics into its fixed workspaces on every solve, the reset-time users (projection,
// impact map) through constraint_rows(), which sizes the buffers to the rows and allocates.
#pragma once

#include <string>
#include <vector>

#include "heeltoe/contact/constrained_dynamics.hpp"

namespace heeltoe::detail {

struct ConstraintRows {
  MatrixX jacobian;                 // J (m × nv)
  MatrixX force_jacobian;           // Ĵ (m × nv): J with −s K j_t added to sliding normal rows
  VectorX bias;                     // unused by the reset-time users (m)
  VectorX position;                 // C(q) (m): gap, x − anchor, pitch
  std::vector<int> contact;         // per row
  std::vector<RowKind> kind;        // per row
  std::vector<double> friction;     // per row: its multiplier's coefficient in the friction bound (normal: K or
                                    // a, tangential: 0, sole angle: b; sole_friction)
  std::vector<Vector3> force, torque;   // per row: world force and moment of a unit multiplier (spatial rows)
  int size() const { return static_cast<int>(contact.size()); }
};

// Where assemble_constraint_rows writes: per row r (capacity = jacobian.rows()), J_r and Ĵ_r (rows of jacobian and
// force_jacobian), γ_r = J̇_r q̇ (bias; only when the velocities are given), C_r(q) (position), its contact, kind and
// friction coefficient, and (spatial rows) the world force and moment of a unit multiplier. point_jacobian (3 × nv)
// and frame_jacobian (6 × nv) are scratch.
struct RowBuffers {
  MatrixX& jacobian;
  MatrixX& force_jacobian;
  VectorX& bias;
  VectorX& position;
  int* contact;
  RowKind* kind;
  double* friction;
  Vector3* force;
  Vector3* torque;
  Matrix3X& point_jacobian;
  Matrix6X& frame_jacobian;
};

// The rows of the active contacts of `modes` (Eq. 9, 12, 14 of seed 001; contact_set.hpp's table) from the
// placements of the last forward kinematics; their biases γ too when `with_bias` (twists of forward_kinematics(q, v)
// in data; else the biases are zero and v is not read). Per contact: the normal row (a sliding contact's force column carries −s a j_t, Eq. 10–11), the
// tangential row when sticking, the angle row of a sole (its force column −s b j_t across two grounds). Returns the
// number of rows; throws SolverError naming the set when they exceed the buffers' capacity. No allocation.
int assemble_constraint_rows(const Model& model, const Data& data, ConstVectorRef v, bool with_bias,
                             const ContactSet& contacts, const ContactModes& modes, const Ground& ground,
                             RowBuffers out);

// The same rows into a new ConstraintRows of exactly their size (reset-time users; allocates).
ConstraintRows constraint_rows(const Model& model, const Data& data, const ContactSet& contacts,
                               const ContactModes& modes, const Ground& ground);

// The rows of one active spatial contact (contact_set.hpp's spatial table), written from row `r` on; returns the next
// free row. Called by assemble_constraint_rows, which has checked the capacity.
int assemble_spatial_rows(const Model& model, const Data& data, ConstVectorRef v, bool with_bias, const Contact& c,
                          int index, const ContactState& state, const Ground& ground, RowBuffers& out, int r);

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
                         const RowKind* row_kind, const double* row_friction, const Vector3* row_force,
                         const Vector3* row_torque, const double* multipliers, std::vector<ContactForce>& forces,
                         std::vector<double>& moment_friction);

// The same into a new vector (reset-time users).
std::vector<ContactForce> contact_forces(const ContactSet& contacts, const ContactModes& modes,
                                         const ConstraintRows& rows, const VectorX& multipliers);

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
// Expands the candidate mask (a candidate sole brings its heel and toe, or its corners and edges; a candidate heel
// and toe, or three corners of a spatial sole counting the ends of candidate edges, bring their sole; the two
// corners of an edge bring the edge), groups it (a sole with its points; a spatial sole's candidate corners and edges
// as one group, with or without the sole) and lists every group's options: Off, Sticking (if `sticking`: the state
// `sticking_states[i]`), Sliding + and − (if `sliding`; a spatial contact: one Sliding option whose slip is zero, the
// direction for the caller to choose, resolve_slip_directions in complementarity.hpp).
std::vector<CandidateGroup> candidate_groups(const ContactSet& contacts, std::vector<char> candidate, bool sticking,
                                             bool sliding, const std::vector<ContactState>& sticking_states);

// Every contact's Sticking state anchored where it is (world x; spatial: position and yaw in the plane under it) from
// the placements of the last forward kinematics, or its anchor in `keep` where that one sticks already.
std::vector<ContactState> sticking_states(const ContactSet& contacts, const Data& data, const Ground& ground,
                                          const ContactModes& keep);

// The tangent basis (columns t₁, t₂, n) of the ground plane under every contact, from the last forward kinematics.
std::vector<Matrix3> tangent_bases(const ContactSet& contacts, const Data& data, const Ground& ground);

// The yaw of a rotation's x axis in the tangent basis of a plane (rad; the spatial sole's yaw row).
double yaw_in_plane(const Matrix3& rotation, const GroundPlane& plane);

}  // namespace heeltoe::detail
