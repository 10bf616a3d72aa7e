// Register-semantics shared memory between Senscon and the Planner.
#include "skinsim/controller/shared_memory.h"

#include <string>

#include "skinsim/core/error.h"

namespace skinsim::controller {

void SharedMemory::out_of_range(int index) {
  throw InputError("shared memory: slot " + std::to_string(index) + " out of range");
}

SharedMemory::Slot& SharedMemory::slot(int index) {
  if (index < 0 || index >= kPairs) out_of_range(index);
  return slots_[static_cast<std::size_t>(index)];
}
const SharedMemory::Slot& SharedMemory::slot(int index) const {
  return const_cast<SharedMemory*>(this)->slot(index);
}

// The data is in flight; readers still see the previous value.
void SharedMemory::begin_write(int index, const PairRecord& rec) { slot(index).pending = rec; }

// The pending value becomes the visible one, stamped.
void SharedMemory::commit(int index, SimTime t) {
  Slot& s = slot(index);
  if (!s.pending) return;
  s.committed = *s.pending;
  s.pending.reset();
  s.committed->written_at = t;
  s.committed->seq = ++s.seq;
}

void SharedMemory::write(int index, const PairRecord& rec, SimTime t) {
  begin_write(index, rec);
  commit(index, t);
}

std::optional<PairRecord> SharedMemory::read(int index) const { return slot(index).committed; }

bool SharedMemory::write_pending(int index) const { return slot(index).pending.has_value(); }

}  // namespace skinsim::controller
