// Derivatives of the KKT dynamics (and of the impact map) for every 3-D row kind against central differences through
// integrate: spatial points, flat soles (six rows sticking, three sliding), edges (lines) and corners, sticking and
// sliding along a held û, with drift control off and on (the spatial rows' ∂C/∂q is exact); on the box on an
// incline, on a 3-D floating-base tree and on Talos (no allocation: tests/test_allocations.cpp).
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "contact_test_models.hpp"
#include "heeltoe/contact/constrained_dynamics_derivatives.hpp"
#include "heeltoe/contact/impact_derivatives.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

double relative_error(const MatrixX& x, const MatrixX& y) {
  if (y.size() == 0) return x.size() == 0 ? 0.0 : 1.0;
  return (x - y).cwiseAbs().maxCoeff() / (1.0 + y.cwiseAbs().maxCoeff());
}

// A random unit vector in the tangent plane under the world point p.
Vector3 random_tangent(const Ground& ground, const Vector3& p, std::mt19937& rng) {
  const double angle = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
  const GroundPlane& plane = ground.plane_under(p);
  return std::cos(angle) * plane.tangent1() + std::sin(angle) * plane.tangent2();
}

// Central differences (step h) of q̈ and of the row multipliers along each tangent of q, each v, each τ, against
// ConstrainedDynamicsDerivatives (1e-6 relative, as for the sagittal rows).
void check_against_differences(const Model& model, const ContactSet& set, const VectorX& q, const VectorX& v,
                               const VectorX& tau, const ContactModes& modes, const Ground& ground,
                               const DriftControl& drift, double h = 1e-5) {
  const int nv = model.nv();
  Data data(model);
  ConstrainedDynamicsDerivatives derivatives(model, set);
  derivatives.compute(data, q, v, tau, modes, ground, drift);
  const int m = derivatives.rows();
  ConstrainedDynamics solver(model, set);
  MatrixX ddq_d[3], dl_d[3];
  for (int which = 0; which < 3; ++which) {
    ddq_d[which].setZero(nv, nv);
    dl_d[which].setZero(m, nv);
    for (int j = 0; j < nv; ++j) {
      VectorX ddq[2], lambda[2];
      for (int side = 0; side < 2; ++side) {
        VectorX dx = VectorX::Zero(nv);
        dx[j] = side == 0 ? h : -h;
        const VectorX qs = which == 0 ? integrate(model, q, dx) : q;
        ddq[side] = solver.solve(data, qs, which == 1 ? VectorX(v + dx) : v, which == 2 ? VectorX(tau + dx) : tau,
                                 modes, ground, drift);
        lambda[side] = solver.row_multipliers();
      }
      ddq_d[which].col(j) = (ddq[0] - ddq[1]) / (2.0 * h);
      dl_d[which].col(j) = (lambda[0] - lambda[1]) / (2.0 * h);
    }
  }
  INFO("modes: " << set.describe(modes) << ", rows " << m << ", drift " << drift.velocity_gain << " / "
                 << drift.position_gain);
  CHECK(relative_error(derivatives.acceleration_dq(), ddq_d[0]) < 1e-6);
  CHECK(relative_error(derivatives.acceleration_dv(), ddq_d[1]) < 1e-6);
  CHECK(relative_error(derivatives.acceleration_dtau(), ddq_d[2]) < 1e-6);
  CHECK(relative_error(derivatives.multipliers_dq(), dl_d[0]) < 1e-6);
  CHECK(relative_error(derivatives.multipliers_dv(), dl_d[1]) < 1e-6);
  CHECK(relative_error(derivatives.multipliers_dtau(), dl_d[2]) < 1e-6);
}

// Every mode of one sole's group, one member active: the sole, corner 0 and edge `edge`, each sticking (anchored
// near where it is) and sliding along a random tangent û.
std::vector<ContactModes> group_modes(const Model& model, const ContactSet& set, int sole, const std::string& edge,
                                      const VectorX& q, const Ground& ground, std::mt19937& rng) {
  Data data(model);
  forward_kinematics(model, data, q);
  std::vector<ContactModes> out;
  for (int member : {sole, set.index(set[sole].name + ".corner0"), set.index(set[sole].name + "." + edge)}) {
    const Contact& c = set[member];
    const Vector3 p = data.body_placement[c.body].act_point(c.placement.translation);
    ContactModes modes = set.all_off();
    modes[member] = ContactState::sticking_at(p + 0.01 * random_tangent(ground, p, rng), 0.2);
    out.push_back(modes);
    modes[member] = ContactState::sliding_along(random_tangent(ground, p, rng));
    out.push_back(modes);
  }
  return out;
}

#ifdef HEELTOE_TALOS_URDF
// Talos as Pinocchio loads it (grippers' mimic joints independent), with its joints' damping.
Model talos() {
  UrdfOptions options;
  options.mimic_as_independent = true;
  Model m = load_urdf(HEELTOE_TALOS_URDF, Base::Floating, options);
  m.set_gravity(Vector3(0.0, 0.0, -9.81));
  return m;
}
#endif

}  // namespace

TEST_CASE("3-D KKT derivatives of the box on an incline match central differences for every row kind",
          "[constrained_dynamics_derivatives][spatial]") {
  const Model model = test::floating_box();
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground = Ground::inclined(0.3, 0.5, 0.6);
  std::mt19937 rng(17);
  for (int sample = 0; sample < 3; ++sample) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 5.0);
    for (const ContactModes& modes : group_modes(model, set, sole, "toe", q, ground, rng))
      for (const DriftControl& drift : {DriftControl(), DriftControl::critically_damped(20.0)})
        check_against_differences(model, set, q, v, tau, modes, ground, drift);
  }
}

TEST_CASE("3-D KKT derivatives on a floating tree: a sole or its edge with a spatial point, sticking and sliding",
          "[constrained_dynamics_derivatives][spatial]") {
  const Model model = test::branching_tree(Base::Floating);
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "foot_sole", "foot", -0.1, 0.2, -0.05, 0.05);
  const int hand = set.add_point(model, "hand", "forearm", ContactSpace::Spatial);
  const Ground ground(std::vector<GroundRegion>{GroundRegion{-1e9, 0.0, 0.7, "", Vector3(0.1, -0.2, 1.0)}});
  std::mt19937 rng(23);
  for (int sample = 0; sample < 3; ++sample) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 3.0);
    Data data(model);
    forward_kinematics(model, data, q);
    const Vector3 p = data.body_placement[set[hand].body].act_point(set[hand].placement.translation);
    for (ContactModes modes : group_modes(model, set, sole, "left", q, ground, rng))
      for (const ContactState& hand_state :
           {ContactState::sticking_at(p), ContactState::sliding_along(random_tangent(ground, p, rng))}) {
        modes[hand] = hand_state;
        check_against_differences(model, set, q, v, tau, modes, ground, DriftControl::critically_damped(15.0));
      }
  }
}

TEST_CASE("3-D impact derivatives match central differences of the impact into a sole, an edge or a corner",
          "[impact_derivatives][spatial]") {
  const Model model = test::floating_box();
  ContactSet set;
  const int sole = set.add_sole_rectangle(model, "bottom", "bottom", -0.25, 0.25, -0.1, 0.1);
  const Ground ground = Ground::inclined(0.2, -0.4, 0.8);
  std::mt19937 rng(29);
  const double h = 1e-6;
  for (int sample = 0; sample < 2; ++sample) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    for (const ContactModes& modes : group_modes(model, set, sole, "heel", q, ground, rng)) {
      Data data(model);
      ImpactDerivatives d(model, set), probe(model, set);
      d.compute(data, q, v, modes, ground);
      const int nv = model.nv(), m = d.rows();
      MatrixX dv_dq(nv, nv), dv_dv(nv, nv), di_dq(m, nv), di_dv(m, nv);
      for (int which = 0; which < 2; ++which)
        for (int j = 0; j < nv; ++j) {
          VectorX after[2], impulses[2];
          for (int side = 0; side < 2; ++side) {
            VectorX dx = VectorX::Zero(nv);
            dx[j] = side == 0 ? h : -h;
            probe.compute(data, which == 0 ? integrate(model, q, dx) : q, which == 1 ? VectorX(v + dx) : v, modes,
                          ground);
            after[side] = probe.velocity_after();
            impulses[side] = probe.impulses();
          }
          (which == 0 ? dv_dq : dv_dv).col(j) = (after[0] - after[1]) / (2.0 * h);
          (which == 0 ? di_dq : di_dv).col(j) = (impulses[0] - impulses[1]) / (2.0 * h);
        }
      INFO("modes: " << set.describe(modes));
      CHECK(relative_error(d.velocity_dq(), dv_dq) < 1e-6);
      CHECK(relative_error(d.velocity_dv(), dv_dv) < 1e-6);
      CHECK(relative_error(d.impulses_dq(), di_dq) < 1e-6);
      CHECK(relative_error(d.impulses_dv(), di_dv) < 1e-6);
    }
  }
}

#ifdef HEELTOE_TALOS_URDF
TEST_CASE("3-D KKT derivatives of Talos: both soles, an edge and a corner, sticking and sliding",
          "[constrained_dynamics_derivatives][spatial][talos]") {
  const Model model = talos();
  ContactSet set;
  const int left = set.add_sole_rectangle(model, "left_sole", "left_sole_link", -0.1, 0.1, -0.065, 0.065);
  const int right = set.add_sole_rectangle(model, "right_sole", "right_sole_link", -0.1, 0.1, -0.065, 0.065);
  const Ground ground(0.0, 0.4);
  std::mt19937 rng(41);
  for (int sample = 0; sample < 2; ++sample) {
    VectorX q = model.neutral_configuration() + test::random_vector(model.nq(), rng, 0.2);
    q.segment<4>(3).normalize();
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 5.0);
    std::vector<ContactModes> modes = group_modes(model, set, left, "toe", q, ground, rng);
    const std::vector<ContactModes> other = group_modes(model, set, right, "right", q, ground, rng);
    // Left sole sticking or sliding together with each state of the right foot's group.
    for (int k = 0; k < 2; ++k)
      for (const ContactModes& r : other) {
        ContactModes both = r;
        both[left] = modes[k][left];
        check_against_differences(model, set, q, v, tau, both, ground, DriftControl::critically_damped(10.0));
      }
  }
}
#endif
