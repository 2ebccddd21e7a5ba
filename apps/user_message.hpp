// Messages for the user of the command: heeltoe's library errors may start with the function that refused an
// argument ("ConstrainedDynamics::solve: the 3 active constraint rows are singular …"); the command shows the
// sentence without the C++ name.
#pragma once

#include <regex>
#include <string>

namespace heeltoe::cli {

// `message` without any "Qualified::name: " in it.
inline std::string without_function_names(const std::string& message) {
  static const std::regex qualified(R"(\b[A-Za-z_][A-Za-z0-9_]*(::[A-Za-z_][A-Za-z0-9_]*)+: )");
  return std::regex_replace(message, qualified, "");
}

}  // namespace heeltoe::cli
