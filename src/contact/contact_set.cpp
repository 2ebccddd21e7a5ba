// ContactSet: named contacts on model frames, and the rows each mode activates.
#include "heeltoe/contact/contact_set.hpp"

#include <algorithm>
#include <cmath>

#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe {

const char* to_string(ContactKind kind) {
  return kind == ContactKind::Sole ? "sole" : kind == ContactKind::Line ? "line" : "point";
}

const char* to_string(ContactMode mode) {
  switch (mode) {
    case ContactMode::Off: return "off";
    case ContactMode::Sliding: return "sliding";
    case ContactMode::Sticking: return "sticking";
  }
  return "?";
}

int ContactSet::add(Contact c) {
  if (c.name.empty()) throw ArgumentError("ContactSet: a contact needs a name");
  if (has(c.name)) throw ArgumentError("ContactSet: a contact named '" + c.name + "' already exists");
  contacts_.push_back(std::move(c));
  return size() - 1;
}

int ContactSet::add_point(const Model& model, const std::string& name, const std::string& frame,
                          ContactSpace space) {
  const int f = model.frame_index(frame);
  Contact c;
  c.name = name;
  c.kind = ContactKind::Point;
  c.frame = f;
  c.body = model.frame(f).body;
  c.placement = model.frame(f).placement;
  c.space = space;
  return add(std::move(c));
}

int ContactSet::add_point(const Model& model, const std::string& name, int body, const Vector3& point,
                          ContactSpace space) {
  if (body < 1 || body >= model.nbodies())
    throw ArgumentError("ContactSet::add_point '" + name + "': body index " + std::to_string(body) +
                        " is not a moving body of model '" + model.name() + "'");
  if (!point.allFinite()) throw ArgumentError("ContactSet::add_point '" + name + "': the point is not finite");
  Contact c;
  c.name = name;
  c.kind = ContactKind::Point;
  c.body = body;
  c.placement = Transform::from_translation(point);
  c.space = space;
  return add(std::move(c));
}

int ContactSet::add_sole_polygon(const Model& model, const std::string& name, const std::string& frame,
                                 const std::vector<Vector2>& vertices, const std::vector<std::string>& edge_names) {
  const std::string where = "ContactSet::add_sole_polygon '" + name + "'";
  const SolePolygonProperties shape = sole_polygon_properties(vertices, where);
  const int n = static_cast<int>(vertices.size());
  if (!edge_names.empty() && static_cast<int>(edge_names.size()) != n)
    throw ArgumentError(where + ": " + std::to_string(edge_names.size()) + " edge names for " + std::to_string(n) +
                        " edges");
  const int f = model.frame_index(frame);
  if (model.frame(f).body == 0) throw ArgumentError(where + ": frame '" + frame + "' is fixed to the world");
  for (int k = 0; k < n; ++k)
    if (has(name + ".corner" + std::to_string(k))) throw ArgumentError(where + ": its corner names are taken");
  Contact s;
  s.name = name;
  s.kind = ContactKind::Sole;
  s.space = ContactSpace::Spatial;
  s.frame = f;
  s.body = model.frame(f).body;
  s.placement = model.frame(f).placement;
  s.polygon = vertices;
  for (int k = 0; k < n; ++k) {
    s.edge_names.push_back(edge_names.empty() ? "edge" + std::to_string(k) : edge_names[k]);
    if (has(name + "." + s.edge_names[k])) throw ArgumentError(where + ": its edge name '" + s.edge_names[k] + "' is taken");
  }
  s.centroid = shape.centroid;
  s.torsion_radius = shape.torsion_radius;
  // Heel and toe extents along the sole's x axis (the pitch split of Eq. 19 reads them).
  s.heel = s.toe = vertices[0].x();
  for (const Vector2& v : vertices) {
    s.heel = std::min(s.heel, v.x());
    s.toe = std::max(s.toe, v.x());
  }
  const int sole = add(s);
  // Its corners as spatial point contacts, linked to the sole.
  for (int k = 0; k < n; ++k) {
    Contact c;
    c.name = name + ".corner" + std::to_string(k);
    c.kind = ContactKind::Point;
    c.space = ContactSpace::Spatial;
    c.frame = f;
    c.body = s.body;
    c.placement = Transform::from_translation(s.placement.act_point(Vector3(vertices[k].x(), vertices[k].y(), 0.0)));
    c.sole = sole;
    const int corner = add(std::move(c));   // may move contacts_: index it afterwards
    contacts_[sole].corner_contacts.push_back(corner);
  }
  // Its edges as line contacts: a frame at the midpoint, x along the edge, z the sole's; ρ = L/4 (uniform pressure).
  for (int k = 0; k < n; ++k) {
    const Vector2 a = vertices[k], b = vertices[(k + 1) % n];
    const Vector2 e = (b - a).normalized();
    Matrix3 axes;
    axes << e.x(), -e.y(), 0.0, e.y(), e.x(), 0.0, 0.0, 0.0, 1.0;
    Contact l;
    l.name = name + "." + s.edge_names[k];
    l.kind = ContactKind::Line;
    l.space = ContactSpace::Spatial;
    l.frame = f;
    l.body = s.body;
    const Vector2 mid = 0.5 * (a + b);
    l.placement = s.placement * Transform(axes, Vector3(mid.x(), mid.y(), 0.0));
    l.toe = 0.5 * (b - a).norm();
    l.heel = -l.toe;
    l.torsion_radius = 0.5 * l.toe;
    l.sole = sole;
    l.corner_contacts = {contacts_[sole].corner_contacts[k], contacts_[sole].corner_contacts[(k + 1) % n]};
    const int line = add(std::move(l));
    contacts_[sole].edge_contacts.push_back(line);
  }
  return sole;
}

int ContactSet::add_sole_rectangle(const Model& model, const std::string& name, const std::string& frame,
                                   double heel, double toe, double right, double left) {
  if (!(std::isfinite(heel) && std::isfinite(toe) && std::isfinite(right) && std::isfinite(left) && heel < toe &&
        right < left))
    throw ArgumentError("ContactSet::add_sole_rectangle '" + name + "': needs finite heel < toe and right < left");
  return add_sole_polygon(model, name, frame,
                          {Vector2(heel, right), Vector2(toe, right), Vector2(toe, left), Vector2(heel, left)},
                          {"right", "toe", "left", "heel"});
}

int ContactSet::add_sole(const Model& model, const std::string& name, const std::string& frame, double heel,
                         double toe) {
  if (!(std::isfinite(heel) && std::isfinite(toe) && heel < toe))
    throw ArgumentError("ContactSet::add_sole '" + name + "': heel " + std::to_string(heel) + " must be before toe " +
                        std::to_string(toe) + " along the sole");
  const int f = model.frame_index(frame);
  if (model.frame(f).body == 0)
    throw ArgumentError("ContactSet::add_sole '" + name + "': frame '" + frame + "' is fixed to the world");
  if (has(name + ".heel") || has(name + ".toe"))
    throw ArgumentError("ContactSet::add_sole '" + name + "': its heel or toe name is already taken");
  Contact s;
  s.name = name;
  s.kind = ContactKind::Sole;
  s.frame = f;
  s.body = model.frame(f).body;
  s.placement = model.frame(f).placement;
  s.heel = heel;
  s.toe = toe;
  const int sole = add(s);
  // Its heel and toe as point contacts, linked both ways.
  Contact h;
  h.name = name + ".heel";
  h.kind = ContactKind::Point;
  h.frame = f;
  h.body = s.body;
  h.placement = Transform::from_translation(s.heel_point());
  h.sole = sole;
  Contact t = h;
  t.name = name + ".toe";
  t.placement = Transform::from_translation(s.toe_point());
  contacts_[sole].heel_contact = add(std::move(h));
  contacts_[sole].toe_contact = add(std::move(t));
  return sole;
}

int ContactSet::index(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (contacts_[i].name == name) return i;
  std::string known;
  for (const Contact& c : contacts_) known += (known.empty() ? "" : ", ") + c.name;
  throw ArgumentError("ContactSet: no contact named '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
}

bool ContactSet::has(const std::string& name) const {
  for (const Contact& c : contacts_)
    if (c.name == name) return true;
  return false;
}

std::vector<int> ContactSet::with_alternatives(int i) const {
  if (i < 0 || i >= size())
    throw ArgumentError("ContactSet::with_alternatives: contact index " + std::to_string(i) + " is not in the set (" +
                        std::to_string(size()) + " contacts)");
  const Contact& c = contacts_[i];
  std::vector<int> family{i};
  if (c.kind != ContactKind::Sole) return family;
  // A sagittal sole's heel and toe points; a spatial sole's edges, then its corners.
  for (int k : {c.heel_contact, c.toe_contact})
    if (k >= 0) family.push_back(k);
  family.insert(family.end(), c.edge_contacts.begin(), c.edge_contacts.end());
  family.insert(family.end(), c.corner_contacts.begin(), c.corner_contacts.end());
  return family;
}

int ContactSet::rows(int i, ContactMode mode) const {
  const bool sole = contacts_[i].kind == ContactKind::Sole, spatial = contacts_[i].spatial();
  if (contacts_[i].kind == ContactKind::Line) return mode == ContactMode::Off ? 0 : mode == ContactMode::Sliding ? 2 : 5;
  switch (mode) {
    case ContactMode::Off: return 0;
    case ContactMode::Sliding: return sole ? (spatial ? 3 : 2) : 1;
    case ContactMode::Sticking: return sole ? (spatial ? 6 : 3) : (spatial ? 3 : 2);
  }
  return 0;
}

int ContactSet::max_rows() const {
  int n = 0;
  for (int i = 0; i < size(); ++i) n += rows(i, ContactMode::Sticking);
  return n;
}

void ContactSet::check(const ContactModes& modes, const char* function) const {
  if (static_cast<int>(modes.size()) != size())
    throw ArgumentError(std::string(function) + ": modes has " + std::to_string(modes.size()) +
                        " entries, expected one per contact (" + std::to_string(size()) + ")");
  for (int i = 0; i < size(); ++i) {
    const ContactState& m = modes[i];
    if (contacts_[i].spatial()) {
      if (m.mode == ContactMode::Sliding && !(std::abs(m.slip.norm() - 1.0) <= 1e-9 || m.slip == Vector3::Zero()))
        throw ArgumentError(std::string(function) + ": spatial contact '" + contacts_[i].name +
                            "' is sliding along a slip direction that is not a unit vector");
      if (m.mode == ContactMode::Sticking && !(m.anchor.allFinite() && std::isfinite(m.anchor_yaw)))
        throw ArgumentError(std::string(function) + ": contact '" + contacts_[i].name + "' has a non-finite anchor");
      continue;
    }
    if (m.mode == ContactMode::Sliding && m.slip_direction != 1 && m.slip_direction != -1)
      throw ArgumentError(std::string(function) + ": contact '" + contacts_[i].name +
                          "' is sliding with slip_direction " + std::to_string(m.slip_direction) +
                          ", expected +1 or -1");
    if (m.mode == ContactMode::Sticking && !std::isfinite(m.anchor_x))
      throw ArgumentError(std::string(function) + ": contact '" + contacts_[i].name + "' has a non-finite anchor");
  }
}

std::string ContactSet::describe(const ContactModes& modes) const {
  std::string s;
  for (int i = 0; i < size() && i < static_cast<int>(modes.size()); ++i) {
    if (!modes[i].active()) continue;
    s += (s.empty() ? "" : " ") + contacts_[i].name + ":" + to_string(modes[i].mode);
    if (modes[i].mode == ContactMode::Sliding) s += contacts_[i].spatial() ? "~" : modes[i].slip_direction > 0 ? "+" : "-";
  }
  return s.empty() ? "none" : s;
}

}  // namespace heeltoe
