// The kernel's observer hook: the trace writer and the timing monitors see every dispatched
// event (before its callback runs).
// The string_views are valid only during the call; an owner id or a name id names the same
// text for the kernel's life.
#pragma once

#include <cstdint>
#include <string_view>

#include "skinsim/core/sim_time.h"
#include "skinsim/scheduler/event_queue.h"
#include "skinsim/scheduler/run_status.h"

namespace skinsim::scheduler {

struct DispatchRecord {
  SimTime time;  // when the event is dispatched (its due time)
  std::int32_t priority;
  OwnerId owner;
  std::string_view owner_name;
  std::string_view event_name;
  std::uint64_t sequence;  // global insertion counter at scheduling
  SimTime scheduled_at;    // simulated time at which it was scheduled
  NameId name = 0;         // the interned event_name's id
};

class KernelObserver {
 public:
  virtual ~KernelObserver() = default;
  // An event is about to run.
  virtual void on_dispatch(const DispatchRecord& record) = 0;
  // run() is about to return this status.
  virtual void on_run_end(const RunStatus& /*status*/) {}
};

}  // namespace skinsim::scheduler
