// The subcommands of the heeltoe command: each lives in its own cmd_<name>.cpp and is listed in heeltoe_main.cpp.
#pragma once

namespace heeltoe::cli {

// Each takes the arguments after the subcommand's name and returns the process exit code; errors are thrown as
// heeltoe::Error and reported by main.
int demo(int argc, char** argv);
int gait(int argc, char** argv);
int pd(int argc, char** argv);
int walk(int argc, char** argv);
int view(int argc, char** argv);

// Only the reading and checking of a subcommand's options, as the subcommand does before it runs anything (throws
// UsageError, or Error for a bad combination); for the command-line fuzzer. check_walk_options also reads the
// scenario file and checks the run's files, as walk does before it runs.
void check_demo_options(int argc, char** argv);
void check_gait_options(int argc, char** argv);
void check_pd_options(int argc, char** argv);
void check_walk_options(int argc, char** argv);

}  // namespace heeltoe::cli
