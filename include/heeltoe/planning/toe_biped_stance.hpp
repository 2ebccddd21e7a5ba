// The 16-DOF toe biped (models/hernandez_biped/) on the ground: its split soles as spatial contacts, and a standing
// posture on a floating base (docs/toe_walking.md).
//
// Each foot's sole splits at the toe joint into two flat contacts of their own: the rear sole on the foot link (frame
// r_sole / l_sole, under the ankle), from the heel to the line under the toe joint, and the toe sole on the toe link
// (frame r_toe_sole / l_toe_sole, under the toe joint), from that line to the toe tip. The paper gives the foot's
// length (Table 3–4: ankle to toe joint 0.151 m forward, toe 0.0786 m) but not the heel nor the width: the heel
// 0.05 m behind the ankle and the width 0.08 m are assumed (ToeBipedSoleGeometry).
//
// Both soles of one foot flat and sticking at once would be a closed loop through the 1-DOF toe joint: 12 rows on the
// 7 coordinates of foot and toe, rank 7, a statically indeterminate split of the foot's load that a rigid-contact
// KKT system cannot decide (ConstrainedDynamics rejects it as redundant). So a foot stands on one of its soles at a
// time: flat on the rear sole with the toe bent up a little (ToeBipedStance::toe_up: its sole just above the ground),
// or on the toe sole with the heel lifted.
#pragma once

#include <array>

#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/kinematics/leg_ik.hpp"

namespace heeltoe {

struct ToeBipedSoleGeometry {
  double heel = 0.05;           // heel behind the ankle (m; assumed)
  double toe_joint = 0.151;     // ankle to the line under the toe joint, forward (m; README: l6 + l7)
  double toe_length = 0.0786;   // toe joint to toe tip (m; Table 4's link 4)
  double width = 0.08;          // sole width (m; assumed), centred under the ankle
};

// The four soles; index 0 is the right foot, 1 the left.
struct ToeBipedFeet {
  ContactSet set;
  std::array<int, 2> rear{{-1, -1}};   // "right_rear", "left_rear"
  std::array<int, 2> toe{{-1, -1}};    // "right_toe", "left_toe"
};
ToeBipedFeet toe_biped_feet(const Model& model, const ToeBipedSoleGeometry& geometry = {});

// Standing on both rear soles, flat, the waist level and centred over the ankles, the feet under the hips.
struct ToeBipedStance {
  double hip_height = 0.52;      // hip centre (yaw–roll axes) above the ankle centre (m; 0.5423 with straight legs)
  double toe_up = 2.0 * M_PI / 180.0;   // toe angle (rad, > 0: bent up), the toe sole's tip 2.7 mm above the ground
};
// q (nq) of `model` (the biped on a 3-D floating base) with both rear soles at height 0. Throws ArgumentError when
// the hip height is out of the leg's reach.
VectorX toe_biped_standing(const Model& model, const ToeBipedStance& stance,
                           const LegGeometry& leg = LegGeometry{});

}  // namespace heeltoe
