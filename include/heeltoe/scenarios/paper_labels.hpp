// Seed 001's names for the 9-link biped's events: the roles of its feet (rear, front), the labels of its witnesses
// ("z6 <= 0", "q_e <= 0", "F_R < 0", "f_n < 0", "slip stops"), its heel strikes and its step count. Names only:
// the contact simulator (hybrid/contact_simulator.hpp) knows none of them; the walker renders them at output.
//
// The rear foot is the one behind in the phase table (walking_phase.hpp). It changes at IV → I: when the rear foot
// has left the ground while the front one touches it, the roles swap (a step).
#pragma once

#include <string>

#include "heeltoe/hybrid/contact_witness.hpp"
#include "heeltoe/scenarios/walking_phase.hpp"

namespace heeltoe {

// The biped's feet in a contact set: per leg (0 right, 1 left), its sole and the sole's heel and toe points.
struct BipedFeet {
  int sole[2] = {-1, -1}, heel[2] = {-1, -1}, toe[2] = {-1, -1};
  FootState foot(const ContactModes& modes, int leg) const { return foot_state(modes, sole[leg], heel[leg], toe[leg]); }
  // The leg whose foot contact `contact` is (−1: none).
  int leg_of(int contact) const;
};

// The label of `witness` in the modes it watches, `rear` the rear leg; `typed` (the simulator's own name) where the
// paper has none.
std::string paper_label(const Witness& witness, const std::string& typed, const BipedFeet& feet,
                        const ContactModes& modes, int rear);

// Whether the witness is a heel strike: the heel of the front foot, in the air, closes (the paper's z6 ≤ 0).
bool is_heel_strike(const Witness& witness, const BipedFeet& feet, const ContactModes& modes, int rear);

// The rear leg after an event that committed `modes`: swapped when the rear foot is in the air and the front one
// touches the ground (IV → I).
int rear_after(const BipedFeet& feet, const ContactModes& modes, int rear);

}  // namespace heeltoe
