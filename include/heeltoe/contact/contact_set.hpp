// Contacts against the ground and their modes: the data that selects the constraint rows of the KKT system.
//
// A contact is either a body point (heel, toe, knee, head top, a point mass…) or a flat sole (a frame whose origin
// lies on the foot's underside, x axis along the sole toward the toe, y axis the pitch axis, and which is
// world-aligned when the foot lies flat). Every contact is in one mode at a time (ContactState):
//
//   mode       Point rows                        Sole rows
//   Off        none                              none
//   Sliding    normal z; friction −s K f_n in x  normal z, pitch angle; friction −s K f_n in x
//   Sticking   normal z, tangential x            normal z, tangential x, pitch angle
//
// (s = slip_direction = ±1, the sign of the slip velocity ẋ; K the ground's friction ratio under the contact, seed
// 001 Eq. 10–11.) A flat sole is ONE frame constraint of three rows (or two plus friction), never two point contacts
// with four rows for three degrees of freedom, which would make the KKT matrix singular. Its heel and toe normal
// forces come from the sole's wrench (seed Eq. 19, see heel_toe_split in constrained_dynamics.hpp).
//
// add_sole also adds the sole's heel and toe as point contacts ("<sole>.heel", "<sole>.toe"), linked to the sole:
// a foot resting on its toe (phases I′, II′, IV) or landing on its heel (phase II) uses those points; a foot lying
// flat uses the sole. A sole and its own heel or toe are never active together (ConstrainedDynamics rejects such a
// set as redundant). Modes are plain data: the hybrid loop switches them, the solvers read them.
//
// Spatial contacts (ContactSpace::Spatial: 3-D, against the plane of the ground region under them, normal n,
// tangents t₁, t₂; ground.hpp):
//
//   mode       Point rows                          Sole rows (a convex polygon on the sole frame's x–y plane)
//   Sliding    normal; friction −K f_n û           normal, roll, pitch; friction −K f_n û at the centre of pressure
//   Sticking   normal, t₁, t₂                      normal, roll, pitch, t₁, t₂, yaw
//
// (û = ContactState::slip, a unit vector of the tangent plane: the slip direction.) The sagittal rows above are the
// planar special case of the same rows: tangent x only, rotation about y only. A spatial sole is one frame constraint
// (never its corners as point rows); add_sole_polygon also adds its corners as spatial point contacts
// ("<sole>.corner<k>") and its edges as line contacts ("<sole>.<edge name>"), the alternatives when the foot tips
// onto a corner or an edge. A line (spatial only) is a frame at the edge's midpoint, x along the edge, from heel to
// toe (−L/2, L/2): rows normal and the rotation about n × e that would lift one end (sliding), plus t₁, t₂ and yaw
// (sticking); it may roll about the edge.
#pragma once

#include <string>
#include <vector>

#include "heeltoe/model/model.hpp"

namespace heeltoe {

enum class ContactKind { Point, Sole, Line };
enum class ContactMode { Off, Sliding, Sticking };
enum class ContactSpace { Sagittal, Spatial };

const char* to_string(ContactKind kind);
const char* to_string(ContactMode mode);   // "off", "sliding", "sticking"

// One contact, fixed for a whole run.
struct Contact {
  std::string name;
  ContactKind kind = ContactKind::Point;
  int frame = -1;            // model frame it was made from
  int body = 0;              // model body it moves with
  Transform placement;       // Point: the point is placement.translation (body coordinates). Sole: the sole frame
                             // in body coordinates (origin on the sole, x toward the toe, z out of the foot)
  double heel = 0.0;         // Sole: heel position along the sole frame's x axis (m), heel < toe
  double toe = 0.0;          // Sole: toe position along the sole frame's x axis (m)
  int sole = -1;             // Point: index of the sole this point is the heel or toe of, −1 if none
  int heel_contact = -1;     // Sole: index of its heel point contact
  int toe_contact = -1;      // Sole: index of its toe point contact
  ContactSpace space = ContactSpace::Sagittal;
  // Spatial sole: the polygon's vertices in the sole frame's x–y plane (m, counter-clockwise seen from +z), the names
  // of its edges (edge k from vertex k to k+1), its corner point contacts, its area centroid (m) and torsion radius
  // ρ (m): the mean distance from the centroid over the area, so that the yaw-moment bound is K ρ f_n (sole_polygon.hpp).
  std::vector<Vector2> polygon;
  std::vector<std::string> edge_names;
  std::vector<int> corner_contacts;   // Sole: its corners; Line: the corners at its two ends
  std::vector<int> edge_contacts;     // Sole: its edges (line contacts)
  Vector2 centroid = Vector2::Zero();
  double torsion_radius = 0.0;
  bool spatial() const { return space == ContactSpace::Spatial; }

  // Body-coordinate positions of the sole's heel and toe (Sole only).
  Vector3 heel_point() const { return placement.act_point(Vector3(heel, 0.0, 0.0)); }
  Vector3 toe_point() const { return placement.act_point(Vector3(toe, 0.0, 0.0)); }
};

// The mode of one contact: plain data, switched by the hybrid loop.
struct ContactState {
  ContactMode mode = ContactMode::Off;
  int slip_direction = 0;    // Sliding: +1 when slipping toward +x, −1 toward −x (friction force −s K f_n)
  double anchor_x = 0.0;     // Sticking: world x (m) where the point (Sole: the sole frame origin) is held; the
                             // tangential row's position drift control and project_to_constraints use it
  // Spatial contacts: the slip direction û (world unit vector in the tangent plane; friction −K f_n û; the zero
  // vector: a direction not chosen yet, no friction force in this solve, as the mode choice's first trial), and where a
  // sticking contact is held: world position of the point (sole origin) and the sole's yaw in the tangent basis (rad).
  Vector3 slip = Vector3::Zero();
  Vector3 anchor = Vector3::Zero();
  double anchor_yaw = 0.0;

  static ContactState off() { return {}; }
  static ContactState sticking(double anchor_x) { return {ContactMode::Sticking, 0, anchor_x}; }
  static ContactState sliding(int direction) { return {ContactMode::Sliding, direction, 0.0}; }
  static ContactState sticking_at(const Vector3& anchor, double yaw = 0.0) {
    ContactState s{ContactMode::Sticking, 0, anchor.x()};
    s.anchor = anchor;
    s.anchor_yaw = yaw;
    return s;
  }
  static ContactState sliding_along(const Vector3& direction) {
    ContactState s{ContactMode::Sliding, 0, 0.0};
    s.slip = direction;
    return s;
  }
  bool active() const { return mode != ContactMode::Off; }
  // The same mode (and, sliding, the same direction: sagittal s; spatial û within 1e-9); anchors aside.
  bool same_mode(const ContactState& o) const {
    return mode == o.mode && (mode != ContactMode::Sliding ||
                              (slip_direction == o.slip_direction && (slip - o.slip).norm() <= 1e-9));
  }
};

// One ContactState per contact of a ContactSet, in the set's order.
using ContactModes = std::vector<ContactState>;

class ContactSet {
 public:
  ContactSet() = default;

  // A point contact at the origin of model frame `frame` (a link, joint, fixed link or point). Returns its index.
  // Throws ArgumentError if the name is taken, ModelError if the frame is unknown.
  int add_point(const Model& model, const std::string& name, const std::string& frame,
                ContactSpace space = ContactSpace::Sagittal);
  // A point contact at `point` (body coordinates) on model body `body`.
  int add_point(const Model& model, const std::string& name, int body, const Vector3& point,
                ContactSpace space = ContactSpace::Sagittal);
  // A spatial flat sole on model frame `frame`: the convex polygon `vertices` (sole frame x–y, m, counter-clockwise),
  // its edges named `edge_names` (one per edge, or empty: "edge<k>"), plus its corners as spatial point contacts
  // "<name>.corner<k>". Throws ArgumentError for fewer than 3 vertices, a polygon that is not convex and
  // counter-clockwise, or names of the wrong count.
  int add_sole_polygon(const Model& model, const std::string& name, const std::string& frame,
                       const std::vector<Vector2>& vertices, const std::vector<std::string>& edge_names = {});
  // A rectangular spatial sole: x from heel to toe, y from right to left (right < left); its edges are named "heel",
  // "right", "toe", "left" (for a left foot the right edge is the inner one) and its corners are
  // corner0 = (heel, right), corner1 = (toe, right), corner2 = (toe, left), corner3 = (heel, left).
  int add_sole_rectangle(const Model& model, const std::string& name, const std::string& frame, double heel,
                         double toe, double right, double left);
  // A flat sole on model frame `frame` with heel and toe at x = heel < toe along the frame's x axis, plus its two
  // point contacts "<name>.heel" and "<name>.toe". Returns the sole's index (the points follow it).
  int add_sole(const Model& model, const std::string& name, const std::string& frame, double heel, double toe);

  int size() const { return static_cast<int>(contacts_.size()); }
  const Contact& operator[](int i) const { return contacts_[i]; }
  const Contact& contact(int i) const { return contacts_[i]; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  int index(const std::string& name) const;     // throws ArgumentError naming the contact if unknown
  bool has(const std::string& name) const;
  // Contact i with the contacts that stand in for it when its foot tips or rolls, i first: a sole's heel and toe
  // points (sagittal), or its edges and corners (spatial); any other contact alone. Throws ArgumentError for an
  // index out of range.
  std::vector<int> with_alternatives(int i) const;

  // Constraint rows of contact i in a mode (Point: Sticking 2, Sliding 1; Sole: Sticking 3, Sliding 2; Off 0;
  // spatial Point: Sticking 3, Sliding 1; spatial Sole: Sticking 6, Sliding 3; Line: Sticking 5, Sliding 2).
  int rows(int i, ContactMode mode) const;
  // Rows when every contact sticks: the capacity the solvers allocate at construction.
  int max_rows() const;
  // Every contact Off.
  ContactModes all_off() const { return ContactModes(contacts_.size()); }
  // Throws ArgumentError if `modes` has the wrong size, a sagittal Sliding state has slip_direction other than ±1,
  // or a spatial one a slip that is neither a unit vector nor zero.
  void check(const ContactModes& modes, const char* function) const;
  // "right_sole:sticking left_sole.heel:sliding+" (active contacts only; "none" if all are off).
  std::string describe(const ContactModes& modes) const;

 private:
  int add(Contact c);
  std::vector<Contact> contacts_;
};

}  // namespace heeltoe
