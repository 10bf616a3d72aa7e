// Runs a body at every activation of a PeriodicClock: activation k is scheduled at
// clock.activation(k), computed from k, never from the previous activation's time.
#pragma once

#include <cstdint>
#include <string>

#include "skinsim/scheduler/event_kernel.h"
#include "skinsim/scheduler/periodic_clock.h"

namespace skinsim::scheduler {

class PeriodicTask {
 public:
  // The body gets the kernel and the activation index k.
  using Body = SmallFunction<void(Kernel&, std::int64_t)>;

  PeriodicTask(PeriodicClock clock, int priority, OwnerId owner, std::string name, Body body)
      : clock_(clock),
        priority_(priority),
        owner_(owner),
        name_(std::move(name)),
        body_(std::move(body)) {}
  // The pending event captures `this`: a task stays where it was constructed.
  PeriodicTask(const PeriodicTask&) = delete;
  PeriodicTask& operator=(const PeriodicTask&) = delete;

  // Schedules the first activation at or after kernel.now().
  void start(Kernel& kernel) {
    name_id_ = kernel.intern(name_);
    stopped_ = false;
    next_k_ = clock_.first_index_at_or_after(kernel.now());
    schedule_next(kernel);
  }
  // Cancels the pending activation; start() may be called again later.
  void stop(Kernel& kernel) {
    kernel.cancel(pending_);
    pending_ = {};
    stopped_ = true;
  }
  // From now on activations follow `clock`'s period and drift (a clock fault): the pending
  // activation keeps its time and becomes the new clock's offset (its index restarts at 0).
  void retime(Kernel& kernel, const PeriodicClock& clock) {
    if (!kernel.pending(pending_)) {
      clock_ = PeriodicClock(kernel.now(), clock.period(), clock.drift_ppb());
      return;
    }
    const SimTime next = clock_.activation(next_k_);
    kernel.cancel(pending_);
    clock_ = PeriodicClock(next, clock.period(), clock.drift_ppb());
    next_k_ = 0;
    schedule_next(kernel);
  }
  bool running(const Kernel& kernel) const { return kernel.pending(pending_); }
  // The index of the next activation to be scheduled (or of the one pending).
  std::int64_t next_index() const { return next_k_; }
  const PeriodicClock& clock() const { return clock_; }

 private:
  void schedule_next(Kernel& kernel) {
    pending_ = kernel.schedule(clock_.activation(next_k_), priority_, owner_, name_id_,
                               [this](Kernel& k) { fire(k); });
  }
  // Runs activation k, then schedules k + 1 unless the body stopped the task.
  void fire(Kernel& kernel) {
    const std::int64_t k = next_k_++;
    pending_ = {};
    stopped_ = false;
    body_(kernel, k);
    if (!stopped_ && !kernel.pending(pending_)) schedule_next(kernel);
  }

  PeriodicClock clock_;
  int priority_;
  OwnerId owner_;
  std::string name_;
  NameId name_id_ = 0;
  Body body_;
  std::int64_t next_k_ = 0;
  EventHandle pending_;
  bool stopped_ = false;  // stop() was called (possibly by the body)
};

}  // namespace skinsim::scheduler
