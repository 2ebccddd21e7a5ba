// The toe biped's whole-body walking reference from a footstep plan (docs/toe_walking.md, "One step"): the CoM by
// ZMP preview of the cart-table (zmp_preview.hpp) on the plan's ZMP, the waist moved with the CoM (level, at the
// standing height), each ankle on the plan's trajectory and each leg's joints by the closed-form IK
// (kinematics/leg_ik.hpp, leg_ik_flat_foot: the sole flat and parallel to the waist), the toes at the standing
// angle. Sampled at the preview's time step, for a MotionReference (motion_reference.hpp).
//
// The ZMP reference is the plan's, under the ankles: the robot must start with its CoM over the ankles' midpoint
// (toe_biped_centred, below), at rest. (Standing with the CoM 3.4 cm ahead of the ankles, as toe_biped_standing's
// posture does, the pitch moment m g 0.034 ≈ 3 N m of two feet side by side cannot be a difference of their normal
// forces: the least-norm split gives each sole half of it, and the unloading foot's centre of pressure reached its
// toe edge at 13 % of its load — measured, the sole then chattered between flat and its toe edge.) The waist is corrected twice per sample for the legs'
// share of the CoM (the swing leg moves the CoM by a few mm): waist += (c_plan − c(q)) in x and y.
#pragma once

#include <vector>

#include "heeltoe/kinematics/leg_ik.hpp"
#include "heeltoe/planning/footstep_plan.hpp"
#include "heeltoe/planning/zmp_preview.hpp"

namespace heeltoe {

struct ToeBipedWalkReference {
  double time_step = 0.0;                        // s between samples, from t = 0
  std::vector<VectorX> configurations;           // q (nq) per sample
  std::vector<Eigen::Vector2d> zmp_reference;    // the ZMP reference fed to the preview (x, y; m) per sample
  CartTablePlan x, y;                            // the cart-table's plan per axis (absolute, m)
};

// The standing posture with the waist moved (level, legs by the closed form, feet where they stand) until the CoM is
// over the rear soles' origins' midpoint (within 1e-6 m, else SolverError).
VectorX toe_biped_centred(const Model& model, const VectorX& standing, const LegGeometry& leg = LegGeometry{});

// `standing`: the robot on both rear soles at the plan's start ankles, its CoM over their midpoint
// (toe_biped_centred; ArgumentError if it is more than 1 mm away); the
// preview's com_height is replaced by the standing CoM's height. Throws ArgumentError when a sample's ankle is out
// of the leg's reach (naming the time and the leg).
ToeBipedWalkReference plan_toe_biped_walk(const Model& model, const VectorX& standing, const FootstepPlan& plan,
                                          ZmpPreviewParameters preview, const LegGeometry& leg = LegGeometry{});

}  // namespace heeltoe
