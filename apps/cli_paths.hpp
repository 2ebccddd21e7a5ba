// Where the command finds the robots of models/ and the scenarios of scenarios/: beside an installed command
// (<prefix>/share/heeltoe/models and …/scenarios, as `cmake --install` puts them), else in the source tree it was
// built from.
#pragma once

#include <unistd.h>

#include <climits>
#include <string>
#include <sys/stat.h>

namespace heeltoe::cli {

inline std::string models_dir() {
  char exe[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, static_cast<std::size_t>(n));
    dir = dir.substr(0, dir.find_last_of('/'));   // <prefix>/bin
    const std::string installed = dir + "/../share/heeltoe/models";
    struct stat info {};
    if (::stat(installed.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) return installed;
  }
  return HEELTOE_MODELS_DIR;
}

inline std::string scenarios_dir() { return models_dir() + "/../scenarios"; }

}  // namespace heeltoe::cli
