// Energies and momentum along trajectories of the free tree, integrated with small RK4 steps of ABA:
// dE/dt = q̇ᵀ(τ − D q̇) with damping, and the spatial momentum is conserved without gravity and torques.
#include <catch2/catch.hpp>

#include "test_models.hpp"

using namespace heeltoe;
using test::relative_error;

namespace {

// State of the free system and the work done on it by the joint forces since t = 0.
struct State {
  VectorX q, v;
  double work = 0.0;
};

// M q̈ + h + D q̇ = τ for constant τ, written as a first-order system (q̇ from v via configuration_rate).
class FreeSystem {
 public:
  FreeSystem(const Model& model, const VectorX& tau) : model_(model), data_(model), tau_(tau) {}

  State derivative(const State& x) {
    State dx;
    dx.q = configuration_rate(model_, x.q, x.v);
    const VectorX force = tau_ - joint_damping_torque(model_, x.v);
    dx.v = aba(model_, data_, x.q, x.v, force);
    dx.work = x.v.dot(force);  // the power q̇ᵀ(τ − D q̇)
    return dx;
  }

  State rk4(const State& x, double dt) {
    const State k1 = derivative(x);
    const State k2 = derivative(axpy(x, 0.5 * dt, k1));
    const State k3 = derivative(axpy(x, 0.5 * dt, k2));
    const State k4 = derivative(axpy(x, dt, k3));
    State out;
    out.q = x.q + dt / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
    out.v = x.v + dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    out.work = x.work + dt / 6.0 * (k1.work + 2.0 * k2.work + 2.0 * k3.work + k4.work);
    normalize(model_, out.q);  // the quaternion's drift off the unit sphere is O(dt⁵) per step
    return out;
  }

  double energy(const State& x) {
    return kinetic_energy(model_, data_, x.q, x.v) + potential_energy(model_, data_, x.q);
  }
  double power(const State& x) const { return x.v.dot(tau_ - joint_damping_torque(model_, x.v)); }
  Vector6 momentum(const State& x) { return total_momentum(model_, data_, x.q, x.v); }

 private:
  static State axpy(const State& x, double a, const State& dx) {
    State y;
    y.q = x.q + a * dx.q;
    y.v = x.v + a * dx.v;
    y.work = x.work + a * dx.work;
    return y;
  }
  const Model& model_;
  Data data_;
  VectorX tau_;
};

}  // namespace

TEST_CASE("kinetic and potential energy are ½ vᵀMv and m g z_com", "[energy]") {
  for (Base base : test::all_bases) {
    const Model model = test::branching_tree(base);
    Data data(model);
    std::mt19937 rng(51);
    for (int trial = 0; trial < 5; ++trial) {
      INFO(test::base_name(base) << " base, trial " << trial);
      const VectorX q = random_configuration(model, rng);
      const VectorX v = test::random_vector(model.nv(), rng, 2.0);
      const MatrixX mass = crba(model, data, q);
      CHECK(kinetic_energy(model, data, q, v) == Approx(0.5 * v.dot(mass * v)).epsilon(1e-13));
      const Vector3 com = center_of_mass(model, data, q);
      CHECK(potential_energy(model, data, q) == Approx(model.total_mass() * 9.81 * com.z()).epsilon(1e-13).margin(1e-13));
    }
  }
}

TEST_CASE("dE/dt = q̇ᵀ(τ − D q̇) along ABA trajectories of the damped free tree", "[energy]") {
  for (Base base : test::all_bases) {
    const Model model = test::branching_tree(base);
    REQUIRE(model.damping().maxCoeff() > 0.0);
    std::mt19937 rng(52);
    const VectorX tau = test::random_vector(model.nv(), rng, 1.0);
    FreeSystem system(model, tau);
    State x{random_configuration(model, rng), test::random_vector(model.nv(), rng, 1.0), 0.0};
    const double e0 = system.energy(x);
    double dissipated = 0.0;
    constexpr double dt = 1e-3, h = 1e-4;
    for (int step = 0; step <= 500; ++step) {
      if (step % 50 == 0) {
        // The rate at this state: a central difference over two RK4 steps of ±h along the trajectory.
        INFO(test::base_name(base) << " base, t = " << step * dt);
        const double rate = (system.energy(system.rk4(x, h)) - system.energy(system.rk4(x, -h))) / (2.0 * h);
        const double power = system.power(x);
        CHECK(std::abs(rate - power) <= 1e-6 * (1.0 + std::abs(power)));
        dissipated += x.v.dot(joint_damping_torque(model, x.v));
      }
      x = system.rk4(x, dt);
    }
    // Energy balance over the whole run: E(T) − E(0) = ∫ q̇ᵀ(τ − D q̇) dt (RK4 error O(dt⁴)).
    INFO(test::base_name(base) << " base: E(0) = " << e0 << ", E(T) = " << system.energy(x) << ", work = " << x.work);
    CHECK(std::abs(system.energy(x) - e0 - x.work) <= 1e-9 * (1.0 + std::abs(e0)));
    // The damping term matters: leaving it out would break the balance.
    CHECK(dissipated > 1e-2);
  }
}

TEST_CASE("total momentum is conserved by a free-floating tree without gravity and torques", "[energy]") {
  Model model = test::branching_tree(Base::Floating);
  model.set_gravity(Vector3::Zero());
  std::mt19937 rng(53);
  // Zero joint torques; the damping D q̇ acts between bodies, so it is internal and conserves momentum too.
  FreeSystem system(model, VectorX::Zero(model.nv()));
  State x{random_configuration(model, rng), test::random_vector(model.nv(), rng, 2.0), 0.0};
  const Vector6 h0 = system.momentum(x);
  REQUIRE(h0.norm() > 1.0);
  const double e0 = system.energy(x);
  for (int step = 0; step < 500; ++step) x = system.rk4(x, 1e-3);
  INFO("h(0) = " << h0.transpose() << ", h(T) = " << system.momentum(x).transpose());
  CHECK(relative_error(system.momentum(x), h0) <= 1e-9);
  // Kinetic energy was lost to the damping meanwhile: the motion was not trivial.
  CHECK(system.energy(x) < e0 - 1e-3);
}

TEST_CASE("with gravity the linear momentum grows by m g t", "[energy]") {
  const Model model = test::branching_tree(Base::Floating);
  std::mt19937 rng(54);
  FreeSystem system(model, VectorX::Zero(model.nv()));
  State x{random_configuration(model, rng), test::random_vector(model.nv(), rng, 2.0), 0.0};
  const Vector6 h0 = system.momentum(x);
  constexpr int steps = 300;
  constexpr double dt = 1e-3;
  for (int step = 0; step < steps; ++step) x = system.rk4(x, dt);
  const Vector3 expected = h0.tail<3>() + model.total_mass() * model.gravity() * (steps * dt);
  CHECK(relative_error(Vector3(system.momentum(x).tail<3>()), expected) <= 1e-9);
}

TEST_CASE("the energies from kinematics already in Data are the full calls', bit for bit", "[energy]") {
  std::mt19937 rng(22);
  for (Base base : test::all_bases) {
    INFO(test::base_name(base) << " base");
    const Model model = test::branching_tree(base);
    Data data(model);
    const VectorX q = random_configuration(model, rng), v = test::random_vector(model.nv(), rng, 2.0);
    const double kinetic = kinetic_energy(model, data, q, v), potential = potential_energy(model, data, q);
    forward_kinematics(model, data, random_configuration(model, rng), test::random_vector(model.nv(), rng, 2.0));
    CHECK(kinetic_energy_from_kinematics(model, data) != kinetic);
    CHECK(potential_energy_from_kinematics(model, data) != potential);
    forward_kinematics(model, data, q, v);
    CHECK(kinetic_energy_from_kinematics(model, data) == kinetic);
    CHECK(potential_energy_from_kinematics(model, data) == potential);
  }
}
