// --shuffle SEED: events of equal (time, priority) are permuted reproducibly per seed,
// differently across seeds, uniformly, and time and priority order are never violated.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "recorder.h"
#include "skinsim/core/rng.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {
namespace {

using testing::Recorder;

// A run full of ties: 6 owners, events at 10 instants with 2 priorities, and callbacks that
// schedule follow-ups (drawn from a fixed-seed stream, so the workload is seed-independent
// except through the dispatch order). Returns the dispatch log.
std::vector<testing::Dispatched> tied_run(std::optional<std::uint64_t> shuffle_seed) {
  Kernel k(Kernel::Options{shuffle_seed});
  for (int o = 0; o < 6; ++o) k.register_owner("o" + std::to_string(o));
  Recorder rec;
  k.set_observer(&rec);
  int followups = 400;
  std::function<void(Kernel&)> body = [&](Kernel& kk) {
    if (followups-- <= 0) return;
    const std::int64_t t = kk.now().count_ns() + 10 * (1 + followups % 3);
    kk.schedule(SimTime::ns(t), followups % 2, static_cast<OwnerId>(followups % 6),
                "f" + std::to_string(followups % 7), [&](Kernel& x) { body(x); });
  };
  for (int i = 0; i < 120; ++i)
    k.schedule(SimTime::ns(10 * (i % 10)), i % 2, static_cast<OwnerId>(i % 6),
               "e" + std::to_string(i), [&](Kernel& x) { body(x); });
  EXPECT_EQ(k.run().reason, RunStatus::kQueueEmpty);
  return rec.log;
}

std::vector<std::string> names_of(const std::vector<testing::Dispatched>& log) {
  std::vector<std::string> out;
  for (const auto& d : log) out.push_back(d.event_name + "@" + std::to_string(d.time.count_ns()));
  return out;
}

TEST(Shuffle, SameSeedGivesTheIdenticalOrder) {
  const auto a = tied_run(42), b = tied_run(42);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].sequence, b[i].sequence) << i;
    ASSERT_EQ(a[i].time, b[i].time) << i;
  }
}

TEST(Shuffle, DifferentSeedsGiveDifferentOrdersAndDifferFromTheDefault) {
  std::set<std::vector<std::string>> orders;
  const auto plain = names_of(tied_run(std::nullopt));
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto order = names_of(tied_run(seed));
    EXPECT_NE(order, plain) << seed;
    orders.insert(order);
  }
  EXPECT_EQ(orders.size(), 8u);
}

TEST(Shuffle, TimeAndPriorityOrderAreNeverViolated) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto log = tied_run(seed);
    const auto plain = tied_run(std::nullopt);
    ASSERT_EQ(log.size(), plain.size());
    for (std::size_t i = 1; i < log.size(); ++i) {
      ASSERT_LE(log[i - 1].time, log[i].time) << seed << " " << i;
      if (log[i - 1].time == log[i].time) {
        ASSERT_LE(log[i - 1].priority, log[i].priority);
      }
    }
    // Per (time, priority) the same number of events as without shuffling.
    std::map<std::pair<std::int64_t, int>, int> count_shuffled, count_plain;
    for (const auto& d : log) ++count_shuffled[{d.time.count_ns(), d.priority}];
    for (const auto& d : plain) ++count_plain[{d.time.count_ns(), d.priority}];
    EXPECT_EQ(count_shuffled, count_plain);
  }
}

// Three events of one instant and priority, from two owners: over 6000 seeds each of the
// 3! orders must appear about 1000 times (a uniform permutation; 5 sigma is about 150).
TEST(Shuffle, PermutationIsUniformOverSeeds) {
  std::map<std::string, int> histogram;
  for (std::uint64_t seed = 0; seed < 6000; ++seed) {
    Kernel k(Kernel::Options{seed});
    const OwnerId a = k.register_owner("a"), b = k.register_owner("b");
    std::string order;
    k.schedule(SimTime::ns(5), 0, a, "x", [&] { order += 'x'; });
    k.schedule(SimTime::ns(5), 0, a, "y", [&] { order += 'y'; });
    k.schedule(SimTime::ns(5), 0, b, "z", [&] { order += 'z'; });
    k.schedule(SimTime::ns(5), 1, a, "last", [&] { order += '.'; });   // other priority: stays last
    k.schedule(SimTime::ns(4), 9, b, "first", [&] { order += '^'; });  // earlier time: stays first
    k.run();
    ASSERT_EQ(order.front(), '^');
    ASSERT_EQ(order.back(), '.');
    ++histogram[order.substr(1, 3)];
  }
  ASSERT_EQ(histogram.size(), 6u);
  for (const auto& [order, n] : histogram) {
    EXPECT_GT(n, 850) << order;
    EXPECT_LT(n, 1150) << order;
  }
}

TEST(Shuffle, AnEventScheduledNowStillRunsAfterItsCause) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Kernel k(Kernel::Options{seed});
    const OwnerId a = k.register_owner("a");
    std::vector<int> order;
    for (int i = 0; i < 4; ++i)
      k.schedule(SimTime::ns(1), 0, a, "cause", [&, i](Kernel& kk) {
        order.push_back(i);
        kk.schedule(kk.now(), 0, a, "effect", [&, i] { order.push_back(10 + i); });
      });
    k.run();
    ASSERT_EQ(order.size(), 8u);
    for (int i = 0; i < 4; ++i) {
      const auto cause = std::find(order.begin(), order.end(), i);
      const auto effect = std::find(order.begin(), order.end(), 10 + i);
      ASSERT_LT(cause, effect) << seed;
    }
  }
}

TEST(Shuffle, ModeIsReported) {
  EXPECT_FALSE(Kernel().shuffling());
  EXPECT_TRUE(Kernel(Kernel::Options{0}).shuffling());
}

}  // namespace
}  // namespace skinsim::scheduler
