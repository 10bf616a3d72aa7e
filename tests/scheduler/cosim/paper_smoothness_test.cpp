// Fig. 16b: on the same return leg (70 deg, 70 deg) -> (0, 0) around the rectangle, the
// contour following with Kp = 25 deg/V is clearly less smooth than with Kp = 10 (the
// paper's gain). Measure (docs/experiments.md): the mean absolute turn of the commanded
// C-space direction per 36 ms command cycle while following, LegResult::follow_turn_deg_mean.
// Both runs reach their targets; Kp = 25 must turn at least 1.3 times as much per cycle.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"

namespace skinsim::scheduler {
namespace {

CosimResult run_paper(const std::string& name) {
  const scenario::Scenario s = scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml",
      {"sim.fidelity=envelope"});
  return run_cosimulation(s, CosimOptions{}, nullptr);
}

TEST(PaperSmoothness, HigherGainFollowsTheContourLessSmoothly) {
  const CosimResult kp10 = run_paper("rectangle");
  const CosimResult kp25 = run_paper("rectangle-kp25");
  ASSERT_EQ(kp10.legs.size(), 2u);
  ASSERT_EQ(kp25.legs.size(), 1u);
  const LegResult& back10 = kp10.legs[1];  // the return leg, from (70, 70) to (0, 0)
  const LegResult& back25 = kp25.legs[0];
  EXPECT_EQ(back10.result, scenario::LegOutcome::kReached);
  EXPECT_EQ(back25.result, scenario::LegOutcome::kReached);
  EXPECT_EQ(back10.kp_deg_per_v, 10.0);
  EXPECT_EQ(back25.kp_deg_per_v, 25.0);
  ASSERT_GT(back10.follow_cycles, 100);  // both legs do follow the contour for a while
  ASSERT_GT(back25.follow_cycles, 100);
  std::printf("mean turn per cycle: Kp = 10 %.3f deg (%d cycles), Kp = 25 %.3f deg (%d)\n",
              back10.follow_turn_deg_mean, back10.follow_cycles, back25.follow_turn_deg_mean,
              back25.follow_cycles);
  EXPECT_GT(back25.follow_turn_deg_mean, 1.3 * back10.follow_turn_deg_mean);
}

}  // namespace
}  // namespace skinsim::scheduler
