// Integer periodic activations: exact at 10^9 periods with and without drift (against an
// independently written __int128 closed form and a long double evaluation), the inverse
// against brute force, and a PeriodicTask in the kernel landing on every activation.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/scheduler/event_kernel.h"
#include "skinsim/scheduler/periodic_clock.h"
#include "skinsim/scheduler/periodic_task.h"

namespace skinsim::scheduler {
namespace {

__extension__ typedef __int128 i128;

// floor(a / b) for b > 0 and any sign of a.
i128 floor_div(i128 a, i128 b) {
  const i128 q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

// Reference, written differently from the implementation: t_k = offset + kP + drift term,
// where the drift term is round(-kP * ppb / 1e9) with ties toward +infinity.
std::int64_t reference(std::int64_t offset, std::int64_t period, std::int64_t ppb, std::int64_t k) {
  const i128 kp = static_cast<i128>(k) * period;
  const i128 drift = floor_div(-2 * kp * ppb + 1'000'000'000, 2'000'000'000);
  return static_cast<std::int64_t>(offset + kp + drift);
}

TEST(PeriodicClock, NoDriftIsOffsetPlusKTimesPeriodAtOneBillion) {
  const PeriodicClock c(SimTime::ns(12'345), SimTime::us(1600), 0);
  const std::int64_t k = 1'000'000'000;
  EXPECT_EQ(c.activation(k).count_ns(), 12'345 + k * 1'600'000);
  EXPECT_EQ(c.activation(k), periodic_time(SimTime::ns(12'345), SimTime::us(1600), k));
  EXPECT_EQ(c.activation(0), SimTime::ns(12'345));
}

TEST(PeriodicClock, DriftAtOneBillionMatchesIndependentClosedForms) {
  // Senscon-like, planner-like and servo-like periods, fast and slow clocks.
  const std::int64_t periods[] = {1'600'000, 36'000'000, 1'000, 999'999'937};
  const std::int64_t drifts[] = {1, -1, 50'000, -50'000, 123'457, 999'999'999, -999'999'999};
  // At k = 10^9 the drift term k*P*ppb/10^9 is an integer; the neighbours test the rounding.
  for (const std::int64_t k : {1'000'000'000LL, 999'999'999LL, 999'999'937LL}) {
    for (const std::int64_t p : periods) {
      for (const std::int64_t ppb : drifts) {
        const PeriodicClock c(SimTime::ns(777), SimTime::ns(p), ppb);
        const std::int64_t t = c.activation(k).count_ns();
        EXPECT_EQ(t, reference(777, p, ppb, k)) << k << " " << p << " " << ppb;
        const long double exact = 777.0L + static_cast<long double>(k) * p * (1.0L - ppb * 1e-9L);
        // Rounding error 0.5 ns, plus long double's own error near 1e18 ns.
        const long double slack = 4.0L * LDBL_EPSILON * std::fabs(exact);
        EXPECT_LE(std::fabs(static_cast<long double>(t) - exact), 0.5L + slack) << p << " " << ppb;
      }
    }
  }
}

TEST(PeriodicClock, RandomIndicesMatchReference) {
  Rng rng(7, "periodic-test");
  for (int i = 0; i < 20000; ++i) {
    const auto period = 1 + static_cast<std::int64_t>(rng.below(50'000'000));
    const auto ppb = static_cast<std::int64_t>(rng.below(2'000'001)) - 1'000'000;
    const auto offset = static_cast<std::int64_t>(rng.below(1'000'000'000));
    const auto k = static_cast<std::int64_t>(rng.below(1'000'000'001));
    const PeriodicClock c(SimTime::ns(offset), SimTime::ns(period), ppb);
    ASSERT_EQ(c.activation(k).count_ns(), reference(offset, period, ppb, k));
  }
}

TEST(PeriodicClock, StepsNearOneBillionAreFloorOrCeilOfTheDriftedPeriod) {
  const std::int64_t p = 1'600'000, ppb = -37'123;  // a slow clock: periods 37 ppm longer
  const PeriodicClock c(SimTime::ns(0), SimTime::ns(p), ppb);
  const i128 scaled = static_cast<i128>(p) * (1'000'000'000 - ppb);
  const auto lo = static_cast<std::int64_t>(scaled / 1'000'000'000);
  const std::int64_t hi = lo + 1;
  std::int64_t sum = 0;
  const std::int64_t k0 = 1'000'000'000 - 100'000;
  for (std::int64_t k = k0; k < k0 + 100'000; ++k) {
    const std::int64_t d = (c.activation(k + 1) - c.activation(k)).count_ns();
    ASSERT_TRUE(d == lo || d == hi) << k << ": " << d;
    sum += d;
  }
  EXPECT_EQ(sum, (c.activation(k0 + 100'000) - c.activation(k0)).count_ns());
}

TEST(PeriodicClock, FastClockHasShorterPeriods) {
  const auto fast = PeriodicClock::from_drift_ppm(SimTime::ns(0), SimTime::ms(36), 50.0);
  const auto slow = PeriodicClock::from_drift_ppm(SimTime::ns(0), SimTime::ms(36), -50.0);
  EXPECT_EQ(fast.drift_ppb(), 50'000);
  EXPECT_EQ(PeriodicClock::from_drift_ppm(SimTime::ns(0), SimTime::ms(1), 12.3456789).drift_ppb(),
            12'346);
  EXPECT_EQ(fast.activation(1000).count_ns(), 36'000'000'000 - 1'800'000);
  EXPECT_EQ(slow.activation(1000).count_ns(), 36'000'000'000 + 1'800'000);
}

TEST(PeriodicClock, InverseIsTheFirstActivationAtOrAfter) {
  Rng rng(8, "periodic-inverse");
  for (int i = 0; i < 5000; ++i) {
    const auto period = 1 + static_cast<std::int64_t>(rng.below(10'000'000));
    const auto ppb = static_cast<std::int64_t>(rng.below(20'000'001)) - 10'000'000;
    const auto offset = static_cast<std::int64_t>(rng.below(1'000'000));
    const PeriodicClock c(SimTime::ns(offset), SimTime::ns(period), ppb);
    const auto k = static_cast<std::int64_t>(rng.below(1'000'000'001));
    const SimTime tk = c.activation(k);
    for (const std::int64_t delta : {-1, 0, 1}) {
      const SimTime t = tk + SimTime::ns(delta);
      const std::int64_t j = c.first_index_at_or_after(t);
      // Brute-force definition: t_j >= t and t_{j-1} < t.
      ASSERT_GE(c.activation(j), t) << i;
      if (j > 0) {
        ASSERT_LT(c.activation(j - 1), t) << i;
      }
      ASSERT_EQ(c.first_activation_at_or_after(t), c.activation(j));
    }
    ASSERT_EQ(c.first_index_at_or_after(tk), k);
  }
  const PeriodicClock c(SimTime::ms(5), SimTime::ms(1), 0);
  EXPECT_EQ(c.first_index_at_or_after(SimTime::ns(-100)), 0);
  EXPECT_EQ(c.first_index_at_or_after(SimTime::ms(5)), 0);
  EXPECT_EQ(c.first_index_at_or_after(SimTime::ms(5) + SimTime::ns(1)), 1);
}

TEST(PeriodicClock, RejectsBadParameters) {
  EXPECT_THROW(PeriodicClock(SimTime::ns(0), SimTime::ns(0), 0), InputError);
  EXPECT_THROW(PeriodicClock(SimTime::ns(0), SimTime::ns(-5), 0), InputError);
  EXPECT_THROW(PeriodicClock(SimTime::ns(0), SimTime::ns(5), 1'000'000'000), InputError);
  EXPECT_THROW(PeriodicClock::from_drift_ppm(SimTime::ns(0), SimTime::ns(5), std::nan("")),
               InputError);
  const PeriodicClock c(SimTime::ns(0), SimTime::s(1), 0);
  EXPECT_THROW(c.activation(-1), InputError);
  EXPECT_THROW(c.activation(std::int64_t{1} << 40), InputError);  // past the end of SimTime
}

TEST(PeriodicTask, EveryActivationLandsOnTheClosedForm) {
  Kernel k;
  const OwnerId owner = k.register_owner("planner");
  const PeriodicClock clock(SimTime::ns(333), SimTime::us(1600), 87'654);
  std::vector<std::int64_t> ks;
  bool exact = true;
  PeriodicTask task(clock, 0, owner, "planner_step", [&](Kernel& kk, std::int64_t kidx) {
    ks.push_back(kidx);
    exact = exact && kk.now().count_ns() == reference(333, 1'600'000, 87'654, kidx);
  });
  task.start(k);
  const RunStatus s = k.run(clock.activation(99'999));
  EXPECT_EQ(s.reason, RunStatus::kStopTime);
  ASSERT_EQ(ks.size(), 100'000u);
  EXPECT_TRUE(exact);
  for (std::size_t i = 0; i < ks.size(); ++i) ASSERT_EQ(ks[i], static_cast<std::int64_t>(i));
  EXPECT_TRUE(task.running(k));
  EXPECT_EQ(task.next_index(), 100'000);
}

TEST(PeriodicTask, StartsAtTheFirstActivationAfterNowAndStopsFromItsBody) {
  Kernel k;
  const OwnerId owner = k.register_owner("servo");
  k.schedule(SimTime::ms(100) + SimTime::ns(1), 0, owner, "later", [] {});
  k.run();
  std::vector<SimTime> times;
  PeriodicTask* self = nullptr;
  PeriodicTask task(PeriodicClock(SimTime::ns(0), SimTime::ms(36), 0), 0, owner, "tick",
                    [&](Kernel& kk, std::int64_t kidx) {
                      times.push_back(kk.now());
                      if (kidx == 5) self->stop(kk);
                    });
  self = &task;
  task.start(k);
  EXPECT_EQ(task.next_index(), 3);  // 108 ms is the first activation after 100 ms + 1 ns
  EXPECT_EQ(k.run().reason, RunStatus::kQueueEmpty);
  EXPECT_EQ(times, (std::vector<SimTime>{SimTime::ms(108), SimTime::ms(144), SimTime::ms(180)}));
  EXPECT_FALSE(task.running(k));
}

}  // namespace
}  // namespace skinsim::scheduler
