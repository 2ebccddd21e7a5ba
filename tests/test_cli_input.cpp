// `heeltoe pd`, `gait` and `demo` on bad command lines: every option checked for range and finiteness with a
// message naming it, no C++ type or function name shown, no run of hours, no output file that is not a regular
// file, names an input or is left half-written, and temporaries removed on SIGTERM.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "cli_run.hpp"
#include "test_folders.hpp"

#ifdef HEELTOE_CLI

namespace {

namespace fs = std::filesystem;
using Catch::Contains;

using test::fresh_folder;

using test::outputs;
using test::shows_internals;
using Result = test::CliResult;

Result run(const std::string& folder, const std::string& arguments, int seconds = 60) {
  return test::run_cli(folder, arguments, seconds);
}

}  // namespace

TEST_CASE("cli: steps, durations and periods out of range are refused at once, naming the option", "[cli]") {
  const std::string folder = fresh_folder("cli_ranges");
  struct Case {
    std::string arguments, option;
  };
  const Case cases[] = {
      {"pd --case i --dt 1e-7", "--allow-large"},   // 1.5e8 steps: 17 minutes before
      {"pd --case i --dt 10", "--dt 10"},            // diverged to 1e116 and exited 0 before
      {"pd --case i --dt 0.5", "diverged"},          // within range, unstable for this chain
      {"pd --case i --duration 1e9", "--duration"},
      {"pd --case i --dt 1e-300", "--dt"},
      {"pd --case i --dt nan", "--dt needs a number"},
      {"pd --case i --dt inf", "--dt inf is outside"},
      {"pd --case i --record-every 2.5", "--record-every needs a whole number"},
      {"pd --case i --kp 1,2,3,1e400 --kv 1,1,1,1", "--kp"},
      {"pd --case i --kp 1e9,1e9,1e9,1e9 --kv 0,0,0,0", "--dt 0.001 s is too long for the gains"},
      {"gait --step-period 1e300", "--step-period"},
      {"gait --sample-dt 1e-300", "--sample-dt"},
      {"gait --sample-dt 1e-6", "--allow-large"},
      {"gait --dt 1e-9", "--allow-large"},
      {"gait --step-length 1e300", "--step-length"},
      {"demo --urdf", "--urdf needs a value"},
      {"demo --urdf --base fixed", "--urdf needs a value, got the option '--base'"},
      {"demo --base", "--base needs a value"},
  };
  for (const Case& c : cases) {
    INFO(c.arguments);
    const Result r = run(folder, c.arguments, 30);
    INFO(r.output);
    CHECK(r.code == 1);
    CHECK_THAT(r.output, Contains(c.option));
    CHECK_FALSE(shows_internals(r.output));
    CHECK(outputs(folder).empty());
  }
}

// AddressSanitizer's operator new reports a failed allocation and aborts instead of throwing std::bad_alloc
// (whatever allocator_may_return_null says), so this case runs only without it.
#ifndef __SANITIZE_ADDRESS__
TEST_CASE("cli: a run too large for memory says so in words", "[cli]") {
  const std::string folder = fresh_folder("cli_memory");
  const Result r = run(folder, "pd --case i --duration 1e6 --dt 1e-5 --record-every 1 --allow-large", 30);
  INFO(r.output);
  CHECK(r.code == 1);
  CHECK_THAT(r.output, Contains("out of memory"));
  CHECK_FALSE(shows_internals(r.output));
}
#endif

TEST_CASE("cli: outputs that are not regular files, or that name an input, are refused before the run", "[cli]") {
  const std::string folder = fresh_folder("cli_outputs");
  const std::string model = std::string(HEELTOE_MODELS_DIR) + "/hernandez_biped/sagittal_4link.dh";
  // A file made read-only stays so, also for root (whom the rename would let replace it).
  const std::string kept = fresh_folder("cli_outputs_kept") + "/read_only.csv";
  std::ofstream(kept) << "kept\n";
  fs::permissions(kept, fs::perms::owner_read);
  test::check_refused(folder, "", {
      {"pd --case i --output /dev/null", "'/dev/null' exists and is not a regular file"},
      {"pd --case i --output " + folder, "is a folder"},
      {"pd --case i --output " + model, "is the input --model"},
      {"pd --case i --output no/such/folder/x.csv", "not an existing folder"},
      {"gait --output /dev/null", "not an existing folder"},
      {"pd --case i --output " + kept, "is read-only"},
  });
  CHECK(outputs(folder).empty());
  std::ifstream in(kept);
  std::string line;
  CHECK((std::getline(in, line) && line == "kept"));
}

TEST_CASE("cli: long pd and gait runs show their progress on stderr, none with --quiet", "[cli]") {
  const std::string folder = fresh_folder("cli_progress");
  // Runs of a few seconds (2e5 steps); before, a run of 17 minutes showed nothing until its summary.
  struct Case {
    std::string arguments, progress, file;
  };
  const Case cases[] = {
      {"pd --case i --duration 6 --dt 3e-5", "heeltoe pd: simulating t = ", "pd_case_i.csv"},
      {"gait --steps 2 --dt 2e-5", "heeltoe gait: tracking t = ", "gait_tracking.csv"},
  };
  for (const Case& c : cases) {
    INFO(c.arguments);
    const Result shown = run(folder, c.arguments, 120);
    INFO(shown.output);
    CHECK(shown.code == 0);
    CHECK_THAT(shown.output, Contains(c.progress) && Contains(" s of ") && Contains(" %)"));
    fs::remove(folder + "/" + c.file);
    const Result quiet = run(folder, c.arguments + " --quiet", 120);
    CHECK(quiet.code == 0);
    CHECK(quiet.output.empty());
    CHECK(fs::exists(folder + "/" + c.file));
  }
}

TEST_CASE("cli: gait writes both files or neither", "[cli]") {
  const std::string folder = fresh_folder("cli_gait_pair");
  // gait_tracking.csv cannot be written (a folder of that name): before, gait_ik.csv was left behind.
  fs::create_directories(folder + "/gait_tracking.csv");
  const Result r = run(folder, "gait --steps 1", 60);
  INFO(r.output);
  CHECK(r.code == 1);
  CHECK_THAT(r.output, Contains("gait_tracking.csv") && Contains("is a folder"));
  CHECK_FALSE(fs::exists(folder + "/gait_ik.csv"));
  CHECK(outputs(folder) == std::vector<std::string>{"gait_tracking.csv"});
}

TEST_CASE("cli: SIGTERM during a run removes its temporary files", "[cli]") {
  const std::string folder = fresh_folder("cli_sigterm");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    if (chdir(folder.c_str()) != 0) _exit(127);
    // A tracking run of a few minutes: gait_ik.csv's temporary exists while it runs.
    execl(HEELTOE_CLI, HEELTOE_CLI, "gait", "--dt", "1e-6", "--allow-large", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the temporary file, then stop the run.
  bool seen = false;
  for (int k = 0; k < 600 && !seen; ++k) {
    for (const std::string& name : outputs(folder)) seen = seen || name.find(".tmp") != std::string::npos;
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  CHECK(seen);
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK(outputs(folder).empty());
}

#endif
