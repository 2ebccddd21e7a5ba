// The contact simulator's spatial contacts: the witnesses of a 3-D foot (a sole with its corners and edges, or a lone
// point), their values and names, the members that touch the ground, and the slip direction of sliding contacts.
#include <algorithm>
#include <cmath>
#include <string>

#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/contact/projection.hpp"
#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"
#include "slip_direction.hpp"

namespace heeltoe {

namespace {

// The active member of a spatial sole's group (the contact set's group: the sole, its corners, its edges; one of
// them active at most), or −1.
int active_member(const ContactSet& contacts, int sole, const ContactModes& modes) {
  if (modes[sole].active()) return sole;
  for (int k : contacts[sole].corner_contacts)
    if (modes[k].active()) return k;
  for (int e : contacts[sole].edge_contacts)
    if (modes[e].active()) return e;
  return -1;
}

// Whether corner `corner` rests on the ground through the active member `active` (itself, or an edge ending there).
bool holds_corner(const ContactSet& contacts, int active, int corner) {
  if (active < 0) return false;
  if (active == corner) return true;
  const Contact& a = contacts[active];
  return a.kind == ContactKind::Line && (a.corner_contacts[0] == corner || a.corner_contacts[1] == corner);
}

}  // namespace

void ContactSimulator::add_spatial_witnesses(const Family& family, const ContactModes& modes,
                                             std::vector<Witness>& witnesses) const {
  // A lone point: its gap in the air, else the witnesses of its mode.
  if (family.point >= 0) {
    if (modes[family.point].active()) add_active_spatial_witnesses(family.point, modes[family.point], witnesses);
    else witnesses.push_back({WitnessKind::Gap, family.point});
    return;
  }
  // A sole: the gaps of the corners its active member does not hold (all four in the air), then that member's.
  const int active = active_member(contacts_, family.sole, modes);
  if (active != family.sole)
    for (int k : contacts_[family.sole].corner_contacts)
      if (!holds_corner(contacts_, active, k)) witnesses.push_back({WitnessKind::Gap, k});
  if (active >= 0) add_active_spatial_witnesses(active, modes[active], witnesses);
}

void ContactSimulator::add_active_spatial_witnesses(int c, const ContactState& state,
                                                    std::vector<Witness>& witnesses) const {
  const Contact& contact = contacts_[c];
  // Lift, and the centre of pressure inside a sole's edges or between a line's two ends.
  witnesses.push_back({WitnessKind::NormalForce, c});
  const int edges = contact.kind == ContactKind::Sole   ? static_cast<int>(contact.polygon.size())
                    : contact.kind == ContactKind::Line ? 2
                                                        : 0;
  for (int k = 0; k < edges; ++k) {
    Witness w{WitnessKind::CentreOfPressure, c};
    w.part = k;
    witnesses.push_back(w);
  }
  // Sticking: the friction cone, and a sole's or line's yaw bound.
  if (state.mode == ContactMode::Sticking) {
    witnesses.push_back({WitnessKind::FrictionMargin, c});
    if (edges > 0) witnesses.push_back({WitnessKind::Spin, c});
    return;
  }
  // Sliding: the slip along û₀, its turn, and the boundaries in x of the ground region under the contact (its
  // friction and plane change there), looked up the policy's gap slack ahead along the slip so that a contact that
  // has just crossed one belongs to the region beyond (as for the sagittal contacts).
  witnesses.push_back({WitnessKind::Slip, c});
  witnesses.push_back({WitnessKind::SlipTurn, c});
  const ContactKinematics k = contact_kinematics(model_, *data_, contact, ground_);
  const double ahead = state.slip.x() > 0.0 ? tolerances_.gap : state.slip.x() < 0.0 ? -tolerances_.gap : 0.0;
  const int region = ground_.region_index(k.position.x() + ahead);
  if (region > 0) witnesses.push_back({WitnessKind::RegionEdge, c, ground_.region(region).x_begin, 1.0});
  if (region + 1 < ground_.nregions())
    witnesses.push_back({WitnessKind::RegionEdge, c, ground_.region(region + 1).x_begin, -1.0});
}

double ContactSimulator::spatial_witness_value(const Witness& w, const ContactModes& modes) const {
  const Contact& c = contacts_[w.index];
  const ContactForce& force = dynamics_->force(w.index);
  switch (w.kind) {
    case WitnessKind::NormalForce: return force.normal;
    case WitnessKind::FrictionMargin: return force.friction_margin();
    case WitnessKind::CentreOfPressure:
    case WitnessKind::Spin: {
      // sole_wrench_margins: f_n (ν_k · p − h_k) of edge (end) k, K ρ f_n − |τ_n,p|.
      const Matrix3 rotation = contact_frame_rotation(c, data_->body_placement[c.body], ground_);
      const SoleWrenchMargins margins = sole_wrench_margins(c, rotation, force);
      return w.kind == WitnessKind::Spin ? margins.spin : margins.edge[w.part];
    }
    default: break;
  }
  // Kinematic witnesses: the gap, the slip along û₀ and the turn of û(v) from it, the region's boundaries.
  const ContactKinematics k = contact_kinematics(model_, *data_, c, ground_);
  const Vector3& committed = modes[w.index].slip;
  switch (w.kind) {
    case WitnessKind::Gap: return k.gap;
    case WitnessKind::Slip: return k.tangential_velocity.dot(committed);
    case WitnessKind::SlipTurn:
      return detail::sliding_direction(k.tangential_velocity, committed, tolerances_.velocity).dot(committed) -
             detail::kSlipTurnCosine;
    case WitnessKind::RegionEdge: return w.offset * (k.position.x() - w.edge);
    default: return 0.0;
  }
}

std::string ContactSimulator::describe_spatial(const Witness& w) const {
  const Contact& c = contacts_[w.index];
  switch (w.kind) {
    case WitnessKind::Gap: return c.name + " gap <= 0";
    case WitnessKind::NormalForce: return c.name + " f_n < 0";
    case WitnessKind::CentreOfPressure:
      return c.name + " tips onto " +
             contacts_[c.kind == ContactKind::Sole ? c.edge_contacts.at(w.part) : c.corner_contacts.at(w.part)].name;
    case WitnessKind::FrictionMargin: return c.name + " starts slipping";
    case WitnessKind::Spin: return c.name + " starts spinning";
    case WitnessKind::Slip: return c.name + " slip stops";
    case WitnessKind::SlipTurn: return c.name + " slip turns";
    case WitnessKind::RegionEdge: return c.name + " reaches the ground region at x = " + std::to_string(w.edge);
    default: return c.name + " " + to_string(w.kind);
  }
}

void ContactSimulator::add_touching_spatial(const Family& family, const ContactModes& modes,
                                            const std::vector<int>& closing, std::vector<int>& touching) const {
  // As for the sagittal feet (touches_ground), on the kinematics at (q_, v_).
  forward_kinematics(model_, *data_, q_, v_);
  auto touches = [&](int point) { return touches_ground(point, closing); };
  if (family.point >= 0) {
    if (modes[family.point].active() || touches(family.point)) touching.push_back(family.point);
    return;
  }
  // A sole: its active member (a sole brings its whole group), the corners that member holds, those that touch.
  // candidate_groups (the contact layer) closes them: two corners of an edge bring the edge, three the sole.
  const int active = active_member(contacts_, family.sole, modes);
  if (active >= 0) touching.push_back(active);
  if (active == family.sole) return;
  for (int k : contacts_[family.sole].corner_contacts)
    if (holds_corner(contacts_, active, k) || touches(k)) touching.push_back(k);
}

const ContactModes& ContactSimulator::with_current_slip(const ContactModes& modes) {
  // û(v) of every sliding spatial contact from the kinematics at (q_, v_) (slip_direction.hpp); the committed modes
  // stay as they are. The copy reuses solve_modes_'s storage: no allocation.
  bool sliding = false;
  for (int c = 0; c < contacts_.size() && !sliding; ++c)
    sliding = contacts_[c].spatial() && modes[c].mode == ContactMode::Sliding && modes[c].slip != Vector3::Zero();
  if (!sliding) return modes;
  forward_kinematics(model_, *data_, q_, v_);
  solve_modes_ = modes;
  for (int c = 0; c < contacts_.size(); ++c) {
    ContactState& state = solve_modes_[c];
    if (!contacts_[c].spatial() || state.mode != ContactMode::Sliding || state.slip == Vector3::Zero()) continue;
    const ContactKinematics k = contact_kinematics(model_, *data_, contacts_[c], ground_);
    state.slip = detail::sliding_direction(k.tangential_velocity, modes[c].slip, tolerances_.velocity);
  }
  return solve_modes_;
}

void ContactSimulator::reanchor_slip(int c) {
  // The slip has turned by 60° from û₀: û₀ ← û(v), the contact slides on.
  forward_kinematics(model_, *data_, q_, v_);
  const ContactKinematics k = contact_kinematics(model_, *data_, contacts_[c], ground_);
  modes_[c].slip = detail::sliding_direction(k.tangential_velocity, modes_[c].slip, tolerances_.velocity);
}

void ContactSimulator::settle_slip_onsets(const ContactModes& modes, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v) {
  // Each spatial contact that slides from rest (slip and spin below the velocity slack) held for one velocity
  // projection: its leftover tangential velocity removed in the kinetic metric; the committed modes stay sliding.
  if (!spatial_sliding_possible_) return;
  forward_kinematics(model_, *data_, q, v);
  ContactModes at_rest = modes;
  bool any = false;
  for (int c = 0; c < contacts_.size(); ++c) {
    const Contact& contact = contacts_[c];
    if (!contact.spatial() || modes[c].mode != ContactMode::Sliding || modes[c].slip == Vector3::Zero()) continue;
    const ContactKinematics k = contact_kinematics(model_, *data_, contact, ground_);
    const Transform& body = data_->body_placement[contact.body];
    const double spin = contact.kind == ContactKind::Point
                            ? 0.0
                            : std::abs(ground_.plane_under(k.position).normal().dot(
                                  body.rotation * data_->body_velocity[contact.body].head<3>())) *
                                  std::max(contact.torsion_radius, 0.5 * (contact.toe - contact.heel));
    if (k.tangential_velocity.norm() > tolerances_.velocity || spin > tolerances_.velocity) continue;
    at_rest[c] = ContactState::sticking_at(k.position);
    any = true;
  }
  if (!any) return;
  anchor_sticking_contacts(model_, *data_, contacts_, at_rest, q, ground_);
  project_to_constraints(model_, *data_, contacts_, at_rest, ground_, q, v);
}

}  // namespace heeltoe
