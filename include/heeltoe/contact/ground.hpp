// Ground: piecewise-plane terrain with a friction ratio per region, as a scenario describes it.
//
// The ground is a list of regions along the walking direction x. Region i covers [x_begin_i, x_begin_{i+1}); the
// first region extends to −∞ and the last to +∞, so every x has exactly one region. Each region is flat and
// horizontal (normal +z), with its own height and its own friction ratio K (seed 001, Eq. 10: f_t = K f_n). A
// height difference between neighbouring regions is a step; the contact layer treats every contact against the
// region under its current x and never looks across a boundary, so a scenario that lets a contact cross a step
// should guard the crossing (region_index changes) in the hybrid loop.
//
// In 3-D a region may be an inclined plane of any heading: the plane through (0, 0, height) with unit normal n
// (`normal`, +z by default). Its tangent basis (t₁, t₂) is world x projected onto the plane (world y if n is along x),
// and t₂ = n × t₁; on a flat region t₁ = x, t₂ = y, n = z exactly. The sagittal contacts use the region's height and
// K only (they need n = +z); the spatial contacts use the plane (contact_set.hpp).
#pragma once

#include <string>
#include <vector>

#include "heeltoe/spatial/types.hpp"

namespace heeltoe {

// One plane stretch of ground.
struct GroundRegion {
  double x_begin = 0.0;    // world x where the region starts (m); ignored for the first region (−∞)
  double height = 0.0;     // world z of the surface at x = y = 0 (m)
  double friction = 0.5;   // friction ratio K ≥ 0 (dimensionless): |f_t| ≤ K f_n, sliding f_t = K f_n
  std::string name;        // optional label for logs ("carpet", "ice")
  Vector3 normal = Vector3::UnitZ();   // unit normal of the plane, n_z > 0 (world)
};

// The plane of a region in world coordinates: unit normal n, tangents t₁, t₂ (t₁ × t₂ = n), and offset d = n·p on it.
struct GroundPlane {
  Matrix3 basis = Matrix3::Identity();   // columns t₁, t₂, n
  double offset = 0.0;                   // n · (0, 0, height) (m)
  Vector3 tangent1() const { return basis.col(0); }
  Vector3 tangent2() const { return basis.col(1); }
  Vector3 normal() const { return basis.col(2); }
  // Signed distance of p above the plane (m, > 0 in the air).
  double distance(const Vector3& p) const { return normal().dot(p) - offset; }
};

class Ground {
 public:
  // Flat ground at height 0 with friction 0.5 everywhere (the paper's K).
  Ground();
  // Flat ground everywhere at `height` with friction ratio `friction`.
  Ground(double height, double friction);
  // Regions in increasing x_begin. Throws ArgumentError naming the region when the list is empty, x_begin does not
  // increase strictly, or a height or friction is not finite or a friction is negative, or a normal is not a finite
  // vector with n_z > 0 (it is normalised).
  explicit Ground(std::vector<GroundRegion> regions);
  // One inclined plane through (0, 0, height): it rises at `slope` (rad, [0, π/2)) toward the world heading `heading`
  // (rad about +z from +x), so its fall line points along −(cos heading, sin heading) in plan.
  static Ground inclined(double slope, double heading, double friction, double height = 0.0);

  // Index of the region that contains x (a point exactly at a boundary belongs to the region that starts there).
  int region_index(double x) const;
  double height(double x) const { return regions_[region_index(x)].height; }
  double friction(double x) const { return regions_[region_index(x)].friction; }
  const GroundRegion& region(int i) const { return regions_[i]; }
  const GroundPlane& plane(int i) const { return planes_[i]; }
  // The plane and friction under a world point (its region by p.x).
  const GroundPlane& plane_under(const Vector3& p) const { return planes_[region_index(p.x())]; }
  // Signed distance of p above the plane of the region under it (m): z − h on a flat region.
  double distance(const Vector3& p) const;
  const std::vector<GroundRegion>& regions() const { return regions_; }
  int nregions() const { return static_cast<int>(regions_.size()); }

 private:
  std::vector<GroundRegion> regions_;
  static GroundPlane plane_of(GroundRegion& region);   // normalises region.normal
  std::vector<GroundPlane> planes_;   // one per region
};

}  // namespace heeltoe
