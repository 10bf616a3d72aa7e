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

// The same in two steps: starts argv (its pid, or -1 with `error` set and the stderr file
// removed), then waits for it and collects its status and stderr (the file removed).
int spawn_child(const std::vector<std::string>& args, const std::filesystem::path& stderr_file,
                std::string& error);
SpawnResult wait_child(int pid, const std::filesystem::path& stderr_file);

}  // namespace skinsim::traces
