// The heeltoe command: a table of subcommands over the library, each in its own cmd_<name>.cpp.
#include <cstring>
#include <iostream>
#include <new>
#include <string>

#include "commands.hpp"
#include "heeltoe/core/error.hpp"
#include "heeltoe/io/temporary_files.hpp"
#include "user_message.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

// One line per subcommand.
const Command kCommands[] = {
    {"demo", heeltoe::cli::demo, "load a model (default: the 9-link walker) and print its inverse dynamics at rest"},
    {"gait", heeltoe::cli::gait, "16-DOF biped: five-step gait through the IK, and its PD + gravity tracking (CSV)"},
    {"pd", heeltoe::cli::pd, "PD + gravity compensation runs of the paper's planar chains, --case i|ii|iii (CSV)"},
    {"walk", heeltoe::cli::walk, "run a walking scenario (default: the paper's) and write state and event CSV files"},
    {"view", heeltoe::cli::view, "a run's state and event CSV files -> one HTML page that replays it in a browser"},
};

void usage(std::ostream& out) {
  out << "usage: heeltoe <command> [options]   (heeltoe <command> --help for its options)\n\ncommands:\n";
  for (const Command& c : kCommands) out << "  " << c.name << std::string(8 - std::strlen(c.name) % 8, ' ') << c.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  // Outputs not yet complete are removed if the run is interrupted.
  heeltoe::remove_temporaries_on_signals();
  for (const Command& c : kCommands) {
    if (name != c.name) continue;
    // Every failure is a sentence for the user: heeltoe's errors name the option or file; nothing else shows a
    // C++ type or function name.
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const heeltoe::Error& e) {
      std::cerr << "heeltoe " << name << ": " << heeltoe::cli::without_function_names(e.what()) << "\n";
    } catch (const std::bad_alloc&) {
      std::cerr << "heeltoe " << name << ": out of memory: the run is too large for this machine (a smaller "
                << "duration, a longer step or fewer rows)\n";
    } catch (const std::exception&) {
      std::cerr << "heeltoe " << name << ": an internal error stopped the run (a defect of heeltoe: please report "
                << "the command line)\n";
    }
    return 1;
  }
  std::cerr << "heeltoe: unknown command '" << name << "'\n";
  usage(std::cerr);
  return 2;
}
