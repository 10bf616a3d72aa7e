// Test helper: an observer that keeps every dispatch and run end, with owned strings.
#pragma once

#include <string>
#include <tuple>
#include <vector>

#include "skinsim/scheduler/kernel_observer.h"

namespace skinsim::scheduler::testing {

struct Dispatched {
  SimTime time;
  int priority;
  OwnerId owner;
  std::string owner_name, event_name;
  std::uint64_t sequence;
  SimTime scheduled_at;
};

class Recorder : public KernelObserver {
 public:
  void on_dispatch(const DispatchRecord& r) override {
    log.push_back({r.time, r.priority, r.owner, std::string(r.owner_name),
                   std::string(r.event_name), r.sequence, r.scheduled_at});
  }
  void on_run_end(const RunStatus& s) override { ends.push_back(s); }

  // The sequence numbers of the dispatched events, in dispatch order.
  std::vector<std::uint64_t> sequences() const {
    std::vector<std::uint64_t> out;
    for (const auto& d : log) out.push_back(d.sequence);
    return out;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& d : log) out.push_back(d.event_name);
    return out;
  }

  std::vector<Dispatched> log;
  std::vector<RunStatus> ends;
};

}  // namespace skinsim::scheduler::testing
