// Contact kinematics: gaps, velocities and sole angles from the last forward kinematics.
#include "heeltoe/contact/contact_kinematics.hpp"

#include <cmath>

namespace heeltoe {

double pitch_angle(const Matrix3& r) { return std::atan2(-r(2, 0), r(0, 0)); }

double point_gap(const Data& data, int body, const Vector3& point, const Ground& ground) {
  const Vector3 p = data.body_placement[body].act_point(point);
  return ground.distance(p);   // z − h(x) on a flat region, bit for bit
}

ContactKinematics contact_kinematics(const Model&, const Data& data, const Contact& contact, const Ground& ground) {
  ContactKinematics k;
  const Transform& body = data.body_placement[contact.body];
  // World twist of the body at the world origin: [ω; v_O]; a point moves with v_O + ω × p.
  const Vector6 twist = body.act_motion(data.body_velocity[contact.body]);
  const Vector3 w = twist.head<3>(), v0 = twist.tail<3>();
  auto velocity_at = [&](const Vector3& p) { return Vector3(v0 + w.cross(p)); };

  k.position = body.act_point(contact.placement.translation);
  k.velocity = velocity_at(k.position);
  if (contact.spatial()) {
    // Against the plane under the point.
    const Vector3 n = ground.plane_under(k.position).normal();
    k.gap = ground.distance(k.position);
    k.normal_velocity = n.dot(k.velocity);
    k.tangential_velocity = k.velocity - k.normal_velocity * n;
    k.slip_velocity = k.tangential_velocity.norm();
    return k;
  }
  k.gap = k.position.z() - ground.height(k.position.x());
  k.normal_velocity = k.velocity.z();
  k.slip_velocity = k.velocity.x();
  if (contact.kind == ContactKind::Sole) {
    k.pitch = pitch_angle(body.rotation * contact.placement.rotation);
    k.pitch_rate = w.y();
    k.heel_position = body.act_point(contact.heel_point());
    k.toe_position = body.act_point(contact.toe_point());
    k.heel_gap = k.heel_position.z() - ground.height(k.heel_position.x());
    k.toe_gap = k.toe_position.z() - ground.height(k.toe_position.x());
    k.heel_normal_velocity = velocity_at(k.heel_position).z();
    k.toe_normal_velocity = velocity_at(k.toe_position).z();
  }
  return k;
}

}  // namespace heeltoe
