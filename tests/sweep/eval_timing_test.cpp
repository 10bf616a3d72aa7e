// Study kind "timing" (sweep/src/eval_timing.cpp): each case is verified like
// `skinsim timing` with one run; a seeded fault in one case (the dwell of
// scenarios/faults/poll_over_budget.yaml) fails its constraint, the reference passes, and
// nothing observed exceeds its analytic bound.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "skinsim/scenario/load.h"
#include "skinsim/sweep/case_evaluator.h"

namespace skinsim::sweep {
namespace {

const std::string kMotion = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/faults/motion.yaml";

CaseInput make_case(std::size_t index, const std::string& dwell) {
  CaseInput in;
  in.index = index;
  in.seed = 7;
  in.sets = {{"controller.senscon.dwell_s", dwell}, {"sim.max_time", "0.15 s"}};
  in.scenario = scenario::load_scenario_or_throw(
      kMotion, {"controller.senscon.dwell_s=" + dwell, "sim.max_time=0.15 s"});
  in.scenario.sim.fidelity = hardware_models::Fidelity::kEnvelope;
  return in;
}

TEST(EvalTiming, FaultFailsItsConstraintAndBoundsHold) {
  const CaseEvaluator eval = evaluator_for("timing");
  const CaseMetrics ok = eval(make_case(0, "0.00125"));
  const CaseMetrics slow = eval(make_case(1, "0.0025"));
  std::map<std::string, double> a(ok.values.begin(), ok.values.end());
  std::map<std::string, double> b(slow.values.begin(), slow.values.end());
  std::map<std::string, std::string> la(ok.labels.begin(), ok.labels.end());
  std::map<std::string, std::string> lb(slow.labels.begin(), slow.labels.end());
  const std::string poll = "poll_within_servo_cycle";
  ASSERT_TRUE(a.count(poll + ".observed_s")) << "constraint missing";
  EXPECT_EQ(la.at(poll + ".verdict"), "pass");
  EXPECT_EQ(lb.at(poll + ".verdict"), "fail");
  // 80 pairs: 16 addresses x 2.5 ms dwell alone exceed the 36 ms servo cycle.
  EXPECT_GT(b.at(poll + ".analytic_s"), 0.036);
  EXPECT_DOUBLE_EQ(b.at(poll + ".limit_s"), 0.036);
  EXPECT_EQ(lb.at("verdict"), "fail");
  // The analysis is an upper bound of what the simulation measures, for every deadline,
  // data-age, reaction and settling constraint (settling on the held-input references, its
  // bound with the model's ripple: docs/timing.md). Not for planner_no_overrun (observed in
  // events, bounded in time).
  int compared = 0;
  for (const auto* m : {&ok, &slow})
    for (const auto& [name, value] : m->values) {
      const auto dot = name.find(".observed");
      if (dot == std::string::npos) continue;
      const std::string base = name.substr(0, dot);
      if (base == "planner_no_overrun") continue;
      const std::string unit = name.substr(dot + 9);
      std::map<std::string, double> all(m->values.begin(), m->values.end());
      EXPECT_LE(value, all.at(base + ".analytic" + unit) * (1 + 1e-12)) << name;
      ++compared;
    }
  EXPECT_GE(compared, 8);  // planner step, poll, data age and settling in both cases
}

}  // namespace
}  // namespace skinsim::sweep
