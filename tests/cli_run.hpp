// Running the heeltoe command from a test: in a folder of its own, with a time limit, its stdout and stderr
// together; the files it left; and whether its messages show what a user must never read.
#pragma once

#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifdef HEELTOE_CLI

namespace test {

struct CliResult {
  int code;             // exit code; -1 if a signal ended it
  std::string output;   // stdout and stderr
};

// Runs `heeltoe <arguments>` in `folder` (its working folder), stopped by `signal` (SIGTERM, or "INT") after
// `seconds` (exit code 124 then); the output is kept in <folder>/cli.log.
inline CliResult run_cli(const std::string& folder, const std::string& arguments, int seconds = 60,
                         const char* signal = "TERM") {
  const std::string command = "cd '" + folder + "' && timeout -s " + signal + " " + std::to_string(seconds) + " " +
                              std::string(HEELTOE_CLI) + " " + arguments + " > cli.log 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(folder + "/cli.log");
  std::ostringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// Files in the folder other than the log.
inline std::vector<std::string> outputs(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    if (e.path().filename() != "cli.log") names.push_back(e.path().filename().string());
  return names;
}

// What a user must never read: a C++ type or function name.
inline bool shows_internals(const std::string& text) {
  for (const char* word : {"std::", "bad_alloc", "vector::", "::run", "::solve", "::apply", "::torque", "terminate",
                           "what()", "simulate_"})
    if (text.find(word) != std::string::npos) return true;
  return false;
}

// A command line the command must refuse: exit 1, a message that contains `message`, no internals shown.
struct Refused {
  std::string arguments, message;
};

// Runs `heeltoe <prefix><arguments>` for each case in `folder`.
inline void check_refused(const std::string& folder, const std::string& prefix, const std::vector<Refused>& cases) {
  for (const Refused& c : cases) {
    INFO(prefix + c.arguments);
    const CliResult r = run_cli(folder, prefix + c.arguments, 30);
    INFO(r.output);
    CHECK(r.code == 1);
    CHECK_THAT(r.output, Catch::Contains(c.message));
    CHECK_FALSE(shows_internals(r.output));
  }
}

}  // namespace test

#endif
