// Ground: piecewise-plane regions along x, each with its tangent basis.
#include "heeltoe/contact/ground.hpp"

#include <cmath>
#include <limits>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

Ground::Ground() : Ground(0.0, 0.5) {}

Ground::Ground(double height, double friction)
    : Ground(std::vector<GroundRegion>{GroundRegion{-std::numeric_limits<double>::infinity(), height, friction, ""}}) {}

Ground::Ground(std::vector<GroundRegion> regions) : regions_(std::move(regions)) {
  if (regions_.empty()) throw ArgumentError("Ground: the region list is empty");
  regions_.front().x_begin = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < regions_.size(); ++i) {
    const GroundRegion& r = regions_[i];
    const std::string where = "Ground: region " + std::to_string(i) + (r.name.empty() ? "" : " ('" + r.name + "')");
    if (!std::isfinite(r.height)) throw ArgumentError(where + " has a height that is not finite");
    if (!std::isfinite(r.friction) || r.friction < 0.0)
      throw ArgumentError(where + " has friction " + std::to_string(r.friction) + ", expected a finite value >= 0");
    if (i > 0 && !(std::isfinite(r.x_begin) && r.x_begin > regions_[i - 1].x_begin))
      throw ArgumentError(where + " starts at x = " + std::to_string(r.x_begin) +
                          ", which is not finite or not after the previous region's start");
    if (!r.normal.allFinite() || !(r.normal.z() > 0.0))
      throw ArgumentError(where + " has a normal that is not finite or does not point up (n_z <= 0)");
    planes_.push_back(plane_of(regions_[i]));
  }
}

GroundPlane Ground::plane_of(GroundRegion& r) {
  // n normalised; t₁ = world x projected on the plane (exactly x on flat ground), t₂ = n × t₁.
  GroundPlane p;
  if (r.normal == Vector3::UnitZ()) {
    p.offset = r.height;
    return p;
  }
  r.normal.normalize();
  const Vector3 n = r.normal;
  Vector3 t1 = Vector3::UnitX() - n.x() * n;
  if (t1.norm() < 1e-6) t1 = Vector3::UnitY() - n.y() * n;
  t1.normalize();
  p.basis.col(0) = t1;
  p.basis.col(1) = n.cross(t1);
  p.basis.col(2) = n;
  p.offset = n.z() * r.height;
  return p;
}

Ground Ground::inclined(double slope, double heading, double friction, double height) {
  if (!(std::isfinite(slope) && slope >= 0.0 && slope < 0.5 * M_PI) || !std::isfinite(heading))
    throw ArgumentError("Ground::inclined: slope " + std::to_string(slope) + " and heading " +
                        std::to_string(heading) + " must be finite, the slope in [0, pi/2)");
  GroundRegion r{-std::numeric_limits<double>::infinity(), height, friction, "incline"};
  // Rising toward (cos ψ, sin ψ): the normal leans the other way.
  r.normal = Vector3(-std::sin(slope) * std::cos(heading), -std::sin(slope) * std::sin(heading), std::cos(slope));
  return Ground(std::vector<GroundRegion>{r});
}

double Ground::distance(const Vector3& p) const {
  const int i = region_index(p.x());
  if (regions_[i].normal == Vector3::UnitZ()) return p.z() - regions_[i].height;
  return planes_[i].distance(p);
}

int Ground::region_index(double x) const {
  // Last region whose start is ≤ x (few regions: a linear scan from the end).
  for (int i = nregions() - 1; i > 0; --i)
    if (x >= regions_[i].x_begin) return i;
  return 0;
}

}  // namespace heeltoe
