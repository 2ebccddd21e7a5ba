// Ground planes (ground.hpp): a flat region's basis is the world's exactly; an incline's normal, tangents and
// distance; bad normals refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "heeltoe/contact/ground.hpp"
#include "heeltoe/core/error.hpp"

using namespace heeltoe;

TEST_CASE("ground planes: flat regions are the world's axes, inclines rise toward their heading", "[contact][spatial]") {
  const Ground flat(0.2, 0.5);
  CHECK(flat.plane(0).basis == Matrix3::Identity());
  CHECK(flat.distance(Vector3(3.0, -1.0, 0.7)) == 0.7 - 0.2);
  const double slope = 0.3, heading = 2.1;
  const Ground incline = Ground::inclined(slope, heading, 0.4, 0.1);
  const GroundPlane& p = incline.plane(0);
  const Vector3 uphill(std::cos(heading) * std::cos(slope), std::sin(heading) * std::cos(slope), std::sin(slope));
  CHECK(std::abs(p.normal().dot(uphill)) < 1e-15);             // the uphill line lies in the plane
  CHECK(std::abs(p.normal().z() - std::cos(slope)) < 1e-15);
  CHECK((p.basis.transpose() * p.basis - Matrix3::Identity()).norm() < 1e-15);
  CHECK(p.basis.determinant() > 0.0);
  CHECK(std::abs(Vector3::UnitX().cross(p.normal()).dot(p.tangent1())) < 1e-15);   // t₁: world x projected
  CHECK(p.tangent1().x() > 0.0);
  // The plane passes through (0, 0, height); a point 0.25 m along n above any point of it is 0.25 m away.
  const Vector3 on = Vector3(0.0, 0.0, 0.1) + 2.0 * uphill + 0.7 * p.tangent2();
  CHECK(std::abs(incline.distance(on + 0.25 * p.normal()) - 0.25) < 1e-15);
  GroundRegion down;
  down.normal = Vector3(0.0, 0.0, -1.0);
  CHECK_THROWS_AS(Ground({down}), ArgumentError);
  CHECK_THROWS_AS(Ground::inclined(2.0, 0.0, 0.5), ArgumentError);
}
