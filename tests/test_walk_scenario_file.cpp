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

TEST_CASE("walking scenario files: numbers that would hang, overflow or write without bound are refused", "[io][scenarios]") {
  struct Case {
    std::string text, error;   // after kMinimal; the error's start (file, line, section, key, what)
  };
  // Each was accepted before, and hung (fixed_step, sample_interval, period), failed later naming a library function
  // (gravity, joints), or ran on nonsense (negative counts).
  const Case cases[] = {
      {"[run]\nfixed_step = 1e-300\n", "bad.scn:4: [run] fixed_step: must be in [1e-09, 0.1]"},
      {"[run]\nfixed_step = 1e300\n", "bad.scn:4: [run] fixed_step: must be in [1e-09, 0.1]"},
      {"[run]\nsample_interval = 1e-300\n", "bad.scn:4: [run] sample_interval: must be in [1e-09, 1e+06]"},
      {"[run]\nsample_interval = -0.01\n", "bad.scn:4: [run] sample_interval: must be in"},
      {"[run]\nmax_step = 1e-300\n", "bad.scn:4: [run] max_step: must be in [1e-09, 1e+06]"},
      {"[run]\nmax_events = -1\n", "bad.scn:4: [run] max_events: must be in [1, 1e+07]"},
      {"[run]\nmax_events = 0\n", "bad.scn:4: [run] max_events: must be in"},
      {"[run]\nmax_events = 2.5\n", "bad.scn:4: [run] max_events: expected an integer"},
      {"[run]\nzeno_events = 1\n", "bad.scn:4: [run] zeno_events: must be in [2, 1e+06]"},
      {"[run]\njacobian_refresh = 0\n", "bad.scn:4: [run] jacobian_refresh: must be in [1, 1e+06]"},
      {"[run]\nevent_time_tolerance = 1e-300\n", "bad.scn:4: [run] event_time_tolerance: must be in [1e-12, 0.001]"},
      {"[run]\nzeno_window = 0\n", "bad.scn:4: [run] zeno_window: must be in"},
      {"[run]\nrtol = 1e300\n", "bad.scn:4: [run] rtol: must be in [1e-14, 0.01]"},
      {"[run]\natol = 0\n", "bad.scn:4: [run] atol: must be in [1e-16, 0.01]"},
      {"[run]\nstart = 1e300\nend = 1e300\n", "bad.scn:4: [run] start: must be in [-1e+06, 1e+06]"},
      {"[run]\nend = 1e300\n", "bad.scn:4: [run] end: must be in [-1e+06, 1e+06]"},
      {"[run]\nstart = 5\nend = 1\n", "bad.scn:5: [run] end: must not be before start"},
      {"[run]\nend = nan\n", "bad.scn:4: [run] end: expected a number, got 'nan'"},
      {"[run]\nend = inf\n", "bad.scn:4: [run] end: expected a number, got 'inf'"},
      {"[physics]\ngravity = 1e300\n", "bad.scn:4: [physics] gravity: must be in [0.001, 1000]"},
      {"[physics]\ndamping = 1e300\n", "bad.scn:4: [physics] damping: must be in [0, 1e+12]"},
      {"[physics]\ndrift_rate = 1e300\n", "bad.scn:4: [physics] drift_rate: must be in [0, 10000]"},
      {"[ground]\nfriction = 1e300\n", "bad.scn:4: [ground] friction: must be in [0, 1000]"},
      {"[ground]\nheight = 1e300\n", "bad.scn:4: [ground] height: must be in [-1e+06, 1e+06]"},
      {"[ground]\nregion = 1e300 0 0.5\n", "bad.scn:4: [ground] region: must be in [-1e+06, 1e+06]"},
      {"[ground]\nregion = 1 1e300 0.5\n", "bad.scn:4: [ground] region: must be in [-1e+06, 1e+06]"},
      {"[ground]\nregion = 1 0 -0.5\n", "bad.scn:4: [ground] region: must be in [0, 1000]"},
      {"[robot]\nsole_heel = -1e300\n", "bad.scn:4: [robot] sole_heel: must be in [-1e+06, 1e+06]"},
      {"[initial]\nx = 1e300\n", "bad.scn:4: [initial] x: must be in [-1e+06, 1e+06]"},
      {"[initial]\nq.left_knee = 1e300\n", "bad.scn:4: [initial] q.left_knee: must be in [-1000, 1000] (rad"},
      {"[initial]\nv.left_knee = 1e300\n", "bad.scn:4: [initial] v.left_knee: must be in [-10000, 10000]"},
      {"[initial]\nq.left_knee = 10\nq.left_knee = 20\n", "bad.scn:5: [initial] q.left_knee: given twice"},
      {"[initial]\nbase = 1e300 0 0\n", "bad.scn:4: [initial] base: must be in [-1e+06, 1e+06]"},
      {"[initial]\nbase = 0 0 0\nbase_rate = 0 1e300 0\n", "bad.scn:5: [initial] base_rate: must be in"},
      {"[controller]\nknee_force_joints = 0 1 2 99\n",
       "bad.scn:4: [controller] knee_force_joints: joint number 99 is not one of the paper's 0 ... 8"},
      {"[controller]\nhead_force_joints = -1\n", "bad.scn:4: [controller] head_force_joints: joint number -1"},
      {"[controller]\nperiod = 1e-300\n", "bad.scn:4: [controller] period: must be in [0.01, 1e+06]"},
      {"[controller]\nknee_force = 1e300 0 0\n", "bad.scn:4: [controller] knee_force: must be in [-1e+06, 1e+06]"},
      {"[controller]\ntype = feedback\n[feedback]\nhip_height = 1e300\n",
       "bad.scn:6: [feedback] hip_height: must be in [-1e+09, 1e+09]"},
      {"[robot]\nbiped = no\n[contacts]\nsole = foot foot_frame -1e300 1\n[initial]\nbase = 0 1 0\n"
       "[controller]\ntype = zero\n",
       "bad.scn:6: [contacts] sole: must be in [-1e+06, 1e+06]"},
      {"[run]\nendd = 3\n", "bad.scn:4: [run] endd: unknown key"},
      {"[run]\nend = 3\nend = 4\n", "bad.scn:5: [run] end: given twice (first on line 4)"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    CHECK_THAT(error_of(std::string(kMinimal) + c.text), Catch::StartsWith(c.error));
  }
  // At the limits, and 0 for "none", still read.
  const heeltoe::WalkScenario s = heeltoe::read_walk_scenario(heeltoe::KeyValueFile::parse(
      std::string(kMinimal) + "[run]\nsample_interval = 0\nmax_step = 0\nfixed_step = 1e-9\nend = 1e6\n", "ok.scn"));
  CHECK(s.integrator.sample_interval == 0.0);
  CHECK(s.integrator.max_step == 0.0);
  CHECK(s.integrator.fixed_step == 1e-9);
  CHECK(s.end_time == 1e6);
}

TEST_CASE("walking scenario files: a floating base with spatial soles, points, an incline and a 3-D pose", "[io][scenarios]") {
  using heeltoe::Vector3;
  const std::string robot = "[robot]\nurdf = box.urdf\nbiped = no\nbase = floating\n";
  const heeltoe::WalkScenario s = heeltoe::read_walk_scenario(heeltoe::KeyValueFile::parse(
      robot +
          "[contacts]\nsole = bottom bottom -0.25 0.25 -0.1 0.1\nsole_polygon = tri top 0 0 0.1 0 0 0.1\n"
          "point = tip top\n[ground]\nfriction = 0.3\nincline = 20 90\n"
          "[initial]\nbase = 1 2 3 10 20 30\nbase_rate = 0.1 0.2 0.3 40 50 60\n",
      "box3d.scn"));
  CHECK(s.base == heeltoe::Base::Floating);
  REQUIRE(s.contacts.size() == 3);
  CHECK(s.contacts[0].kind == heeltoe::ContactKind::Sole);
  CHECK((s.contacts[0].heel == -0.25 && s.contacts[0].toe == 0.25));
  CHECK((s.contacts[0].right == -0.1 && s.contacts[0].left == 0.1));
  REQUIRE(s.contacts[1].polygon.size() == 3);
  CHECK(s.contacts[1].polygon[1] == heeltoe::Vector2(0.1, 0.0));
  CHECK(s.contacts[2].kind == heeltoe::ContactKind::Point);
  // The incline rises 20° toward +y (heading 90°): its normal leans toward −y.
  REQUIRE(s.ground.size() == 1);
  const double d = M_PI / 180.0;
  CHECK((s.ground[0].normal - Vector3(0.0, -std::sin(20 * d), std::cos(20 * d))).norm() < 1e-15);
  CHECK(s.ground[0].friction == 0.3);
  CHECK(s.base_position == Vector3(1, 2, 3));
  CHECK((s.base_rpy - d * Vector3(10, 20, 30)).norm() < 1e-15);
  CHECK(s.base_linear_rate == Vector3(0.1, 0.2, 0.3));
  CHECK((s.base_angular_rate - d * Vector3(40, 50, 60)).norm() < 1e-15);

  // Each mistake names its key.
  const std::string box = robot + "[initial]\nbase = 0 0 0.1 0 0 0\n";
  CHECK_THAT(error_of(robot + "[contacts]\nsole = bottom bottom -0.25 0.25\n[initial]\nbase = 0 0 0.1 0 0 0\n"),
             Catch::Contains("[contacts] sole") && Catch::Contains("HEEL TOE RIGHT LEFT"));
  CHECK_THAT(error_of(robot + "[contacts]\nsole = b bottom -0.25 0.25 0.1 -0.1\n[initial]\nbase = 0 0 0.1 0 0 0\n"),
             Catch::Contains("RIGHT < LEFT"));
  CHECK_THAT(error_of(robot + "[contacts]\nsole_polygon = p bottom 0 0 1 0\n[initial]\nbase = 0 0 0.1 0 0 0\n"),
             Catch::Contains("at least three vertices"));
  CHECK_THAT(error_of(std::string(kMinimal) + "biped = no\n[contacts]\nsole_polygon = p b 0 0 1 0 0 1\n"
                                              "[initial]\nbase = 0 0 0\n"),
             Catch::Contains("needs a floating base"));
  CHECK_THAT(error_of(robot + "[contacts]\npoint = p top\n"), Catch::Contains("[initial] base") &&
                                                                  Catch::Contains("x y z roll pitch yaw"));
  CHECK_THAT(error_of(robot + "[contacts]\npoint = p top\n[initial]\nbase = 0 0 0.1\n"),
             Catch::Contains("[initial] base"));
  CHECK_THAT(error_of("[robot]\nurdf = r.urdf\nbase = floating\n"), Catch::Contains("[robot] base") &&
                                                                        Catch::Contains("biped = no"));
  CHECK_THAT(error_of(robot + "[contacts]\npoint = p top\n[physics]\nslope = 10\n[initial]\nbase = 0 0 0.1 0 0 0\n"),
             Catch::Contains("[physics] slope") && Catch::Contains("incline"));
  CHECK_THAT(error_of(robot + "[contacts]\npoint = p top\n[ground]\nincline = 95 0\n[initial]\nbase = 0 0 0.1 0 0 0\n"),
             Catch::Contains("[ground] incline") && Catch::Contains("[0, 90)"));
  CHECK_THAT(error_of(robot + "[contacts]\npoint = p top\n[ground]\nincline = 5 0\nregion = 1 0 0.5\n"
                              "[initial]\nbase = 0 0 0.1 0 0 0\n"),
             Catch::Contains("one plane"));
  CHECK_THAT(error_of(std::string(kMinimal) + "biped = no\n[contacts]\npoint = p top\n[ground]\nincline = 5 0\n"
                                              "[initial]\nbase = 0 0 0\n"),
             Catch::Contains("[ground] incline") && Catch::Contains("floating base"));
  CHECK_THAT(error_of(std::string(kMinimal) + "base = spherical\n"), Catch::Contains("[robot] base"));
}
