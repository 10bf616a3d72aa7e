// The discrete-event kernel: one simulated clock (integer ns), a totally ordered set of
// pending events, and the continuous models advanced between them.
//
// EVENT ORDER. Every event has the key (time, priority, owner, sequence), compared
// lexicographically, smallest first:
//   time      SimTime when it is due;
//   priority  a small integer in [-32768, 32767], lower runs first;
//   owner     the OwnerId of the component that scheduled it (register_owner order);
//   sequence  a global insertion counter (the n-th schedule() call of this kernel gets n).
// The key is unique (sequence is), so simultaneous events are never ordered by accident.
//
// SHUFFLE MODE (Options::shuffle_seed, the command line's --shuffle SEED). The key becomes
// (time, priority, shuffle_key, sequence), where shuffle_key is 48 bits drawn, at the moment
// the event is scheduled, from skinsim::Rng(seed, "kernel-shuffle"). So among events of equal
// (time, priority) the owner and insertion order are replaced by a random permutation:
// uniform over those events, reproducible for one seed (the draws happen in the run's
// deterministic scheduling order), different for different seeds. Time and priority are
// never reordered, and an event scheduled at the current instant by a running callback
// still runs after its cause (it cannot run in the past). The point: equal time and priority
// mean the real hardware gives no order (asynchronous computers, a shared bus), so a result
// that changes under --shuffle depended on an order the hardware does not guarantee.
// A component that needs its own events at one instant in a fixed order must say so with
// different priorities.
//
// ONE KERNEL STEP (run() repeats it until it returns):
//
//   step():
//     if request_stop() was called:                      return {kStopped, now}
//     if queue is empty and (no continuous model or stop_time == SimTime::max()):
//                                                        return {kQueueEmpty, now}
//     horizon = min(time of the least pending event, stop_time)
//     for m in models (registration order):              // continuous models move here
//       m.advance_to(horizon)                            // checked: m.time() == horizon
//     now = horizon
//     if queue is empty or its least event is after stop_time:
//                                                        return {kStopTime, stop_time}
//     e = pop the least pending event (cancelled ones are skipped)
//     observer.on_dispatch(e)
//     e.callback(kernel)                                 // may schedule at >= now, cancel,
//                                                        // request_stop()
//
// Consequences: every model's state is at exactly `now` when an event callback runs;
// continuous models interact only through events (their inputs are held between events),
// and a threshold crossing inside a model is found by the event that reads it. Events at
// stop_time run; a later run() resumes where the last one stopped. An exception thrown by a
// callback or a model ends the run with {kError, now, component, what()} and is not
// propagated; after it every run() returns that same status.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/core/sim_time.h"
#include "skinsim/scheduler/continuous_model.h"
#include "skinsim/scheduler/event_queue.h"
#include "skinsim/scheduler/kernel_observer.h"
#include "skinsim/scheduler/run_status.h"

namespace skinsim::scheduler {

class Kernel {
 public:
  struct Options {
    std::optional<std::uint64_t> shuffle_seed;  // set: shuffle mode (see above)
  };
  static constexpr int kMinPriority = -32768;
  static constexpr int kMaxPriority = 32767;

  Kernel() : Kernel(Options{}) {}
  explicit Kernel(Options options);
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  // Registers a component that schedules events; ids are 0, 1, 2, ... in call order.
  // Throws InputError for a duplicate or empty name.
  OwnerId register_owner(std::string_view name);
  std::string_view owner_name(OwnerId owner) const { return owners_.at(owner); }
  std::size_t num_owners() const { return owners_.size(); }

  // Interns an event name (for traces) once, so scheduling does not copy strings.
  NameId intern(std::string_view event_name);
  std::string_view event_name(NameId name) const { return names_.at(name); }

  // Schedules `callback` (invocable as f(Kernel&) or f()) at time t >= now(). Throws
  // InputError for a time in the past, a priority outside [kMinPriority, kMaxPriority], or
  // an unknown owner or name.
  template <class F>
  EventHandle schedule(SimTime t, int priority, OwnerId owner, NameId name, F&& callback) {
    return schedule_callback(t, priority, owner, name, wrap(std::forward<F>(callback)));
  }
  template <class F>
  EventHandle schedule(SimTime t, int priority, OwnerId owner, std::string_view name,
                       F&& callback) {
    return schedule_callback(t, priority, owner, intern(name), wrap(std::forward<F>(callback)));
  }
  // Removes a pending event; false if it already ran, was cancelled, or is invalid.
  bool cancel(EventHandle handle) { return queue_.cancel(handle); }
  bool pending(EventHandle handle) const { return queue_.pending(handle); }

  // Adds a continuous model (not owned; it must outlive the kernel's runs). Its time()
  // must equal now().
  void add_model(ContinuousModel& model);
  // Sets (or, with nullptr, removes) the observer; not owned.
  void set_observer(KernelObserver* observer) { observer_ = observer; }

  // Asks run() to return kStopped after the current callback; `reason` goes to message.
  void request_stop(std::string reason = {});
  // Runs steps until stop_time (events at stop_time included), a stop request, an empty
  // queue, or an error. Never throws for a failure inside the run; throws Interrupted
  // (core/interrupt.h) after SIGINT/SIGTERM.
  RunStatus run(SimTime stop_time = SimTime::max());

  // Which dispatched event ends run_until_event(): its owner and/or its name (neither: any).
  struct EventFilter {
    std::optional<OwnerId> owner;
    std::optional<NameId> name;
  };
  // As run(stop_time), but it also returns right after the first dispatched event that
  // `after` matches: reason kStopTime at that event's time (stopped_after_event() is then
  // true). The events, their order and the models are the same as with run() (stepping).
  RunStatus run_until_event(SimTime stop_time, const EventFilter& after);
  // Whether the last run() or run_until_event() returned after a matching event.
  bool stopped_after_event() const { return stopped_after_event_; }
  // The owner and name of the last dispatched event (0, 0 before the first).
  OwnerId last_owner() const { return last_owner_; }
  NameId last_event() const { return last_name_; }

  // What the kernel is doing, readable from another thread while run() goes on (the stall
  // watch): the simulated time of the last step and the event or model it is in.
  struct Activity {
    std::int64_t now_ns = 0;
    std::string what;  // "event 'NAME' of 'OWNER'", "continuous model 'NAME'" or "between steps"
  };
  Activity activity() const;

  SimTime now() const { return now_; }
  std::size_t pending_events() const { return queue_.size(); }
  std::uint64_t dispatched_events() const { return dispatched_; }
  bool shuffling() const { return shuffle_.has_value(); }

 private:
  // Adapts f() to the kernel's f(Kernel&) callback signature.
  template <class F>
  static EventCallback wrap(F&& f) {
    if constexpr (std::is_invocable_v<std::remove_cvref_t<F>&, Kernel&>) {
      return EventCallback(std::forward<F>(f));
    } else {
      return EventCallback([g = std::forward<F>(f)](Kernel&) mutable { g(); });
    }
  }
  EventHandle schedule_callback(SimTime t, int priority, OwnerId owner, NameId name,
                                EventCallback&& callback);
  std::uint64_t order_key(int priority, OwnerId owner);
  // One step of the pseudocode above; returns a status when the run ends.
  std::optional<RunStatus> step(SimTime stop_time);
  // Advances every model to `horizon` (the loop in step() above).
  void advance_models(SimTime horizon);
  RunStatus finish(RunStatus status);

  std::optional<Rng> shuffle_;
  EventQueue queue_;
  // Deques: an element never moves, so activity() may read one while another is added.
  std::deque<std::string> owners_;
  std::deque<std::string> names_;
  std::map<std::string, NameId, std::less<>> name_ids_;
  // Recently interned names by the address of their characters (the callers pass string
  // literals, so the same name comes back at the same address); a hit is confirmed by
  // comparing the characters, so a reused buffer with other text cannot alias.
  struct RecentName {
    std::uintptr_t data = 0;  // an address only compared, never followed
    std::size_t size = 0;
    NameId id = 0;
  };
  std::array<RecentName, 64> recent_names_{};
  std::vector<ContinuousModel*> models_;  // registration order
  KernelObserver* observer_ = nullptr;
  SimTime now_;
  std::uint64_t next_sequence_ = 0;
  std::uint64_t dispatched_ = 0;
  bool stop_requested_ = false;
  const EventFilter* stop_after_ = nullptr;  // run_until_event()'s filter while it runs
  bool stopped_after_event_ = false;
  OwnerId last_owner_ = 0;
  NameId last_name_ = 0;
  std::string stop_reason_, stop_component_;
  bool running_ = false;
  std::optional<RunStatus> failure_;  // set after kError; every later run() returns it
  // Who is running, for error statuses: an event's owner or a model (index), or nobody (-1).
  std::int64_t current_owner_ = -1;
  std::int64_t current_model_ = -1;
  // activity(): relaxed stores on the run's thread (they order nothing in the run itself).
  std::vector<std::string> model_names_;  // fixed while running (add_model refuses)
  std::atomic<std::int64_t> watch_now_ns_{0};
  std::atomic<const std::string*> watch_event_{nullptr}, watch_owner_{nullptr};
  std::atomic<std::int64_t> watch_model_{-1};
  // The component name for a failure right now.
  std::string current_component() const;
};

}  // namespace skinsim::scheduler
