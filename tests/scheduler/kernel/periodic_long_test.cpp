// Long (label "long"): a drifting PeriodicTask driven through 10^9 activations in the kernel
// lands on the closed form at every one of them, including the last.
#include <gtest/gtest.h>

#include <cstdint>

#include "skinsim/scheduler/event_kernel.h"
#include "skinsim/scheduler/periodic_task.h"

namespace skinsim::scheduler {
namespace {

__extension__ typedef __int128 i128;

TEST(PeriodicTaskLong, OneBillionActivationsEachExact) {
  const std::int64_t period = 1'000, offset = 3, ppb = -123'457;  // slow clock, 1 us period
  Kernel k;
  const OwnerId owner = k.register_owner("clock");
  std::int64_t mismatches = 0, count = 0;
  PeriodicTask task(PeriodicClock(SimTime::ns(offset), SimTime::ns(period), ppb), 0, owner, "tick",
                    [&](Kernel& kk, std::int64_t kidx) {
                      // offset + kP + round(-kP*ppb/1e9); -kP*ppb > 0 here, so plain division.
                      const i128 kp = static_cast<i128>(kidx) * period;
                      const i128 expected =
                          offset + kp + (-2 * kp * ppb + 1'000'000'000) / 2'000'000'000;
                      mismatches += kk.now().count_ns() != static_cast<std::int64_t>(expected);
                      ++count;
                    });
  task.start(k);
  const std::int64_t last = 1'000'000'000;
  const SimTime end = task.clock().activation(last);
  EXPECT_EQ(k.run(end).reason, RunStatus::kStopTime);
  EXPECT_EQ(count, last + 1);
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(end.count_ns(), 3 + 1'000'000'000'000 + 123'457'000);
}

}  // namespace
}  // namespace skinsim::scheduler
