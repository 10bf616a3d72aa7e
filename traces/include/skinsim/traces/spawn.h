// A child program run to its end with stderr captured (gnuplot, vcd2fst): internal to traces.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace skinsim::traces {

struct SpawnResult {
  int exit_status = -1;  // -1: could not start or killed by a signal
  std::string stderr_text;
  std::string spawn_error;
};

// Runs argv with stdin/stdout on /dev/null and stderr into `stderr_file`; waits for it.
SpawnResult spawn_and_wait(const std::vector<std::string>& args,
                           const std::filesystem::path& stderr_file);

}  // namespace skinsim::traces
