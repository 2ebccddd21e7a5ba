// Where a contact is and how it moves relative to the ground: the kinematic guards of the hybrid loop.
//
// Gaps are heights above the ground region under the point (z − h(x), m; > 0 in the air). Velocities are world
// velocities. The pitch of a sole is the world rotation of its frame about +y (rad; > 0 when the toe points down),
// so the paper's sole angle q_e (toe up positive, seed 001 Eq. 14) is −pitch and its guard "q_e ≤ 0" (forefoot flat)
// is pitch ≥ 0 — or, for a foot standing on its heel, toe_gap ≤ 0.
//
// A spatial contact measures against the plane of the region under it: gap = n·p − d, normal_velocity = n·ṗ,
// tangential_velocity the tangential part of ṗ and slip_velocity its length (≥ 0: the slip speed); a spatial sole's
// heel and toe values stay zero (its corners are contacts of their own).
#pragma once

#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"
#include "heeltoe/model/data.hpp"

namespace heeltoe {

struct ContactKinematics {
  Vector3 position = Vector3::Zero();   // world position of the point, or of the sole frame origin (m)
  Vector3 velocity = Vector3::Zero();   // its world velocity (m/s)
  double gap = 0.0;                     // position.z − h(position.x) (m)
  double normal_velocity = 0.0;         // velocity.z (m/s): d(gap)/dt on flat ground
  double slip_velocity = 0.0;           // velocity.x (m/s): the sign sliding friction opposes (spatial: |v_t|)
  Vector3 tangential_velocity = Vector3::Zero();   // spatial: the velocity's part in the tangent plane (m/s)
  // Sole only (zero for points).
  double pitch = 0.0;                   // world pitch of the sole frame about +y (rad), toe down > 0
  double pitch_rate = 0.0;              // its rate (rad/s)
  Vector3 heel_position = Vector3::Zero(), toe_position = Vector3::Zero();   // world (m)
  double heel_gap = 0.0, toe_gap = 0.0;                                       // heights above the ground (m)
  double heel_normal_velocity = 0.0, toe_normal_velocity = 0.0;               // ż of heel and toe (m/s)
};

// The kinematics of one contact from the placements and twists of the last forward_kinematics(model, data, q, v)
// (ConstrainedDynamics::solve leaves them in data).
ContactKinematics contact_kinematics(const Model& model, const Data& data, const Contact& contact,
                                     const Ground& ground);

// Height above the ground of a point fixed on `body` at `point` (body coordinates), from the placements of the last
// forward_kinematics (m; against the plane of the region under it). Turnover detection for any frame:
// point_gap(data, f.body, f.placement.translation, ground).
double point_gap(const Data& data, int body, const Vector3& point, const Ground& ground);

// World pitch about +y (rad) of a rotation whose x axis is (cos θ, ·, −sin θ): atan2(−R(2,0), R(0,0)).
double pitch_angle(const Matrix3& rotation);

}  // namespace heeltoe
