// The memory Senscon writes and the Planner reads, with register semantics: each pair has
// one slot; a write is begin_write (data in flight) then commit (the value becomes
// visible, stamped with its write time and the pair's next sequence number). A reader
// always gets the newest complete value, never a half-written one.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <optional>

#include "skinsim/controller/sensor_site.h"
#include "skinsim/controller/tangent.h"
#include "skinsim/core/sim_time.h"

namespace skinsim::controller {

// What Senscon computed for one pair from one ADC byte.
struct PairRecord {
  SimTime written_at;     // set on commit
  std::uint64_t seq = 0;  // 1, 2, ... per pair; set on commit
  int module = 0, pair = 0;
  int code = 0;            // the ADC byte
  double vs_v = 0;         // analog out the byte stands for
  bool sensing = false;    // code at or below the detection threshold, not a self view
  bool self_view = false;  // the beam meets the arm's own other link: reading ignored
  double distance_m = 0;   // range conversion (meaningful when sensing)
  ContactType type = ContactType::kNone;
  Tangent tangent;  // local tangent (ok = false when not sensing or impossible)
  Eigen::Vector2d theta_rad = Eigen::Vector2d::Zero();  // pose the tangent was computed at
};

class SharedMemory {
 public:
  // Starts a write of `rec` into slot `index` (InputError out of range). Until commit the
  // slot's previous complete value stays visible.
  void begin_write(int index, const PairRecord& rec);
  // Completes the pending write of slot `index` at time `t` (no-op without one).
  void commit(int index, SimTime t);
  // begin_write + commit.
  void write(int index, const PairRecord& rec, SimTime t);
  // The newest complete value of slot `index`, if any was ever committed.
  std::optional<PairRecord> read(int index) const;
  // The same value without a copy: null if none was ever committed; valid until the
  // slot's next commit.
  const PairRecord* peek(int index) const {
    if (index < 0 || index >= kPairs) out_of_range(index);
    const Slot& s = slots_[static_cast<std::size_t>(index)];
    return s.committed ? &*s.committed : nullptr;
  }
  bool write_pending(int index) const;

 private:
  struct Slot {
    std::optional<PairRecord> committed, pending;
    std::uint64_t seq = 0;
  };
  [[noreturn]] static void out_of_range(int index);  // throws InputError
  Slot& slot(int index);
  const Slot& slot(int index) const;
  std::array<Slot, kPairs> slots_{};
};

}  // namespace skinsim::controller
