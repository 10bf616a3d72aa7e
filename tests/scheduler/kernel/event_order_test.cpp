// The kernel's total order (time, priority, owner, sequence): ties on each key, a brute-force
// comparison against sorting every scheduled event by the documented tuple, cancellation.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <tuple>
#include <vector>

#include "recorder.h"
#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {
namespace {

using testing::Recorder;

TEST(EventOrder, EarlierTimeFirstWhateverTheOtherKeys) {
  Kernel k;
  const OwnerId a = k.register_owner("a"), b = k.register_owner("b");
  Recorder rec;
  k.set_observer(&rec);
  // Later times get the "better" priority, owner and sequence.
  k.schedule(SimTime::ns(30), -5, a, "t30", [] {});
  k.schedule(SimTime::ns(20), 0, a, "t20", [] {});
  k.schedule(SimTime::ns(10), 5, b, "t10", [] {});
  EXPECT_EQ(k.run().reason, RunStatus::kQueueEmpty);
  EXPECT_EQ(rec.names(), (std::vector<std::string>{"t10", "t20", "t30"}));
}

TEST(EventOrder, EqualTimeLowerPriorityFirst) {
  Kernel k;
  const OwnerId a = k.register_owner("a"), b = k.register_owner("b");
  Recorder rec;
  k.set_observer(&rec);
  k.schedule(SimTime::ns(7), 3, a, "p3", [] {});
  k.schedule(SimTime::ns(7), -2, b, "p-2", [] {});
  k.schedule(SimTime::ns(7), 0, a, "p0", [] {});
  k.run();
  EXPECT_EQ(rec.names(), (std::vector<std::string>{"p-2", "p0", "p3"}));
}

TEST(EventOrder, EqualTimeAndPriorityLowerOwnerFirst) {
  Kernel k;
  const OwnerId a = k.register_owner("a"), b = k.register_owner("b"), c = k.register_owner("c");
  Recorder rec;
  k.set_observer(&rec);
  k.schedule(SimTime::ns(7), 1, c, "c", [] {});
  k.schedule(SimTime::ns(7), 1, b, "b", [] {});
  k.schedule(SimTime::ns(7), 1, a, "a", [] {});
  k.run();
  EXPECT_EQ(rec.names(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(rec.log[0].owner_name, "a");
  EXPECT_EQ(rec.log[2].owner, c);
}

TEST(EventOrder, FullTieInInsertionOrder) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  Recorder rec;
  k.set_observer(&rec);
  std::vector<std::uint64_t> seqs;
  for (int i = 0; i < 50; ++i)
    seqs.push_back(k.schedule(SimTime::ns(3), 0, a, "x", [] {}).sequence);
  k.run();
  EXPECT_EQ(rec.sequences(), seqs);
  EXPECT_TRUE(std::is_sorted(seqs.begin(), seqs.end()));
}

TEST(EventOrder, ObserverSeesScheduledAtAndNames) {
  Kernel k;
  const OwnerId a = k.register_owner("senscon");
  Recorder rec;
  k.set_observer(&rec);
  k.schedule(SimTime::us(5), 2, a, "poll",
             [](Kernel& kk) { kk.schedule(kk.now() + SimTime::us(3), 1, 0, "adc_sample", [] {}); });
  k.run();
  ASSERT_EQ(rec.log.size(), 2u);
  EXPECT_EQ(rec.log[0].scheduled_at, SimTime::ns(0));
  EXPECT_EQ(rec.log[1].time, SimTime::us(8));
  EXPECT_EQ(rec.log[1].scheduled_at, SimTime::us(5));
  EXPECT_EQ(rec.log[1].event_name, "adc_sample");
  EXPECT_EQ(rec.log[1].owner_name, "senscon");
  EXPECT_EQ(rec.log[1].priority, 1);
  EXPECT_EQ(k.dispatched_events(), 2u);
}

// Every scheduled, not-cancelled event, sorted by (time, priority, owner, sequence), must be
// exactly the dispatch order. Callbacks schedule more events (in the future, or now with a
// larger priority, so the sort is a valid reference) and cancel pending ones.
struct Scheduled {
  std::int64_t time;
  int priority;
  OwnerId owner;
  std::uint64_t sequence;
  auto key() const { return std::tie(time, priority, owner, sequence); }
};

void brute_force_order(std::uint64_t seed, double cancel_fraction) {
  Kernel k;
  for (int o = 0; o < 5; ++o) k.register_owner("o" + std::to_string(o));
  Recorder rec;
  k.set_observer(&rec);
  Rng rng(seed, "brute-force");
  std::vector<Scheduled> all;
  std::vector<EventHandle> handles;
  std::vector<bool> cancelled;
  int budget = 3000;  // events scheduled from callbacks

  std::function<void(Kernel&)> body;
  auto add = [&](Kernel& kk, std::int64_t t, int prio) {
    const auto owner = static_cast<OwnerId>(rng.below(5));
    const EventHandle h =
        kk.schedule(SimTime::ns(t), prio, owner, "e", [&](Kernel& x) { body(x); });
    all.push_back({t, prio, owner, h.sequence});
    handles.push_back(h);
    cancelled.push_back(false);
  };
  body = [&](Kernel& kk) {
    const int n = static_cast<int>(rng.below(3));
    for (int i = 0; i < n && budget > 0; ++i, --budget) {
      if (rng.below(4) == 0) {  // now, after the running event in the order
        const int prio = rec.log.back().priority + 1 + static_cast<int>(rng.below(2));
        add(kk, kk.now().count_ns(), prio);
      } else {
        add(kk, kk.now().count_ns() + 1 + static_cast<std::int64_t>(rng.below(30)),
            static_cast<int>(rng.below(3)) - 1);
      }
    }
    if (rng.uniform() < cancel_fraction && !handles.empty()) {
      const std::size_t victim = rng.below(handles.size());
      if (kk.cancel(handles[victim])) cancelled[victim] = true;
    }
  };
  for (int i = 0; i < 500; ++i)
    add(k, static_cast<std::int64_t>(rng.below(40)), static_cast<int>(rng.below(3)) - 1);
  const RunStatus s = k.run();
  ASSERT_EQ(s.reason, RunStatus::kQueueEmpty) << s.message;

  std::vector<Scheduled> expected;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (!cancelled[i]) expected.push_back(all[i]);
  std::sort(expected.begin(), expected.end(),
            [](const Scheduled& x, const Scheduled& y) { return x.key() < y.key(); });
  ASSERT_EQ(rec.log.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(rec.log[i].time.count_ns(), expected[i].time) << i;
    ASSERT_EQ(rec.log[i].priority, expected[i].priority) << i;
    ASSERT_EQ(rec.log[i].owner, expected[i].owner) << i;
    ASSERT_EQ(rec.log[i].sequence, expected[i].sequence) << i;
  }
  EXPECT_GT(std::count(cancelled.begin(), cancelled.end(), true), 0);
  EXPECT_GT(all.size(), 3000u);
}

TEST(EventOrder, DispatchOrderEqualsSortedTuplesBruteForce) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) brute_force_order(seed, 0.1);
}

TEST(EventOrder, BruteForceWithHeavyCancellation) {
  for (std::uint64_t seed = 11; seed <= 13; ++seed) brute_force_order(seed, 0.9);
}

// Cancelling most of a large queue compacts the heap; the survivors and later pushes must
// still come out in key order.
TEST(EventQueue, CompactionAfterMassCancellationKeepsTheOrder) {
  EventQueue q;
  Rng rng(21, "compaction");
  std::vector<std::tuple<std::int64_t, std::uint64_t, std::uint64_t>> expected;
  std::vector<EventHandle> handles;
  std::vector<std::tuple<std::int64_t, std::uint64_t, std::uint64_t>> keys;
  std::uint64_t seq = 0;
  auto push = [&](std::int64_t t, std::uint64_t order) {
    EventRecord e;
    e.time = SimTime::ns(t);
    e.sequence = seq++;
    handles.push_back(q.push(std::move(e), order));
    keys.emplace_back(t, order, seq - 1);
  };
  for (int i = 0; i < 4000; ++i) push(static_cast<std::int64_t>(rng.below(100)), rng.below(4));
  std::vector<bool> gone(handles.size(), false);
  for (std::size_t i = 0; i < handles.size(); ++i)
    if (rng.below(10) != 0) gone[i] = q.cancel(handles[i]);
  for (int i = 0; i < 500; ++i) push(static_cast<std::int64_t>(rng.below(100)), rng.below(4));
  gone.resize(handles.size(), false);
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (!gone[i]) expected.push_back(keys[i]);
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(q.size(), expected.size());
  std::vector<std::tuple<std::int64_t, std::uint64_t, std::uint64_t>> got;
  while (!q.empty()) {
    const EventRecord e = q.pop();
    got.emplace_back(e.time.count_ns(), std::get<1>(keys[e.sequence]), e.sequence);
  }
  EXPECT_EQ(got, expected);
}

TEST(Cancellation, CancelledEventDoesNotRunAndReleasesItsCapture) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  auto token = std::make_shared<int>(0);
  bool ran = false;
  const EventHandle h = k.schedule(SimTime::ns(5), 0, a, "x", [token, &ran] { ran = true; });
  EXPECT_EQ(token.use_count(), 2);
  EXPECT_TRUE(k.pending(h));
  EXPECT_TRUE(k.cancel(h));
  EXPECT_EQ(token.use_count(), 1);  // released at cancellation, not when the key surfaces
  EXPECT_FALSE(k.cancel(h));
  EXPECT_FALSE(k.pending(h));
  EXPECT_EQ(k.pending_events(), 0u);
  EXPECT_EQ(k.run().reason, RunStatus::kQueueEmpty);
  EXPECT_FALSE(ran);
}

TEST(Cancellation, AfterDispatchAndAfterSlotReuse) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  int runs = 0;
  const EventHandle first = k.schedule(SimTime::ns(1), 0, a, "first", [&] { ++runs; });
  k.run();
  EXPECT_FALSE(k.cancel(first));  // already ran
  // The freed slot is reused by the next event; the stale handle must not cancel it.
  const EventHandle second = k.schedule(SimTime::ns(2), 0, a, "second", [&] { ++runs; });
  EXPECT_EQ(second.slot, first.slot);
  EXPECT_FALSE(k.cancel(first));
  EXPECT_TRUE(k.pending(second));
  k.run();
  EXPECT_EQ(runs, 2);
  EXPECT_FALSE(k.cancel(EventHandle{}));
}

TEST(Cancellation, SimultaneousEventCancelledByAnEarlierOne) {
  Kernel k;
  const OwnerId a = k.register_owner("a"), b = k.register_owner("b");
  Recorder rec;
  k.set_observer(&rec);
  EventHandle victim;
  k.schedule(SimTime::ns(9), 0, a, "canceller",
             [&](Kernel& kk) { EXPECT_TRUE(kk.cancel(victim)); });
  victim = k.schedule(SimTime::ns(9), 0, b, "victim", [] {});
  k.schedule(SimTime::ns(9), 0, b, "survivor", [] {});
  k.run();
  EXPECT_EQ(rec.names(), (std::vector<std::string>{"canceller", "survivor"}));
}

TEST(Scheduling, RejectsPastTimesBadPrioritiesAndUnknownOwners) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  k.schedule(SimTime::ns(10), 0, a, "x", [] {});
  k.run();
  EXPECT_EQ(k.now(), SimTime::ns(10));
  EXPECT_THROW(k.schedule(SimTime::ns(9), 0, a, "late", [] {}), InputError);
  EXPECT_THROW(k.schedule(SimTime::ns(11), 40000, a, "x", [] {}), InputError);
  EXPECT_THROW(k.schedule(SimTime::ns(11), -40000, a, "x", [] {}), InputError);
  EXPECT_THROW(k.schedule(SimTime::ns(11), 0, 7, "x", [] {}), InputError);
  EXPECT_THROW(k.schedule(SimTime::ns(11), 0, a, NameId{99}, [] {}), InputError);
  EXPECT_NO_THROW(k.schedule(SimTime::ns(10), Kernel::kMinPriority, a, "now", [] {}));
  EXPECT_THROW(k.register_owner("a"), InputError);
  EXPECT_THROW(k.register_owner(""), InputError);
  EXPECT_EQ(k.intern("x"), k.intern("x"));
}

// Names are interned by their characters, not by where they are stored: a buffer reused
// for another name (same address, same length) gets that name's id, and equal text from
// different buffers gets one id.
TEST(Scheduling, InternDependsOnTheTextNotTheAddress) {
  Kernel k;
  char buffer[4] = "abc";
  const NameId abc = k.intern(std::string_view(buffer, 3));
  buffer[0] = 'x';
  const NameId xbc = k.intern(std::string_view(buffer, 3));
  EXPECT_NE(abc, xbc);
  EXPECT_EQ(k.event_name(abc), "abc");
  EXPECT_EQ(k.event_name(xbc), "xbc");
  const std::string copy = "abc";
  EXPECT_EQ(k.intern(copy), abc);
  buffer[0] = 'a';
  EXPECT_EQ(k.intern(std::string_view(buffer, 3)), abc);
  EXPECT_EQ(k.intern(std::string_view(buffer, 2)), k.intern("ab"));
  EXPECT_NE(k.intern("ab"), abc);
  for (int i = 0; i < 200; ++i) {  // more names than the fast path remembers
    const std::string name = "n" + std::to_string(i % 70);
    EXPECT_EQ(k.event_name(k.intern(name)), name);
  }
}

TEST(Scheduling, SchedulingInThePastFromACallbackIsAnErrorStatus) {
  Kernel k;
  const OwnerId a = k.register_owner("planner");
  k.schedule(SimTime::ns(10), 0, a, "x",
             [](Kernel& kk) { kk.schedule(SimTime::ns(5), 0, 0, "back_in_time", [] {}); });
  const RunStatus s = k.run();
  EXPECT_EQ(s.reason, RunStatus::kError);
  EXPECT_EQ(s.component, "planner");
  EXPECT_EQ(s.error_kind, RunStatus::kInputError);
  EXPECT_NE(s.message.find("back_in_time"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace skinsim::scheduler
