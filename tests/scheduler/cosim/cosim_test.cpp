// The co-simulation in one process: the same scenario twice gives bit-identical traces,
// the run's outcome is consistent with its trace, and bad wiring input is an InputError.
#include "skinsim/scheduler/cosim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/scenario/load.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::scheduler {
namespace {

namespace fs = std::filesystem;

scenario::Scenario rectangle(double max_time_s) {
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml",
      {"sim.max_time=" + std::to_string(max_time_s)});
}

// Runs into a fresh folder and returns the hash of its traces.
std::string run_hash(const scenario::Scenario& s, const fs::path& dir, CosimResult* out = nullptr) {
  fs::remove_all(dir);
  traces::OutputDir o(dir);
  const CosimResult r = run_cosimulation(s, {}, &o);
  o.commit();
  if (out) *out = r;
  return traces::trace_sha256(dir);
}

TEST(Cosim, SameScenarioTwiceInOneProcessIsBitIdentical) {
  const auto s = rectangle(2.0);
  const fs::path base = fs::temp_directory_path() / "skinsim_cosim_test";
  CosimResult a, b;
  const std::string ha = run_hash(s, base / "a", &a), hb = run_hash(s, base / "b", &b);
  EXPECT_EQ(ha, hb);
  EXPECT_EQ(a.planner_steps, b.planner_steps);
  EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
  fs::remove_all(base);
}

TEST(Cosim, CountsMatchTheClocksAndTheTrace) {
  const auto s = rectangle(1.0);
  const fs::path dir = fs::temp_directory_path() / "skinsim_cosim_counts";
  CosimResult r;
  run_hash(s, dir, &r);
  ASSERT_EQ(r.status.reason, RunStatus::kStopTime) << r.status.message;
  // Planner every 1.6 ms from phase 0 over [0, 1 s], events at the stop time included:
  // activations 0, 1.6 ms, ..., 1000 ms = 1000 / 1.6 + 1.
  EXPECT_EQ(r.planner_steps + r.planner_overruns, 626);
  // One ADC sample row per sample; one signal row every 36 ms from 0.
  const auto samples = traces::read_signal_trace(dir / "adc_samples.csv");
  EXPECT_EQ(static_cast<std::int64_t>(samples.rows()), r.samples.samples);
  const auto signals = traces::read_signal_trace(dir / "signals.csv");
  EXPECT_EQ(signals.rows(), 28u);  // 0, 36, ..., 972 ms
  // A poll of 80 pairs at a 1.25 ms dwell lasts at least 16 dwells.
  EXPECT_GE(r.max_poll_time, SimTime::ms(20));
  fs::remove_all(dir);
}

// A free leg: the planner's path (to T's tolerance disc) is no shorter than the straight
// line to that disc and no longer than a servo's bow off it; the leg's whole path adds
// the arm's stop beyond the disc, after the planner has seen T.
TEST(Cosim, PathToTargetEndsAtTheTargetDisc) {
  const auto s = scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/reference.yaml",
      {"host.start_theta1_deg=100", "host.start_theta2_deg=35",
       "host.targets=[{theta1_deg: 102, theta2_deg: 8}]"});
  const CosimResult r = run_cosimulation(s, {}, nullptr);
  ASSERT_EQ(r.legs.size(), 1u);
  const LegResult& leg = r.legs[0];
  ASSERT_EQ(leg.result, scenario::LegOutcome::kReached);
  EXPECT_TRUE(leg.target_entered);
  const double d = units::deg_to_rad(std::hypot(2.0, 27.0));
  const double tol = units::deg_to_rad(s.controller.planner.target_tolerance_deg);
  EXPECT_GE(leg.path_to_target_rad, d - tol);
  EXPECT_LE(leg.path_to_target_rad, d * 1.001);
  EXPECT_GT(leg.path_length_rad, leg.path_to_target_rad);
}

TEST(Cosim, ModuleCountMismatchIsBadInput) {
  auto s = rectangle(0.1);
  s.hardware.modules.pop_back();
  EXPECT_THROW(run_cosimulation(s, {}, nullptr), InputError);
}

}  // namespace
}  // namespace skinsim::scheduler
