// The toe biped's walking reference from a footstep plan (planning/toe_biped_walk.hpp).
#include "heeltoe/planning/toe_biped_walk.hpp"

#include <array>
#include <cmath>
#include <string>

#include "heeltoe/algorithms/center_of_mass.hpp"
#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/planning/gait_ik.hpp"

namespace heeltoe {

namespace {

// Where the standing robot's hips and ankles are, relative to its base and its soles (world-aligned: level waist,
// flat feet).
struct StandingGeometry {
  std::array<Vector3, 2> hip_from_base;    // hip centre (yaw–roll axes) − base origin
  std::array<Vector3, 2> ankle_from_sole;  // ankle centre − rear sole frame origin
  std::array<double, 2> toe{{0.0, 0.0}};   // the toe angles
};

StandingGeometry standing_geometry(const Model& model, Data& data, const VectorX& q, const LegGeometry& leg) {
  forward_kinematics(model, data, q);
  const BipedLegs legs;
  const auto point = [&](const std::string& frame) {
    const Frame& f = model.frame(model.frame_index(frame));
    return Vector3(data.body_placement[f.body].act_point(f.placement.translation));
  };
  StandingGeometry g;
  for (int side = 0; side < 2; ++side) {
    const Vector3 ankle = point(side == 0 ? legs.right_ankle : legs.left_ankle);
    const Vector3 sole = point(side == 0 ? "r_sole" : "l_sole");
    g.ankle_from_sole[side] = ankle - sole;
    // The closed form's hip centre: at the base's height, l1 to the side (as toe_biped_standing places it).
    g.hip_from_base[side] = Vector3(0.0, side == 0 ? -leg.hip_lateral : leg.hip_lateral, 0.0);
    g.toe[side] = q[model.q_index((side == 0 ? legs.right : legs.left)[7])];
  }
  return g;
}

// The whole-body q with the base at `base` (level) and each ankle centre at `ankles` (world), by the closed form.
VectorX posture(const Model& model, const VectorX& standing, const StandingGeometry& g, const Vector3& base,
                const std::array<Vector3, 2>& ankles, const LegGeometry& leg, double t) {
  VectorX q = standing;
  q.head<3>() = base;
  const BipedLegs legs;
  for (int side = 0; side < 2; ++side) {
    const LegIk ik = leg_ik_flat_foot(leg, ankles[side] - (base + g.hip_from_base[side]));
    if (!ik.flags.reachable)
      throw ArgumentError("plan_toe_biped_walk: at t = " + std::to_string(t) + " s the " +
                          (side == 0 ? "right" : "left") + " ankle is out of reach: " + ik.flags.message);
    const std::vector<std::string>& names = side == 0 ? legs.right : legs.left;
    for (int k = 0; k < 7; ++k) q[model.q_index(names[k])] = ik.q[k];
    q[model.q_index(names[7])] = g.toe[side];
  }
  return q;
}

}  // namespace

VectorX toe_biped_centred(const Model& model, const VectorX& standing, const LegGeometry& leg) {
  Data data(model);
  const StandingGeometry g = standing_geometry(model, data, standing, leg);
  std::array<Vector3, 2> ankles;
  Eigen::Vector2d midpoint = Eigen::Vector2d::Zero();
  forward_kinematics(model, data, standing);
  for (int side = 0; side < 2; ++side) {
    const Frame& sole = model.frame(model.frame_index(side == 0 ? "r_sole" : "l_sole"));
    const Vector3 origin = data.body_placement[sole.body].act_point(sole.placement.translation);
    ankles[side] = origin + g.ankle_from_sole[side];
    midpoint += 0.5 * origin.head<2>();
  }
  // The waist moved by the CoM's offset, until it is within 1e-9 m (each pass leaves a third of it: the legs stay).
  VectorX q = standing;
  for (int pass = 0; pass < 40; ++pass) {
    const Vector3& com = center_of_mass(model, data, q);
    if ((com.head<2>() - midpoint).norm() < 1e-9) break;
    Vector3 base = q.head<3>();
    base.head<2>() += midpoint - com.head<2>();
    q = posture(model, standing, g, base, ankles, leg, 0.0);
  }
  const double off = (center_of_mass(model, data, q).head<2>() - midpoint).norm();
  if (!(off < 1e-6))
    throw SolverError("toe_biped_centred: the CoM is still " + std::to_string(off) + " m off the ankles' midpoint");
  return q;
}

ToeBipedWalkReference plan_toe_biped_walk(const Model& model, const VectorX& standing, const FootstepPlan& plan,
                                          ZmpPreviewParameters preview, const LegGeometry& leg) {
  Data data(model);
  const Vector3 com0 = center_of_mass(model, data, standing);
  const StandingGeometry g = standing_geometry(model, data, standing, leg);
  preview.com_height = com0.z();
  const double dt = preview.time_step;
  // The ZMP reference (the CoM must start over it); the cart-table per axis.
  const auto& start = plan.feet_after(-1);
  const Eigen::Vector2d midpoint = 0.5 * (start[0] + start[1]);
  if ((com0.head<2>() - midpoint).norm() > 1e-3)
    throw ArgumentError("plan_toe_biped_walk: the standing CoM is " +
                        std::to_string((com0.head<2>() - midpoint).norm()) +
                        " m off the start ankles' midpoint (use toe_biped_centred)");
  ToeBipedWalkReference out;
  out.time_step = dt;
  const int samples = static_cast<int>(std::ceil(plan.end() / dt)) + 1;
  std::vector<double> zx(samples), zy(samples);
  for (int k = 0; k < samples; ++k) {
    out.zmp_reference.push_back(plan.zmp(k * dt));
    zx[k] = out.zmp_reference.back().x();
    zy[k] = out.zmp_reference.back().y();
  }
  const ZmpPreview cart(preview);
  CartTableState sx, sy;
  sx.x = Eigen::Vector3d(com0.x(), 0.0, 0.0);
  sy.x = Eigen::Vector3d(com0.y(), 0.0, 0.0);
  out.x = plan_cart_table(cart, zx, sx);
  out.y = plan_cart_table(cart, zy, sy);
  // Per sample: the ankles on the plan; the waist moved with the CoM, corrected twice for the legs' share.
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    std::array<Vector3, 2> ankles;
    for (int side = 0; side < 2; ++side) ankles[side] = plan.ankle(side, t) + g.ankle_from_sole[side];
    const Eigen::Vector2d target(out.x.com[k].x(), out.y.com[k].x());
    Vector3 base = standing.head<3>();
    base.head<2>() += target - com0.head<2>();
    for (int pass = 0; pass < 2; ++pass) {
      const Vector3& com = center_of_mass(model, data, posture(model, standing, g, base, ankles, leg, t));
      base.head<2>() += target - com.head<2>();
    }
    out.configurations.push_back(posture(model, standing, g, base, ankles, leg, t));
  }
  return out;
}

}  // namespace heeltoe
