// The skinsim command line as a function: parses the arguments, runs one subcommand and
// returns its exit code (0, 1, 2, 3, 130/143; command.h); it never ends the process.
// main() installs the signal handlers and calls it; the command-line fuzzer
// (fuzz/cli_fuzz.cpp) calls it in-process, many times.
#pragma once

#include <string>
#include <vector>

namespace skinsim::apps {

struct CliLimits {
  // "key.path=value" overrides applied after the user's --set to every scenario a command
  // loads from its FILE argument (the fuzzer: a short sim.max_time).
  std::vector<std::string> scenario_sets;
};

int run_cli(int argc, const char* const* argv, const CliLimits& limits = {});

// The limits of the run_cli() in progress (empty outside one).
const CliLimits& cli_limits();

}  // namespace skinsim::apps
