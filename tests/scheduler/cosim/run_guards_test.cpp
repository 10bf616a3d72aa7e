// The run's guards: the cost estimate against a real run's counts, the output and event
// limits refusing before anything runs, the stall watch naming a stuck event and stopping
// a run through the signal path (or ending one stuck in an event), and a
// diverging arm ending as a numerical failure of the arm (not a crash in the geometry).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/event_kernel.h"
#include "skinsim/scheduler/stall_watch.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::scheduler {
namespace {

namespace fs = std::filesystem;

scenario::Scenario rectangle(const std::vector<std::string>& sets = {}) {
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml", sets);
}

std::uintmax_t folder_bytes(const fs::path& dir) {
  std::uintmax_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) n += e.file_size();
  return n;
}

// The estimate is an upper bound of a real run's events and bytes, and not far above it
// (within 4x), so the limits refuse what is really too big: for the compressed traces (the
// default) and the full ones.
TEST(RunGuards, EstimateBoundsARealRun) {
  const auto s = rectangle({"sim.max_time=2"});
  for (const bool full : {false, true}) {
    const fs::path dir = fs::temp_directory_path() / "skinsim_guard_estimate";
    fs::remove_all(dir);
    traces::OutputDir out(dir);
    CosimOptions o;
    o.full_traces = full;
    const CosimResult r = run_cosimulation(s, o, &out);
    out.commit();
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const RunEstimate e = estimate_run(s, o, true);
    EXPECT_DOUBLE_EQ(e.sim_seconds, 2.0);
    const double bytes = static_cast<double>(folder_bytes(dir));
    EXPECT_GE(e.output_bytes, bytes) << "full " << full;
    EXPECT_LE(e.output_bytes, 4.0 * bytes) << "full " << full;
    fs::remove_all(dir);
  }
}

TEST(RunGuards, LimitsRefuseBeforeTheRunStarts) {
  // 10^5 s at a 10 us signal period: about 2.6 TB of signals alone.
  const auto s =
      rectangle({"sim.max_time=1e5", "sim.trace_signal_period=10 us", "host.leg_timeout=1e5"});
  CosimOptions o;
  o.max_output_bytes = 2e9;
  const fs::path dir = fs::temp_directory_path() / "skinsim_guard_limit";
  fs::remove_all(dir);
  traces::OutputDir out(dir);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_cosimulation(s, o, &out);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the run would write about"), std::string::npos) << what;
    EXPECT_NE(what.find("--max-output-gb"), std::string::npos) << what;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  CosimOptions events;
  events.max_events = 1e6;
  EXPECT_THROW(run_cosimulation(s, events, nullptr), InputError);
}

TEST(RunGuards, StallWatchNamesTheStuckEvent) {
  Kernel k;
  const OwnerId owner = k.register_owner("spinner");
  std::atomic<bool> release{false};
  std::string message;
  std::atomic<int> calls{0};
  StallWatch watch(0.2, [&](const std::string& m) {
    message = m;
    ++calls;
    release = true;
  });
  watch.attach(k);
  k.schedule(SimTime::ms(5), 0, owner, "spin.forever", [&] {
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  });
  const RunStatus st = k.run(SimTime::ms(10));
  watch.detach();
  EXPECT_TRUE(st.ok());
  EXPECT_EQ(calls.load(), 1);
  EXPECT_TRUE(watch.fired());
  EXPECT_NE(message.find("t=0.005000000 s"), std::string::npos) << message;
  EXPECT_NE(message.find("event 'spin.forever' of 'spinner'"), std::string::npos) << message;
}

TEST(RunGuards, StallWatchStaysQuietWhileTimeMoves) {
  Kernel k;
  const OwnerId owner = k.register_owner("ticker");
  int calls = 0;
  StallWatch watch(0.2, [&](const std::string&) { ++calls; });
  watch.attach(k);
  // 0.6 s of wall time in 60 events of 10 ms, each at a new simulated time.
  for (int i = 0; i < 60; ++i)
    k.schedule(SimTime::ms(i), 0, owner, "tick",
               [] { std::this_thread::sleep_for(std::chrono::milliseconds(10)); });
  k.run(SimTime::s(1));
  watch.detach();
  EXPECT_EQ(calls, 0);
}

// Events at one instant forever: simulated time stands still while events flow. With an
// on_stuck, the watch stops the run through the kernel's poll point (Interrupted with
// kStallStop, exit code 3) and, the run having unwound, never calls on_stuck.
TEST(RunGuards, StallWatchStopsAZeroTimeLoopThroughThePollPoints) {
  set_interrupt_signal_for_test(0);
  Kernel k;
  const OwnerId owner = k.register_owner("looper");
  std::function<void()> again = [&] { k.schedule(k.now(), 0, owner, "loop.same_instant", again); };
  k.schedule(SimTime::ms(2), 0, owner, "loop.same_instant", again);
  std::atomic<int> stalls{0}, stuck{0};
  int code = 0;
  {
    StallWatch watch(
        0.1, [&](const std::string&) { ++stalls; }, 5.0, [&] { ++stuck; });
    watch.attach(k);
    try {
      k.run(SimTime::s(1));
      ADD_FAILURE() << "run() returned from an endless instant";
    } catch (const Interrupted& e) {
      code = e.exit_code();
      EXPECT_NE(std::string(e.what()).find("stopped by the stall watch"), std::string::npos)
          << e.what();
    }
    watch.detach();
  }
  EXPECT_EQ(code, 3);
  EXPECT_EQ(stalls.load(), 1);
  EXPECT_EQ(stuck.load(), 0);
  EXPECT_EQ(k.now(), SimTime::ms(2));
  set_interrupt_signal_for_test(0);
}

// One event that never returns reaches no poll point: on_stuck comes a grace period after
// the stop request.
TEST(RunGuards, StallWatchCallsOnStuckAfterTheGracePeriod) {
  set_interrupt_signal_for_test(0);
  Kernel k;
  const OwnerId owner = k.register_owner("spinner");
  std::atomic<bool> release{false};
  std::atomic<int> stuck{0};
  const auto t0 = std::chrono::steady_clock::now();
  std::chrono::steady_clock::duration stuck_after{};
  StallWatch watch(
      0.1, [](const std::string&) {}, 0.3,
      [&] {
        stuck_after = std::chrono::steady_clock::now() - t0;
        ++stuck;
        release = true;
      });
  watch.attach(k);
  k.schedule(SimTime::ms(1), 0, owner, "spin.forever", [&] {
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  });
  try {
    k.run(SimTime::ms(2));  // the poll point after the release may or may not come
  } catch (const Interrupted&) {
  }
  watch.detach();
  EXPECT_EQ(stuck.load(), 1);
  EXPECT_EQ(interrupt_signal(), kStallStop);
  EXPECT_GE(stuck_after, std::chrono::milliseconds(400));  // timeout 0.1 + grace 0.3 s
  set_interrupt_signal_for_test(0);
}

// Steps of a long setup computation (work_step(): calibration, envelope tables) are
// progress: no stall while they come, one once they stop.
TEST(RunGuards, StallWatchTakesWorkStepsAsProgress) {
  set_interrupt_signal_for_test(0);
  std::atomic<int> calls{0};
  StallWatch watch(0.2, [&](const std::string&) { ++calls; });
  for (int i = 0; i < 12; ++i) {  // 0.6 s of setup in steps of 50 ms
    work_step();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(calls.load(), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_EQ(calls.load(), 1);
}

// A tiny elbow inertia with the largest damping gain: the fixed-step integrator diverges.
TEST(RunGuards, DivergingArmIsANumericalFailureOfTheArm) {
  const auto s =
      rectangle({"sim.max_time=1", "arm.dynamics.m22_link_kgm2=1e-4", "arm.dynamics.rotor2_kgm2=0",
                 "arm.dynamics.m12_const_kgm2=0", "arm.dynamics.m_cos_kgm2=0",
                 "arm.dynamics.m_sin_kgm2=0", "arm.servo.kd2_nms_rad=1e5"});
  const CosimResult r = run_cosimulation(s, {}, nullptr);
  ASSERT_EQ(r.status.reason, RunStatus::kError);
  EXPECT_EQ(r.status.error_kind, RunStatus::kNumericalError) << r.status.message;
  EXPECT_NE(r.status.message.find("arm at t="), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("not finite"), std::string::npos) << r.status.message;
}

}  // namespace
}  // namespace skinsim::scheduler
