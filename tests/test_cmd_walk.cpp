// `heeltoe walk` from the command line: the paper's walking scenario end to end into CSV, every phase change logged;
// failed runs write nothing and exit non-zero.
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

#ifdef HEELTOE_CLI

namespace {

// Each test case writes into its own empty folder under the test output folder (ctest runs them in parallel: a
// shared log or a shared folder would let one case read the other's files).
std::string fresh_folder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(HEELTOE_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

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
  CHECK(slurp(kOut + "/cmd_walk.log").find("integrator must be 'cvode' or 'fixed'") != std::string::npos);
  CHECK(run(kOut, "walk --scenario /nonexistent.scn") != 0);
  CHECK(slurp(kOut + "/cmd_walk.log").find("/nonexistent.scn: cannot open the file") != std::string::npos);
  CHECK(run(kOut, "walk --help") == 0);
  CHECK(slurp(kOut + "/cmd_walk.log").find("usage: heeltoe walk") != std::string::npos);
}

#endif
