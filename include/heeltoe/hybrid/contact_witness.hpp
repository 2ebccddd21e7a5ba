// The witnesses of a contact mode: one typed scalar per way the mode can end, positive while it holds.
//
//   kind            of                          value                                         handler at zero
//   Gap             a point in the air          its height above the ground (m)               impact map or landing
//   HeelForce       an active sole              its heel force F_R (Eq. 19, N)                release (tip on toe)
//   ToeForce        an active sole              its toe force F_F (N)                         release (tip on heel)
//   NormalForce     an active point             its normal force λ_n (N)                      release
//   FrictionMargin  a sticking contact          K λ_n − |λ_t| (N)                             slip
//   Slip            a sliding contact           s ẋ, its slip speed along its direction (m/s) stick or slide on
//   RegionEdge      a sliding contact           distance to the next ground region (m)        new friction bound
//   Turnover        a turnover point            its height above the ground (m)               the run stops
// and for spatial contacts (docs/hybrid.md, "Contacts in 3-D"):
//   Gap             a corner of a sole in the air, or not held by its active edge or corner
//   NormalForce     an active spatial point, sole or line: its normal force f_n (lift, N)   release
//   CentreOfPressure an active sole (each edge k) or line (each end): f_n (ν_k·p − h_k)     onto that edge or
//                   (N m), the centre of pressure inside (sole_wrench_margins)              corner
//   FrictionMargin  a sticking one: K f_n − |f_t| (N)                                      slip
//   Spin            a sticking sole or line: K ρ f_n − |τ_n| (N m)                          spin
//   Slip            a sliding one: v_t · û₀, the slip velocity along the direction û₀      stick or slide on
//                   committed at the last event (m/s)
//   SlipTurn        a sliding one: û(v) · û₀ − cos 60°, the slip direction's turn           û₀ ← û (no mode change)
//   RegionEdge      a sliding one: its distance in x to either boundary of its region (m)  new friction bound
//
// Every handler ends in the mode choice of the complementarity core (contact_simulator.hpp, "Resets"). Names are
// typed here ("right_sole.heel gap", "left_sole F_R"); a scenario may render its own labels from kind and contact.
#pragma once

#include <string>

namespace heeltoe {

enum class WitnessKind {
  Gap, HeelForce, ToeForce, NormalForce, FrictionMargin, Slip, RegionEdge, Turnover,
  CentreOfPressure, Spin, SlipTurn,   // spatial contacts
};

const char* to_string(WitnessKind kind);   // "gap", "heel force", …

struct Witness {
  WitnessKind kind = WitnessKind::Gap;
  int index = -1;       // the contact (Turnover: the turnover point)
  double edge = 0.0;    // RegionEdge: the boundary's world x (m)
  double offset = 0.0;  // RegionEdge: where along a sliding sole the crossing point is (its heel or toe; 0: a point);
                        // spatial: +1 for the start of the contact's region (x − edge), −1 for the next (edge − x)
  int part = -1;        // CentreOfPressure: the sole's edge k, or the line's end (0 heel, 1 toe)
  // Force witnesses are in newtons (or N m): their dead band after a reset is scaled to the robot's weight.
  bool is_force() const {
    return kind == WitnessKind::HeelForce || kind == WitnessKind::ToeForce || kind == WitnessKind::NormalForce ||
           kind == WitnessKind::FrictionMargin || kind == WitnessKind::CentreOfPressure || kind == WitnessKind::Spin;
  }
};

}  // namespace heeltoe
