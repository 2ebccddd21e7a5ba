#include "heeltoe/scenarios/paper_labels.hpp"

namespace heeltoe {

int BipedFeet::leg_of(int contact) const {
  for (int leg = 0; leg < 2; ++leg)
    if (contact >= 0 && (contact == sole[leg] || contact == heel[leg] || contact == toe[leg])) return leg;
  return -1;
}

std::string paper_label(const Witness& w, const std::string& typed, const BipedFeet& feet, const ContactModes& modes,
                        int rear) {
  if (w.kind == WitnessKind::Turnover || w.kind == WitnessKind::RegionEdge) return typed;
  const int leg = feet.leg_of(w.index);
  if (leg < 0) return typed;
  const bool is_rear = leg == rear;
  const FootState mine = feet.foot(modes, leg), front = feet.foot(modes, 1 - rear);
  switch (w.kind) {
    // Fig. 6: the front heel reaching the ground from the air (z₆), the front sole turning flat from its heel (q_e).
    case WitnessKind::Gap:
      if (!is_rear && w.index == feet.heel[leg] && mine.support == FootSupport::Air) return "z6 <= 0";
      if (!is_rear && w.index == feet.toe[leg] && mine.support == FootSupport::Heel) return "q_e <= 0";
      return typed;
    // The rear heel lifting (F_R of Eq. 19), the rear toe lifting once the front foot is down (IV → I).
    case WitnessKind::HeelForce: return is_rear ? "F_R < 0" : typed;
    case WitnessKind::NormalForce:
      return is_rear && w.index == feet.toe[leg] && front.support != FootSupport::Air ? "f_n < 0" : typed;
    // The front sole's slip stopping (III → IV).
    case WitnessKind::Slip: return !is_rear && w.index == feet.sole[leg] ? "slip stops" : typed;
    default: return typed;
  }
}

bool is_heel_strike(const Witness& w, const BipedFeet& feet, const ContactModes& modes, int rear) {
  const int leg = feet.leg_of(w.index);
  return w.kind == WitnessKind::Gap && leg >= 0 && leg != rear && w.index == feet.heel[leg] &&
         feet.foot(modes, leg).support == FootSupport::Air;
}

int rear_after(const BipedFeet& feet, const ContactModes& modes, int rear) {
  if (feet.foot(modes, rear).support == FootSupport::Air && feet.foot(modes, 1 - rear).support != FootSupport::Air)
    return 1 - rear;
  return rear;
}

}  // namespace heeltoe
