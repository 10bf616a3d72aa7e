// The command line's answer to a stall (stall_stop.h).
#include "skinsim/scheduler/stall_stop.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace skinsim::scheduler {
namespace {
std::atomic<bool> keep_process{false};
}  // namespace

void keep_process_on_stuck_stall(bool keep) { keep_process.store(keep); }

double stall_grace_s(double timeout_s) { return std::clamp(timeout_s, 1.0, 10.0); }

void stop_on_stall(CosimOptions& o, double timeout_s, const std::string& who,
                   std::shared_ptr<const std::filesystem::path> staging) {
  o.stall_timeout_s = timeout_s;
  o.stall_grace_s = stall_grace_s(timeout_s);
  o.on_stall = [who](const std::string& message) {
    std::fprintf(stderr, "\n%s: %s; stopping\n", who.c_str(), message.c_str());
    std::fflush(stderr);
  };
  o.on_stall_stuck = [who, staging, grace = o.stall_grace_s] {
    if (keep_process.load()) return;
    std::fprintf(stderr, "%s: the run did not stop within %g s of the stop request; giving up\n",
                 who.c_str(), grace);
    std::fflush(stderr);
    std::error_code ec;  // the run's thread is stuck, so nothing writes into it any more
    if (staging && !staging->empty()) std::filesystem::remove_all(*staging, ec);
    std::_Exit(3);
  };
}

}  // namespace skinsim::scheduler
