// The command line's answer to a stall (stall_watch.h), shared by run, timing and study:
// the watch's message on stderr, then a clean stop through the poll points (exit 3, staging
// removed by the unwinding), and only if the run is stuck inside one event for the grace
// period as well, the staging folder removed from the watch thread and the process ended
// with exit 3 (std::_Exit: a thread stuck in a model cannot be unwound).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "skinsim/scheduler/cosim.h"

namespace skinsim::scheduler {

// Seconds a stalled run gets to unwind after the stop request: the timeout, within [1, 10].
double stall_grace_s(double timeout_s);

// Sets o.stall_timeout_s, o.on_stall, o.on_stall_stuck and o.stall_grace_s. `who` prefixes
// the message ("skinsim run"); `staging`, when set by the caller before the run, is removed
// before the process ends.
void stop_on_stall(CosimOptions& o, double timeout_s, const std::string& who,
                   std::shared_ptr<const std::filesystem::path> staging = {});

// In-process callers of the command line (the fuzzer): a run stuck past the grace period
// is left running, for the caller's own timeout to report, instead of ending the process.
void keep_process_on_stuck_stall(bool keep);

}  // namespace skinsim::scheduler
