// `heeltoe view`: a run's state CSV (and event CSV) → one self-contained HTML page that replays it in a browser
// (docs/viewer.md; the page's code is web/viewer).
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_paths.hpp"
#include "commands.hpp"
#include "heeltoe/io/file_writer.hpp"
#include "heeltoe/io/output_files.hpp"
#include "heeltoe/scenarios/walk_scenario_file.hpp"
#include "options.hpp"
#include "view_replay.hpp"

namespace heeltoe::cli {

namespace {

const char* kViewHelp =
    R"(usage: heeltoe view RUN_state.csv [--events FILE | --no-events] [--scenario FILE] [--base B] [-o FILE]

Writes one self-contained HTML page that replays a run of heeltoe walk in a browser, offline: the robot drawn from
its URDF on heeltoe's kinematics of every row, the ground's friction regions, contact forces coloured by mode, the
centre of mass and the centres of pressure; play, scrub, speed, steps from event to event, a timeline of phases and
events, and a plot of any column (docs/viewer.md).

options:
  --events FILE     the run's event CSV (default: RUN_events.csv beside RUN_state.csv, if there)
  --no-events       no event file (the phase bands then come from the state file's phase column)
  --scenario FILE   the scenario that wrote the run (default: the shipped scenario of scenarios/, or of
                    <prefix>/share/heeltoe/scenarios, whose [output] state_csv has the state file's name)
  --base B          auto (default: from the q columns), planar (q.base_x, q.base_z, q.base_pitch) or floating
                    (q.root_joint.x, .y, .z, .qx, .qy, .qz, .qw)
  -o, --output FILE the page (default: RUN.html beside RUN_state.csv)
  --quiet           no summary on stdout
  --help            this text

A state file with a missing or malformed column, rows out of time order, or a centre of mass that is not the
scenario robot's is refused with the file, line and column named; nothing is written then, and the exit code is 1.
)";

struct ViewOptions {
  std::string state, events, scenario, output;
  bool no_events = false, quiet = false, help = false;
  ViewBase base = ViewBase::Auto;
};

bool is_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}


std::string name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// RUN_state.csv → RUN (and any other name.csv → name).
std::string run_stem(const std::string& state) {
  if (ends_with(state, "_state.csv")) return state.substr(0, state.size() - 10);
  if (ends_with(state, ".csv")) return state.substr(0, state.size() - 4);
  return state;
}

ViewOptions parse_view(int argc, char** argv) {
  ViewOptions o;
  OptionReader in("view", argc, argv);
  while (in.next()) {
    const std::string& word = in.option();
    if (in.is("--help") || in.is("-h")) {
      o.help = true;
    } else if (in.is("--events")) {
      o.events = in.text();
    } else if (in.is("--no-events")) {
      o.no_events = true;
    } else if (in.is("--scenario")) {
      o.scenario = in.text();
    } else if (in.is("--base")) {
      const std::string b = in.choice({"auto", "planar", "floating"});
      o.base = b == "planar" ? ViewBase::Planar : b == "floating" ? ViewBase::Floating : ViewBase::Auto;
    } else if (in.is("-o") || in.is("--output")) {
      o.output = in.text();
    } else if (in.is("--quiet")) {
      o.quiet = true;
    } else if (!word.empty() && word[0] != '-') {
      if (!o.state.empty())
        in.fail("one state file only: got '" + o.state + "' and '" + word + "' (see heeltoe view --help)");
      o.state = word;
    } else {
      in.unknown();
    }
  }
  if (o.help) return o;
  if (o.state.empty()) in.fail("which run? name its state file: heeltoe view RUN_state.csv (see heeltoe view --help)");
  if (o.no_events && !o.events.empty()) in.fail("--events and --no-events together");
  return o;
}

// The shipped scenario (scenarios/, or beside an installed command) whose [output] state_csv names a file of this
// name, or "".
std::string shipped_scenario_for(const std::string& state) {
  const std::string folder = scenarios_dir();
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return "";
  std::vector<std::string> files;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (ends_with(name, ".scn")) files.push_back(folder + "/" + name);
  }
  ::closedir(dir);
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) {
    try {
      if (name_of(load_walk_scenario(f).state_csv) == name_of(state))
        return std::filesystem::path(f).lexically_normal().string();
    } catch (const Error&) {
      // A broken scenario file is not this run's.
    }
  }
  return "";
}

}  // namespace

int view(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  ViewOptions o = parse_view(argc, argv);
  if (o.help) {
    std::cout << kViewHelp;
    return 0;
  }
  if (!viewer_built()) replay_page(Replay());   // says why, before any file is read
  if (o.scenario.empty()) {
    o.scenario = shipped_scenario_for(o.state);
    if (o.scenario.empty())
      throw ArgumentError("which scenario wrote '" + o.state + "'? No shipped scenario writes a state file of that "
                          "name: pass --scenario FILE");
  }
  if (o.events.empty() && !o.no_events && is_file(run_stem(o.state) + "_events.csv"))
    o.events = run_stem(o.state) + "_events.csv";
  if (o.output.empty()) o.output = run_stem(o.state) + ".html";

  const WalkScenario scenario = load_walk_scenario(o.scenario);
  OutputPlan plan;
  plan.input(o.state, "the state file");
  if (!o.events.empty()) plan.input(o.events, "--events");
  plan.input(o.scenario, "--scenario");
  plan.input(scenario.urdf, "the scenario's [robot] urdf");
  plan.output(o.output, "-o");
  plan.check();

  const CsvTable state = read_csv_table(o.state);
  std::unique_ptr<CsvTable> events;
  if (!o.events.empty()) events = std::make_unique<CsvTable>(read_csv_table(o.events));
  const Replay replay = make_replay(scenario, o.scenario, state, events.get(), o.base);
  const std::string page = replay_page(replay);
  FileWriter out(o.output);
  out.write(page);
  out.commit();
  if (!o.quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::cout << "wrote " << o.output << " (" << page.size() / 1024 << " KiB): " << replay.frames << " frames, "
              << replay.events.size() << " events, " << replay.bodies.size() << " links, " << replay.contacts.size()
              << " contacts, " << replay.base << " base, scenario " << o.scenario << ", in " << seconds << " s\n";
  }
  return 0;
}

}  // namespace heeltoe::cli
