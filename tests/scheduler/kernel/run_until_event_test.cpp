// Kernel::run_until_event (stepping): it stops right after the first matching event (by
// owner, by name, or any), mid-instant when others of that instant are due, and a run cut
// into such steps dispatches exactly the events of one run(), in the same order.
#include <gtest/gtest.h>

#include <vector>

#include "recorder.h"
#include "skinsim/core/rng.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {
namespace {

using testing::Recorder;

// Self-rescheduling events of three owners at random times, ties included.
void populate(Kernel& k, std::vector<OwnerId>& owners) {
  for (const char* name : {"a", "b", "c"}) owners.push_back(k.register_owner(name));
  auto rng = std::make_shared<Rng>(5, "run-until-event");
  for (int i = 0; i < 30; ++i) {
    const OwnerId o = owners[static_cast<std::size_t>(i % 3)];
    const char* name = i % 2 ? "odd" : "even";
    k.schedule(SimTime::ns(static_cast<std::int64_t>(rng->below(50))), i % 4, o, name,
               [rng, o, name](Kernel& kk) {
                 if (kk.now() < SimTime::ns(2000))
                   kk.schedule(kk.now() + SimTime::ns(static_cast<std::int64_t>(rng->below(40))), 1,
                               o, name, [] {});
               });
  }
}

TEST(RunUntilEvent, StepsDispatchTheEventsOfOneRun) {
  Kernel whole, stepped;
  std::vector<OwnerId> ow, os;
  populate(whole, ow);
  populate(stepped, os);
  Recorder rw, rs;
  whole.set_observer(&rw);
  stepped.set_observer(&rs);
  whole.run(SimTime::ns(3000));
  // Alternately: any next event, the next of owner b, the next named "odd", a time.
  const Kernel::EventFilter any, of_b{os[1], std::nullopt},
      odd{std::nullopt, stepped.intern("odd")};
  for (int i = 0; stepped.now() < SimTime::ns(3000); ++i) {
    const std::size_t before = rs.log.size();
    RunStatus s;
    switch (i % 4) {
      case 0:
        s = stepped.run_until_event(SimTime::ns(3000), any);
        if (stepped.stopped_after_event()) {
          EXPECT_EQ(rs.log.size(), before + 1);
        }
        break;
      case 1:
        s = stepped.run_until_event(SimTime::ns(3000), of_b);
        if (stepped.stopped_after_event()) {
          EXPECT_EQ(rs.log.back().owner_name, "b");
          EXPECT_EQ(stepped.owner_name(stepped.last_owner()), "b");
          for (std::size_t j = before; j + 1 < rs.log.size(); ++j)
            EXPECT_NE(rs.log[j].owner_name, "b");
        }
        break;
      case 2:
        s = stepped.run_until_event(SimTime::ns(3000), odd);
        if (stepped.stopped_after_event()) {
          EXPECT_EQ(rs.log.back().event_name, "odd");
          EXPECT_EQ(stepped.event_name(stepped.last_event()), "odd");
          EXPECT_EQ(stepped.now(), rs.log.back().time);
        }
        break;
      default:
        s = stepped.run(stepped.now() + SimTime::ns(7));
        EXPECT_FALSE(stepped.stopped_after_event());
    }
    if (s.reason == RunStatus::kQueueEmpty) break;  // the events ran out (no models)
    ASSERT_EQ(s.reason, RunStatus::kStopTime);
    ASSERT_LT(i, 100000);
  }
  EXPECT_EQ(rs.sequences(), rw.sequences());
  EXPECT_EQ(rs.names(), rw.names());
}

TEST(RunUntilEvent, StopsMidInstantAndResumesThere) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  Recorder rec;
  k.set_observer(&rec);
  for (const char* n : {"x", "y", "z"}) k.schedule(SimTime::ns(10), 0, a, n, [] {});
  k.schedule(SimTime::ns(200), 0, a, "later", [] {});
  const RunStatus s = k.run_until_event(SimTime::ns(100), {std::nullopt, k.intern("y")});
  EXPECT_EQ(s.reason, RunStatus::kStopTime);
  EXPECT_TRUE(k.stopped_after_event());
  EXPECT_EQ(k.now(), SimTime::ns(10));
  EXPECT_EQ(rec.names(), (std::vector<std::string>{"x", "y"}));
  k.run(SimTime::ns(10));  // the rest of the instant
  EXPECT_EQ(rec.names(), (std::vector<std::string>{"x", "y", "z"}));
  // No match before the stop time: it runs to the stop time like run().
  const RunStatus t = k.run_until_event(SimTime::ns(50), {std::nullopt, k.intern("w")});
  EXPECT_FALSE(k.stopped_after_event());
  EXPECT_EQ(t.time, SimTime::ns(50));
}

}  // namespace
}  // namespace skinsim::scheduler
