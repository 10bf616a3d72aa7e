// The run's guards: the cost estimate against a real run's counts, the output and event
// limits refusing before anything runs, the stall watch naming a stuck event, and a
// diverging arm ending as a numerical failure of the arm (not a crash in the geometry).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "skinsim/core/error.h"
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
// (within 4x), so the limits refuse what is really too big.
TEST(RunGuards, EstimateBoundsARealRun) {
  const auto s = rectangle({"sim.max_time=2"});
  const fs::path dir = fs::temp_directory_path() / "skinsim_guard_estimate";
  fs::remove_all(dir);
  traces::OutputDir out(dir);
  const CosimResult r = run_cosimulation(s, {}, &out);
  out.commit();
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const RunEstimate e = estimate_run(s, {}, true);
  EXPECT_DOUBLE_EQ(e.sim_seconds, 2.0);
  const double bytes = static_cast<double>(folder_bytes(dir));
  EXPECT_GE(e.output_bytes, bytes);
  EXPECT_LE(e.output_bytes, 4.0 * bytes);
  fs::remove_all(dir);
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
