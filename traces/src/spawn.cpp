// posix_spawnp and waitpid, EINTR-safe, for the programs the traces library runs.
#include "skinsim/traces/spawn.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"

extern char** environ;

namespace skinsim::traces {
namespace fs = std::filesystem;

int spawn_child(const std::vector<std::string>& args, const fs::path& stderr_file,
                std::string& error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = std::strerror(rc);
    std::error_code ec;
    fs::remove(stderr_file, ec);
    return -1;
  }
  return pid;
}

SpawnResult wait_child(int pid, const fs::path& stderr_file) {
  SpawnResult result;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  try {
    result.stderr_text = read_file(stderr_file);
  } catch (const skinsim::InputError&) {
  }
  std::error_code ec;
  fs::remove(stderr_file, ec);
  return result;
}

SpawnResult spawn_and_wait(const std::vector<std::string>& args, const fs::path& stderr_file) {
  std::string error;
  const int pid = spawn_child(args, stderr_file, error);
  if (pid < 0) {
    SpawnResult result;
    result.spawn_error = error;
    return result;
  }
  return wait_child(pid, stderr_file);
}

}  // namespace skinsim::traces
