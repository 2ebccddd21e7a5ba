// `heeltoe walk` from the command line: the paper's walking scenario end to end into CSV, every phase change logged;
// failed runs write nothing and exit non-zero; bad options, scenario values and outputs are refused before the run,
// naming the option or `file:line: [section] key`; a long run shows its progress.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "test_folders.hpp"

#ifdef HEELTOE_CLI

namespace {

using test::fresh_folder;

// Fields of one CSV line (the walker's CSV never quotes a field that holds a comma in these tests' columns, but
// descriptive phase names are plain text; a quoted field is unquoted here).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(split(line));
  return rows;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// Runs the command with stdout and stderr into <folder>/cmd_walk.log; its exit code.
int run(const std::string& folder, const std::string& arguments) {
  const std::string command = std::string(HEELTOE_CLI) + " " + arguments + " > " + folder + "/cmd_walk.log 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("heeltoe walk runs the paper's scenario end to end, logging every phase change", "[cli][walker]") {
  const std::string kOut = fresh_folder("cli_walk_run");
  for (const char* integrator : {"cvode", "fixed"}) {
    INFO(integrator);
    const std::string states = kOut + "/cli_walk_state_" + integrator + ".csv";
    const std::string events = kOut + "/cli_walk_events_" + integrator + ".csv";
    std::remove(states.c_str());
    std::remove(events.c_str());
    const int code = run(kOut, std::string("walk --quiet --integrator ") + integrator + " --state-csv " + states +
                         " --events-csv " + events);
    INFO(slurp(kOut + "/cmd_walk.log"));
    REQUIRE(code == 0);
    const auto s = read_csv(states), e = read_csv(events);
    REQUIRE(s.size() > 100);
    REQUIRE(e.size() >= 3);
    // Headers as documented in docs/cli.md.
    const std::vector<std::string>& h = s[0];
    CHECK(h[0] == "t");
    CHECK(h[1] == "phase");
    CHECK(h[2] == "stance");
    CHECK(h[3] == "q.base_x");
    const std::vector<std::string> tail{"com.x", "com.z", "com.vx", "com.vz", "energy.kinetic", "energy.potential",
                                        "residual.position", "residual.velocity"};
    CHECK(std::vector<std::string>(h.end() - 8, h.end()) == tail);
    for (const char* column : {"v.base_pitch", "q.left_knee", "v.neck", "f.right_sole.n", "f.right_sole.t",
                               "f.left_sole.toe.n", "f.left_sole.heel"})
      CHECK(std::find(h.begin(), h.end(), column) != h.end());
    CHECK(e[0] == std::vector<std::string>{"t", "from", "to", "condition", "heel_x"});
    for (const auto& row : s) CHECK(row.size() == h.size());
    // The event log: a start row, a chain of events, and a turnover or the end time as the last row.
    CHECK(e[1][1] == "start");
    CHECK(e[1][2] == s[1][1]);
    for (std::size_t k = 2; k < e.size(); ++k) CHECK(e[k][1] == e[k - 1][2]);
    const std::string last = e.back()[2];
    CHECK((last == "turnover" || last == "end"));
    if (last == "end") CHECK(std::stod(e.back()[0]) == 20.0);
    // Every phase change of the state file happens at a logged event with that from → to.
    for (std::size_t k = 2; k < s.size(); ++k) {
      if (s[k][1] == s[k - 1][1]) continue;
      bool logged = false;
      for (std::size_t j = 2; j < e.size(); ++j)
        if (e[j][0] == s[k][0] && e[j][2] == s[k][1]) logged = true;
      INFO("phase change at t = " << s[k][0] << ": " << s[k - 1][1] << " -> " << s[k][1]);
      CHECK(logged);
    }
    // No temporary file left beside the outputs.
    for (const auto& entry : std::filesystem::directory_iterator(kOut))
      CHECK(entry.path().string().find(".csv.tmp") == std::string::npos);
  }
}

TEST_CASE("heeltoe walk: a failed run says why, exits non-zero and writes nothing", "[cli][walker]") {
  const std::string kOut = fresh_folder("cli_walk_failed");
  const std::string states = kOut + "/cli_walk_failed_state.csv", events = kOut + "/cli_walk_failed_events.csv";
  std::remove(states.c_str());
  std::remove(events.c_str());
  // At most two events for this scenario (it has six): the run must stop and write nothing.
  const std::string scenario = kOut + "/cli_walk_zeno.scn";
  {
    std::string text = slurp(HEELTOE_MODELS_DIR "/../scenarios/maeba_walk.scn");
    text.replace(text.find("urdf = ../models"), 16, std::string("urdf = ") + HEELTOE_MODELS_DIR);
    text.replace(text.find("[run]"), 5, "[run]\nmax_events = 2");
    std::ofstream(scenario) << text;
  }
  CHECK(run(kOut, "walk --scenario " + scenario + " --state-csv " + states + " --events-csv " + events) == 1);
  const std::string log = slurp(kOut + "/cmd_walk.log");
  CHECK(log.find("the run failed: too many events") != std::string::npos);
  CHECK(log.find("no output written") != std::string::npos);
  CHECK_FALSE(exists(states));
  CHECK_FALSE(exists(events));
  for (const auto& entry : std::filesystem::directory_iterator(kOut))
    CHECK(entry.path().string().find(".csv.tmp") == std::string::npos);
  // Bad options and bad scenario files are errors too.
  CHECK(run(kOut, "walk --integrator rk4") != 0);
  CHECK(slurp(kOut + "/cmd_walk.log").find("--integrator must be one of cvode, fixed, not 'rk4'") != std::string::npos);
  CHECK(run(kOut, "walk --scenario /nonexistent.scn") != 0);
  CHECK(slurp(kOut + "/cmd_walk.log").find("/nonexistent.scn: cannot open the file") != std::string::npos);
  CHECK(run(kOut, "walk --help") == 0);
  CHECK(slurp(kOut + "/cmd_walk.log").find("usage: heeltoe walk") != std::string::npos);
}

namespace {

using Catch::Contains;

// The paper's scenario copied into `folder` with `extra` keys put at the top of their sections ("[run]\nend = 1"
// replaces "[run]" by that), its URDF named absolutely (or as `urdf`).
std::string scenario_copy(const std::string& folder, const std::string& name, const std::string& section = "",
                          const std::string& keys = "", const std::string& urdf = "") {
  std::string text = slurp(HEELTOE_MODELS_DIR "/../scenarios/maeba_walk.scn");
  const std::string model = urdf.empty() ? std::string(HEELTOE_MODELS_DIR) + "/maeba_biped/maeba_biped.urdf" : urdf;
  const std::size_t at = text.find("urdf = ../models");
  text.replace(at, text.find('\n', at) - at, "urdf = " + model);
  // A key given here replaces the file's own (a key given twice is an error).
  std::istringstream lines(keys);
  std::string line;
  while (std::getline(lines, line)) {
    const std::string key = line.substr(0, line.find(" ="));
    const std::size_t section_at = text.find("[" + section + "]");
    const std::size_t own = text.find("\n" + key + " =", section_at);
    const std::size_t next_section = text.find("\n[", section_at + 1);
    if (own != std::string::npos && own < next_section) text.erase(own, text.find('\n', own + 1) - own);
    text.insert(text.find('\n', section_at) + 1, line + "\n");
  }
  const std::string path = folder + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("heeltoe walk: options and scenario values that would hang or run away are refused before the run",
          "[cli][walker]") {
  const std::string folder = test::fresh_folder("cli_walk_ranges");
  const std::string tiny_step = scenario_copy(folder, "tiny_step.scn", "run", "integrator = fixed\nfixed_step = 1e-300");
  const std::string tiny_sample = scenario_copy(folder, "tiny_sample.scn", "run", "sample_interval = 1e-300");
  const std::string fine_sample = scenario_copy(folder, "fine_sample.scn", "run", "sample_interval = 1e-9");
  const std::string joints = scenario_copy(folder, "joints.scn", "controller", "knee_force_joints = 0 1 2 99");
  const std::string gravity = scenario_copy(folder, "gravity.scn", "physics", "gravity = 1e300");
  const std::string no_samples = scenario_copy(folder, "no_samples.scn", "run", "sample_interval = 0");
  // Before: --step 1e-300 and the two sample intervals hung (or would have written 200 GB), --end nan showed
  // simulate_cvode, --rtol 1e300 a mass matrix, gravity and the joint numbers a library function.
  test::check_refused(folder, "walk ", {
      {"--end nan", "--end needs a number, got 'nan'"},
      {"--end inf", "--end inf is outside [-1e+06, 1e+06]"},
      {"--end -1", "--end -1 is before the scenario's start time 0 s"},
      {"--end 1e300", "--end 1e300 is outside"},
      {"--end", "--end needs a value"},
      {"--end --quiet", "--end needs a value, got the option '--quiet'"},
      {"--integrator fixed --step 1e-300", "--step 1e-300 is outside [1e-09, 0.1]"},
      {"--integrator fixed --step 10", "--step 10 is outside"},
      {"--integrator fixed --step 1e-6", "makes 20000000 steps, more than the 1000000 allowed (use --allow-large"},
      {"--end 1e6", "--end 1e+06 s / [run] sample_interval 0.01 s makes 100000001 rows of the state file"},
      {"--end 1e5 --scenario " + no_samples, "--end 100000 s / [run] max_step 0.01 s makes 10000000 steps at least"},
      {"--rtol 1e300", "--rtol 1e300 is outside [1e-14, 0.01]"},
      {"--rtol 1e-300", "--rtol 1e-300 is outside"},
      {"--atol -1", "--atol -1 is outside [1e-16, 0.01]"},
      {"--integrator rk4", "--integrator must be one of cvode, fixed, not 'rk4'"},
      {"--scenario /dev/zero", "/dev/zero: is larger than 4 MiB"},
      {"--scenario " + folder, "is a directory, not a file"},
      {"--bogus", "unknown option '--bogus'"},
      {"--scenario " + tiny_step, "tiny_step.scn:51: [run] fixed_step: must be in [1e-09, 0.1]"},
      {"--scenario " + tiny_sample, "tiny_sample.scn:51: [run] sample_interval: must be in [1e-09, 1e+06]"},
      {"--scenario " + fine_sample,
       "[run] end 20 s / [run] sample_interval 1e-09 s makes 20000000001 rows of the state file, more than the 100000"},
      {"--scenario " + joints, "joints.scn:42: [controller] knee_force_joints: joint number 99 is not one of"},
      {"--scenario " + gravity, "gravity.scn:19: [physics] gravity: must be in [0.001, 1000]"},
  });
  std::vector<std::string> left = test::outputs(folder);
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{"fine_sample.scn", "gravity.scn", "joints.scn", "no_samples.scn",
                                         "tiny_sample.scn", "tiny_step.scn"});
}

TEST_CASE("heeltoe walk: outputs that are not regular files, inputs, shared or unwritable are refused before the run",
          "[cli][walker]") {
  const std::string folder = test::fresh_folder("cli_walk_outputs");
  const std::string urdf = folder + "/robot.urdf";
  std::filesystem::copy_file(HEELTOE_MODELS_DIR "/maeba_biped/maeba_biped.urdf", urdf);
  const std::string scenario = scenario_copy(folder, "own.scn", "", "", urdf);
  const std::string shared = scenario_copy(folder, "shared.scn", "output", "state_csv = x.csv\nevents_csv = x.csv");
  const std::string device = scenario_copy(folder, "device.scn", "output", "events_csv = /dev/null");
  const std::string read_only = folder + "/read_only.csv";
  std::ofstream(read_only) << "kept\n";
  std::filesystem::permissions(read_only, std::filesystem::perms::owner_read);
  std::filesystem::create_directories(folder + "/a_folder");
  const std::string original_scenario = slurp(scenario), original_urdf = slurp(urdf);
  // Before: the scenario and the URDF were overwritten, the same file for both kept only the events, and a failed
  // events file left the complete state file behind.
  test::check_refused(folder, "walk --end 0.5 ", {
      {"--state-csv /dev/null", "--state-csv '/dev/null' exists and is not a regular file"},
      {"--events-csv /dev/null", "--events-csv '/dev/null' exists and is not a regular file"},
      {"--scenario " + device, "[output] events_csv '/dev/null' exists and is not a regular file"},
      {"--scenario " + scenario + " --state-csv " + scenario, "is the input --scenario"},
      {"--scenario " + scenario + " --events-csv " + urdf, "is the input [robot] urdf"},
      {"--state-csv same.csv --events-csv ./same.csv", "--events-csv './same.csv' is also --state-csv 'same.csv'"},
      {"--scenario " + shared, "[output] events_csv 'x.csv' is also [output] state_csv 'x.csv'"},
      {"--events-csv no/such/folder/e.csv", "'no/such/folder', which is not an existing folder"},
      {"--events-csv a_folder", "--events-csv 'a_folder' is a folder"},
      {"--state-csv " + read_only, "is read-only"},
  });
  CHECK(slurp(scenario) == original_scenario);
  CHECK(slurp(urdf) == original_urdf);
  CHECK(slurp(read_only) == "kept\n");
  std::vector<std::string> left = test::outputs(folder);
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{"a_folder", "device.scn", "own.scn", "read_only.csv", "robot.urdf",
                                         "shared.scn"});
}

TEST_CASE("heeltoe walk: a joint that moves no mass is named before the run", "[cli][walker]") {
  const std::string folder = test::fresh_folder("cli_walk_massless");
  // The head without mass or inertia: before, the run stopped with "project_to_constraints: the mass matrix is not
  // positive definite", no joint named.
  std::string urdf = slurp(HEELTOE_MODELS_DIR "/maeba_biped/maeba_biped.urdf");
  const std::size_t head = urdf.find("<link name=\"head\">");
  const std::size_t mass = urdf.find("<mass value=", head), inertia = urdf.find("<inertia ", head);
  urdf.replace(inertia, urdf.find("/>", inertia) - inertia, "<inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"");
  urdf.replace(mass, urdf.find("/>", mass) - mass, "<mass value=\"0\"");
  std::ofstream(folder + "/massless_head.urdf") << urdf;
  const std::string scenario = scenario_copy(folder, "massless.scn", "", "", folder + "/massless_head.urdf");
  const test::CliResult r = test::run_cli(folder, "walk --end 1 --scenario " + scenario, 30);
  INFO(r.output);
  CHECK(r.code == 1);
  CHECK_THAT(r.output, Contains("massless_head.urdf': joint 'neck' moves no mass: link 'head'"));
  CHECK_FALSE(test::shows_internals(r.output));
  CHECK_FALSE(std::filesystem::exists(folder + "/maeba_walk_state.csv"));
}

TEST_CASE("heeltoe walk: progress about once a second, none with --quiet, and no file left by SIGINT", "[cli][walker]") {
  const std::string folder = test::fresh_folder("cli_walk_progress");
  // A fixed-step run of minutes (4e5 steps to the turnover), stopped by SIGINT while both temporaries exist.
  const std::string slow = "walk --integrator fixed --step 1e-5 --allow-large --state-csv s.csv --events-csv e.csv";
  const test::CliResult shown = test::run_cli(folder, slow, 4, "INT");
  INFO(shown.output);
  CHECK(shown.code == 124);
  CHECK_THAT(shown.output, Contains("heeltoe walk: t = ") && Contains(" s of 20 s, phase I"));
  CHECK(test::outputs(folder).empty());
  const test::CliResult quiet = test::run_cli(folder, slow + " --quiet", 3, "INT");
  CHECK(quiet.code == 124);
  CHECK(quiet.output.empty());
  CHECK(test::outputs(folder).empty());
}

#endif
