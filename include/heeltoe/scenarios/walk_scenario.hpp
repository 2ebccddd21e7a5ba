// Everything one walking run needs, as plain data: the robot, its initial state, the controller, the ground, the
// integrator and the outputs. A scenario file (walk_scenario_file.hpp, format in docs/scenarios.md) fills it;
// nothing about a run is a constant in code.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "heeltoe/contact/contact_set.hpp"
#include "heeltoe/contact/ground.hpp"
#include "heeltoe/control/puppet.hpp"
#include "heeltoe/control/walking_feedback.hpp"
#include "heeltoe/hybrid/integrator.hpp"
#include "heeltoe/io/urdf.hpp"

namespace heeltoe {

// How the stance foot touches the ground at the start.
enum class StanceContact { Flat, Toe, Heel };

enum class ControllerKind {
  Zero,     // τ = 0 (the free-fall checks of seed 001 Fig. 8 and 9)
  Puppet,   // the feed-forward puppet input of seed 001 Eq. 25–27
  Feedback, // the puppet input plus posture and swing feedback (control/walking_feedback.hpp)
};

const char* to_string(ControllerKind kind);

struct WalkScenario {
  std::string source;          // the scenario file (for messages)
  std::string name;            // short name
  std::string description;     // one line

  // Robot: a URDF on a planar base (or, for any robot that is not the biped, a 3-D floating base: base =
  // Base::Floating, its contacts spatial), its two soles (frames, heel and toe along the sole's x axis) and the points
  // whose touching the ground is a turnover.
  std::string urdf;
  Base base = Base::Planar;                        // Planar or Floating ([robot] base)
  BipedLayout layout = BipedLayout::maeba();
  double sole_heel = -0.5;                         // m, along each sole frame's x axis
  double sole_toe = 1.0;                           // m
  std::vector<std::string> turnover_frames;        // model frames (knees, hips, head…)
  // Any other planar robot: biped = false, its contacts listed (sole = NAME FRAME HEEL TOE, point = NAME FRAME in
  // [contacts]); the biped's legs add their soles before these.
  bool biped = true;
  // On a floating base the contacts are spatial: a sole is a polygon (sole = NAME FRAME HEEL TOE RIGHT LEFT, a
  // rectangle, or sole_polygon = NAME FRAME x1 y1 x2 y2 …), a point is a 3-D point.
  struct ContactSpec {
    ContactKind kind = ContactKind::Point;
    std::string name, frame;
    double heel = 0.0, toe = 0.0;   // a sole's ends along its frame's x axis (m)
    double right = 0.0, left = 0.0; // a spatial rectangle's sides along its frame's y axis (m), right < left
    std::vector<Vector2> polygon;   // a spatial polygon's vertices (sole frame x–y, m, counter-clockwise)
  };
  std::vector<ContactSpec> contacts;

  // Physics.
  double gravity = 9.8;                            // m/s², along −z …
  double slope = 0.0;                              // … tilted toward +x by this angle (rad): the flat ground is
                                                   // then an incline of that angle whose fall line is +x
  bool override_damping = false;                   // replace every joint's damping by `damping`
  double damping = 50.0;                           // N m s/rad
  double drift_rate = 20.0;                        // Baumgarte rate (1/s): k_v = 2 rate, k_p = rate²
  bool frictionless_impact = false;                // landings by the paper's Eq. 23 as printed (no friction
                                                   // impulse, normal and angle rows only) instead of the plastic
                                                   // impact with Coulomb friction
  std::vector<GroundRegion> ground{GroundRegion{}};

  // Initial state. Joint angles (rad) and rates (rad/s) by joint name; unnamed joints start at 0. The planar base
  // is placed so that the stance foot touches the ground as `stance_contact` says, its sole frame origin at world
  // x = stance_x, the sole pitched by stance_pitch (rad, toe down > 0; 0 for Flat). Base rates follow from the
  // constraints (the initial velocity is projected onto them).
  int stance_leg = 0;                              // index into layout.legs (0: right, 1: left)
  StanceContact stance_contact = StanceContact::Flat;
  double stance_x = 0.0;                           // m
  double stance_pitch = 0.0;                       // rad
  // Or the planar base set directly (base = x z pitch, base_rate = ẋ ż pitch rate): any robot.
  bool base_given = false;
  Vector3 base_pose = Vector3::Zero();             // m, m, rad
  Vector3 base_rate = Vector3::Zero();             // m/s, m/s, rad/s
  // A floating base: base = x y z roll pitch yaw (the root link's origin in the world and its orientation,
  // R = Rz(yaw) Ry(pitch) Rx(roll)), base_rate = ẋ ẏ ż ω_x ω_y ω_z (world axes: the origin's velocity and the
  // angular velocity).
  Vector3 base_position = Vector3::Zero();         // m
  Vector3 base_rpy = Vector3::Zero();              // rad
  Vector3 base_linear_rate = Vector3::Zero();      // m/s, world
  Vector3 base_angular_rate = Vector3::Zero();     // rad/s, world
  std::map<std::string, double> joint_angles;      // rad
  std::map<std::string, double> joint_rates;       // rad/s

  // Controller.
  ControllerKind controller = ControllerKind::Puppet;
  PuppetParameters puppet;
  WalkingFeedbackParameters feedback;              // used by ControllerKind::Feedback ([feedback] section)

  // Run.
  double start_time = 0.0;                         // s
  double end_time = 20.0;                          // s
  IntegratorOptions integrator;

  // Outputs (empty: none).
  std::string state_csv = "maeba_walk_state.csv";
  std::string events_csv = "maeba_walk_events.csv";
};

}  // namespace heeltoe
