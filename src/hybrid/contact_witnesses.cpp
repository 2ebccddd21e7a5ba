// The contact simulator's witnesses: one per way its contact mode can end (a gap, a heel/toe or normal force, a
// friction margin, a slip speed, a region edge) and one per turnover point, with their names, scales and values.
#include <string>

#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/contact/contact_kinematics.hpp"
#include "heeltoe/hybrid/contact_simulator.hpp"

namespace heeltoe {

const char* to_string(WitnessKind kind) {
  switch (kind) {
    case WitnessKind::Gap: return "gap";
    case WitnessKind::HeelForce: return "heel force";
    case WitnessKind::ToeForce: return "toe force";
    case WitnessKind::NormalForce: return "normal force";
    case WitnessKind::FrictionMargin: return "friction margin";
    case WitnessKind::Slip: return "slip";
    case WitnessKind::RegionEdge: return "region edge";
    case WitnessKind::Turnover: return "turnover";
    case WitnessKind::CentreOfPressure: return "centre of pressure";
    case WitnessKind::Spin: return "spin";
    case WitnessKind::SlipTurn: return "slip turn";
  }
  return "?";
}

std::string ContactSimulator::describe(const Witness& w) const {
  if (w.kind == WitnessKind::Turnover) return "turnover: " + turnover_.at(w.index).frame;
  const Contact& c = contacts_[w.index];
  if (c.spatial()) return describe_spatial(w);
  switch (w.kind) {
    case WitnessKind::Gap: return c.name + " gap <= 0";
    case WitnessKind::HeelForce: return c.name + " F_R < 0";
    case WitnessKind::ToeForce: return c.name + " F_F < 0";
    case WitnessKind::NormalForce: return c.name + " f_n < 0";
    case WitnessKind::FrictionMargin: return c.name + " starts slipping";
    case WitnessKind::Slip: return c.name + " slip stops";
    case WitnessKind::RegionEdge: {
      const std::string who = c.kind != ContactKind::Sole ? c.name : c.name + (w.offset == c.heel ? " heel" : " toe");
      return who + " reaches the ground region at x = " + std::to_string(w.edge);
    }
    default: break;
  }
  return "?";
}

void ContactSimulator::rebuild_witnesses() {
  forward_kinematics(model_, *data_, q_, v_);
  witnesses_ = make_witnesses(modes_);
}

std::vector<Witness> ContactSimulator::make_witnesses(const ContactModes& modes) const {
  std::vector<Witness> witnesses;
  for (const Family& family : families_) {
    if (family.spatial) {
      add_spatial_witnesses(family, modes, witnesses);
      continue;
    }
    // Points in the air: their height. A foot in the air watches heel and toe; a foot on one end, the other end.
    std::vector<int> points, members;
    if (family.point >= 0) {
      if (!modes[family.point].active()) points = {family.point};
      members = {family.point};
    } else {
      if (!modes[family.sole].active())
        for (int p : {family.heel, family.toe})
          if (!modes[p].active()) points.push_back(p);
      members = {family.sole, family.heel, family.toe};
    }
    for (int point : points) witnesses.push_back({WitnessKind::Gap, point});
    // Active contacts: forces, friction, slip.
    for (int c : members) {
      const ContactState& state = modes[c];
      if (!state.active()) continue;
      if (contacts_[c].kind == ContactKind::Sole) {
        witnesses.push_back({WitnessKind::HeelForce, c});
        witnesses.push_back({WitnessKind::ToeForce, c});
      } else {
        witnesses.push_back({WitnessKind::NormalForce, c});
      }
      if (state.mode == ContactMode::Sticking) {
        witnesses.push_back({WitnessKind::FrictionMargin, c});
      } else {
        witnesses.push_back({WitnessKind::Slip, c});
        add_region_edges(c, state, witnesses);
      }
    }
  }
  for (int i = 0; i < static_cast<int>(turnover_.size()); ++i) witnesses.push_back({WitnessKind::Turnover, i});
  return witnesses;
}

void ContactSimulator::add_region_edges(int c, const ContactState& state, std::vector<Witness>& witnesses) const {
  // The next ground region in the slip direction: friction (and height) change there. A sliding sole lies flat, so
  // its heel and toe are at fixed offsets along x from its origin; each has its own edge.
  const ContactKinematics k = contact_kinematics(model_, *data_, contacts_[c], ground_);
  const bool sole = contacts_[c].kind == ContactKind::Sole;
  const double ends[2] = {contacts_[c].heel, contacts_[c].toe};
  for (int e = 0; e < (sole ? 2 : 1); ++e) {
    const double offset = sole ? ends[e] : 0.0;
    // (Looked up the policy's gap slack ahead: a point at an edge, to the event's tolerance, belongs to the region
    // beyond it.)
    const double x_end = k.position.x() + offset;
    const int region = ground_.region_index(x_end + tolerances_.gap * state.slip_direction);
    const int next = region + state.slip_direction;
    if (next < 0 || next >= ground_.nregions()) continue;
    const double edge = ground_.region(state.slip_direction > 0 ? next : region).x_begin;
    witnesses.push_back({WitnessKind::RegionEdge, c, edge, offset});
  }
}

void ContactSimulator::guards(double t, const double* x, double* g) {
  solve_once(t, x, true);
  witness_values(witnesses_, modes_, g);
}

void ContactSimulator::witness_values(const std::vector<Witness>& witnesses, const ContactModes& modes,
                                      double* g) const {
  for (std::size_t i = 0; i < witnesses.size(); ++i) {
    const Witness& w = witnesses[i];
    if (w.kind != WitnessKind::Turnover && contacts_[w.index].spatial()) {
      g[i] = spatial_witness_value(w, modes);
      continue;
    }
    switch (w.kind) {
      case WitnessKind::Gap: g[i] = contact_kinematics(model_, *data_, contacts_[w.index], ground_).gap; break;
      case WitnessKind::HeelForce: g[i] = dynamics_->force(w.index).heel; break;
      case WitnessKind::ToeForce: g[i] = dynamics_->force(w.index).toe; break;
      case WitnessKind::NormalForce: g[i] = dynamics_->force(w.index).normal; break;
      case WitnessKind::FrictionMargin: g[i] = dynamics_->force(w.index).friction_margin(); break;
      case WitnessKind::Slip:
        g[i] = modes[w.index].slip_direction *
               contact_kinematics(model_, *data_, contacts_[w.index], ground_).slip_velocity;
        break;
      case WitnessKind::RegionEdge:
        g[i] = modes[w.index].slip_direction *
               (w.edge - w.offset - contact_kinematics(model_, *data_, contacts_[w.index], ground_).position.x());
        break;
      case WitnessKind::Turnover: {
        const TurnoverPoint& p = turnover_[w.index];
        g[i] = point_gap(*data_, p.body, p.point, ground_);
        break;
      }
      default: break;   // spatial kinds: above
    }
  }
}

}  // namespace heeltoe
