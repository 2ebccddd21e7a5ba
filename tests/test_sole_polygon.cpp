// Sole polygons (sole_polygon.hpp): area, centroid and torsion radius against closed forms and a fine quadrature;
// the wrench margins against a wrench of known centre of pressure; bad polygons refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "heeltoe/contact/sole_polygon.hpp"
#include "heeltoe/core/error.hpp"

using namespace heeltoe;

TEST_CASE("a sole polygon's torsion radius is the mean distance from its centroid", "[contact][spatial]") {
  // Rectangle with half-sides A, B, diagonal D: (1/(AB)) ∫₀^A∫₀^B r = (2ABD + A³ ln((B+D)/A) + B³ ln((A+D)/B))/(6AB).
  const double a = 0.13, b = 0.05, d = std::hypot(a, b);
  const double expected = (2 * a * b * d + a * a * a * std::log((b + d) / a) + b * b * b * std::log((a + d) / b)) /
                          (6 * a * b);
  const SolePolygonProperties r = sole_polygon_properties(
      {Vector2(-a + 0.02, -b), Vector2(a + 0.02, -b), Vector2(a + 0.02, b), Vector2(-a + 0.02, b)}, "test");
  CHECK(std::abs(r.area - 4 * a * b) < 1e-15);
  CHECK((r.centroid - Vector2(0.02, 0.0)).norm() < 1e-15);
  CHECK(std::abs(r.torsion_radius - expected) < 1e-14);
  // A triangle against a midpoint quadrature of (1/A) ∫ |r − c| on a 2000 × 2000 grid.
  const std::vector<Vector2> tri{Vector2(0.0, 0.0), Vector2(0.3, 0.05), Vector2(0.1, 0.2)};
  const SolePolygonProperties t = sole_polygon_properties(tri, "test");
  double sum = 0.0, area = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vector2 p((i + 0.5) * 0.3 / n, (j + 0.5) * 0.2 / n);
      auto left = [&](const Vector2& u, const Vector2& w) { return (w - u).x() * (p - u).y() - (w - u).y() * (p - u).x() >= 0; };
      if (left(tri[0], tri[1]) && left(tri[1], tri[2]) && left(tri[2], tri[0])) sum += (p - t.centroid).norm(), area += 1;
    }
  CHECK(std::abs(sum / area - t.torsion_radius) < 1e-4 * t.torsion_radius);
  CHECK(std::abs(t.area - 0.5 * (0.3 * 0.2 - 0.05 * 0.1)) < 1e-15);
}

TEST_CASE("bad sole polygons are refused, naming the sole", "[contact][spatial]") {
  CHECK_THROWS_WITH(sole_polygon_properties({Vector2(0, 0), Vector2(1, 0)}, "sole 'x'"), Catch::Contains("sole 'x'"));
  // Clockwise, and not convex.
  CHECK_THROWS_AS(sole_polygon_properties({Vector2(0, 0), Vector2(0, 1), Vector2(1, 1), Vector2(1, 0)}, "s"), ArgumentError);
  CHECK_THROWS_AS(sole_polygon_properties({Vector2(0, 0), Vector2(1, 0), Vector2(0.2, 0.2), Vector2(0, 1)}, "s"), ArgumentError);
  CHECK_THROWS_AS(sole_polygon_properties({Vector2(0, 0), Vector2(1, 0), Vector2(NAN, 1)}, "s"), ArgumentError);
}

TEST_CASE("a sole wrench's margins: centre of pressure, edges, slip and spin", "[contact][spatial]") {
  // A sole turned by 0.3 rad about z; a normal force f at the sole point p, a tangential force and a yaw moment about
  // p: the margins are f times the distance of p to each edge, K f − |f_t| and K ρ f − |τ_p|.
  Contact sole;
  sole.kind = ContactKind::Sole;
  sole.space = ContactSpace::Spatial;
  sole.polygon = {Vector2(-0.1, -0.05), Vector2(0.15, -0.05), Vector2(0.15, 0.05), Vector2(-0.1, 0.05)};
  sole.torsion_radius = sole_polygon_properties(sole.polygon, "s").torsion_radius;
  const Matrix3 r = Eigen::AngleAxisd(0.3, Vector3::UnitZ()).toRotationMatrix();
  const Vector2 p(0.1, -0.02);
  const double fn = 300.0;
  const Vector3 ft = r * Vector3(40.0, -20.0, 0.0), pw = r * Vector3(p.x(), p.y(), 0.0);
  const double yaw_about_p = 3.0;
  ContactForce f;
  f.active = true;
  f.normal = fn;
  f.friction = 0.6;
  f.force = ft + fn * r.col(2);
  f.torque = pw.cross(f.force) + yaw_about_p * r.col(2);
  const SoleWrenchMargins m = sole_wrench_margins(sole, r, f);
  CHECK((m.center_of_pressure - p).norm() < 1e-14);
  CHECK(m.edges == 4);
  CHECK(std::abs(m.edge[0] - fn * (p.y() + 0.05)) < 1e-12);   // right edge y = −0.05
  CHECK(std::abs(m.edge[1] - fn * (0.15 - p.x())) < 1e-12);   // toe
  CHECK(std::abs(m.edge[2] - fn * (0.05 - p.y())) < 1e-12);   // left
  CHECK(std::abs(m.edge[3] - fn * (p.x() + 0.1)) < 1e-12);    // heel
  CHECK(m.weakest_edge() == 0);   // the right edge, 0.03 m from p
  CHECK(std::abs(m.slip - (0.6 * fn - std::hypot(40.0, 20.0))) < 1e-12);
  CHECK(std::abs(m.spin - (0.6 * sole.torsion_radius * fn - yaw_about_p)) < 1e-12);
  CHECK(m.lift == fn);
}
