// Keeping a controller's planned sole wrench inside the sole's admissible set, with margins (docs/toe_walking.md,
// "Wrench limits").
//
// A flat sole's wrench (force f and moment τ at the sole frame origin, world coordinates) is admissible while its
// normal force f_n = f·z_s ≥ 0, its centre of pressure p (f_n p = (−τ·y_s, τ·x_s), sole coordinates) is inside the
// polygon, |f_t| ≤ K f_n and the yaw moment about p, τ_n,p = τ·n − (p × f_t)·n, is within K ρ f_n
// (contact/sole_polygon.hpp). clamp_sole_wrench moves a wrench with f_n > 0 to the nearest point of the set shrunk
// by the limits: p onto the polygon shrunk by `cop_margin` (Euclidean projection, edge by edge; the centroid when
// the margin leaves nothing), f_t scaled to friction_scale K f_n, τ_n,p clipped to friction_scale K ρ f_n, after
// f_n is raised to `min_normal` (N, ≥ 0; a wrench whose f_n is then still 0 becomes zero). With min_normal = −∞ (a
// sole being released) a wrench with f_n ≤ 0 is left as it is.
#pragma once

#include "heeltoe/contact/contact_set.hpp"

namespace heeltoe {

struct SoleWrenchLimits {
  double cop_margin = 0.01;      // the centre of pressure stays this far inside every edge (m, ≥ 0)
  double friction_scale = 0.8;   // the fraction of the friction cone and of the yaw bound used (0 < s ≤ 1)
  double min_load_share = 0.05;  // a fully loaded sole presses with at least this share of the mean normal force
  bool active = true;            // false: no wrench is clamped (the plain split, e.g. to compare with it)
};

// Clamps (force, torque) of spatial sole `sole` whose frame has world rotation `rotation` (its z axis the normal:
// the sole lies flat), on ground of friction coefficient `friction`. Returns whether it moved the wrench. No
// allocation.
bool clamp_sole_wrench(const Contact& sole, const Matrix3& rotation, double friction, const SoleWrenchLimits& limits,
                       double min_normal, Vector3& force, Vector3& torque);

}  // namespace heeltoe
