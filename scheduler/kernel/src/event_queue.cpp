// Binary min-heap with lazy cancellation over a slot pool (see event_queue.h).
#include "skinsim/scheduler/event_queue.h"

#include <utility>

namespace skinsim::scheduler {

// Stores the record in a free slot and its key in the heap.
EventHandle EventQueue::push(EventRecord&& event, std::uint64_t order_key) {
  std::uint32_t slot;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
  } else {
    slot = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  const EventHandle handle{slot, event.sequence};
  heap_.push_back(Key{event.time.count_ns(), order_key, event.sequence, slot});
  Slot& s = slots_[slot];
  s.event = std::move(event);
  s.live = true;
  ++live_;
  sift_up(heap_.size() - 1);
  return handle;
}

// Frees the record now (releasing what its callback captured); the key stays in the heap
// until it reaches the top, where drop_dead_tops() discards it.
bool EventQueue::cancel(EventHandle handle) {
  if (!pending(handle)) return false;
  Slot& s = slots_[handle.slot];
  s.live = false;
  s.event.callback.reset();
  --live_;
  if (heap_.size() > 64 && heap_.size() > 4 * live_) compact();
  return true;
}

// Rebuilds the heap from its live keys, so that many cancellations of far-future events
// cannot make it grow without bound.
void EventQueue::compact() {
  std::size_t kept = 0;
  for (const Key& k : heap_) {
    if (slots_[k.slot].live) {
      heap_[kept++] = k;
    } else {
      free_slots_.push_back(k.slot);
    }
  }
  heap_.resize(kept);
  for (std::size_t i = heap_.size() / 2; i-- > 0;) sift_down(i);
}

// A handle is pending when its slot is live and still holds the same sequence number.
bool EventQueue::pending(EventHandle handle) const {
  return handle.slot < slots_.size() && slots_[handle.slot].live &&
         slots_[handle.slot].event.sequence == handle.sequence;
}

// Discards heap keys whose record was cancelled (or reused by a later event).
void EventQueue::drop_dead_tops() {
  while (!heap_.empty()) {
    const Key& top = heap_.front();
    if (slots_[top.slot].live) return;
    free_slots_.push_back(top.slot);  // a cancelled record: its slot is free from now on
    pop_top_key();
  }
}

EventRecord EventQueue::pop() {
  drop_dead_tops();
  const std::uint32_t slot = heap_.front().slot;
  pop_top_key();
  Slot& s = slots_[slot];
  s.live = false;
  --live_;
  free_slots_.push_back(slot);
  return std::move(s.event);
}

void EventQueue::clear() {
  heap_.clear();
  slots_.clear();
  free_slots_.clear();
  live_ = 0;
}

// Moves the last key to the root and restores the heap property.
void EventQueue::pop_top_key() {
  heap_.front() = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) sift_down(0);
}

void EventQueue::sift_up(std::size_t i) {
  const Key k = heap_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!before(k, heap_[parent])) break;
    heap_[i] = heap_[parent];
    i = parent;
  }
  heap_[i] = k;
}

void EventQueue::sift_down(std::size_t i) {
  const std::size_t n = heap_.size();
  const Key k = heap_[i];
  while (true) {
    std::size_t child = 2 * i + 1;
    if (child >= n) break;
    if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
    if (!before(heap_[child], k)) break;
    heap_[i] = heap_[child];
    i = child;
  }
  heap_[i] = k;
}

}  // namespace skinsim::scheduler
