// Timing verification on the co-simulation (slow: each run is a full co-simulation).
// The reference scenario passes every constraint; a seeded fault fails its constraint in
// the analysis and the simulation agrees; no measured value exceeds its analytic bound.
#include <gtest/gtest.h>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/timing_verify.h"

namespace skinsim::scheduler::timing {
namespace {

const std::string kDir = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/";

VerifyOptions quick(int runs) {
  VerifyOptions o;
  o.runs = runs;
  o.sim_time = SimTime::ms(500);
  o.threads = 2;
  return o;
}

TEST(TimingCosim, ReferencePassesWithSlack) {
  const auto sc = scenario::load_scenario_or_throw(kDir + "reference.yaml");
  const Verification v = verify_timing(sc, quick(2));
  EXPECT_EQ(v.failed_runs, 0);
  for (const auto& c : v.verdicts) {
    EXPECT_TRUE(c.pass) << c.analysis.constraint.name;
    EXPECT_FALSE(c.analysis_error) << c.analysis.constraint.name;
    EXPECT_GT(c.slack, 0) << c.analysis.constraint.name;
  }
  EXPECT_TRUE(v.pass);
}

TEST(TimingCosim, MotionMeasuredWithinBounds) {
  const auto sc = scenario::load_scenario_or_throw(kDir + "faults/motion.yaml");
  VerifyOptions o = quick(2);
  o.sim_time = SimTime::s(2);
  const Verification v = verify_timing(sc, o);
  EXPECT_EQ(v.failed_runs, 0);
  EXPECT_FALSE(v.any_analysis_error);
  for (const auto& c : v.verdicts) {
    if (c.analysis.constraint.kind == ConstraintKind::kReaction) {
      EXPECT_GT(c.occurrences, 0);
    }
    if (c.analysis.constraint.kind == ConstraintKind::kSettling) {
      // Measured on the held-input references: the address step alone settles in time
      // (the sampled values, moving past obstacle edges, do not: docs/timing.md).
      EXPECT_TRUE(c.pass) << c.observed;
      EXPECT_LE(c.observed, c.analysis.analytic);
    }
  }
  EXPECT_TRUE(v.pass);
}

TEST(TimingCosim, PollOverBudgetIsObserved) {
  const auto sc = scenario::load_scenario_or_throw(kDir + "faults/poll_over_budget.yaml");
  const Verification v = verify_timing(sc, quick(1));
  EXPECT_FALSE(v.pass);
  for (const auto& c : v.verdicts)
    if (c.analysis.constraint.name == "poll_within_servo_cycle") {
      EXPECT_FALSE(c.pass);
      EXPECT_GT(c.observed, 36e6);  // the simulation sees the poll exceed 36 ms
      EXPECT_FALSE(c.analysis_error);
    }
}

// The Gantt chart centres on the first failing constraint's worst occurrence, in its run,
// not on the reaction chain (issue 19 part 4).
TEST(TimingCosim, GanttWindowIsOnTheFailingConstraint) {
  // A moving arm (reactions measured, the old focus) whose polls overrun the servo cycle.
  const auto sc = scenario::load_scenario_or_throw(kDir + "faults/motion.yaml",
                                                   {"controller.senscon.dwell_s=0.0025"});
  VerifyOptions o = quick(2);
  o.sim_time = SimTime::s(2);
  const Verification v = verify_timing(sc, o);
  const ConstraintVerdict* failing = nullptr;
  for (const auto& c : v.verdicts)
    if (!failing && !c.pass && c.monitored && c.worst_run >= 0 && c.occurrences > 0) failing = &c;
  ASSERT_NE(failing, nullptr);
  EXPECT_EQ(v.focus_run, failing->worst_run) << failing->analysis.constraint.name;
  EXPECT_LE(v.focus_from, failing->worst_at);
  EXPECT_GE(v.focus_to, failing->worst_at);
  EXPECT_FALSE(v.focus_events.empty());
  EXPECT_NE(failing->analysis.constraint.kind, ConstraintKind::kReaction)
      << failing->analysis.constraint.name;
  EXPECT_EQ(v.focus_what.find("reaction"), std::string::npos) << v.focus_what;
}

}  // namespace
}  // namespace skinsim::scheduler::timing
