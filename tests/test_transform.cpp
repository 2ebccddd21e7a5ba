// Plücker transforms of motions, forces and 6×6 inertias against the explicit 6×6 matrices of RBDA Eq. 2.24–2.25.
#include <catch2/catch.hpp>

#include "test_models.hpp"

using namespace heeltoe;

TEST_CASE("act_motion, act_force and act_inertia equal the 6x6 Pluecker matrices", "[spatial]") {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const Transform x = test::random_transform(rng);
    const Matrix6 motion = x.motion_matrix();                          // aXb
    const Matrix6 force = x.inverse().motion_matrix().transpose();     // aXb* = (bXa)ᵀ
    const Vector6 m = test::random_vector(6, rng, 2.0);
    CHECK((x.act_motion(m) - motion * m).norm() <= 1e-13 * (1.0 + m.norm()));
    CHECK((act_motion(x.rotation, x.translation, m) - motion * m).norm() <= 1e-13 * (1.0 + m.norm()));
    CHECK((x.act_force(m) - force * m).norm() <= 1e-13 * (1.0 + m.norm()));
    // A rigid and an articulated-like inertia (any symmetric matrix): I_a = aXb* I_b bXa.
    const Matrix6 rigid = test::random_inertia(rng).matrix();
    Matrix6 articulated = Matrix6::Random();
    articulated = articulated * articulated.transpose() + rigid;
    for (const Matrix6& inertia : {rigid, articulated}) {
      const Matrix6 expected = force * inertia * x.inverse().motion_matrix();
      CHECK((x.act_inertia(inertia) - expected).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
      // add_act_inertia accumulates into what is there.
      Matrix6 sum = rigid;
      x.add_act_inertia(inertia, sum);
      CHECK((sum - rigid - expected).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
    }
  }
}
