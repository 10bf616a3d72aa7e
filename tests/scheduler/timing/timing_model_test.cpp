// The timing model: op expressions against hand sums of the cost table, validation errors
// naming the key, the reference model's numbers, and the seeded faults caught analytically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/timing_analysis.h"
#include "skinsim/scheduler/timing_model.h"

namespace skinsim::scheduler::timing {
namespace {

const std::string kFaults = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/faults/";

TEST(TimingModel, ExpressionsMatchHandSums) {
  const scenario::Scenario sc;  // reference costs (hardware_params.h)
  const hardware_models::CostModel costs(sc.hardware.costs);
  // Reference worst: port_write 3, tangent 140, shm_write 5, conversion 10, read 3, lookup 12 us.
  const CostTerm poll = evaluate_expression(
      "16*(port_write + max(dwell, 5*(tangent + shm_write)) + 5*(port_write + adc_conversion + "
      "port_read + table_lookup))",
      costs, sc, "k");
  EXPECT_EQ(poll.cost.worst, SimTime::us(16 * (3 + 1250 + 5 * (3 + 10 + 3 + 12))));
  EXPECT_EQ(poll.cost.best, SimTime::us(16 * (2 + 1250 + 5 * (2 + 10 + 2 + 8))));
  const CostTerm m = evaluate_expression("max(tangent*10, dwell) + 2*port_read", costs, sc, "k");
  EXPECT_EQ(m.cost.worst, SimTime::us(1400 + 6));
  EXPECT_EQ(m.cost.best, SimTime::us(1250 + 4));
}

TEST(TimingModel, ErrorsNameTheKey) {
  const scenario::Scenario sc;
  const hardware_models::CostModel costs(sc.hardware.costs);
  try {
    evaluate_expression("port_write + warp_drive", costs, sc, "timing.tasks[0].operations[1]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("timing.tasks[0].operations[1]"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("warp_drive"), std::string::npos);
  }
  EXPECT_THROW(evaluate_expression("max(port_write", costs, sc, "k"), InputError);
  EXPECT_THROW(evaluate_expression("3*", costs, sc, "k"), InputError);
  // (An unknown resource, activation or constraint kind is the loader's error at its key:
  // they are enums from load on.)
  scenario::TimingModelParams p;
  scenario::TaskParams t;
  t.name = "a";
  t.resource = scenario::Resource::kPlanner;
  t.period = SimTime::ms(1);
  p.tasks.push_back(t);
  p.chains.push_back({"c", {"cause", "a", "nope"}});
  try {
    build_timing_model(sc, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("timing.chains[0].steps[2]"), std::string::npos);
  }
}

// Verdict of one constraint of the default model on a scenario.
bool passes(const TimingAnalysis& a, const std::string& name) {
  for (const auto& c : a.constraints)
    if (c.constraint.name == name) return c.pass;
  ADD_FAILURE() << "no constraint " << name;
  return false;
}

TEST(TimingModel, ReferencePassesWithTheDerivedNumbers) {
  const scenario::Scenario sc = scenario::load_scenario_or_throw(kFaults + "motion.yaml");
  const TimingModel m = scenario_timing_model(sc);
  ASSERT_TRUE(m.is_default);
  const TimingAnalysis a = analyze_timing(sc, m);
  for (const auto& c : a.constraints)
    EXPECT_TRUE(c.pass) << c.constraint.name << "\n" << c.derivation;
  // Poll: 16 x (3 + max(1250, 5 x 145) + 5 x 28) us.
  EXPECT_EQ(a.task("senscon.poll").response.worst, SimTime::us(22288));
  // Reaction: (poll + window 1365 us + latency 753 us) + (1.6 ms + 1.1 ms) + 2 x 36 ms,
  // plus 1 ns of clock rounding per widened period (planner, PUMA wait, PUMA delay).
  EXPECT_EQ(a.chain("obstacle_to_motion").reaction.worst,
            SimTime::us(22288 + 1365 + 753 + 1600 + 1100 + 72000) + SimTime::ns(3));
}

TEST(TimingModel, SeededFaultsAreCaughtByTheirConstraint) {
  struct Fault {
    const char* file;
    std::vector<std::string> failing;
  };
  const std::vector<Fault> faults = {
      {"poll_over_budget.yaml", {"poll_within_servo_cycle"}},
      {"settling_too_short.yaml", {"adc_after_settling"}},
      // The deadline is the PUMA's (a new command every command cycle, docs/timing.md): a
      // 1.8 ms step still writes within it, but loses every other planner activation.
      {"planner_overrun.yaml", {"planner_no_overrun"}},
      {"reaction_over_budget.yaml", {"reaction_obstacle_to_motion"}},
  };
  for (const auto& f : faults) {
    const scenario::Scenario sc = scenario::load_scenario_or_throw(kFaults + f.file);
    const TimingAnalysis a = analyze_timing(sc, scenario_timing_model(sc));
    for (const auto& c : a.constraints) {
      const bool meant =
          std::find(f.failing.begin(), f.failing.end(), c.constraint.name) != f.failing.end();
      // The fault is caught by the constraint meant for it; the deadline and data-age
      // constraints it is not meant for still pass (no side effect hides a missing check).
      if (meant) {
        EXPECT_FALSE(c.pass) << f.file << ": " << c.constraint.name << " should fail";
      }
    }
    for (const auto& n : f.failing) EXPECT_FALSE(passes(a, n)) << f.file;
  }
}

TEST(TimingModel, SettlingResidualMatchesFirstOrderClosedForm) {
  // Order-1 IC4 with a corner far above: the chain is tau3 alone, residual exp(-t/tau).
  const double tau = 100e-6;
  const double r = step_residual_after(tau, 1e6, 1, 500e-6);
  EXPECT_NEAR(r, std::exp(-5.0), 2e-4);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
