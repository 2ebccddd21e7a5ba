// Derivatives of the KKT dynamics of one contact mode against central differences of ConstrainedDynamics::solve
// through integrate, on random states of the planar biped (every foot mode, drift control on and off) and of a 3-D
// floating-base tree; exact identities of ∂/∂τ; no allocation once built.
#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "contact_test_models.hpp"
#include "heeltoe/contact/constrained_dynamics_derivatives.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

double relative_error(const MatrixX& x, const MatrixX& y) {
  if (y.size() == 0) return x.size() == 0 ? 0.0 : 1.0;
  return (x - y).cwiseAbs().maxCoeff() / (1.0 + y.cwiseAbs().maxCoeff());
}

// λ of the solver's rows, from its per-contact forces.
VectorX row_multipliers(const ConstrainedDynamics& s) {
  VectorX l(s.rows());
  for (int r = 0; r < s.rows(); ++r) {
    const ContactForce& f = s.force(s.row_contact(r));
    l[r] = s.row_kind(r) == RowKind::Normal ? f.normal : s.row_kind(r) == RowKind::Tangential ? f.tangential : f.moment;
  }
  return l;
}

struct Differences {
  MatrixX ddq_dq, ddq_dv, ddq_dtau, dl_dq, dl_dv, dl_dtau;
};

// Central differences (step h) of q̈ and λ along each tangent direction of q, each v and each τ.
Differences central_differences(const Model& model, const ContactSet& set, const VectorX& q, const VectorX& v,
                                const VectorX& tau, const ContactModes& modes, const Ground& ground,
                                const DriftControl& drift, double h) {
  const int nv = model.nv();
  Data data(model);
  ConstrainedDynamics solver(model, set);
  const int m = (solver.solve(data, q, v, tau, modes, ground, drift), solver.rows());
  Differences d{MatrixX(nv, nv), MatrixX(nv, nv), MatrixX(nv, nv), MatrixX(m, nv), MatrixX(m, nv), MatrixX(m, nv)};
  auto column = [&](int j, int which) {
    VectorX ddq[2], lambda[2];
    for (int side = 0; side < 2; ++side) {
      const double e = side == 0 ? h : -h;
      VectorX dq = VectorX::Zero(nv), qs = q, vs = v, ts = tau;
      dq[j] = e;
      if (which == 0) qs = integrate(model, q, dq);
      if (which == 1) vs[j] += e;
      if (which == 2) ts[j] += e;
      ddq[side] = solver.solve(data, qs, vs, ts, modes, ground, drift);
      lambda[side] = row_multipliers(solver);
    }
    MatrixX& a = which == 0 ? d.ddq_dq : which == 1 ? d.ddq_dv : d.ddq_dtau;
    MatrixX& l = which == 0 ? d.dl_dq : which == 1 ? d.dl_dv : d.dl_dtau;
    a.col(j) = (ddq[0] - ddq[1]) / (2.0 * h);
    l.col(j) = (lambda[0] - lambda[1]) / (2.0 * h);
  };
  for (int which = 0; which < 3; ++which)
    for (int j = 0; j < nv; ++j) column(j, which);
  return d;
}

// Every derivative against its central difference (1e-6 relative: the dynamics' third derivatives reach 10²–10³,
// and h = 1e-5 leaves ~1e-8 of truncation and ~1e-9 of rounding).
void check_against_differences(const Model& model, const ContactSet& set, const VectorX& q, const VectorX& v,
                               const VectorX& tau, const ContactModes& modes, const Ground& ground,
                               const DriftControl& drift) {
  Data data(model);
  ConstrainedDynamicsDerivatives derivatives(model, set);
  derivatives.compute(data, q, v, tau, modes, ground, drift);
  const Differences d = central_differences(model, set, q, v, tau, modes, ground, drift, 1e-5);
  INFO("modes: " << set.describe(modes) << ", rows " << derivatives.rows());
  CHECK(relative_error(derivatives.acceleration_dq(), d.ddq_dq) < 1e-6);
  CHECK(relative_error(derivatives.acceleration_dv(), d.ddq_dv) < 1e-6);
  CHECK(relative_error(derivatives.acceleration_dtau(), d.ddq_dtau) < 1e-6);
  CHECK(relative_error(derivatives.multipliers_dq(), d.dl_dq) < 1e-6);
  CHECK(relative_error(derivatives.multipliers_dv(), d.dl_dv) < 1e-6);
  CHECK(relative_error(derivatives.multipliers_dtau(), d.dl_dtau) < 1e-6);
  CHECK(relative_error(derivatives.multipliers(), row_multipliers(derivatives.solver())) == 0.0);
}

// Modes of the biped's feet: both soles sticking; one sticking and one sliding; toe and heel points.
std::vector<ContactModes> biped_modes(const ContactSet& set) {
  const int right = set.index("right_sole"), left = set.index("left_sole");
  std::vector<ContactModes> out;
  ContactModes m = set.all_off();
  out.push_back(m);
  m[right] = ContactState::sticking(0.02);
  m[left] = ContactState::sticking(-0.03);
  out.push_back(m);
  m[left] = ContactState::sliding(+1);
  out.push_back(m);
  m = set.all_off();
  m[set[right].toe_contact] = ContactState::sticking(0.1);
  m[set[left].heel_contact] = ContactState::sliding(-1);
  out.push_back(m);
  m[set[right].toe_contact] = ContactState::sliding(+1);
  out.push_back(m);
  return out;
}

}  // namespace

TEST_CASE("KKT derivatives of the planar biped match central differences in every foot mode",
          "[constrained_dynamics_derivatives]") {
  const Model model = test::maeba_biped();
  const ContactSet set = test::maeba_contacts(model);
  std::mt19937 rng(31);
  // Two grounds: the left foot's heel and toe on different friction (the sole's moment carries friction).
  const Ground ground({{-1e9, 0.0, 0.5, "", Vector3::UnitZ()}, {0.05, 0.0, 0.8, "", Vector3::UnitZ()}});
  for (int sample = 0; sample < 4; ++sample) {
    const VectorX q = test::maeba_standing(model, 0.3 + 0.1 * sample) + test::random_vector(model.nq(), rng, 0.1);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 5.0);
    for (const ContactModes& modes : biped_modes(set))
      for (const DriftControl& drift : {DriftControl(), DriftControl::critically_damped(20.0)})
        check_against_differences(model, set, q, v, tau, modes, ground, drift);
  }
}

TEST_CASE("KKT derivatives on a 3-D floating base use integrate's tangent and match central differences",
          "[constrained_dynamics_derivatives]") {
  const Model model = test::branching_tree(Base::Floating);
  ContactSet set;
  const int sole = set.add_sole(model, "foot_sole", "foot", -0.1, 0.2);
  const int hand = set.add_point(model, "hand", "forearm");
  std::mt19937 rng(5);
  // The sole's pitch residual is not integrable in 3-D (∂C/∂q = J only in the sagittal plane): velocity gain only.
  const DriftControl drift{15.0, 0.0};
  for (int sample = 0; sample < 3; ++sample) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    const VectorX tau = test::random_vector(model.nv(), rng, 3.0);
    ContactModes modes = set.all_off();
    modes[sole] = ContactState::sticking(0.0);
    modes[hand] = ContactState::sliding(-1);
    check_against_differences(model, set, q, v, tau, modes, Ground(), drift);
    modes[sole] = ContactState::sliding(+1);
    modes[hand] = ContactState::sticking(0.3);
    check_against_differences(model, set, q, v, tau, modes, Ground(), drift);
  }
}

TEST_CASE("KKT derivatives: ∂/∂τ solves the bordered system exactly, and nothing is allocated",
          "[constrained_dynamics_derivatives]") {
  const Model model = test::maeba_biped();
  const ContactSet set = test::maeba_contacts(model);
  std::mt19937 rng(8);
  const VectorX q = test::maeba_standing(model) + test::random_vector(model.nq(), rng, 0.1);
  const VectorX v = test::random_vector(model.nv(), rng), tau = test::random_vector(model.nv(), rng, 5.0);
  Data data(model);
  ConstrainedDynamicsDerivatives d(model, set);
  // Both soles sticking (Ĵ = J): X = ∂q̈/∂τ = M⁻¹ − M⁻¹Jᵀ(J M⁻¹Jᵀ)⁻¹J M⁻¹ is symmetric, J X = 0 and X M X = X.
  d.compute(data, q, v, tau, biped_modes(set)[1], Ground());
  const MatrixX x = d.acceleration_dtau(), j = d.solver().row_jacobian();
  const MatrixX mass = crba(model, data, q);
  const double scale = 1.0 + x.cwiseAbs().maxCoeff();
  CHECK((j * x).cwiseAbs().maxCoeff() < 1e-12 * scale);
  CHECK((x - x.transpose()).cwiseAbs().maxCoeff() < 1e-12 * scale);
  CHECK(relative_error(x * mass * x, x) < 1e-12);
  // Once built, a compute allocates nothing (a sliding mode, drift on).
  const ContactModes sliding = biped_modes(set)[2];
  const Ground ground;
  const DriftControl drift = DriftControl::critically_damped(10.0);
  d.compute(data, q, v, tau, sliding, ground, drift);
  CHECK(test::allocations_in([&] { d.compute(data, q, v, tau, sliding, ground, drift); }) == 0);
}
