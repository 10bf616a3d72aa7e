// SIGINT/SIGTERM: the kernel polls the signal flag and unwinds with Interrupted, leaving
// the kernel usable (not a kError status, not a silent stop that looks like a result).
#include <gtest/gtest.h>

#include <csignal>
#include <string>

#include "skinsim/core/interrupt.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler {
namespace {

// Resets the process-wide flag around each test.
struct FlagReset {
  FlagReset() { set_interrupt_signal_for_test(0); }
  ~FlagReset() { set_interrupt_signal_for_test(0); }
};

// Schedules an event every microsecond forever; counts them.
void tick_forever(Kernel& k, OwnerId o, long& n) {
  k.schedule(k.now() + SimTime::us(1), 0, o, "tick", [&k, o, &n] {
    ++n;
    tick_forever(k, o, n);
  });
}

TEST(Interrupt, KernelUnwindsWithinAThousandEventsOfTheSignal) {
  FlagReset reset;
  Kernel k;
  const OwnerId o = k.register_owner("ticker");
  long n = 0;
  tick_forever(k, o, n);
  EXPECT_EQ(k.run(SimTime::ms(5)).reason, RunStatus::kStopTime);  // no signal: runs
  const long before = n;
  EXPECT_GT(before, 4000);
  set_interrupt_signal_for_test(SIGTERM);
  try {
    k.run(SimTime::s(1000));
    FAIL() << "run() returned after a signal";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal_number(), SIGTERM);
    EXPECT_EQ(e.exit_code(), 143);
    EXPECT_STREQ(e.what(), "interrupted by SIGTERM");
  }
  EXPECT_LE(n - before, 1024);
  set_interrupt_signal_for_test(0);
  EXPECT_EQ(k.run(k.now() + SimTime::ms(1)).reason, RunStatus::kStopTime);  // still usable
}

TEST(Interrupt, ExitCodesAndDetail) {
  const Interrupted i(SIGINT, "nothing written to out");
  EXPECT_EQ(i.exit_code(), 130);
  EXPECT_STREQ(i.what(), "interrupted by SIGINT: nothing written to out");
}

TEST(Interrupt, HandlerOnlySetsTheFlag) {
  FlagReset reset;
  std::signal(SIGINT, SIG_DFL);  // as a terminal starts it (not ignored by a parent)
  install_interrupt_handlers();
  EXPECT_EQ(interrupt_signal(), 0);
  std::raise(SIGINT);  // the process survives: the handler stores the number
  EXPECT_EQ(interrupt_signal(), SIGINT);
  EXPECT_THROW(throw_if_interrupted(), Interrupted);
  std::signal(SIGINT, SIG_DFL);
}

TEST(Interrupt, AnIgnoredSignalStaysIgnored) {
  FlagReset reset;
  std::signal(SIGTERM, SIG_IGN);  // e.g. nohup, or a parent that wants it ignored
  install_interrupt_handlers();
  std::raise(SIGTERM);
  EXPECT_EQ(interrupt_signal(), 0);
  std::signal(SIGTERM, SIG_DFL);
}

// The stall watch's stop request takes the signal path: the first reason stays, the
// poll points throw, the exit code is 3 (an internal failure, not 128 + signal).
TEST(Interrupt, AStopRequestIsASignalWithExitCodeThree) {
  FlagReset reset;
  EXPECT_TRUE(request_stop(kStallStop));
  EXPECT_FALSE(request_stop(SIGINT));
  EXPECT_EQ(interrupt_signal(), kStallStop);
  try {
    throw_if_interrupted();
    FAIL() << "no throw after a stop request";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.exit_code(), 3);
    EXPECT_EQ(std::string(e.what()), "stopped by the stall watch");
  }
  EXPECT_EQ(Interrupted(SIGINT, "x").exit_code(), 130);
  EXPECT_EQ(std::string(Interrupted(SIGTERM, "x").what()), "interrupted by SIGTERM: x");
}

}  // namespace
}  // namespace skinsim::scheduler
