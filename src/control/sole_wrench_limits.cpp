// A planned sole wrench clamped into the sole's admissible set (control/sole_wrench_limits.hpp).
#include "heeltoe/control/sole_wrench_limits.hpp"

#include <algorithm>
#include <cmath>

namespace heeltoe {

namespace {

// The smallest distance of p inside the edges of the polygon (negative outside) and the inward normal of that edge.
double inner_distance(const std::vector<Vector2>& polygon, const Vector2& p, Vector2& inward) {
  double smallest = INFINITY;
  const int n = static_cast<int>(polygon.size());
  for (int k = 0; k < n; ++k) {
    const Vector2 edge = polygon[(k + 1) % n] - polygon[k];
    const Vector2 normal = Vector2(-edge.y(), edge.x()).normalized();   // counter-clockwise: inward is to the left
    const double d = normal.dot(p - polygon[k]);
    if (d < smallest) smallest = d, inward = normal;
  }
  return smallest;
}

}  // namespace

bool clamp_sole_wrench(const Contact& sole, const Matrix3& rotation, double friction, const SoleWrenchLimits& limits,
                       double min_normal, Vector3& force, Vector3& torque) {
  // In the sole's frame (z_s the ground's normal while the sole lies flat), as sole_wrench_margins reads it.
  const Vector3 normal = rotation.col(2);
  const double asked = force.dot(normal);
  // A sole being released keeps its pull; a loaded one asked to pull carries nothing.
  if (!(asked > 0.0) && min_normal == -INFINITY) return false;
  const double fn = std::max(asked, min_normal);
  if (!(fn > 0.0)) {
    force.setZero();
    torque.setZero();
    return true;
  }
  bool moved = fn != asked;
  const Vector3 xs = rotation.col(0), ys = rotation.col(1);
  // The centre of pressure, the tangential force and the yaw moment about the centre of pressure.
  Vector2 p(-torque.dot(ys) / fn, torque.dot(xs) / fn);
  Vector3 tangential = force - asked * normal;
  double yaw = torque.dot(normal) - (p.x() * xs + p.y() * ys).cross(tangential).dot(normal);
  // p onto the polygon shrunk by the margin: push it along the weakest edge's inward normal until every edge is
  // at the margin (one pass for a rectangle; a few for a polygon's corner regions).
  for (int pass = 0; pass < 16; ++pass) {
    Vector2 inward;
    const double d = inner_distance(sole.polygon, p, inward);
    if (d >= limits.cop_margin - 1e-15) break;
    p += (limits.cop_margin - d) * inward;
    moved = true;
  }
  Vector2 inward;
  if (inner_distance(sole.polygon, p, inward) < limits.cop_margin - 1e-12) p = sole.centroid;
  // The friction cone and the yaw bound, scaled.
  const double bound = limits.friction_scale * friction * fn, t = tangential.norm();
  if (t > bound) {
    tangential *= bound / t;
    moved = true;
  }
  const double yaw_bound = bound * sole.torsion_radius;
  if (std::abs(yaw) > yaw_bound) {
    yaw = std::copysign(yaw_bound, yaw);
    moved = true;
  }
  if (!moved) return false;
  // The wrench back at the origin: f_n and f_t, the moment of the pressure at p, the yaw moment about p.
  const Vector3 at = p.x() * xs + p.y() * ys;
  force = fn * normal + tangential;
  torque = fn * p.y() * xs - fn * p.x() * ys + (yaw + at.cross(tangential).dot(normal)) * normal;
  return true;
}

}  // namespace heeltoe
