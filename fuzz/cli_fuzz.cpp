// libFuzzer target of the whole command line: every input is one `skinsim ...` command run
// in-process in a sandbox, bounded in simulated and wall time (cli_harness.h has the input
// format and the properties). A violated property aborts, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {
std::unique_ptr<skinsim::fuzz::Sandbox> sandbox;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  sandbox = std::make_unique<skinsim::fuzz::Sandbox>(SKINSIM_SOURCE_DIR);
  std::atexit([] { sandbox.reset(); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  if (!skinsim::fuzz::split_arguments({reinterpret_cast<const char*>(data), size}, args)) return -1;
  std::string err;
  const char* budget = std::getenv("SKINSIM_FUZZ_BUDGET_S");
  const int rc = sandbox->run(args, budget ? std::atof(budget) : 3.0, err);
  const std::string wrong = skinsim::fuzz::check_outcome(rc, err, sandbox->stopped_by_budget());
  if (!wrong.empty()) {
    std::string line;
    for (const auto& a : args) line += " '" + a + "'";
    std::fprintf(stderr, "skinsim%s: %s\n", line.c_str(), wrong.c_str());
    std::abort();
  }
  return 0;
}
