// Walking scenario files: the shipped scenarios carry the paper's numbers; bad files name file, line and key.
#include <catch2/catch.hpp>

#include "heeltoe/scenarios/walk_scenario_file.hpp"

namespace {

std::string scenario_path(const std::string& name) { return std::string(HEELTOE_MODELS_DIR "/../scenarios/") + name; }

std::string error_of(const std::string& text) {
  try {
    heeltoe::read_walk_scenario(heeltoe::KeyValueFile::parse(text, "bad.scn"));
  } catch (const heeltoe::ScenarioError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = "[robot]\nurdf = robot.urdf\n";

}  // namespace

TEST_CASE("the paper's walking scenario has the paper's numbers", "[io][scenarios]") {
  const heeltoe::WalkScenario s = heeltoe::load_walk_scenario(scenario_path("maeba_walk.scn"));
  CHECK(s.gravity == 9.8);
  CHECK(s.override_damping);
  CHECK(s.damping == 50.0);
  REQUIRE(s.ground.size() == 1);
  CHECK(s.ground[0].friction == 0.5);
  CHECK(s.ground[0].height == 0.0);
  CHECK(s.controller == heeltoe::ControllerKind::Puppet);
  CHECK(s.puppet.period == 2.9);
  CHECK(s.puppet.knee_force_amplitude == heeltoe::Vector3(4.0, 0.0, 40.0));
  CHECK(s.puppet.head_force == heeltoe::Vector3(0.49, 0.0, 4.8));
  CHECK(s.puppet.knee_force_joints == std::vector<int>{0, 1, 2, 3});
  CHECK(s.puppet.head_force_joints == std::vector<int>{0, 1, 2, 6, 7, 8});
  CHECK(s.end_time == 20.0);
  CHECK(s.integrator.kind == heeltoe::IntegratorKind::Cvode);
  CHECK(s.integrator.fixed_step == 0.002);
  CHECK(s.joint_rates.empty());   // q̇ = 0 at the start
  CHECK(s.stance_leg == 0);
  CHECK(s.stance_contact == heeltoe::StanceContact::Flat);
  CHECK(std::abs(s.joint_angles.at("left_hip") - (-20.0 * M_PI / 180.0)) < 1e-15);
  CHECK(s.urdf.find("models/maeba_biped/maeba_biped.urdf") != std::string::npos);
  for (const char* f : {"right_knee", "left_knee", "right_hip", "neck", "head_top"})
    CHECK(std::find(s.turnover_frames.begin(), s.turnover_frames.end(), f) != s.turnover_frames.end());
}

TEST_CASE("the free-fall scenarios: tau = 0, the stance contacts of Fig. 8 and 9", "[io][scenarios]") {
  const heeltoe::WalkScenario toe = heeltoe::load_walk_scenario(scenario_path("maeba_free_fall_toe.scn"));
  CHECK(toe.controller == heeltoe::ControllerKind::Zero);
  CHECK(toe.stance_contact == heeltoe::StanceContact::Toe);
  const heeltoe::WalkScenario slide = heeltoe::load_walk_scenario(scenario_path("maeba_free_fall_slide.scn"));
  CHECK(slide.controller == heeltoe::ControllerKind::Zero);
  REQUIRE(slide.ground.size() == 2);
  CHECK(slide.ground[1].friction == 0.0);
  CHECK(slide.ground[1].name == "frictionless");
}

TEST_CASE("walking scenario files: feedback parameters by name, ground regions, errors", "[io][scenarios]") {
  const heeltoe::WalkScenario s = heeltoe::read_walk_scenario(heeltoe::KeyValueFile::parse(
      std::string(kMinimal) +
          "[controller]\ntype = feedback\n[feedback]\nhip_height = 3.9\npush_off_torque = 123\npuppet_gain = 0\n"
          "[ground]\nfriction = 0.5\nregion = 10 0 0.1 ice\nregion = 14 0 0.5\n[initial]\nangle_unit = rad\n"
          "q.left_knee = 0.25\n",
      "ok.scn"));
  CHECK(s.controller == heeltoe::ControllerKind::Feedback);
  CHECK(s.feedback.hip_height == 3.9);
  CHECK(s.feedback.push_off_torque == 123.0);
  CHECK(s.feedback.puppet_gain == 0.0);
  CHECK(s.feedback.step_length == heeltoe::WalkingFeedbackParameters().step_length);
  REQUIRE(s.ground.size() == 3);
  CHECK(s.ground[1].x_begin == 10.0);
  CHECK(s.ground[1].friction == 0.1);
  CHECK(s.ground[1].name == "ice");
  CHECK(s.joint_angles.at("left_knee") == 0.25);

  CHECK(error_of("[robot]\n") == "bad.scn: [robot] urdf: missing (a required key)");
  CHECK(error_of(std::string(kMinimal) + "[controller]\ntype = pid\n") ==
        "bad.scn:4: [controller] type: expected one of puppet, zero, feedback, got 'pid'");
  CHECK(error_of(std::string(kMinimal) + "[physics]\ndamping = -1\n") ==
        "bad.scn:4: [physics] damping: must be in [0, 1e+12] (N m s/rad, as for a URDF's joints), got -1");
  CHECK(error_of(std::string(kMinimal) + "[ground]\nregion = 5 0\n") ==
        "bad.scn:4: [ground] region: expected 'x_begin height friction [name]'");
  CHECK(error_of(std::string(kMinimal) + "[ground]\nregion = 5 0 0.1\nregion = 4 0 0.1\n") ==
        "bad.scn:5: [ground] region: x_begin must increase");
  CHECK(error_of(std::string(kMinimal) + "[run]\nintegrator = rk4\n") ==
        "bad.scn:4: [run] integrator: expected one of cvode, fixed, got 'rk4'");
  CHECK(error_of(std::string(kMinimal) + "[run]\nend = -1\n") == "bad.scn:4: [run] end: must not be before start");
  CHECK(error_of(std::string(kMinimal) + "[controller]\ntype = zero\nperiod = 3\n") ==
        "bad.scn:5: [controller] period: unknown key (misspelt, or not meaningful here)");
  CHECK(error_of(std::string(kMinimal) + "[initial]\nq.left_knee = bent\n") ==
        "bad.scn:4: [initial] q.left_knee: expected a number, got 'bent'");
}
