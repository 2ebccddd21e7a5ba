// Derivatives of the plastic impact of one mode against central differences through integrate, on random states of
// the planar biped and a 3-D floating-base tree; v⁺ and Λ equal ImpactMap's for the mode it chooses; ∂v⁺/∂v⁻ is the
// projection it must be; no allocation once built.
#include <catch2/catch.hpp>

#include "allocation_counter.hpp"
#include "contact_test_models.hpp"
#include "heeltoe/contact/impact.hpp"
#include "heeltoe/contact/impact_derivatives.hpp"
#include "test_models.hpp"

using namespace heeltoe;

namespace {

double relative_error(const MatrixX& x, const MatrixX& y) {
  if (y.size() == 0) return x.size() == 0 ? 0.0 : 1.0;
  return (x - y).cwiseAbs().maxCoeff() / (1.0 + y.cwiseAbs().maxCoeff());
}

// ∂v⁺/∂q, ∂v⁺/∂v⁻, ∂Λ/∂q, ∂Λ/∂v⁻ against central differences (step 1e-5; 1e-6 relative as for the dynamics).
void check_against_differences(const Model& model, const ContactSet& set, const VectorX& q, const VectorX& v,
                               const ContactModes& modes, const Ground& ground) {
  const int nv = model.nv();
  Data data(model);
  ImpactDerivatives d(model, set), probe(model, set);
  d.compute(data, q, v, modes, ground);
  const int m = d.rows();
  MatrixX vq(nv, nv), vv(nv, nv), lq(m, nv), lv(m, nv);
  const double h = 1e-5;
  for (int j = 0; j < nv; ++j) {
    VectorX dq = VectorX::Zero(nv);
    dq[j] = h;
    probe.compute(data, integrate(model, q, dq), v, modes, ground);
    const VectorX vp = probe.velocity_after(), lp = probe.impulses();
    probe.compute(data, integrate(model, q, -dq), v, modes, ground);
    vq.col(j) = (vp - probe.velocity_after()) / (2.0 * h);
    lq.col(j) = (lp - probe.impulses()) / (2.0 * h);
    probe.compute(data, q, v + dq, modes, ground);
    const VectorX vp2 = probe.velocity_after(), lp2 = probe.impulses();
    probe.compute(data, q, v - dq, modes, ground);
    vv.col(j) = (vp2 - probe.velocity_after()) / (2.0 * h);
    lv.col(j) = (lp2 - probe.impulses()) / (2.0 * h);
  }
  INFO("modes: " << set.describe(modes) << ", rows " << m);
  CHECK(relative_error(d.velocity_dq(), vq) < 1e-6);
  CHECK(relative_error(d.velocity_dv(), vv) < 1e-6);
  CHECK(relative_error(d.impulses_dq(), lq) < 1e-6);
  CHECK(relative_error(d.impulses_dv(), lv) < 1e-6);
}

}  // namespace

TEST_CASE("Impact derivatives of the planar biped match central differences", "[impact_derivatives]") {
  const Model model = test::maeba_biped();
  const ContactSet set = test::maeba_contacts(model);
  const int right = set.index("right_sole"), left = set.index("left_sole");
  std::mt19937 rng(12);
  const Ground ground({{-1e9, 0.0, 0.5, "", Vector3::UnitZ()}, {0.05, 0.0, 0.8, "", Vector3::UnitZ()}});
  for (int sample = 0; sample < 4; ++sample) {
    const VectorX q = test::maeba_standing(model, 0.3 + 0.1 * sample) + test::random_vector(model.nq(), rng, 0.1);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    ContactModes modes = set.all_off();
    modes[right] = ContactState::sticking(0.0);
    modes[left] = ContactState::sticking(0.1);
    check_against_differences(model, set, q, v, modes, ground);
    modes[left] = ContactState::sliding(-1);
    check_against_differences(model, set, q, v, modes, ground);
    modes = set.all_off();
    modes[set[right].toe_contact] = ContactState::sliding(+1);
    modes[set[left].heel_contact] = ContactState::sticking(0.0);
    check_against_differences(model, set, q, v, modes, ground);
  }
}

TEST_CASE("Impact derivatives on a 3-D floating base match central differences along integrate's tangent",
          "[impact_derivatives]") {
  const Model model = test::branching_tree(Base::Floating);
  ContactSet set;
  const int sole = set.add_sole(model, "foot_sole", "foot", -0.1, 0.2);
  const int hand = set.add_point(model, "hand", "forearm");
  std::mt19937 rng(3);
  for (int sample = 0; sample < 3; ++sample) {
    const VectorX q = random_configuration(model, rng);
    const VectorX v = test::random_vector(model.nv(), rng, 1.0);
    ContactModes modes = set.all_off();
    modes[sole] = ContactState::sliding(+1);
    modes[hand] = ContactState::sticking(0.0);
    check_against_differences(model, set, q, v, modes, Ground());
  }
}

TEST_CASE("Impact derivatives: v⁺ is ImpactMap's for its chosen mode, ∂v⁺/∂v⁻ projects, no allocation",
          "[impact_derivatives]") {
  const Model model = test::maeba_biped();
  const ContactSet set = test::maeba_contacts(model);
  const int right = set.index("right_sole"), left = set.index("left_sole");
  Data data(model);
  // Standing on the right sole, the left sole lands flat while the body moves down and forward.
  VectorX q = test::maeba_standing(model);
  VectorX v = VectorX::Zero(model.nv());
  v[model.v_index("base_x")] = 0.3;
  v[model.v_index("base_z")] = -0.4;
  v[model.v_index("left_knee")] = 0.5;
  ContactModes before = set.all_off();
  forward_kinematics(model, data, q);
  before[right] = ContactState::sticking(data.body_placement[set[right].body].act_point(set[right].placement.translation).x());
  ImpactMap map(model, set);
  VectorX v_after = v;
  const ImpactResult& result = map.apply(data, q, v_after, before, {left}, Ground());
  ImpactDerivatives d(model, set);
  d.compute(data, q, v, result.modes, Ground());
  CHECK(relative_error(d.velocity_after(), v_after) < 1e-12);
  // P = ∂v⁺/∂v⁻ = I − M⁻¹Ĵᵀ(J M⁻¹Ĵᵀ)⁻¹J is a projection: P P = P, and P v⁻ = v⁺ (the map is linear in v⁻).
  const MatrixX p = d.velocity_dv();
  CHECK((p - p * p).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + p.cwiseAbs().maxCoeff()));
  CHECK(relative_error(p * v, v_after) < 1e-12);
  for (int r = 0; r < d.rows(); ++r) {
    const ContactImpulse& impulse = result.impulses[d.row_contact(r)];
    const double expected = d.row_kind(r) == RowKind::Normal ? impulse.normal
                            : d.row_kind(r) == RowKind::Tangential ? impulse.tangential : impulse.moment;
    CHECK(std::abs(d.impulses()[r] - expected) < 1e-10 * (1.0 + std::abs(expected)));
  }
  CHECK(d.rows() > 0);
  const Ground ground;
  CHECK(test::allocations_in([&] { d.compute(data, q, v, result.modes, ground); }) == 0);
}
