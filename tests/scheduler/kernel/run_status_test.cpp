// How runs end: stop time (inclusive, resumable), explicit stop, empty queue, and errors
// from callbacks that become a status naming the component instead of an exception.
#include <gtest/gtest.h>

#include <stdexcept>

#include "recorder.h"
#include "skinsim/core/error.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {
namespace {

using testing::Recorder;

TEST(RunStatus, StopTimeIsInclusiveAndARunResumes) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  std::vector<std::int64_t> ran;
  for (int i = 1; i <= 5; ++i) k.schedule(SimTime::ms(i), 0, a, "e", [&, i] { ran.push_back(i); });
  RunStatus s = k.run(SimTime::ms(3));
  EXPECT_EQ(s.reason, RunStatus::kStopTime);
  EXPECT_EQ(s.time, SimTime::ms(3));
  EXPECT_EQ(ran, (std::vector<std::int64_t>{1, 2, 3}));
  s = k.run(SimTime::ms(4) + SimTime::us(500));
  EXPECT_EQ(s.time, SimTime::ms(4) + SimTime::us(500));
  EXPECT_EQ(k.now(), s.time);
  EXPECT_EQ(ran.size(), 4u);
  s = k.run();
  EXPECT_EQ(s.reason, RunStatus::kQueueEmpty);
  EXPECT_EQ(s.time, SimTime::ms(5));
  EXPECT_EQ(ran.size(), 5u);
  EXPECT_TRUE(s.ok());
  EXPECT_STREQ(to_string(s.reason), "queue_empty");
}

TEST(RunStatus, ExplicitStopAfterTheCurrentCallback) {
  Kernel k;
  const OwnerId a = k.register_owner("a"), host = k.register_owner("host");
  std::vector<int> ran;
  k.schedule(SimTime::ms(1), 0, a, "e1", [&] { ran.push_back(1); });
  k.schedule(SimTime::ms(2), 0, host, "abort", [&](Kernel& kk) {
    kk.request_stop("abort_at reached");
    ran.push_back(2);  // the callback itself completes
  });
  k.schedule(SimTime::ms(2), 0, host, "same_instant", [&] { ran.push_back(3); });
  k.schedule(SimTime::ms(3), 0, a, "e3", [&] { ran.push_back(4); });
  RunStatus s = k.run();
  EXPECT_EQ(s.reason, RunStatus::kStopped);
  EXPECT_EQ(s.time, SimTime::ms(2));
  EXPECT_EQ(s.component, "host");
  EXPECT_EQ(s.message, "abort_at reached");
  EXPECT_EQ(ran, (std::vector<int>{1, 2}));
  s = k.run();  // the remaining events are still there
  EXPECT_EQ(s.reason, RunStatus::kQueueEmpty);
  EXPECT_EQ(ran, (std::vector<int>{1, 2, 3, 4}));
}

TEST(RunStatus, ThrowingCallbacksBecomeErrorStatuses) {
  struct Case {
    std::function<void()> thrower;
    RunStatus::ErrorKind kind;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[] { throw InputError("bad sensor index 81"); }, RunStatus::kInputError,
       "bad sensor index 81"},
      {[] { throw NumericalError("planner", 0.002, "singular"); }, RunStatus::kNumericalError,
       "planner at t=0.002000 s: singular"},
      {[] { throw std::out_of_range("vector::at"); }, RunStatus::kOtherError, "vector::at"},
      {[] { throw 42; }, RunStatus::kOtherError, "unknown exception"},
  };
  for (const Case& c : cases) {
    Kernel k;
    const OwnerId a = k.register_owner("senscon"), b = k.register_owner("planner");
    Recorder rec;
    k.set_observer(&rec);
    bool later_ran = false;
    k.schedule(SimTime::us(10), 0, a, "fine", [] {});
    k.schedule(SimTime::us(20), 0, b, "boom", [&] { c.thrower(); });
    k.schedule(SimTime::us(30), 0, a, "later", [&] { later_ran = true; });
    RunStatus s;
    ASSERT_NO_THROW(s = k.run());
    EXPECT_EQ(s.reason, RunStatus::kError);
    EXPECT_EQ(s.time, SimTime::us(20));
    EXPECT_EQ(s.component, "planner");
    EXPECT_EQ(s.error_kind, c.kind);
    EXPECT_EQ(s.message, c.message);
    EXPECT_FALSE(s.ok());
    EXPECT_FALSE(later_ran);
    ASSERT_EQ(rec.ends.size(), 1u);
    EXPECT_EQ(rec.ends[0].reason, RunStatus::kError);
    // A failed kernel keeps its status; it does not resume.
    const RunStatus again = k.run();
    EXPECT_EQ(again.reason, RunStatus::kError);
    EXPECT_EQ(again.message, c.message);
    EXPECT_FALSE(later_ran);
  }
}

TEST(RunStatus, EmptyQueueAndStopTimeInThePast) {
  Kernel k;
  EXPECT_EQ(k.run().reason, RunStatus::kQueueEmpty);
  EXPECT_EQ(k.run(SimTime::s(1)).reason, RunStatus::kQueueEmpty);  // no model to advance
  EXPECT_EQ(k.now(), SimTime::ns(0));
  const OwnerId a = k.register_owner("a");
  k.schedule(SimTime::ms(5), 0, a, "e", [] {});
  k.run();
  const RunStatus s = k.run(SimTime::ms(1));
  EXPECT_EQ(s.reason, RunStatus::kStopTime);
  EXPECT_EQ(s.time, SimTime::ms(5));
}

TEST(RunStatus, RunFromInsideACallbackIsAnError) {
  Kernel k;
  const OwnerId a = k.register_owner("a");
  k.schedule(SimTime::ms(1), 0, a, "reentrant", [](Kernel& kk) { kk.run(); });
  const RunStatus s = k.run();
  EXPECT_EQ(s.reason, RunStatus::kError);
  EXPECT_EQ(s.component, "a");
  EXPECT_NE(s.message.find("inside"), std::string::npos);
}

}  // namespace
}  // namespace skinsim::scheduler
