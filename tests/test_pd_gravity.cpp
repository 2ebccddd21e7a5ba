// PD + gravity compensation: the engine's M, h, g of Table 4's and Table 5's chains against hand-derived Lagrangian
// models, the simulator's energy balance, and the closed loop's convergence to q_d with τ → g(q_d).
#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "heeltoe/control/pd_gravity.hpp"
#include "heeltoe/io/dh_file.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

constexpr double kG = 9.81;

Model chain_model(const char* name) {
  return build_model(load_dh_file(HEELTOE_MODELS_DIR "/hernandez_biped/" + std::string(name) + ".dh"));
}

// A planar chain hanging from a fixed pivot, relative joint angles, link i at absolute angle φ_i = q_1 + … + q_i
// from the downward vertical; mass m_i, length l_i, centre c_i from its proximal joint, inertia I_i about the
// centre. Its Lagrangian, derived by hand:
//   p_ci = Σ_{k<i} l_k e(φ_k) + c_i e(φ_i),  e(φ) = (−sin φ, −cos φ)   (in the chain's plane)
//   T = ½ Σ_i (m_i |ṗ_ci|² + I_i φ̇_i²),  V = Σ_i m_i g z_ci
// With r_ik = l_k (k < i), c_i (k = i):
//   M_jm  = Σ_{i ≥ max(j,m)} [ I_i + m_i Σ_{k=j}^{i} Σ_{l=m}^{i} r_ik r_il cos(φ_k − φ_l) ]
//   ∂M_jm/∂q_p = −Σ_i m_i Σ_k Σ_l r_ik r_il sin(φ_k − φ_l) ([p ≤ k] − [p ≤ l])
//   h_j = Σ_{m,p} (∂M_jm/∂q_p − ½ ∂M_mp/∂q_j) q̇_m q̇_p + g_j,   g_j = g Σ_{i ≥ j} m_i Σ_{k=j}^{i} r_ik sin φ_k.
struct PlanarChain {
  std::vector<double> m, l, c, inertia;
  int n() const { return static_cast<int>(m.size()); }
  double r(int i, int k) const { return k < i ? l[k] : c[i]; }
  std::vector<double> phi(const VectorX& q) const {
    std::vector<double> p(n());
    double sum = 0.0;
    for (int i = 0; i < n(); ++i) p[i] = sum += q[i];
    return p;
  }
  MatrixX mass(const VectorX& q) const {
    const auto p = phi(q);
    MatrixX out = MatrixX::Zero(n(), n());
    for (int j = 0; j < n(); ++j)
      for (int mm = 0; mm < n(); ++mm)
        for (int i = std::max(j, mm); i < n(); ++i) {
          double s = inertia[i];
          for (int k = j; k <= i; ++k)
            for (int ll = mm; ll <= i; ++ll) s += m[i] * r(i, k) * r(i, ll) * std::cos(p[k] - p[ll]);
          out(j, mm) += s;
        }
    return out;
  }
  double dmass(const VectorX& q, int j, int mm, int pp) const {
    const auto p = phi(q);
    double out = 0.0;
    for (int i = std::max(j, mm); i < n(); ++i)
      for (int k = j; k <= i; ++k)
        for (int ll = mm; ll <= i; ++ll)
          out -= m[i] * r(i, k) * r(i, ll) * std::sin(p[k] - p[ll]) * ((pp <= k ? 1.0 : 0.0) - (pp <= ll ? 1.0 : 0.0));
    return out;
  }
  VectorX gravity(const VectorX& q) const {
    const auto p = phi(q);
    VectorX g = VectorX::Zero(n());
    for (int j = 0; j < n(); ++j)
      for (int i = j; i < n(); ++i)
        for (int k = j; k <= i; ++k) g[j] += kG * m[i] * r(i, k) * std::sin(p[k]);
    return g;
  }
  VectorX nonlinear(const VectorX& q, const VectorX& v) const {
    VectorX h = gravity(q);
    for (int j = 0; j < n(); ++j)
      for (int mm = 0; mm < n(); ++mm)
        for (int pp = 0; pp < n(); ++pp)
          h[j] += (dmass(q, j, mm, pp) - 0.5 * dmass(q, mm, pp, j)) * v[mm] * v[pp];
    return h;
  }
};

// Table 4 and Table 5 of the paper.
const PlanarChain kSagittal{{1.029, 0.856, 0.757, 0.107}, {0.2, 0.2, 0.158, 0.0786}, {0.09864, 0.0274, 0.0787, 0.00605},
                            {0.00579, 0.00398, 0.00255, 0.000041}};
const PlanarChain kFrontal{{2.219, 0.5309}, {0.5423, 0.08235}, {0.2438, 0.0350}, {0.05659, 0.00093}};

}  // namespace

TEST_CASE("2-link frontal chain (Table 5): engine M, h, g equal the textbook Lagrangian", "[pd]") {
  const Model model = chain_model("frontal_2link");
  Data data(model);
  const double m1 = 2.219, m2 = 0.5309, l1 = 0.5423, c1 = 0.2438, c2 = 0.0350, i1 = 0.05659, i2 = 0.00093;
  std::mt19937 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const VectorX q = test::random_vector(2, rng, M_PI), v = test::random_vector(2, rng, 3.0);
    const double s2 = std::sin(q[1]), k2 = std::cos(q[1]);
    // Spong, Hutchinson & Vidyasagar's two-link arm with angles from the downward vertical.
    MatrixX mass(2, 2);
    mass(0, 0) = m1 * c1 * c1 + i1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * k2) + i2;
    mass(0, 1) = mass(1, 0) = m2 * (c2 * c2 + l1 * c2 * k2) + i2;
    mass(1, 1) = m2 * c2 * c2 + i2;
    const double g1 = (m1 * c1 + m2 * l1) * kG * std::sin(q[0]) + m2 * c2 * kG * std::sin(q[0] + q[1]);
    const double g2 = m2 * c2 * kG * std::sin(q[0] + q[1]);
    const double hc = m2 * l1 * c2 * s2;
    const Eigen::Vector2d h(-hc * (2 * v[0] * v[1] + v[1] * v[1]) + g1, hc * v[0] * v[0] + g2);
    CHECK((crba(model, data, q) - mass).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((nonlinear_effects(model, data, q, v) - h).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((gravity(model, data, q) - Eigen::Vector2d(g1, g2)).cwiseAbs().maxCoeff() < 1e-12);
    // The general n-link formulas reduce to the textbook ones.
    CHECK((kFrontal.mass(q) - mass).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((kFrontal.nonlinear(q, v) - h).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("4-link sagittal chain (Table 4): engine M, h, g equal the hand-derived Lagrangian", "[pd]") {
  const Model model = chain_model("sagittal_4link");
  Data data(model);
  std::mt19937 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const VectorX q = test::random_vector(4, rng, M_PI), v = test::random_vector(4, rng, 3.0);
    CHECK((crba(model, data, q) - kSagittal.mass(q)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((nonlinear_effects(model, data, q, v) - kSagittal.nonlinear(q, v)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((gravity(model, data, q) - kSagittal.gravity(q)).cwiseAbs().maxCoeff() < 1e-12);
  }
  // The paper's case (i): g(q_d) at q_d = (π/6, 0, 0, 0) is the whole straight chain's moment about the hip.
  const VectorX qd = (VectorX(4) << M_PI / 6, 0, 0, 0).finished();
  const double moment = 1.029 * 0.09864 + 0.856 * (0.2 + 0.0274) + 0.757 * (0.4 + 0.0787) + 0.107 * (0.558 + 0.00605);
  CHECK(gravity(model, data, qd)[0] == Approx(kG * moment * 0.5).epsilon(1e-14));
}

// The same chain with viscous damping d_i on joint i.
Model damped_chain(const char* name, const VectorX& d) {
  const DhRobot robot = load_dh_file(HEELTOE_MODELS_DIR "/hernandez_biped/" + std::string(name) + ".dh");
  DhRobot out = robot;
  out.chains.clear();
  for (const DhRobot::Attached& a : robot.chains) {
    DhChain chain(a.chain.name(), a.chain.base());
    for (int i = 0; i < a.chain.size(); ++i) {
      DhJoint j = a.chain.joint(i);
      j.damping = d[i];
      chain.add_joint(j);
    }
    for (const DhFrame& f : a.chain.frames()) chain.add_frame(f.name, f.link, f.placement);
    out.chains.push_back({a.parent, chain});
  }
  return build_model(out);
}

TEST_CASE("Simulator: energy is conserved without damping, and drained by the model's damping", "[pd]") {
  const Model model = chain_model("sagittal_4link");
  Data data(model);
  const PdGains zero{VectorX::Zero(4), VectorX::Zero(4)};
  const auto any = [](double, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v) { q.setZero(), v.setZero(); };
  const VectorX q0 = (VectorX(4) << 0.3, -0.5, 0.8, 0.2).finished();
  const VectorX v0 = (VectorX(4) << 1.0, -2.0, 0.5, 3.0).finished();
  // Zero gains leave τ = g(q): gravity is cancelled exactly, so the chain moves freely and keeps its kinetic
  // energy (with g of the wrong sign it would gain twice the potential energy instead).
  FixedBaseSimulator free(model, zero);
  const double e0 = kinetic_energy(model, data, q0, v0);
  const auto run = free.run(any, q0, v0, 2.0, 1e-4, 1000);
  CHECK(std::abs(kinetic_energy(model, data, run.back().q, run.back().v) - e0) < 1e-9 * e0);
  CHECK((run.back().tau - gravity(model, data, run.back().q)).cwiseAbs().maxCoeff() < 1e-12);
  // With damping D the kinetic energy falls by ∫ q̇ᵀ D q̇ dt (Table 5's chain, whose links are not too light for
  // the step).
  const double d = 0.05;
  const Model damped = damped_chain("frontal_2link", VectorX::Constant(2, d));
  Data ddata(damped);
  FixedBaseSimulator lossy(damped, PdGains{VectorX::Zero(2), VectorX::Zero(2)});
  const VectorX p0 = q0.head(2), w0 = v0.head(2);
  const double f0 = kinetic_energy(damped, ddata, p0, w0);
  const auto decay = lossy.run(any, p0, w0, 1.0, 1e-4, 1);
  double dissipated = 0.0;
  for (size_t k = 1; k < decay.size(); ++k)
    dissipated += 0.5 * (decay[k].t - decay[k - 1].t) * d * (decay[k].v.squaredNorm() + decay[k - 1].v.squaredNorm());
  const double f_end = kinetic_energy(damped, ddata, decay.back().q, decay.back().v);
  CHECK(f_end < 0.9 * f0);
  CHECK(std::abs(f0 - f_end - dissipated) < 1e-6 * f0);
  // A step far too large for the damping of a light link is a clear error, not a NaN.
  const Model stiff = damped_chain("sagittal_4link", VectorX::Constant(4, 1.0));
  FixedBaseSimulator unstable(stiff, zero);
  CHECK_THROWS_WITH(unstable.run(any, q0, v0, 1.0, 1e-2), Catch::Contains("no longer finite"));
}

TEST_CASE("PD + g: converges to q_d with no steady-state error and τ → g(q_d), with or without damping", "[pd]") {
  for (const char* name : {"frontal_2link", "sagittal_4link"}) {
    for (double d : {0.0, 0.5}) {
      // Damping as a fraction of each joint's K_v, so that light links are not overdamped into a slow mode.
      const Model plain = chain_model(name);
      const int n = plain.nv();
      VectorX qd = VectorX::Zero(n);
      qd[0] = n == 2 ? M_PI / 12 : M_PI / 6;   // the paper's cases (iii) and (i)
      if (n == 4) qd[2] = -0.3;
      const PdGains gains = critically_damped_gains(plain, qd, 4.0);
      const Model model = d == 0.0 ? plain : damped_chain(name, d * gains.kv);
      const auto reference = [&](double, Eigen::Ref<VectorX> q, Eigen::Ref<VectorX> v) { q = qd, v.setZero(); };
      FixedBaseSimulator sim(model, gains);
      const auto run = sim.run(reference, VectorX::Zero(n), VectorX::Zero(n), 20.0, 1e-3, 100);
      Data data(model);
      const VectorX g = gravity(model, data, qd);
      INFO(name << ", damping " << d);
      CHECK((run.back().q - qd).cwiseAbs().maxCoeff() < 1e-10);
      CHECK(run.back().v.cwiseAbs().maxCoeff() < 1e-10);
      CHECK((run.back().tau - g).cwiseAbs().maxCoeff() < 1e-9);
      // Gravity does work: the steady torque is far from zero.
      CHECK(std::abs(g[0]) > 1.0);
    }
  }
}

TEST_CASE("Gains, controller and sampled references check their input", "[pd]") {
  const Model model = chain_model("frontal_2link");
  Data data(model);
  const VectorX q = (VectorX(2) << 0.2, -0.1).finished();
  const PdGains gains = critically_damped_gains(model, q, 2.0, 0.7);
  const MatrixX m = crba(model, data, q);
  CHECK(gains.kp[1] == Approx(m(1, 1) * 4.0));
  CHECK(gains.kv[0] == Approx(2 * 0.7 * 2.0 * m(0, 0)));
  PdGravityController controller(model, gains);
  const VectorX v = (VectorX(2) << 0.3, 0.4).finished(), qd = (VectorX(2) << 0.5, 0.0).finished();
  const VectorX vd = VectorX::Zero(2);
  const VectorX tau = controller.torque(data, q, v, qd, vd);
  const VectorX expected = gains.kp.cwiseProduct(qd - q) + gains.kv.cwiseProduct(vd - v) + gravity(model, data, q);
  CHECK((tau - expected).cwiseAbs().maxCoeff() < 1e-15);
  CHECK_THROWS_AS(PdGravityController(model, PdGains{VectorX::Ones(3), VectorX::Ones(2)}), ArgumentError);
  CHECK_THROWS_AS(PdGravityController(model, PdGains{VectorX::Ones(2), -VectorX::Ones(2)}), ArgumentError);
  CHECK_THROWS_AS(critically_damped_gains(model, q, 0.0), ArgumentError);
  CHECK_THROWS_AS(controller.torque(data, q, v, VectorX::Zero(3), vd), ArgumentError);
  // A sampled straight line is interpolated exactly, with its slope as the velocity.
  std::vector<VectorX> samples;
  for (int k = 0; k <= 10; ++k) samples.push_back((VectorX(2) << 1.0 + 0.5 * k * 0.1, -2.0 * k * 0.1).finished());
  const SampledJointReference line(0.0, 0.1, samples);
  VectorX qs(2), vs(2);
  line(0.437, qs, vs);
  CHECK(qs[0] == Approx(1.0 + 0.5 * 0.437));
  CHECK(qs[1] == Approx(-2.0 * 0.437));
  CHECK(vs[0] == Approx(0.5));
  CHECK(vs[1] == Approx(-2.0));
  CHECK_THROWS_AS(SampledJointReference(0.0, 0.0, samples), ArgumentError);
  FixedBaseSimulator sim(model, gains);
  CHECK_THROWS_AS(sim.run(line, q, v, 1.0, -1.0), ArgumentError);
}

TEST_CASE("The controller and the simulator's right-hand side do not allocate", "[pd][allocations]") {
  REQUIRE(test::AllocationCounter::available());
  const Model model = chain_model("sagittal_4link");
  Data data(model);
  const VectorX q = (VectorX(4) << 0.3, -0.2, 0.1, 0.4).finished(), v = VectorX::Constant(4, 0.5);
  const VectorX qd = VectorX::Constant(4, 0.2), vd = VectorX::Zero(4);
  const PdGains gains = critically_damped_gains(model, qd, 3.0);
  PdGravityController controller(model, gains);
  FixedBaseSimulator sim(model, gains);
  const auto reference = [&](double, Eigen::Ref<VectorX> qr, Eigen::Ref<VectorX> vr) { qr = qd, vr = vd; };
  const JointReference function(reference);
  VectorX dq(4), dv(4);
  test::AllocationCounter::start();
  controller.torque(data, q, v, qd, vd);
  sim.derivative(function, 0.1, q, v, dq, dv);
  CHECK(test::AllocationCounter::stop() == 0);
  CHECK(dq == v);
  CHECK(dv.allFinite());
}
