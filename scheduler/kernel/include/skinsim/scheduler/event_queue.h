// The pending-event set of the kernel: a binary min-heap of small keys over a pool of event
// records, with lazy cancellation (a cancelled record is freed at once; its heap key is
// dropped when it reaches the top). The order of two events is their key
//   (time, order_key, sequence)
// compared lexicographically; the kernel builds order_key from (priority, owner) or, in
// shuffle mode, from (priority, random bits) — see event_kernel.h.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/scheduler/small_function.h"

namespace skinsim::scheduler {

class Kernel;

using OwnerId = std::uint32_t;  // index of a registered owner (component)
using NameId = std::uint32_t;   // index of an interned event name
using EventCallback = SmallFunction<void(Kernel&)>;

// Refers to one scheduled event; stays safe to use (cancel returns false) after the event
// ran or was cancelled, even when its storage has been reused.
struct EventHandle {
  std::uint32_t slot = std::numeric_limits<std::uint32_t>::max();
  std::uint64_t sequence = 0;
  bool valid() const { return slot != std::numeric_limits<std::uint32_t>::max(); }
};

// Everything the kernel knows about one scheduled event.
struct EventRecord {
  SimTime time;          // when it is due
  SimTime scheduled_at;  // simulated time at which it was scheduled
  std::int32_t priority = 0;
  OwnerId owner = 0;
  NameId name = 0;
  std::uint64_t sequence = 0;  // global insertion counter
  EventCallback callback;
};

class EventQueue {
 public:
  // Adds an event; `order_key` ranks events of equal time before their sequence number.
  EventHandle push(EventRecord&& event, std::uint64_t order_key);
  // Removes a pending event; false if it already ran, was cancelled, or never existed.
  bool cancel(EventHandle handle);
  // True if the handle refers to an event that is still pending.
  bool pending(EventHandle handle) const;
  // Number of pending (not cancelled) events.
  std::size_t size() const { return live_; }
  bool empty() const { return live_ == 0; }
  // Time of the earliest pending event; precondition: !empty(). Drops cancelled tops.
  SimTime next_time() {
    if (!slots_[heap_.front().slot].live) drop_dead_tops();
    return SimTime::ns(heap_.front().time_ns);
  }
  // Removes and returns the earliest pending event; precondition: !empty().
  EventRecord pop();
  // Drops every pending event.
  void clear();

 private:
  struct Key {
    std::int64_t time_ns;
    std::uint64_t order;
    std::uint64_t sequence;
    std::uint32_t slot;
  };
  struct Slot {
    EventRecord event;
    bool live = false;
  };
  // Strict "a is due before b".
  static bool before(const Key& a, const Key& b) {
    if (a.time_ns != b.time_ns) return a.time_ns < b.time_ns;
    if (a.order != b.order) return a.order < b.order;
    return a.sequence < b.sequence;
  }
  void drop_dead_tops();
  void compact();
  void sift_up(std::size_t i);
  void sift_down(std::size_t i);
  void pop_top_key();

  std::vector<Key> heap_;
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::size_t live_ = 0;
};

}  // namespace skinsim::scheduler
