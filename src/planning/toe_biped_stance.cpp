// The toe biped's split soles and its standing posture (planning/toe_biped_stance.hpp).
#include "heeltoe/planning/toe_biped_stance.hpp"

#include <string>

#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/planning/gait_ik.hpp"

namespace heeltoe {

ToeBipedFeet toe_biped_feet(const Model& model, const ToeBipedSoleGeometry& g) {
  if (!(g.heel >= 0.0 && g.toe_joint > 0.0 && g.toe_length > 0.0 && g.width > 0.0))
    throw ArgumentError("toe_biped_feet: sole geometry must be positive (heel >= 0)");
  ToeBipedFeet feet;
  const double half = 0.5 * g.width;
  // Rear sole from the heel to the line under the toe joint; toe sole from that line to the tip.
  feet.rear[0] = feet.set.add_sole_rectangle(model, "right_rear", "r_sole", -g.heel, g.toe_joint, -half, half);
  feet.toe[0] = feet.set.add_sole_rectangle(model, "right_toe", "r_toe_sole", 0.0, g.toe_length, -half, half);
  feet.rear[1] = feet.set.add_sole_rectangle(model, "left_rear", "l_sole", -g.heel, g.toe_joint, -half, half);
  feet.toe[1] = feet.set.add_sole_rectangle(model, "left_toe", "l_toe_sole", 0.0, g.toe_length, -half, half);
  return feet;
}

VectorX toe_biped_standing(const Model& model, const ToeBipedStance& stance, const LegGeometry& leg) {
  if (!(stance.toe_up >= 0.0 && stance.toe_up < M_PI / 3.0))
    throw ArgumentError("toe_biped_standing: toe_up must be in [0, 60°) (rad)");
  // Each leg by the closed form (leg_ik_flat_foot): the ankle straight below its hip.
  const LegIk ik = leg_ik_flat_foot(leg, Vector3(0.0, 0.0, -stance.hip_height));
  if (!ik.flags.reachable)
    throw ArgumentError("toe_biped_standing: hip_height " + std::to_string(stance.hip_height) +
                        " m is out of reach: " + ik.flags.message);
  VectorX q = model.neutral_configuration();
  const BipedLegs legs;
  for (const auto* names : {&legs.right, &legs.left})
    for (int k = 0; k < 8; ++k) q[model.q_index((*names)[k])] = ik.q[k];
  q[model.q_index(legs.right[7])] = q[model.q_index(legs.left[7])] = stance.toe_up;
  // The base lowered until the rear soles are at z = 0.
  Data data(model);
  forward_kinematics(model, data, q);
  const Frame& sole = model.frame(model.frame_index("r_sole"));
  q[2] -= data.body_placement[sole.body].act_point(sole.placement.translation).z();
  return q;
}

}  // namespace heeltoe
