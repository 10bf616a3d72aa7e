// The co-simulation's speed approximations (scenario keys sim.*) against the exact reference
// computation, on the rectangle experiment up to and through its first contour following
// (12 s, envelope fidelity):
//  - optics reuse (sim.optics_reuse_below_m = 0.15 mm, the default): in check mode the settled
//    value each ADC sample sees is compared with the settled value of the exact coupling at
//    that instant; samples more than 2 counts off stay under 0.2 % of all and within 3x
//    (+5) of the reference's (optics at every servo tick, which is also up to a servo
//    period stale), the mean within 0.02 counts, and the reuse does save evaluations;
//  - the RK4 arm (sim.arm_rk4_substeps = 2, the default) with both: the legs end the same way, the
//  minimum
//    clearance agrees within 0.5 mm and the path length within 0.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"

namespace skinsim::scheduler {
namespace {

// The rectangle experiment with `sets` after the test's own.
scenario::Scenario rectangle(double max_time_s, std::vector<std::string> sets = {}) {
  sets.insert(sets.begin(),
              {"sim.max_time=" + std::to_string(max_time_s), "sim.fidelity=envelope"});
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml", sets);
}

TEST(CosimApprox, OpticsReuseKeepsTheSampledSettledValues) {
  const auto exact = rectangle(12.0, {"sim.optics_reuse_below_m=0"});
  const auto reuse = rectangle(12.0);  // the default
  ASSERT_EQ(reuse.sim.optics_reuse_below_m, 1.5e-4);
  CosimOptions check;
  check.optics_check = true;
  const CosimResult a = run_cosimulation(exact, check, nullptr);
  const CosimResult b = run_cosimulation(reuse, check, nullptr);
  ASSERT_GT(a.samples.sensing_samples, 100);  // the run does sense the obstacle
  EXPECT_EQ(a.samples.optics_reuses, 0);
  EXPECT_GT(b.samples.optics_reuses, b.samples.optics_evaluations / 4);
  // Both runs' inputs are up to a servo interval old at a sample, the reused ones up to a
  // few; where the light jumps (a link sweeping over a pair at the elbow, an edge leaving
  // the beam) either can be far off at a single sample, so the worst value is printed, not
  // bounded; what reuse must keep is how rarely a sample is more than 2 counts off.
  std::printf(
      "optics check: exact %.4f mean / %.1f worst / %lld over 2 counts; reused %.4f "
      "/ %.1f / %lld (%lld samples)\n",
      a.samples.optics_mean_error_counts, a.samples.optics_max_error_counts,
      static_cast<long long>(a.samples.optics_samples_over_2_counts),
      b.samples.optics_mean_error_counts, b.samples.optics_max_error_counts,
      static_cast<long long>(b.samples.optics_samples_over_2_counts),
      static_cast<long long>(b.samples.samples));
  EXPECT_LE(b.samples.optics_samples_over_2_counts, 3 * a.samples.optics_samples_over_2_counts + 5);
  EXPECT_LT(b.samples.optics_samples_over_2_counts, b.samples.samples / 500);
  EXPECT_LT(b.samples.optics_mean_error_counts, 0.02) << a.samples.optics_mean_error_counts;
}

TEST(CosimApprox, ApproximatedRunMatchesTheReferenceRun) {
  const auto ref = rectangle(12.0, {"sim.arm_rk4_substeps=0", "sim.optics_reuse_below_m=0"});
  const auto fast = rectangle(12.0);
  ASSERT_EQ(fast.sim.arm_rk4_substeps, 2);
  const CosimResult a = run_cosimulation(ref, CosimOptions{}, nullptr);
  const CosimResult b = run_cosimulation(fast, CosimOptions{}, nullptr);
  ASSERT_EQ(a.legs.size(), b.legs.size());
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    EXPECT_EQ(a.legs[i].result, b.legs[i].result);
    EXPECT_EQ(a.legs[i].hits, b.legs[i].hits);
  }
  EXPECT_NEAR(a.min_clearance_m, b.min_clearance_m, 5e-4);
  EXPECT_NEAR(a.path_length_rad, b.path_length_rad, 5e-3 * a.path_length_rad);
}

}  // namespace
}  // namespace skinsim::scheduler
