// Progress of a long run on stderr, about once per wall second ("heeltoe pd: t = 3.2 s of 15 s"), so that a run of
// minutes is never silent; --quiet turns it off. A run shorter than a second prints nothing.
#pragma once

#include <chrono>
#include <iostream>
#include <string>

namespace heeltoe::cli {

class Progress {
 public:
  // `command` starts each line ("pd"); `quiet` silences it.
  Progress(const char* command, bool quiet) : command_(command), quiet_(quiet), last_(Clock::now()) {}

  // At simulated time t of `t_end`, in the part of the run `stage` names ("tracking"); cheap enough for every
  // integrator stage (the clock is read every 64 calls).
  void at(const char* stage, double t, double t_end) {
    if (quiet_ || ++calls_ % 64 != 0) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    std::cerr << "heeltoe " << command_ << ": " << stage << " t = " << t << " s of " << t_end << " s ("
              << static_cast<int>(t_end > 0.0 ? 100.0 * t / t_end : 100.0) << " %)\n";
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string command_;
  bool quiet_;
  Clock::time_point last_;
  unsigned long calls_ = 0;
};

}  // namespace heeltoe::cli
