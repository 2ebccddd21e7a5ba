// The checks of a run's files before it starts (output_files.hpp).
#include "heeltoe/io/output_files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "heeltoe/core/error.hpp"

namespace heeltoe {

namespace {

namespace fs = std::filesystem;

// Two paths name the same file: the same inode when both exist, else the same normalised absolute path.
bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a), ea), pb = fs::weakly_canonical(fs::absolute(b), eb);
  return !ea && !eb && pa == pb;
}

// What is wrong with writing `path`, or "".
std::string output_problem(const std::string& path) {
  if (path.empty()) return "is empty";
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) return "is a folder, not a file; heeltoe writes only regular files";
    if (!S_ISREG(info.st_mode))
      return "exists and is not a regular file (a device, pipe or socket); heeltoe writes only regular files";
    // A file made read-only is kept so, also from a user (root) whom the system would let replace it.
    if ((info.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0) return "is read-only; heeltoe does not replace it";
    if (::access(path.c_str(), W_OK) != 0) return "cannot be written by this user";
  }
  const fs::path folder = fs::path(path).parent_path();
  std::error_code error;
  if (!folder.empty() && !fs::is_directory(folder, error))
    return "is in '" + folder.string() + "', which is not an existing folder";
  // The temporary file is made beside the target, and renamed onto it.
  const std::string where = folder.empty() ? "." : folder.string();
  if (::access(where.c_str(), W_OK | X_OK) != 0) return "is in '" + where + "', where this user cannot create files";
  return "";
}

}  // namespace

void OutputPlan::input(const std::string& path, const std::string& option) { inputs_.push_back({path, option}); }
void OutputPlan::output(const std::string& path, const std::string& option) { outputs_.push_back({path, option}); }

void OutputPlan::check() const {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const Entry& out = outputs_[i];
    const std::string where = out.option + " '" + out.path + "'";
    const std::string problem = output_problem(out.path);
    if (!problem.empty()) throw ArgumentError(where + " " + problem);
    for (const Entry& in : inputs_)
      if (same_file(out.path, in.path))
        throw ArgumentError(where + " is the input " + in.option + " '" + in.path + "' of the same run");
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(out.path, outputs_[j].path))
        throw ArgumentError(where + " is also " + outputs_[j].option + " '" + outputs_[j].path +
                            "': two outputs cannot share a file");
  }
}

}  // namespace heeltoe
