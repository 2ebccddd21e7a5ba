// Models and contact sets shared by the contact-layer tests: the Maeba biped with both soles (and their heel and toe
// points) plus knee points, and a point mass on prismatic x and z joints.
#pragma once

#include <random>
#include <string>

#include "heeltoe/heeltoe.hpp"
#include "heeltoe/contact/contact_set.hpp"

namespace heeltoe::test {

inline Model maeba_biped() {
  Model m = load_urdf(std::string(HEELTOE_MODELS_DIR) + "/maeba_biped/maeba_biped.urdf", Base::Planar);
  m.set_gravity(Vector3(0.0, 0.0, -9.8));
  return m;
}

// right_sole (0), right_sole.heel (1), right_sole.toe (2), left_sole (3), left_sole.heel (4), left_sole.toe (5),
// right_knee (6), left_knee (7), head_top (8).
inline ContactSet maeba_contacts(const Model& m) {
  ContactSet c;
  c.add_sole(m, "right_sole", "right_sole", -0.5, 1.0);
  c.add_sole(m, "left_sole", "left_sole", -0.5, 1.0);
  c.add_point(m, "right_knee", "right_knee");
  c.add_point(m, "left_knee", "left_knee");
  c.add_point(m, "head_top", "head_top");
  return c;
}

// A standing posture: both feet flat on z = 0, both knees bent by `bend` (rad) symmetrically (shanks lean
// forward by bend/2, thighs back), torso upright.
inline VectorX maeba_standing(const Model& m, double bend = 0.4) {
  VectorX q = m.neutral_configuration();
  const double half = 0.5 * bend;
  q[m.q_index("base_z")] = 0.5;
  q[m.q_index("right_ankle")] = half;    // shank pitches forward (about +y: top moves +x)
  q[m.q_index("right_knee")] = -bend;    // thigh back
  q[m.q_index("right_hip")] = half;      // waist upright again
  q[m.q_index("left_hip")] = -half;      // left thigh: same world angle as the right thigh (−half)
  q[m.q_index("left_knee")] = bend;      // left shank: world angle +half
  q[m.q_index("left_ankle")] = -half;    // left foot flat
  return q;
}

// A point mass m on prismatic x and z joints (no rotation), with a contact point at its centre.
inline Model point_mass(double mass, double damping = 0.0) {
  ModelBuilder b("point_mass");
  JointSpec jx;
  jx.name = "x";
  jx.type = JointType::Prismatic;
  jx.axis = Vector3::UnitX();
  jx.damping = damping;
  JointSpec jz = jx;
  jz.name = "z";
  jz.axis = Vector3::UnitZ();
  const int bx = b.add_joint(ModelBuilder::world, jx, "carriage", Inertia());
  const int bz = b.add_joint(bx, jz, "ball", Inertia::point(mass, Vector3::Zero()));
  b.add_point(bz, "centre", Vector3::Zero());
  b.set_gravity(Vector3(0.0, 0.0, -9.8));
  return b.build();
}

}  // namespace heeltoe::test

namespace heeltoe::test {

// A rigid planar body (x, z, pitch base) with contact points A at its origin and B at (length, 0, 0), and its mass
// concentrated at (com_x, 0, 0) with a small rotational inertia.
inline Model lever(double length, double com_x, double mass = 2.0) {
  ModelBuilder b("lever");
  const Matrix3 inertia = Vector3(0.01, 0.01, 0.01).asDiagonal();
  const int body = b.add_planar_base("base", "plank", Inertia(mass, Vector3(com_x, 0.0, 0.0), inertia));
  b.add_point(body, "A", Vector3::Zero());
  b.add_point(body, "B", Vector3(length, 0.0, 0.0));
  b.set_gravity(Vector3(0.0, 0.0, -9.8));
  return b.build();
}

// The 2 kg box of models/box (0.5 × 0.2 × 0.2 m, its sole frame "bottom") on a floating base, gravity g along −z.
inline Model floating_box(double g = 9.81) {
  Model m = load_urdf(std::string(HEELTOE_MODELS_DIR) + "/box/box.urdf", Base::Floating);
  m.set_gravity(Vector3(0.0, 0.0, -g));
  return m;
}

}  // namespace heeltoe::test
