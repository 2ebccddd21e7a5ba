// The files one run reads and writes, checked before it starts: every output is a regular file or absent, writable
// (a read-only file is refused even where the user could replace it), in a folder that exists and where the user
// can create files, names no input of the run, and is not shared by two outputs. The commands check their plan
// first, so that a run that could not write its results is refused before it computes them.
//
//   OutputPlan plan;
//   plan.input(model_file, "--model");
//   plan.output(folder + "/gait_ik.csv", "--output");
//   plan.check();   // throws ArgumentError naming the option and the path
#pragma once

#include <string>
#include <vector>

namespace heeltoe {

class OutputPlan {
 public:
  // `option` names where the path came from, in messages ("--output", "[output] state_csv").
  void input(const std::string& path, const std::string& option);
  void output(const std::string& path, const std::string& option);
  void check() const;

 private:
  struct Entry {
    std::string path, option;
  };
  std::vector<Entry> inputs_, outputs_;
};

}  // namespace heeltoe
