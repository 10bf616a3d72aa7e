// Analytic chain bounds against brute force: a 3-stage chain of periodic tasks with register
// semantics simulated over every relative phase and cause time on a fine grid.
#include <gtest/gtest.h>

#include <algorithm>

#include "skinsim/scheduler/timing_analysis.h"
#include "skinsim/scheduler/timing_model.h"

namespace skinsim::scheduler::timing {
namespace {

struct Stage {
  std::int64_t period_ns, offset_ns, cost_ns;
};

// First read of a periodic task strictly after t (a read at the same instant as a write
// may miss it: the worst case of an unordered tie).
std::int64_t next_read_after(const Stage& s, std::int64_t t) {
  if (t < s.offset_ns) return s.offset_ns;
  const std::int64_t k = (t - s.offset_ns) / s.period_ns + 1;
  return s.offset_ns + k * s.period_ns;
}

// Reaction of the chain to a cause at t0: each stage reads the newest complete value.
std::int64_t simulate_reaction(const std::vector<Stage>& st, std::int64_t t0) {
  std::int64_t t = t0;
  for (const auto& s : st) t = next_read_after(s, t) + s.cost_ns;
  return t - t0;
}

// A scenario whose timing section is the chain (costs as table ops, one resource each).
scenario::Scenario chain_scenario(const std::vector<Stage>& st) {
  scenario::Scenario sc;
  const scenario::Resource res[3] = {scenario::Resource::kSenscon, scenario::Resource::kPlanner,
                                     scenario::Resource::kPuma};
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double c = static_cast<double>(st[i].cost_ns) * 1e-9;
    sc.hardware.costs.push_back({"op" + std::to_string(i), c, c});
    scenario::TaskParams t;
    t.name = "t" + std::to_string(i);
    t.resource = res[i];
    t.period = SimTime::ns(st[i].period_ns);
    t.offset = SimTime::ns(st[i].offset_ns);
    t.operations = {"op" + std::to_string(i)};
    sc.timing.tasks.push_back(t);
  }
  scenario::ChainParams ch{"c", {"cause", "t0", "t1", "t2"}};
  sc.timing.chains.push_back(ch);
  scenario::ConstraintParams k;
  k.name = "r";
  k.kind = scenario::ConstraintKind::kReaction;
  k.target = "c";
  k.bound = SimTime::s(1);
  sc.timing.constraints.push_back(k);
  return sc;
}

TEST(TimingBruteForce, ChainBoundIsTightOverAllPhases) {
  const std::int64_t us = 1000;
  const std::vector<std::vector<Stage>> cases = {
      {{5 * us, 0, 1 * us}, {7 * us, 0, 2 * us}, {3 * us, 0, 1 * us}},
      {{4 * us, 0, 3 * us}, {6 * us, 0, 1 * us}, {9 * us, 0, 4 * us}},
  };
  for (auto st : cases) {
    const scenario::Scenario sc = chain_scenario(st);
    const TimingModel m = build_timing_model(sc, sc.timing);
    const TimingAnalysis a = analyze_timing(sc, m);
    const std::int64_t bound = a.chain("c").reaction.worst.count_ns();
    const std::int64_t best_bound = a.chain("c").reaction.best.count_ns();
    const std::int64_t step = us / 4;
    std::int64_t worst = 0, best = std::numeric_limits<std::int64_t>::max();
    for (std::int64_t p1 = 0; p1 < st[1].period_ns; p1 += step)
      for (std::int64_t p2 = 0; p2 < st[2].period_ns; p2 += step) {
        st[1].offset_ns = p1;
        st[2].offset_ns = p2;
        for (std::int64_t t0 = 0; t0 < 2 * st[0].period_ns; t0 += step) {
          const std::int64_t r = simulate_reaction(st, t0 + 20 * us);
          worst = std::max(worst, r);
          best = std::min(best, r);
        }
      }
    EXPECT_GE(bound, worst);
    EXPECT_LE(bound - worst, 3 * 2);  // only the analysis' +-1 ns clock rounding per hop
    EXPECT_LE(best_bound, best);
    // The closed form of Davare et al.: sum of (period + cost) per stage.
    std::int64_t sum = 0;
    for (const auto& s : st) sum += s.period_ns + s.cost_ns;
    EXPECT_EQ(worst, sum);
  }
}

TEST(TimingBruteForce, DataAgeBoundIsTight) {
  const std::int64_t us = 1000;
  Stage w{5 * us, 0, 2 * us};
  Stage r{3 * us, 0, 0};
  scenario::Scenario sc = chain_scenario({w, r, {7 * us, 0, us}});
  sc.timing.tasks[0].writes = {"x"};
  const TimingModel m = build_timing_model(sc, sc.timing);
  const TimingAnalysis a = analyze_timing(sc, m);
  std::int64_t bound = -1;
  for (const auto& d : a.ages)
    if (d.item == "x") bound = d.age.worst.count_ns();
  ASSERT_GE(bound, 0);
  std::int64_t worst = 0;
  const std::int64_t step = us / 8;
  for (std::int64_t p = 0; p < r.period_ns; p += step) {
    r.offset_ns = p;
    for (int j = 10; j < 40; ++j) {
      const std::int64_t read = r.offset_ns + j * r.period_ns;
      // Newest write strictly before the read: writes at k*T + C.
      const std::int64_t k = (read - w.cost_ns - 1) / w.period_ns;
      worst = std::max(worst, read - k * w.period_ns);
    }
  }
  EXPECT_GE(bound, worst);
  EXPECT_LE(bound - worst, step + 2);
}

TEST(TimingBruteForce, DriftWidensPeriods) {
  const auto [lo, hi] = periodic_interval(SimTime::ms(36), 0.0, 100.0);
  EXPECT_EQ(lo.count_ns(), 36'000'000 - 3'600 - 1);
  EXPECT_EQ(hi.count_ns(), 36'000'000 + 3'600 + 1);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
