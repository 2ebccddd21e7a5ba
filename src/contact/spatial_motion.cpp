// The motion of a spatial contact that the complementarity conditions judge: gap, normal and tangential motion of its
// point, a sole's spin and its corners.
#include "complementarity.hpp"

namespace heeltoe::detail {

ContactMotion spatial_motion(const Data& data, const Contact& c, const Ground& ground, bool with_rates) {
  ContactMotion m;
  spatial_motion(data, c, ground, with_rates, m);
  return m;
}

void spatial_motion(const Data& data, const Contact& c, const Ground& ground, bool with_rates, ContactMotion& m) {
  // Every field written again; the corner lists keep their capacity.
  m.gap = m.heel_gap = m.toe_gap = m.slip = m.slip_rate = m.normal = m.normal_rate = 0.0;
  m.heel_normal = m.heel_normal_rate = m.toe_normal = m.toe_normal_rate = m.spin = 0.0;
  m.slip_vector.setZero();
  m.slip_vector_rate.setZero();
  m.corner_gap.clear();
  m.corner_normal.clear();
  m.corner_normal_rate.clear();
  const Transform& body = data.body_placement[c.body];
  const Vector6 twist = body.act_motion(data.body_velocity[c.body]);   // world, at the world origin
  const Vector3 w = twist.head<3>(), v0 = twist.tail<3>();
  const Vector3 p = body.act_point(c.placement.translation);
  const GroundPlane& plane = ground.plane_under(p);
  const Vector3 n = plane.normal();
  // The point (sole: its origin): gap, normal velocity, tangential velocity, and their rates.
  const Vector3 velocity = v0 + w.cross(p);
  m.gap = plane.distance(p);
  m.normal = n.dot(velocity);
  m.slip_vector = velocity - m.normal * n;
  if (with_rates) {
    const Vector3 a = point_acceleration(data, c.body, c.placement.translation);
    m.normal_rate = n.dot(a);
    m.slip_vector_rate = a - m.normal_rate * n;
  }
  if (c.kind == ContactKind::Point) return;
  // A sole: its spin about n and each corner's gap and normal motion (a line: its two ends).
  m.spin = n.dot(w);
  const int corners = c.kind == ContactKind::Line ? 2 : static_cast<int>(c.polygon.size());
  for (int k = 0; k < corners; ++k) {
    const Vector2 corner = c.kind == ContactKind::Line ? Vector2(k == 0 ? c.heel : c.toe, 0.0) : c.polygon[k];
    const Vector3 local = c.placement.act_point(Vector3(corner.x(), corner.y(), 0.0));
    const Vector3 x = body.act_point(local);
    m.corner_gap.push_back(ground.distance(x));
    m.corner_normal.push_back(ground.plane_under(x).normal().dot(v0 + w.cross(x)));
    m.corner_normal_rate.push_back(with_rates ? ground.plane_under(x).normal().dot(point_acceleration(data, c.body, local)) : 0.0);
  }
}

}  // namespace heeltoe::detail
