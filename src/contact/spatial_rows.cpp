// The constraint rows of a spatial contact (a 3-D point or a flat sole against the plane of its ground region).
#include <cmath>

#include "constraint_rows.hpp"
#include "heeltoe/algorithms/jacobian.hpp"
#include "heeltoe/core/error.hpp"

namespace heeltoe::detail {

// The angle of the x axis from t₁ toward t₂.
double yaw_in_plane(const Matrix3& rotation, const GroundPlane& plane) {
  return std::atan2(plane.tangent2().dot(rotation.col(0)), plane.tangent1().dot(rotation.col(0)));
}

int assemble_spatial_rows(const Model& model, const Data& data, ConstVectorRef v, bool with_bias, const Contact& c,
                          int index, const ContactState& state, const Ground& ground, RowBuffers& out, int r) {
  const Transform& body = data.body_placement[c.body];
  const Vector3 p = body.act_point(c.placement.translation);
  const GroundPlane& plane = ground.plane_under(p);
  const Vector3 n = plane.normal(), t1 = plane.tangent1(), t2 = plane.tangent2();
  const double friction = ground.friction(p.x());
  const bool sole = c.kind == ContactKind::Sole, line = c.kind == ContactKind::Line;
  const bool turns = sole || line, sticking = state.mode == ContactMode::Sticking;
  const Vector3 u = sticking ? Vector3::Zero() : state.slip;
  if (!sticking && !(std::abs(n.dot(u)) <= 1e-9))
    throw ArgumentError("constraint rows: spatial contact '" + c.name +
                        "' slides along a direction that is not in the ground's tangent plane");
  // World-aligned Jacobians at the point (sole: frame origin, [ω; ṗ]) and the biases γ = J̇ q̇ of one pass.
  Vector6 bias = Vector6::Zero();
  if (sole) {
    frame_jacobian_from_kinematics(model, data, c.frame, ReferenceFrame::World, out.frame_jacobian);
    out.point_jacobian = out.frame_jacobian.bottomRows<3>();
    if (with_bias) bias = frame_bias_acceleration(model, data, v, c.frame);
  } else if (line) {
    // A line: its body's angular rows (from its sole's frame), the linear rows at the edge's midpoint.
    frame_jacobian_from_kinematics(model, data, c.frame, ReferenceFrame::World, out.frame_jacobian);
    point_jacobian_from_kinematics(model, data, c.body, c.placement.translation, out.point_jacobian);
    if (with_bias) {
      bias.head<3>() = frame_bias_acceleration(model, data, v, c.frame).head<3>();
      bias.tail<3>() = point_bias_acceleration(model, data, v, c.body, c.placement.translation);
    }
  } else {
    point_jacobian_from_kinematics(model, data, c.body, c.placement.translation, out.point_jacobian);
    if (with_bias) bias.tail<3>() = point_bias_acceleration(model, data, v, c.body, c.placement.translation);
  }
  const Matrix3 rotation = body.rotation * c.placement.rotation;
  // One row: its Jacobian a·J_v + b·J_ω (J_ω of soles only), its force column, the wrench of a unit multiplier;
  // nonzero on the columns of the body's support path only, the only ones computed.
  auto row = [&](RowKind kind, const Vector3& linear, const Vector3& angular, double position, double coefficient,
                 const Vector3& force, const Vector3& torque) {
    out.jacobian.row(r).setZero();
    out.force_jacobian.row(r).setZero();
    for (int j = c.body; j > 0; j = model.parent(j))
      for (int col = model.v_index(j); col < model.v_index(j) + model.joint_nv(j); ++col) {
        const Vector3 velocity = out.point_jacobian.col(col);
        out.jacobian(r, col) = linear.dot(velocity);
        out.force_jacobian(r, col) = force.dot(velocity);
        if (!turns) continue;
        const Vector3 rotation_rate = out.frame_jacobian.col(col).head<3>();
        out.jacobian(r, col) += angular.dot(rotation_rate);
        out.force_jacobian(r, col) += torque.dot(rotation_rate);
      }
    out.bias[r] = linear.dot(bias.tail<3>()) + angular.dot(bias.head<3>());
    out.position[r] = position;
    out.contact[r] = index;
    out.kind[r] = kind;
    out.friction[r] = coefficient;
    out.force[r] = force;
    out.torque[r] = torque;
    ++r;
  };
  const Vector3 zero = Vector3::Zero();
  // Normal row: the distance to the plane; sliding, its force column carries the friction −K û (Eq. 10–11 in 3-D).
  row(RowKind::Normal, n, zero, plane.distance(p), friction, n - friction * u, zero);
  // Flat sole: roll and pitch, C = t_k · (n × z_s); sliding friction acts at the centre of pressure, whose yaw moment
  // about the origin is K (m₁ u₁ + m₂ u₂) (sole_polygon.hpp): the moment rows' columns carry it.
  if (sole) {
    const Vector3 tilt = n.cross(rotation.col(2));
    row(RowKind::Roll, zero, t1, t1.dot(tilt), 0.0, zero, t1 + friction * u.dot(t1) * n);
    row(RowKind::Pitch, zero, t2, t2.dot(tilt), 0.0, zero, t2 + friction * u.dot(t2) * n);
  }
  // Line (a foot on one edge, direction e in the plane): the rotation about b = n × e that would lift one end,
  // C = −n·e; friction at the centre of pressure s e has the yaw moment K m ((e × û)·n), m the b-row's multiplier.
  if (line) {
    const Vector3 edge = (rotation.col(0) - n.dot(rotation.col(0)) * n).normalized(), b = n.cross(edge);
    row(RowKind::Pitch, zero, b, -n.dot(rotation.col(0)), 0.0, zero, b + friction * edge.cross(u).dot(n) * n);
  }
  if (!sticking) return r;
  // Sticking: both tangents held at the anchor, and a sole's yaw at its anchor yaw.
  row(RowKind::Tangential, t1, zero, t1.dot(p - state.anchor), 0.0, t1, zero);
  row(RowKind::Tangential2, t2, zero, t2.dot(p - state.anchor), 0.0, t2, zero);
  if (turns) {
    const double yaw = std::remainder(yaw_in_plane(rotation, plane) - state.anchor_yaw, 2.0 * M_PI);
    row(RowKind::Yaw, zero, n, yaw, 0.0, zero, n);
  }
  return r;
}

}  // namespace heeltoe::detail
