// A sole polygon's area, centroid and torsion radius, and the margins of a sole wrench to its admissible set.
#include "heeltoe/contact/sole_polygon.hpp"

#include <cmath>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

double cross2(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

// ∫ |r| dA over the triangle (0, a, b): in polar coordinates about 0 with h the distance to the line ab and s the
// signed position along it, ∫ ρ² dφ / 3 = (h³/6) [u √(1 + u²) + asinh u] from s_a/h to s_b/h.
double distance_integral(const Vector2& a, const Vector2& b) {
  const Vector2 e = (b - a).normalized();
  const double h = std::abs(cross2(e, a));   // |a × e|: the distance of the line from 0
  if (h == 0.0) return 0.0;
  auto f = [h](double s) {
    const double u = s / h;
    return u * std::sqrt(1.0 + u * u) + std::asinh(u);
  };
  return h * h * h / 6.0 * (f(e.dot(b)) - f(e.dot(a)));
}

}  // namespace

SolePolygonProperties sole_polygon_properties(const std::vector<Vector2>& v, const std::string& where) {
  const int n = static_cast<int>(v.size());
  if (n < 3 || n > kMaxSoleVertices)
    throw ArgumentError(where + ": a sole polygon needs 3 to " + std::to_string(kMaxSoleVertices) + " vertices, not " +
                        std::to_string(n));
  for (const Vector2& p : v)
    if (!p.allFinite()) throw ArgumentError(where + ": a vertex of the sole polygon is not finite");
  // Convex and counter-clockwise: every turn strictly to the left.
  for (int k = 0; k < n; ++k) {
    const Vector2 &a = v[k], &b = v[(k + 1) % n], &c = v[(k + 2) % n];
    if (!(cross2(b - a, c - b) > 0.0))
      throw ArgumentError(where + ": the sole polygon is not strictly convex and counter-clockwise at vertex " +
                          std::to_string((k + 1) % n));
  }
  // Area and centroid (shoelace), then ρ = (1/A) Σ_k ∫_{(c, v_k, v_k+1)} |r − c| dA.
  SolePolygonProperties out;
  Vector2 moment = Vector2::Zero();
  for (int k = 0; k < n; ++k) {
    const double w = cross2(v[k], v[(k + 1) % n]);
    out.area += 0.5 * w;
    moment += w * (v[k] + v[(k + 1) % n]) / 6.0;
  }
  out.centroid = moment / out.area;
  double integral = 0.0;
  for (int k = 0; k < n; ++k) integral += distance_integral(v[k] - out.centroid, v[(k + 1) % n] - out.centroid);
  out.torsion_radius = integral / out.area;
  return out;
}

int SoleWrenchMargins::weakest_edge() const {
  int best = 0;
  for (int k = 1; k < edges; ++k)
    if (edge[k] < edge[best]) best = k;
  return best;
}

SoleWrenchMargins sole_wrench_margins(const Contact& sole, const Matrix3& rotation, const ContactForce& f) {
  SoleWrenchMargins m;
  const Vector3 xs = rotation.col(0), ys = rotation.col(1), n = rotation.col(2);
  const double fn = f.normal;
  // f_n p from the moment of the pressure about the sole origin: τ_in-plane = f_n (−p_x y_s + p_y x_s).
  const Vector2 fn_p(-f.torque.dot(ys), f.torque.dot(xs));
  m.lift = fn;
  m.edges = sole.kind == ContactKind::Line ? 2 : static_cast<int>(sole.polygon.size());
  if (sole.kind == ContactKind::Line) {
    // A line's two ends: the centre of pressure between heel and toe along x_s.
    m.edge[0] = fn_p.x() - sole.heel * fn;
    m.edge[1] = sole.toe * fn - fn_p.x();
  }
  for (int k = 0; k < m.edges && sole.kind != ContactKind::Line; ++k) {
    const Vector2 &a = sole.polygon[k], &b = sole.polygon[(k + 1) % m.edges];
    const Vector2 inward = Vector2(-(b - a).y(), (b - a).x()).normalized();   // left of a → b
    m.edge[k] = inward.dot(fn_p) - inward.dot(a) * fn;
  }
  // Tangential force: the world force less its normal part.
  const Vector3 tangential = f.force - f.force.dot(n) * n;
  m.slip = f.friction * fn - tangential.norm();
  if (fn > 0.0) {
    m.center_of_pressure = fn_p / fn;
    const Vector3 p = m.center_of_pressure.x() * xs + m.center_of_pressure.y() * ys;
    const double yaw_about_p = f.torque.dot(n) - p.cross(tangential).dot(n);
    m.spin = f.friction * sole.torsion_radius * fn - std::abs(yaw_about_p);
  } else {
    m.spin = f.friction * sole.torsion_radius * fn;
  }
  return m;
}

Matrix3 contact_frame_rotation(const Contact& c, const Transform& body, const Ground& ground) {
  const Matrix3 rotation = body.rotation * c.placement.rotation;
  if (c.kind != ContactKind::Line) return rotation;
  const Vector3 n = ground.plane_under(body.act_point(c.placement.translation)).normal();
  const Vector3 e = (rotation.col(0) - n.dot(rotation.col(0)) * n).normalized();
  Matrix3 out;
  out << e, n.cross(e), n;
  return out;
}

}  // namespace heeltoe
