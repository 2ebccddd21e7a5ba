// A spatial flat sole's polygon and the admissible set of its contact wrench: the quantities whose zeros are the ways
// a flat foot leaves its mode (the hybrid layer makes them witnesses).
//
// The wrench of the ground on a flat sole, at the sole frame origin: normal force f_n, tangential force f_t, moment τ.
// It is admissible while
//   lift      f_n ≥ 0                                                   (the foot lifts off when it reaches 0)
//   edge k    f_n (ν_k · p − h_k) ≥ 0 for every edge: centre of pressure p inside the polygon   (tipping onto edge k;
//             two edges at once: onto their corner)
//   slip      K f_n − |f_t| ≥ 0                                          (Coulomb's cone)
//   spin      K ρ f_n − |τ_n,p| ≥ 0                                      (the yaw moment about p within its bound)
// with ν_k the inward unit normal of edge k and h_k = ν_k · v_k (sole coordinates), f_n p = (−τ·y_s, τ·x_s) from the
// moment of the pressure about the origin, and τ_n,p = τ·n − (p × f_t)·n the yaw moment about the centre of pressure.
// Each is linear in the wrench except spin (bilinear through p); all are in N or N m, so a tolerance in newtons
// applies to them alike.
//
// The torsion bound K ρ f_n takes ρ, the mean distance from the area centroid under uniform pressure (Goyal, Ruina
// and Papadopoulos, "Planar sliding with dry friction", Wear 143, 1991, part 1, §3: the friction moment of a patch
// spinning about a point is K ∫ |r − c| p(r) dA). A rigid sole's pressure distribution is not determined, so the
// true bound lies anywhere from 0 (pressure at the centre of pressure) to K f_n max_k |v_k − p| (at the farthest
// corner): docs/contact.md states what this choice costs. The slip and spin bounds are taken independently (a box
// around the limit surface of Goyal et al.), which overestimates the combined load: at full slip the exact moment
// bound is 0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "heeltoe/contact/constrained_dynamics.hpp"

namespace heeltoe {

constexpr int kMaxSoleVertices = 8;

struct SolePolygonProperties {
  double area = 0.0;                  // m²
  Vector2 centroid = Vector2::Zero(); // m, sole coordinates
  double torsion_radius = 0.0;        // ρ = (1/A) ∫ |r − c| dA (m)
};

// Area, centroid and torsion radius of a convex polygon (sole coordinates, counter-clockwise). Throws ArgumentError
// naming `where` for fewer than 3 or more than kMaxSoleVertices vertices, a non-finite vertex, or a polygon that is
// not strictly convex and counter-clockwise.
SolePolygonProperties sole_polygon_properties(const std::vector<Vector2>& vertices, const std::string& where);

// The witness quantities of a flat spatial sole's wrench (all ≥ 0 while admissible).
struct SoleWrenchMargins {
  double lift = 0.0;                                  // f_n (N)
  std::array<double, kMaxSoleVertices> edge{};        // f_n (ν_k · p − h_k) per edge (N m); `edges` are used
  int edges = 0;
  double slip = 0.0;                                  // K f_n − |f_t| (N)
  double spin = 0.0;                                  // K ρ f_n − |τ_n,p| (N m)
  Vector2 center_of_pressure = Vector2::Zero();       // p (m, sole coordinates; 0 when f_n ≤ 0)
  // The smallest edge margin and its edge (the one the foot would tip onto).
  int weakest_edge() const;
};

// The margins of `sole` (a spatial sole) under its force `force` (ConstrainedDynamics::force), with `rotation` the
// sole frame's world rotation (body rotation times the contact placement's). A line contact (an edge) is the same
// with its two ends as the edges (edge[0] the heel end, edge[1] the toe end) and `rotation` = [e, n × e, n], e its
// direction in the ground plane (contact_frame_rotation). No allocation.
SoleWrenchMargins sole_wrench_margins(const Contact& sole, const Matrix3& rotation, const ContactForce& force);

// The rotation sole_wrench_margins takes for a sole or line contact on a body at world placement `body`: a sole's
// frame rotation; a line's [e, n × e, n] with n the ground's normal under it and e its direction projected on the
// plane.
Matrix3 contact_frame_rotation(const Contact& contact, const Transform& body, const Ground& ground);

}  // namespace heeltoe
