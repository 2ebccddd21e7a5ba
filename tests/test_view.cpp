// `heeltoe view` (docs/viewer.md): the CSV reader and the atomic file writer it uses, the replay of the hand-made 3-D
// run (tests/view) against heeltoe's own frame placements, and the command on bad input — a missing or malformed
// column, rows out of order, a file of another robot — refused in words, with no page (and no temporary) left.
// The page itself is tested in a browser: web/viewer/test/browser.mjs (ctest viewer_browser_*).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "heeltoe/algorithms/kinematics.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/io/csv_table.hpp"
#include "heeltoe/io/file_writer.hpp"
#include "heeltoe/io/urdf.hpp"
#include "heeltoe/model/data.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "test_folders.hpp"
#include "view_replay.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;

const std::string kViewData = HEELTOE_MODELS_DIR "/../tests/view/";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The message of the Error that `f` throws ("" if none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const heeltoe::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("view: the CSV reader takes what CsvWriter writes (quotes, CRLF, blank lines) and refuses broken files by line",
          "[view][csv]") {
  const heeltoe::CsvTable t("t,phase,x\r\n0,\"a, \"\"b\"\"\",1.5\n\n1,\"two\nlines\",-2e-3\n2,,3", "run.csv");
  REQUIRE(t.rows() == 3);
  CHECK(t.text(0, 1) == "a, \"b\"");
  CHECK(t.text(1, 1) == "two\nlines");
  CHECK(t.text(2, 1).empty());
  CHECK(t.line(0) == 2);
  CHECK(t.line(1) == 4);
  CHECK(t.line(2) == 6);
  CHECK(t.numbers("x", "") == std::vector<double>{1.5, -2e-3, 3});
  CHECK_THAT(error_of([&] { t.numbers("y", "the y of the robot"); }), Contains("run.csv: no column 'y' (the y of the robot)"));
  CHECK_THAT(error_of([&] { t.numbers("phase", ""); }), Contains("run.csv, line 2, column 'phase': 'a, \"b\"' is not a finite number"));
  CHECK_THAT(error_of([] { heeltoe::CsvTable("a,b\n1,2\n3\n", "f.csv"); }), Contains("f.csv, line 3: 1 field, but the header has 2 columns"));
  CHECK_THAT(error_of([] { heeltoe::CsvTable("a,b\n1,\"2\n", "f.csv"); }), Contains("line 2: a quoted field is never closed"));
  CHECK_THAT(error_of([] { heeltoe::CsvTable("a,b\n1,\"2\"x\n", "f.csv"); }), Contains("text after the closing quote"));
  CHECK_THAT(error_of([] { heeltoe::CsvTable("a,a\n", "f.csv"); }), Contains("the column 'a' appears twice"));
  CHECK_THAT(error_of([] { heeltoe::CsvTable("a,,b\n", "f.csv"); }), Contains("column 2 has no name"));
  CHECK_THAT(error_of([] { heeltoe::CsvTable("", "f.csv"); }), Contains("the file is empty"));
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "1.5x", " ", "0x"})
    CHECK_THAT(error_of([&] { heeltoe::CsvTable(std::string("a\n") + bad + "\n", "f.csv").numbers("a", ""); }),
               Contains("is not a finite number"));
  CHECK(heeltoe::CsvTable("a\n4.9e-324\n", "f.csv").numbers("a", "")[0] > 0.0);   // a subnormal is a number
  CHECK_THAT(error_of([] { heeltoe::read_csv_table("/nonexistent/run.csv"); }), Contains("/nonexistent/run.csv: cannot open"));
  CHECK_THAT(error_of([] { heeltoe::read_csv_table("/"); }), Contains("is a directory"));
}

TEST_CASE("view: the file writer leaves the whole file or nothing", "[view]") {
  const std::string folder = test::fresh_folder("view_writer");
  {
    heeltoe::FileWriter w(folder + "/page.html");
    w.write("half");
  }
  CHECK(fs::is_empty(folder));
  {
    heeltoe::FileWriter w(folder + "/page.html");
    w.write("<html>").write(std::string("</html>"));
    w.commit();
    CHECK(w.bytes() == 13);
  }
  CHECK(read(folder + "/page.html") == "<html></html>");
  CHECK_THAT(error_of([&] { heeltoe::FileWriter w(folder); }), Contains("is not a regular file"));
}

TEST_CASE("view: the 3-D replay places every link where heeltoe's kinematics of the floating base does", "[view]") {
  const std::string scenario_path = kViewData + "floating_biped.scn";
  const heeltoe::WalkScenario scenario = heeltoe::load_walk_scenario(scenario_path);
  const heeltoe::CsvTable state = heeltoe::read_csv_table(kViewData + "floating_biped_state.csv");
  const heeltoe::CsvTable events = heeltoe::read_csv_table(kViewData + "floating_biped_events.csv");
  const heeltoe::cli::Replay r =
      heeltoe::cli::make_replay(scenario, scenario_path, state, &events, heeltoe::cli::ViewBase::Auto);
  CHECK(r.base == "floating");
  REQUIRE(r.frames == 6);
  CHECK(r.bodies.size() == 9);
  CHECK(r.contacts.size() == 6);
  CHECK(r.feet == std::vector<std::string>{"right_sole", "left_sole"});
  CHECK(r.events.size() == 3);
  REQUIRE(r.phases.size() == 2);
  CHECK(r.phases[0].name == "I");
  CHECK(r.phases[1].begin == 1.0);

  const heeltoe::Model model = heeltoe::load_urdf(scenario.urdf, heeltoe::Base::Floating);
  heeltoe::Data data(model);
  const std::vector<std::string> names = model.q_names();
  double worst = 0.0, worst_rotation = 0.0;
  for (std::size_t i = 0; i < r.frames; ++i) {
    heeltoe::VectorX q(model.nq());
    for (std::size_t k = 0; k < names.size(); ++k)
      q[static_cast<Eigen::Index>(k)] = state.numbers("q." + names[k], "")[i];
    for (std::size_t b = 0; b < r.bodies.size(); ++b) {
      const heeltoe::Transform X = heeltoe::frame_placement(model, data, q, r.bodies[b]);
      for (int j = 0; j < 3; ++j)
        worst = std::max(worst, std::abs(r.body_position[(i * r.bodies.size() + b) * 3 + j] - X.translation[j]));
      const float* xyzw = &r.body_rotation[(i * r.bodies.size() + b) * 4];
      const heeltoe::Quaternion drawn(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
      worst_rotation = std::max(worst_rotation, heeltoe::Quaternion(X.rotation).angularDistance(drawn.normalized()));
    }
    // The right sole carries 0.6 n at its heel and 0.4 n at its toe: its centre of pressure is 0.1 m ahead of the
    // sole frame (heel −0.5, toe 1.0), and the force acts there; the left foot carries nothing.
    const heeltoe::Vector3 cop = heeltoe::frame_placement(model, data, q, "right_sole").act_point(heeltoe::Vector3(0.1, 0, 0));
    const bool loaded = i < 5;
    for (int j = 0; j < 3; ++j) {
      if (loaded) CHECK(std::abs(r.cop[(i * 2 + 0) * 3 + j] - cop[j]) < 1e-12);
      if (loaded) CHECK(std::abs(r.contact_point[(i * 6 + 0) * 3 + j] - cop[j]) < 1e-12);
      CHECK(std::isnan(r.cop[(i * 2 + 1) * 3 + j]));
    }
    CHECK(r.contact_mode[i * 6 + 0] == (loaded ? heeltoe::cli::kModeSticking : heeltoe::cli::kModeOff));
    const double n = loaded ? 100.0 + 10.0 * r.time[i] : 0.0;
    CHECK(r.contact_force[(i * 6 + 0) * 3 + 0] == Approx(0.2 * n));
    CHECK(r.contact_force[(i * 6 + 0) * 3 + 1] == Approx(-0.05 * n));
    CHECK(r.contact_force[(i * 6 + 0) * 3 + 2] == Approx(n));
  }
  CHECK(worst < 1e-12);
  CHECK(worst_rotation < 1e-6);   // rotations are float32

  // The same rows read as a planar run have no planar base columns.
  CHECK_THAT(error_of([&] { heeltoe::cli::make_replay(scenario, scenario_path, state, nullptr, heeltoe::cli::ViewBase::Planar); }),
             Contains("no column 'q.base_x'"));
  // A quaternion that is not a unit one is refused, naming its line.
  std::string text = read(kViewData + "floating_biped_state.csv");
  const std::size_t row = text.find("\n0.5,I,0.15,0.1,0.525,") + 1;
  text.replace(text.find(",0.9913077127456439,", row), 20, ",0.5,");
  const heeltoe::CsvTable skewed(text, "skewed.csv");
  CHECK_THAT(error_of([&] { heeltoe::cli::make_replay(scenario, scenario_path, skewed, nullptr, heeltoe::cli::ViewBase::Auto); }),
             Contains("skewed.csv, line 3: the base quaternion (q.root_joint.qx … qw) has norm"));
}

#ifdef HEELTOE_CLI

namespace {

struct Result {
  int code;
  std::string output;
};

Result run(const std::string& folder, const std::string& arguments) {
  const std::string command = "cd '" + folder + "' && timeout 120 " + std::string(HEELTOE_CLI) + " " + arguments +
                              " > cli.log 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(folder + "/cli.log")};
}

// A fresh folder holding the paper's walking run (maeba_walk_state.csv, maeba_walk_events.csv).
std::string folder_with_run(const std::string& name) {
  const std::string folder = test::fresh_folder(name);
  const Result walk = run(folder, "walk --quiet --scenario " HEELTOE_MODELS_DIR "/../scenarios/maeba_walk.scn --end 2");
  REQUIRE(walk.code == 0);
  return folder;
}

bool shows_internals(const std::string& text) {
  for (const char* word : {"std::", "bad_alloc", "vector::", "terminate", "what()"})
    if (text.find(word) != std::string::npos) return true;
  return false;
}

// Every file of the folder but the run's CSV files and the log.
std::vector<std::string> others(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string n = e.path().filename().string();
    if (n != "cli.log" && n != "maeba_walk_state.csv" && n != "maeba_walk_events.csv" && n != "bad_state.csv")
      names.push_back(n);
  }
  return names;
}

// The state file with the field of `column` on the data row `row` (1 = the first) replaced by `value`, or the
// column's name replaced (row 0).
std::string edited(const std::string& text, const std::string& column, int row, const std::string& value) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<std::string> header;
  std::istringstream h(lines[0]);
  for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  const std::size_t c = static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  REQUIRE(c < header.size());
  std::vector<std::string> fields;
  std::istringstream r(lines[static_cast<std::size_t>(row)]);
  for (std::string f; std::getline(r, f, ',');) fields.push_back(f);
  fields[c] = value;
  std::string joined;
  for (std::size_t k = 0; k < fields.size(); ++k) joined += (k ? "," : "") + fields[k];
  lines[static_cast<std::size_t>(row)] = joined;
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST_CASE("view: the command writes the page of a shipped run, finding its scenario and events by name", "[view][cli]") {
  const std::string folder = folder_with_run("view_page");
  const Result r = run(folder, "view maeba_walk_state.csv");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("wrote maeba_walk.html"));
  CHECK_THAT(r.output, Contains("scenarios/maeba_walk.scn"));
  const std::string page = read(folder + "/maeba_walk.html");
  if (!heeltoe::cli::viewer_built()) {
    WARN("heeltoe view was built without its page (tools/web_env.sh): its contents are not checked");
    return;
  }
  CHECK_THAT(page, Contains("<script type=\"application/json\" id=\"heeltoe-replay\">{\"format\":\"heeltoe-replay-1\""));
  CHECK_THAT(page, Contains("\"events\":[{\"t\":0,\"from\":\"start\",\"to\":\"I\",\"condition\":\"initial state\"}"));
  // Nothing to fetch: no script, style or image from elsewhere (the browser test also watches every request).
  for (const char* outside : {"<script src", "<link", "<img", "https://"}) CHECK(page.find(outside) == std::string::npos);
}

TEST_CASE("view: a missing or malformed column, rows out of order, another robot's file: an error in words, no page",
          "[view][cli]") {
  const std::string folder = folder_with_run("view_errors");
  const std::string scenario = "--scenario " HEELTOE_MODELS_DIR "/../scenarios/maeba_walk.scn";
  const std::string text = read(folder + "/maeba_walk_state.csv");
  struct Case {
    std::string state, arguments, message;
  };
  const std::vector<Case> cases = {
      {edited(text, "q.right_knee", 0, "q.right_kneee"), scenario,
       "bad_state.csv: no column 'q.right_knee' (a coordinate of the robot 'maeba_biped' of the run of scenario "
       "'maeba_walk'"},
      {edited(text, "f.left_sole.n", 7, "abc"), scenario, "bad_state.csv, line 8, column 'f.left_sole.n': 'abc' is not a finite number"},
      {edited(text, "q.base_x", 3, ""), scenario, "bad_state.csv, line 4, column 'q.base_x': '' is not a finite number"},
      {edited(text, "energy.kinetic", 5, "nan"), scenario, "line 6, column 'energy.kinetic': 'nan' is not a finite number"},
      {edited(text, "t", 9, "0.001"), scenario, "bad_state.csv, line 10: t = 0.001 is before the previous row's 0.07"},
      {edited(text, "q.right_hip", 4, "0.5"), scenario, "bad_state.csv, line 5: com.x = "},
      {edited(text, "com.z", 0, "com.z,extra"), scenario, "bad_state.csv, line 2: 49 fields, but the header has 50 columns"},
      {text.substr(0, text.find('\n') + 1), scenario, "bad_state.csv: the file has a header but no rows"},
      {"", scenario, "bad_state.csv: the file is empty"},
      {text, "--scenario " HEELTOE_MODELS_DIR "/../scenarios/box_incline.scn", "no column 'f.bottom.n'"},
      {text, "", "which scenario wrote 'bad_state.csv'? No shipped scenario writes a state file of that name"},
      {text, scenario + " --base floating", "no column 'q.root_joint.x'"},
      {text, scenario + " --events maeba_walk_state.csv", "maeba_walk_state.csv: no column 'from'"},
      {text, scenario + " -o bad_state.csv", "is the input the state file 'bad_state.csv'"},
      {text, scenario + " -o /", "is a folder"},
      {text, scenario + " --base sideways", "--base must be one of auto, planar, floating"},
      {text, scenario + " --speed 2", "unknown option '--speed'"},
      {text, scenario + " other.csv", "one state file only"},
  };
  for (const Case& c : cases) {
    INFO(c.arguments << " / " << c.message);
    write(folder + "/bad_state.csv", c.state);
    const Result r = run(folder, "view bad_state.csv " + c.arguments);
    CHECK(r.code != 0);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK_FALSE(shows_internals(r.output));
    CHECK(others(folder).empty());   // no page and no temporary
  }
  const Result none = run(folder, "view");
  CHECK(none.code != 0);
  CHECK_THAT(none.output, Contains("which run? name its state file"));
}

#endif
