// One command line of the skinsim CLI run in-process on fuzzer bytes (fuzz/cli_fuzz.cpp;
// the regression replay of tests/apps/cli_replay.cpp runs the kept inputs the same way).
//
// The bytes are the arguments after `skinsim`, one a line (NUL also ends one). "$S" in an
// argument is the source tree's copy in the sandbox, "$F" the hostile corpus's files, "$T"
// the input's own empty folder (the hostile_inputs cases' words, so their ARGS seed the
// corpus). The run happens in a sandbox folder holding copies of scenarios/, studies/ and
// tests/apps/hostile/files/; an argument that could reach outside it (an absolute path, a
// ".." component) makes the input uninteresting. Bounded: every scenario loaded from a FILE
// argument gets sim.max_time at most 0.05 s (cli.h, the --set path), and a wall-clock budget
// per input stops the command through the SIGINT path (core/interrupt.h), so a long study
// or sweep ends with 130 instead of running on. Properties checked: the exit code is one of
// 0, 1, 2, 3, 130, 143 (3 and 130 only as a failure or the budget's stop), and stderr
// never says "internal error" (an exception no command expected).
#pragma once

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "cli.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/scheduler/stall_stop.h"

namespace skinsim::fuzz {

namespace fs = std::filesystem;

// The arguments of one input, or nothing (return false) when the input is uninteresting.
inline bool split_arguments(std::string_view bytes, std::vector<std::string>& args) {
  args.clear();
  std::string cur;
  auto finish = [&] {
    if (args.size() >= 48) return false;
    args.push_back(cur);
    cur.clear();
    return true;
  };
  for (const char c : bytes) {
    if (c == '\n' || c == '\0') {
      if (!finish()) return false;
    } else {
      cur += c;
      if (cur.size() > 512) return false;
    }
  }
  if (!cur.empty() && !finish()) return false;
  for (auto& a : args) {
    std::string out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] == '$' && i + 1 < a.size() &&
          (a[i + 1] == 'S' || a[i + 1] == 'F' || a[i + 1] == 'T')) {
        out += a[i + 1] == 'S' ? "src" : a[i + 1] == 'F' ? "src/tests/apps/hostile/files" : "t";
        ++i;
      } else {
        out += a[i];
      }
    }
    a = out;
    // Stay inside the sandbox: no absolute path, no "..", no home folder, anywhere in a word
    // (options such as --out=/x carry paths too).
    if (a.find('/') == 0 || a.find("=/") != std::string::npos ||
        a.find("..") != std::string::npos || a.find('~') != std::string::npos)
      return false;
  }
  return true;
}

class Sandbox {
 public:
  // Makes the sandbox under the system temp folder and enters it.
  explicit Sandbox(const fs::path& source_dir) : source_dir_(source_dir) {
    std::string tmpl = (fs::temp_directory_path() / "skinsim-cli-fuzz-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    root_ = tmpl;
    fs::current_path(root_);
    if (!std::getenv("SKINSIM_CACHE_DIR"))
      ::setenv("SKINSIM_CACHE_DIR", (root_ / "cache").c_str(), 1);
    ::setenv("TMPDIR", (root_ / "tmp").c_str(), 1);
    fs::create_directories(root_ / "tmp");
    scheduler::keep_process_on_stuck_stall(true);  // libFuzzer's -timeout reports a stuck run
  }
  ~Sandbox() {
    std::error_code ec;
    fs::current_path(root_.parent_path(), ec);
    fs::remove_all(root_, ec);
  }
  const fs::path& root() const { return root_; }

  // Runs one command line with a wall-clock budget; returns its exit code and the text it
  // wrote on std::cerr. Every input finds fresh copies of the sources (a command may write
  // next to them) and an empty $T.
  int run(const std::vector<std::string>& args, double budget_s, std::string& err) {
    std::error_code ec;
    for (const char* sub : {"src", "t", "tmp"}) fs::remove_all(root_ / sub, ec);
    for (const char* sub : {"scenarios", "studies", "tests/apps/hostile/files"}) {
      fs::create_directories(root_ / "src" / sub);
      fs::copy(source_dir_ / sub, root_ / "src" / sub, fs::copy_options::recursive);
    }
    fs::create_directories(root_ / "t");
    fs::create_directories(root_ / "tmp");
    std::vector<const char*> argv{"skinsim"};
    for (const auto& a : args) argv.push_back(a.c_str());
    apps::CliLimits limits;
    limits.scenario_sets = {"sim.max_time=0.05"};
    set_interrupt_signal_for_test(0);
    std::mutex mu;
    std::condition_variable cv;
    bool done = false;
    std::thread budget([&] {
      std::unique_lock<std::mutex> lock(mu);
      if (!cv.wait_for(lock, std::chrono::duration<double>(budget_s), [&] { return done; }))
        request_stop(SIGINT);
    });
    std::ostringstream captured;
    std::streambuf* saved = std::cerr.rdbuf(captured.rdbuf());
    const int rc = apps::run_cli(static_cast<int>(argv.size()), argv.data(), limits);
    std::cerr.rdbuf(saved);
    {
      std::lock_guard<std::mutex> lock(mu);
      done = true;
    }
    cv.notify_all();
    budget.join();
    stopped_by_budget_ = interrupt_signal() == SIGINT;
    set_interrupt_signal_for_test(0);
    err = captured.str();
    return rc;
  }
  bool stopped_by_budget() const { return stopped_by_budget_; }

 private:
  fs::path source_dir_, root_;
  bool stopped_by_budget_ = false;
};

// Empty when the outcome is allowed, else what is wrong with it.
inline std::string check_outcome(int rc, const std::string& err, bool stopped_by_budget) {
  if (rc == 130 && !stopped_by_budget) return "exit 130 without a stop request";
  if (rc != 0 && rc != 1 && rc != 2 && rc != 3 && rc != 130 && rc != 143)
    return "exit code " + std::to_string(rc) + " is none of 0, 1, 2, 3, 130, 143";
  if (err.find("internal error") != std::string::npos && !stopped_by_budget)
    return "an internal error: " + err.substr(0, 400);
  if ((rc == 2) && err.empty()) return "a refusal without a message";
  return "";
}

}  // namespace skinsim::fuzz
