// A wall-clock watch on a kernel's progress: a thread that wakes a few times a second and,
// when the simulated time has not moved for `timeout_s` seconds of wall time, calls
// `on_stall` once with a message naming the time and the event or model the kernel is in.
// It reads only Kernel::activity() and work_steps() (atomics), so it cannot change a run's
// results. Before attach() it watches the run's setup (calibration, model construction),
// whose circuit steady states count as progress (work_step(), core/interrupt.h).
// With an `on_stuck`, after `on_stall` the watch also asks the run to stop cleanly
// (request_stop(kStallStop), core/interrupt.h: the kernel's poll points unwind as after a
// signal, staging folders are removed) and, if the watch is still alive `grace_s` later
// (the run is stuck inside one event, where no poll point is reached), calls `on_stuck`,
// which ends the process.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {

class StallWatch {
 public:
  using Callback = std::function<void(const std::string& message)>;
  StallWatch(double timeout_s, Callback on_stall, double grace_s = 0,
             std::function<void()> on_stuck = {});
  ~StallWatch();  // stops and joins the thread
  StallWatch(const StallWatch&) = delete;
  StallWatch& operator=(const StallWatch&) = delete;

  // From now on the watch reads this kernel (which must outlive the watch or detach()).
  void attach(const Kernel& kernel);
  void detach();
  bool fired() const { return fired_.load(); }

 private:
  void loop();

  double timeout_s_;
  Callback on_stall_;
  double grace_s_;
  std::function<void()> on_stuck_;
  std::atomic<const Kernel*> kernel_{nullptr};
  std::atomic<bool> fired_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace skinsim::scheduler
