// The seven walking phases of seed 001 (Fig. 6) as names for combinations of contact modes.
//
// Each foot has three contacts in the ContactSet (its sole and the sole's heel and toe points, at most one active).
// Its FootState says which one touches and how. A phase is a pair (rear foot, front foot), looked up in one table:
//
//   phase   rear (stance) foot      front (swing) foot
//   I       flat, sticking          air
//   I'      toe, sticking           air
//   II      flat, sticking          heel, sliding forward
//   II'     toe, sticking           heel, sliding forward
//   III     flat, sticking          flat, sliding forward
//   III'    toe, sticking           flat, sliding forward
//   IV      toe, sticking           flat, sticking
//
// Any other pair is named from its parts, "rear <state> + front <state>" (e.g. "rear flat sticking + front flat
// sticking", "rear air + front air"), never forced into one of the seven. States: "air", "<where> sticking",
// "<where> sliding forward|back" with <where> one of flat, heel, toe. "Forward" is world +x, the walking direction.
#pragma once

#include <string>

#include "heeltoe/contact/contact_set.hpp"

namespace heeltoe {

enum class FootSupport { Air, Flat, Heel, Toe };

struct FootState {
  FootSupport support = FootSupport::Air;
  ContactMode mode = ContactMode::Off;   // of the touching contact (Off in the air)
  int slip_direction = 0;                // Sliding: +1 forward, −1 back
  bool operator==(const FootState& o) const {
    return support == o.support && mode == o.mode &&
           (mode != ContactMode::Sliding || slip_direction == o.slip_direction);
  }
  bool operator!=(const FootState& o) const { return !(*this == o); }
};

// The state of the foot whose contacts are (sole, heel, toe) in `modes`. Throws ArgumentError if more than one
// of them is active.
FootState foot_state(const ContactModes& modes, int sole, int heel, int toe);

// "air", "flat sticking", "heel sliding forward", "toe sliding back", …
std::string describe(const FootState& foot);

// "I", "I'", "II", "II'", "III", "III'", "IV", or "rear <state> + front <state>".
std::string phase_name(const FootState& rear, const FootState& front);

// True if the name is one of the seven phases of Fig. 6.
bool is_paper_phase(const std::string& name);

}  // namespace heeltoe
