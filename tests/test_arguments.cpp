// Bad arguments to every algorithm: a vector of the wrong size, a NaN or an infinity in q, v, a or tau, and indices
// out of range each throw ArgumentError naming the function and the argument, before anything is computed.
#include <catch2/catch.hpp>

#include <functional>
#include <limits>

#include "test_models.hpp"

using namespace heeltoe;
using Catch::Contains;

namespace {

// One algorithm call with its arguments by name; `call` receives the (possibly corrupted) vectors.
struct Call {
  const char* function;
  std::vector<const char*> arguments;  // names of the vector arguments, in order
  std::function<void(const std::vector<VectorX>&)> call;
};

}  // namespace

TEST_CASE("wrong-size and non-finite vectors are named with their function", "[arguments]") {
  const Model model = test::branching_tree(Base::Floating);
  Data data(model);
  const int body = model.nbodies() - 1, frame = model.frame_index("toe");
  const Vector3 point(0.1, 0.0, 0.0);
  Matrix6X jac6(6, model.nv());
  Matrix3X jac3(3, model.nv());
  auto& m = model;
  auto& d = data;
  const std::vector<Call> calls = {
      {"rnea", {"q", "v", "a"}, [&](const auto& x) { rnea(m, d, x[0], x[1], x[2]); }},
      {"nonlinear_effects", {"q", "v"}, [&](const auto& x) { nonlinear_effects(m, d, x[0], x[1]); }},
      {"gravity", {"q"}, [&](const auto& x) { gravity(m, d, x[0]); }},
      {"crba", {"q"}, [&](const auto& x) { crba(m, d, x[0]); }},
      {"aba", {"q", "v", "tau"}, [&](const auto& x) { aba(m, d, x[0], x[1], x[2]); }},
      {"forward_kinematics", {"q"}, [&](const auto& x) { forward_kinematics(m, d, x[0]); }},
      {"forward_kinematics", {"q", "v"}, [&](const auto& x) { forward_kinematics(m, d, x[0], x[1]); }},
      {"forward_kinematics", {"q", "v", "a"}, [&](const auto& x) { forward_kinematics(m, d, x[0], x[1], x[2]); }},
      {"frame_placement", {"q"}, [&](const auto& x) { frame_placement(m, d, x[0], "toe"); }},
      {"frame_jacobian", {"q"}, [&](const auto& x) { frame_jacobian(m, d, x[0], frame); }},
      {"point_jacobian", {"q"}, [&](const auto& x) { point_jacobian(m, d, x[0], body, point); }},
      {"point_bias_acceleration", {"v"}, [&](const auto& x) { point_bias_acceleration(m, d, x[0], body, point); }},
      {"frame_bias_acceleration", {"v"}, [&](const auto& x) { frame_bias_acceleration(m, d, x[0], frame); }},
      {"center_of_mass", {"q"}, [&](const auto& x) { center_of_mass(m, d, x[0]); }},
      {"center_of_mass_velocity", {"q", "v"}, [&](const auto& x) { center_of_mass_velocity(m, d, x[0], x[1]); }},
      {"center_of_mass_jacobian", {"q"}, [&](const auto& x) { center_of_mass_jacobian(m, d, x[0]); }},
      {"kinetic_energy", {"q", "v"}, [&](const auto& x) { kinetic_energy(m, d, x[0], x[1]); }},
      {"potential_energy", {"q"}, [&](const auto& x) { potential_energy(m, d, x[0]); }},
      {"total_momentum", {"q", "v"}, [&](const auto& x) { total_momentum(m, d, x[0], x[1]); }},
      {"joint_damping_torque", {"v"}, [&](const auto& x) { joint_damping_torque(m, x[0]); }},
      {"integrate", {"q", "v"}, [&](const auto& x) { integrate(m, x[0], x[1]); }},
      {"difference", {"q0", "q1"}, [&](const auto& x) { difference(m, x[0], x[1]); }},
      {"configuration_rate", {"q", "v"}, [&](const auto& x) { configuration_rate(m, x[0], x[1]); }},
  };
  std::mt19937 rng(81);
  const VectorX q = random_configuration(model, rng);
  const VectorX v = test::random_vector(model.nv(), rng);
  auto good_value = [&](const std::string& name) { return name[0] == 'q' ? q : v; };

  for (const Call& c : calls) {
    std::vector<VectorX> good;
    for (const char* name : c.arguments) good.push_back(good_value(name));
    INFO(c.function << " with " << c.arguments.size() << " vector arguments");
    REQUIRE_NOTHROW(c.call(good));
    for (size_t i = 0; i < c.arguments.size(); ++i) {
      const std::string name = c.arguments[i];
      INFO("argument " << name);
      // Too short, too long, empty.
      for (Eigen::Index size : {good[i].size() - 1, good[i].size() + 1, Eigen::Index(0)}) {
        std::vector<VectorX> bad = good;
        bad[i] = VectorX::Ones(size);
        CHECK_THROWS_AS(c.call(bad), ArgumentError);
        CHECK_THROWS_WITH(c.call(bad), Contains(std::string(c.function) + ": " + name + " has size " +
                                                std::to_string(size) + ", expected " +
                                                std::to_string(good[i].size())));
      }
      // NaN and infinity, at the last entry.
      for (double bad_value : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        std::vector<VectorX> bad = good;
        const Eigen::Index last = bad[i].size() - 1;
        bad[i][last] = bad_value;
        CHECK_THROWS_AS(c.call(bad), ArgumentError);
        CHECK_THROWS_WITH(c.call(bad), Contains(std::string(c.function) + ": " + name + "[" + std::to_string(last) +
                                                "] is not finite"));
      }
    }
  }
}

TEST_CASE("indices out of range and wrong-size outputs are refused", "[arguments]") {
  const Model model = test::branching_tree(Base::Fixed);
  Data data(model);
  const VectorX q = model.neutral_configuration();
  const VectorX v = VectorX::Zero(model.nv());
  forward_kinematics(model, data, q, v);
  const int nf = model.nframes(), nb = model.nbodies();
  Matrix6X jac6(6, model.nv());
  Matrix3X jac3(3, model.nv());
  const Vector3 point = Vector3::Zero();
  for (int bad : {-1, nf}) {
    CHECK_THROWS_WITH(frame_jacobian(model, data, q, bad), Contains("frame_jacobian: frame index"));
    CHECK_THROWS_WITH(frame_jacobian_from_kinematics(model, data, bad, ReferenceFrame::World, jac6),
                      Contains("frame_jacobian_from_kinematics: frame index " + std::to_string(bad)));
    CHECK_THROWS_WITH(frame_bias_acceleration(model, data, v, bad), Contains("frame_bias_acceleration: frame"));
    CHECK_THROWS_WITH(frame_placement(model, data, bad), Contains("frame_placement: frame"));
    CHECK_THROWS_WITH(frame_velocity(model, data, bad), Contains("frame_velocity: frame"));
    CHECK_THROWS_WITH(frame_acceleration(model, data, bad), Contains("frame_acceleration: frame"));
  }
  for (int bad : {-1, nb}) {
    CHECK_THROWS_WITH(point_jacobian(model, data, q, bad, point), Contains("point_jacobian: body index"));
    CHECK_THROWS_WITH(point_jacobian_from_kinematics(model, data, bad, point, jac3),
                      Contains("point_jacobian_from_kinematics: body index"));
    CHECK_THROWS_WITH(point_bias_acceleration(model, data, v, bad, point), Contains("point_bias_acceleration: body"));
  }
  // An output Jacobian of the wrong width.
  Matrix6X narrow(6, model.nv() - 1);
  Matrix3X wide(3, model.nv() + 1);
  CHECK_THROWS_WITH(frame_jacobian_from_kinematics(model, data, 0, ReferenceFrame::World, narrow),
                    Contains("frame_jacobian_from_kinematics: jacobian is 6 x " + std::to_string(model.nv() - 1)));
  CHECK_THROWS_WITH(point_jacobian_from_kinematics(model, data, 1, point, wide),
                    Contains("point_jacobian_from_kinematics: jacobian is 3 x " + std::to_string(model.nv() + 1)));
  // A point that is not finite, and an unknown frame name.
  CHECK_THROWS_WITH(point_jacobian(model, data, q, 1, Vector3(0.0, std::nan(""), 0.0)),
                    Contains("point_jacobian: point"));
  CHECK_THROWS_WITH(frame_placement(model, data, q, "no_such_frame"), Contains("no_such_frame"));
  CHECK_THROWS_AS(model.q_index("no_such_joint"), ModelError);
  CHECK_THROWS_WITH(model.v_index("no_such_joint"), Contains("no_such_joint"));
}

TEST_CASE("aba refuses a joint that moves no mass instead of returning NaN", "[arguments]") {
  // A massless leaf link on a revolute joint: M(q) is singular (a legal URDF, but no forward dynamics).
  ModelBuilder b("massless_leaf");
  JointSpec j;
  j.name = "shoulder";
  j.axis = Vector3::UnitY();
  const int arm = b.add_joint(ModelBuilder::world, j, "arm", Inertia::rod(1.0, 0.5, -Vector3::UnitZ()));
  j.name = "wrist";
  j.placement = Transform::from_translation(Vector3(0.0, 0.0, -0.5));
  b.add_joint(arm, j, "hand", Inertia());
  const Model model = b.build();
  Data data(model);
  const VectorX zero = VectorX::Zero(model.nv());
  CHECK_THROWS_AS(aba(model, data, zero, zero, zero), SolverError);
  CHECK_THROWS_WITH(aba(model, data, zero, zero, zero), Contains("aba") && Contains("'wrist'"));
  // aba_derivatives solves with M itself and names the same joint.
  CHECK_THROWS_AS(aba_derivatives(model, data, zero, zero, zero), SolverError);
  CHECK_THROWS_WITH(aba_derivatives(model, data, zero, zero, zero), Contains("'wrist'"));
  // The same on a floating base that carries nothing.
  ModelBuilder fb("massless_base");
  fb.add_floating_base("root_joint", "ghost", Inertia());
  const Model floating = fb.build();
  Data fdata(floating);
  const VectorX zero6 = VectorX::Zero(6);
  CHECK_THROWS_WITH(aba(floating, fdata, floating.neutral_configuration(), zero6, zero6),
                    Contains("aba") && Contains("'root_joint'"));
}
