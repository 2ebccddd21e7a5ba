// A footstep plan for a biped on flat ground: where each foot lands and when, and from it the ZMP reference, each
// ankle's trajectory and each foot's load weight (docs/toe_walking.md, "One step").
//
// Time line. A lead-in of double support with the ZMP at the feet's midpoint (longer than the ZMP preview, so that
// the CoM plan starts at rest: planning/zmp_preview.hpp). Then per step k (foot f moves, the other foot s stands):
//   shift   [a_k, l_k]        double support: the ZMP goes linearly to s's ankle, f's load weight from 1 to 0;
//   lift    l_k = a_k + T_ds  f's load weight crosses zero (going on to −weight_floor: f is asked to pull a little,
//                             so that its lift witness fires), f's ankle starts to rise;
//   swing   [l_k, d_k]        single support on s: f's ankle moves to its footstep (minimum-jerk in x, y) over a
//                             bump of height h, ending `landing_depth` below the ground (so that it touches down
//                             with a small speed before d_k and is not left grazing it);
//   land    d_k = l_k + T_ss  f carries load again (weight 1 from d_k − landing_lead).
// The next step's shift starts at d_k − zmp_lead (the ZMP leaves s's ankle a little before the landing, so that the
// landed foot takes load at once). After the last step the ZMP goes to the feet's midpoint over T_ds and stays there
// for `settle`.
//
// Ankles are the rear sole frames' origins (under the ankle joint); x forward, y left (DESIGN.md). Feet: 0 right,
// 1 left.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace heeltoe {

struct Footstep {
  int foot = 0;                                      // the foot that moves (0 right, 1 left)
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // its ankle's (x, y) where it lands (m)
};

struct FootstepTiming {
  double lead_in = 2.0;          // s of double support before the first shift (> the ZMP preview)
  double double_support = 0.8;   // T_ds (s)
  double single_support = 0.6;   // T_ss (s)
  double settle = 2.0;           // s of double support after the last step
  double lift_height = 0.02;     // h: the swing ankle's bump (m)
  double landing_depth = 0.0005; // the swing ankle's end below the ground (m): a soft touchdown (docs/toe_walking.md)
  double zmp_lead = 0.1;         // the ZMP leaves the stance ankle this long before the landing (s)
  double landing_lead = 0.05;    // the landing foot's weight is 1 from this long before the landing (s)
  double weight_floor = 0.1;     // the lifting foot's weight goes on to −weight_floor (1)
};

class FootstepPlan {
 public:
  // `start`: both ankles' (x, y) at t = 0 (right, left). Throws ArgumentError naming the step whose foot is not 0
  // or 1 or whose target is not finite, or the timing value that is out of range.
  FootstepPlan(const std::array<Eigen::Vector2d, 2>& start, std::vector<Footstep> steps,
               const FootstepTiming& timing = {});

  int steps() const { return static_cast<int>(steps_.size()); }
  const Footstep& step(int k) const { return steps_.at(static_cast<std::size_t>(k)); }
  const FootstepTiming& timing() const { return timing_; }
  double shift_time(int k) const;     // a_k (s)
  double lift_time(int k) const;      // l_k (s)
  double landing_time(int k) const;   // d_k (s)
  double end() const;                 // the plan's last instant (s)

  // The ZMP reference (x, y) at t (m).
  Eigen::Vector2d zmp(double t) const;
  // The ankle of `foot` at t: (x, y, z), z = 0 on the ground (m).
  Eigen::Vector3d ankle(int foot, double t) const;
  // The load weight of `foot` at t (ContactInverseDynamics::set_load_weight): 1 standing, 0 at its lift.
  double load_weight(int foot, double t) const;
  // The ankles' (x, y) after step k (k = −1: the start).
  const std::array<Eigen::Vector2d, 2>& feet_after(int k) const;

 private:
  FootstepTiming timing_;
  std::vector<Footstep> steps_;
  std::vector<std::array<Eigen::Vector2d, 2>> feet_;   // feet_[k + 1]: the ankles after step k
};

}  // namespace heeltoe
