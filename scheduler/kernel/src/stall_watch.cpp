// The wall-clock progress watch (see stall_watch.h).
#include "skinsim/scheduler/stall_watch.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "skinsim/core/interrupt.h"

namespace skinsim::scheduler {

StallWatch::StallWatch(double timeout_s, Callback on_stall, double grace_s,
                       std::function<void()> on_stuck)
    : timeout_s_(timeout_s),
      on_stall_(std::move(on_stall)),
      grace_s_(grace_s),
      on_stuck_(std::move(on_stuck)) {
  thread_ = std::thread([this] { loop(); });
}

StallWatch::~StallWatch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

// Under the mutex: the watch thread reads the kernel only while holding it.
void StallWatch::attach(const Kernel& kernel) {
  std::lock_guard<std::mutex> lock(mutex_);
  kernel_.store(&kernel);
}
void StallWatch::detach() {
  std::lock_guard<std::mutex> lock(mutex_);
  kernel_.store(nullptr);
}

void StallWatch::loop() {
  using clock = std::chrono::steady_clock;
  const auto timeout = std::chrono::duration<double>(timeout_s_);
  // A few looks per timeout, at most 4 a second.
  const auto tick = std::chrono::duration_cast<clock::duration>(
      std::min(std::chrono::duration<double>(0.25), timeout / 4));
  std::unique_lock<std::mutex> lock(mutex_);
  const Kernel* watched = kernel_.load();
  std::int64_t last_ns = watched ? watched->activity().now_ns : -1;
  unsigned long long last_steps = work_steps();  // calibration and table builds move too
  auto since = clock::now();
  while (!stop_) {
    wake_.wait_for(lock, tick, [this] { return stop_; });
    if (stop_) break;
    const Kernel* k = kernel_.load();
    const std::int64_t now_ns = k ? k->activity().now_ns : -1;
    const unsigned long long steps = work_steps();
    if (k != watched || now_ns != last_ns || steps != last_steps) {
      watched = k;
      last_ns = now_ns;
      last_steps = steps;
      since = clock::now();
      continue;
    }
    if (clock::now() - since < timeout || fired_.load()) continue;
    fired_.store(true);
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", timeout_s_);
    std::string message;
    if (k) {
      const Kernel::Activity a = k->activity();
      char t[48];
      std::snprintf(t, sizeof t, "%.9f", static_cast<double>(a.now_ns) * 1e-9);
      message = std::string("no progress: simulated time has stayed at t=") + t + " s for " +
                seconds + " s of wall time, in " + a.what;
    } else {
      message = std::string("no progress: the run's setup (calibration, models) has gone ") +
                seconds + " s of wall time without a step and without starting the simulation";
    }
    lock.unlock();
    if (on_stall_) on_stall_(message);
    lock.lock();
    if (!on_stuck_) continue;
    request_stop(kStallStop);
    // The destructor (the run has unwound) ends the wait; a stuck run does not.
    if (wake_.wait_for(lock, std::chrono::duration<double>(grace_s_), [this] { return stop_; }))
      break;
    lock.unlock();
    on_stuck_();
    lock.lock();
  }
}

}  // namespace skinsim::scheduler
