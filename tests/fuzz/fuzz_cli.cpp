// libFuzzer target: the option reading of `heeltoe demo`, `gait`, `pd` and `walk` (what each does before it runs:
// walk also reads its scenario file and checks its outputs, without writing any). The input's first byte chooses the
// command, the rest split at zero bytes is argv. Only heeltoe::Error may come out, and its message must not show a
// C++ name. Arguments that could name a file outside the fuzzer's working folder (an absolute path, or one with
// "..") are skipped: a pipe or /dev/stdin read as a scenario or model would wait for ever, as it should.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "../../apps/commands.hpp"
#include "heeltoe/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<std::string> words(1);
  for (std::size_t i = 1; i < size; ++i) {
    if (data[i] == 0) words.emplace_back();
    else words.back() += static_cast<char>(data[i]);
  }
  if (size == 1) words.clear();
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  const int argc = static_cast<int>(words.size());
  for (const std::string& w : words)
    if ((!w.empty() && w[0] == '/') || w.find("..") != std::string::npos) return 0;
  try {
    switch (data[0] % 4) {
      case 0: heeltoe::cli::check_demo_options(argc, argv.data()); break;
      case 1: heeltoe::cli::check_gait_options(argc, argv.data()); break;
      case 2: heeltoe::cli::check_pd_options(argc, argv.data()); break;
      default: heeltoe::cli::check_walk_options(argc, argv.data()); break;
    }
  } catch (const heeltoe::Error& e) {
    // A C++ name in the message that the user did not type ("unknown option '--std::x'" quotes the user).
    const std::string what = e.what(), typed(reinterpret_cast<const char*>(data), size);
    if (typed.find("::") == std::string::npos && what.find("::") != std::string::npos) std::abort();
  }
  return 0;
}
