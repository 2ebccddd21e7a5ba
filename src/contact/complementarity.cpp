// The complementarity conditions of one contact, and the enumeration with its tie-break.
#include "complementarity.hpp"

#include <algorithm>
#include <cmath>

#include "heeltoe/contact/sole_polygon.hpp"

namespace heeltoe::detail {

namespace {

// How hard a released point at the ground goes into it (N; 0 if it does not): approaching, or at rest and
// accelerating into it.
double into_ground(double gap, double normal, double normal_rate, const ComplementarityTolerances& tol, double weight,
                   double mass) {
  if (gap > tol.gap) return 0.0;
  if (normal < -tol.velocity) return -normal * weight;
  if (normal > tol.velocity) return 0.0;
  return normal_rate < -tol.acceleration ? -normal_rate * mass : 0.0;
}

}  // namespace

double complementarity_violation(const Contact& c, const ContactState& state, const ContactForce& f,
                                 const ContactMotion& m, bool heel_held, bool toe_held,
                                 const ComplementarityTolerances& tol, double weight, double mass) {
  double violation = 0.0;
  auto below = [&](double value, double slack, double scale) {
    if (value < -slack) violation += -value * scale;
  };
  if (!state.active()) {
    // Released: it must not go into the ground (a sole: neither its heel nor its toe, unless held).
    if (c.kind == ContactKind::Sole) {
      if (!heel_held) violation += into_ground(m.heel_gap, m.heel_normal, m.heel_normal_rate, tol, weight, mass);
      if (!toe_held) violation += into_ground(m.toe_gap, m.toe_normal, m.toe_normal_rate, tol, weight, mass);
    } else if (!heel_held) {
      violation += into_ground(m.gap, m.normal, m.normal_rate, tol, weight, mass);
    }
    return violation;
  }
  // Normal: the ground pushes (a sole: on its heel and on its toe, Eq. 19).
  below(f.normal, tol.force, 1.0);
  if (c.kind == ContactKind::Sole) {
    below(f.heel, tol.force, 1.0);
    below(f.toe, tol.force, 1.0);
  }
  if (state.mode == ContactMode::Sticking) {
    // Sticking: no slip, the force inside the cone.
    if (std::abs(m.slip) > tol.velocity) violation += std::abs(m.slip) * weight;
    below(f.friction_margin(), tol.force, 1.0);
  } else {
    // Sliding the way s says: s ẋ > 0, or ẋ = 0 and s ẍ ≥ 0 (it starts slipping that way).
    below(state.slip_direction * m.slip, tol.velocity, weight);
    if (std::abs(m.slip) <= tol.velocity) below(state.slip_direction * m.slip_rate, tol.acceleration, mass);
  }
  return violation;
}

double spatial_complementarity_violation(const Contact& c, const ContactState& state, const ContactForce& f,
                                         const ContactMotion& m, const Matrix3& rotation,
                                         const std::vector<char>& held, const ComplementarityTolerances& tol,
                                         double weight, double mass) {
  double violation = 0.0;
  auto below = [&](double value, double slack, double scale) {
    if (value < -slack) violation += -value * scale;
  };
  const bool sole = c.kind != ContactKind::Point;   // a sole or a line: margins, spin, ends
  if (!state.active()) {
    // Released: no point (a sole: no corner not held) goes into the ground.
    if (!sole) return held.empty() || !held[0] ? into_ground(m.gap, m.normal, m.normal_rate, tol, weight, mass) : 0.0;
    for (std::size_t k = 0; k < m.corner_gap.size(); ++k)
      if (!held[k]) violation += into_ground(m.corner_gap[k], m.corner_normal[k], m.corner_normal_rate[k], tol, weight, mass);
    return violation;
  }
  // Normal: the ground pushes; a sole's centre of pressure inside its polygon.
  below(f.normal, tol.force, 1.0);
  const SoleWrenchMargins margins = sole ? sole_wrench_margins(c, rotation, f) : SoleWrenchMargins();
  for (int k = 0; k < margins.edges; ++k) below(margins.edge[k], tol.force, 1.0);
  if (state.mode == ContactMode::Sticking) {
    // Sticking: no slip, no spin; the force in the cone, the yaw moment within its bound.
    if (m.slip_vector.norm() > tol.velocity) violation += m.slip_vector.norm() * weight;
    if (sole && std::abs(m.spin) > tol.velocity) violation += std::abs(m.spin) * weight;
    below(f.friction_margin(), tol.force, 1.0);
    if (sole) below(margins.spin, tol.force, 1.0);
    return violation;
  }
  // Sliding along û: the slip (at rest, its rate) a non-negative multiple of û.
  const bool moving = m.slip_vector.norm() > tol.velocity;
  const Vector3 w = moving ? m.slip_vector : m.slip_vector_rate;
  const double slack = moving ? tol.velocity : tol.acceleration, scale = moving ? weight : mass;
  below(state.slip.dot(w), slack, scale);
  const double across = (w - state.slip.dot(w) * state.slip).norm();
  if (across > slack) violation += across * scale;
  return violation;
}

std::vector<char> held_partners(const ContactSet& contacts, int i, const ContactModes& modes) {
  std::vector<char> held;
  held_partners(contacts, i, modes, held);
  return held;
}

void held_partners(const ContactSet& contacts, int i, const ContactModes& modes, std::vector<char>& held) {
  const Contact& c = contacts[i];
  held.clear();
  // Whether corner k of a spatial sole rests on an active partner: itself, or an edge that ends at it.
  auto corner_held = [&](const Contact& sole, int k) {
    if (modes[k].active()) return true;
    for (int e : sole.edge_contacts)
      if (modes[e].active() && (contacts[e].corner_contacts[0] == k || contacts[e].corner_contacts[1] == k)) return true;
    return false;
  };
  if (c.kind == ContactKind::Line) {
    const bool sole = modes[c.sole].active();
    held.push_back(static_cast<char>(sole || modes[c.corner_contacts[0]].active()));
    held.push_back(static_cast<char>(sole || modes[c.corner_contacts[1]].active()));
    return;
  }
  if (c.kind == ContactKind::Point) {
    held.push_back(0);
    if (c.sole < 0) return;
    const Contact& sole = contacts[c.sole];
    if (modes[c.sole].active()) {
      held[0] = 1;
      return;
    }
    if (!c.spatial()) return;
    for (int e : sole.edge_contacts)
      if (modes[e].active() && (contacts[e].corner_contacts[0] == i || contacts[e].corner_contacts[1] == i))
        held[0] = 1;
    return;
  }
  if (!c.spatial()) {
    held.push_back(static_cast<char>(modes[c.heel_contact].active()));
    held.push_back(static_cast<char>(modes[c.toe_contact].active()));
    return;
  }
  for (int k : c.corner_contacts) held.push_back(corner_held(c, k));
}

namespace {

// û ← w(û)/|w(û)| from the frictionless trial until it settles (false: a w vanishes, or no settling).
bool slip_fixed_point(ContactModes& modes, const std::vector<int>& open, const SlipMotion& motion, int iterations,
                      std::vector<Vector3>& w) {
  w.assign(modes.size(), Vector3::Zero());
  for (int i : open) modes[i].slip.setZero();
  for (int it = 0; it <= iterations; ++it) {
    if (!motion(modes, w)) return false;
    double change = 0.0;
    for (int i : open) {
      const double size = w[i].norm();
      if (!(size > 1e-12)) return false;
      const Vector3 next = w[i] / size;
      change = std::max(change, (next - modes[i].slip).norm());
      modes[i].slip = next;
    }
    if (it > 0 && change <= 1e-12) return true;
  }
  return false;
}

// One open direction û(φ) = cos φ t₁ + sin φ t₂: the roots of (û × w(û))·n with û·w > 0, bracketed on a grid of 72
// angles and bisected to 1e-14 rad. The first root found.
bool slip_angle_search(ContactModes& modes, int i, const Matrix3& basis, const SlipMotion& motion,
                       std::vector<Vector3>& w) {
  w.assign(modes.size(), Vector3::Zero());
  const auto residual = [&](double phi, double& along) {
    modes[i].slip = std::cos(phi) * basis.col(0) + std::sin(phi) * basis.col(1);
    if (!motion(modes, w)) return std::nan("");
    along = modes[i].slip.dot(w[i]);
    return modes[i].slip.cross(w[i]).dot(basis.col(2));
  };
  constexpr int kGrid = 72;
  double along = 0.0, previous_along = 0.0;
  double previous = residual(0.0, previous_along);
  for (int k = 1; k <= kGrid; ++k) {
    double lo = 2.0 * M_PI * (k - 1) / kGrid, hi = 2.0 * M_PI * k / kGrid;
    const double current = residual(hi, along);
    const bool bracket = std::isfinite(previous) && std::isfinite(current) && (previous <= 0.0) != (current <= 0.0);
    if (bracket && (along > 0.0 || previous_along > 0.0)) {
      double f_lo = previous;
      for (int it = 0; it < 60 && hi - lo > 1e-14; ++it) {
        const double mid = 0.5 * (lo + hi), f_mid = residual(mid, along);
        if (!std::isfinite(f_mid)) return false;
        if ((f_mid <= 0.0) == (f_lo <= 0.0)) lo = mid, f_lo = f_mid;
        else hi = mid;
      }
      residual(0.5 * (lo + hi), along);
      if (along > 0.0) return true;
      residual(hi, along);   // restore the grid's march
    }
    previous = current;
    previous_along = along;
  }
  return false;
}

}  // namespace

bool resolve_slip_directions(ContactModes& modes, const ContactSet& contacts, const std::vector<Matrix3>& bases,
                             const SlipMotion& motion, int iterations, SlipScratch* scratch) {
  SlipScratch local;
  SlipScratch& work = scratch ? *scratch : local;
  std::vector<int>& open = work.open;
  open.clear();
  for (int i = 0; i < contacts.size(); ++i)
    if (contacts[i].spatial() && modes[i].mode == ContactMode::Sliding && modes[i].slip == Vector3::Zero())
      open.push_back(i);
  if (open.empty()) return true;
  // The fixed point first (exact in one step where friction keeps the motion's direction), then, for one open
  // direction, the search over its angle.
  work.start = modes;
  if (slip_fixed_point(modes, open, motion, iterations, work.motion)) return true;
  modes = work.start;
  return open.size() == 1 && slip_angle_search(modes, open[0], bases[open[0]], motion, work.motion);
}

bool ranks_before(const RankedAssignment& a, const RankedAssignment& b) {
  if (a.rows != b.rows) return a.rows > b.rows;
  if (a.sticking != b.sticking) return a.sticking > b.sticking;
  return a.cost < b.cost;
}

std::vector<RankedAssignment> enumerate_assignments(const ContactModes& base,
                                                    const std::vector<CandidateGroup>& groups,
                                                    const std::function<bool(RankedAssignment&)>& evaluate,
                                                    int& tried) {
  std::vector<RankedAssignment> admissible;
  tried = 0;
  std::vector<int> choice(groups.size(), 0);
  // Every choice of one option per group (odometer order), its members off but for the option's active one; one
  // trial object for all (copied when admissible).
  RankedAssignment trial;
  for (;;) {
    ++tried;
    trial.modes = base;
    trial.rows = trial.sticking = 0;
    trial.cost = 0.0;
    trial.solution = -1;
    for (const CandidateGroup& g : groups)
      for (int member : g.members) trial.modes[member] = ContactState::off();
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (const auto& [contact, state] : groups[g].options[choice[g]].active) trial.modes[contact] = state;
    if (evaluate(trial)) admissible.push_back(trial);
    std::size_t g = 0;
    while (g < groups.size() && ++choice[g] == static_cast<int>(groups[g].options.size())) choice[g++] = 0;
    if (g == groups.size()) break;
  }
  // Best first; equal ranks keep the enumeration's order.
  std::stable_sort(admissible.begin(), admissible.end(), ranks_before);
  return admissible;
}

}  // namespace heeltoe::detail
