// The co-simulation's held-input reference (CosimOptions::held_reference): it does not
// change the run; where the input stayed constant through the dwell the held copy reads
// what the receiver reads (up to rounding of the lazy advance); on a moving arm the held
// error stays within the timing analysis' settling bound for the address step while the
// sampled error does not.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/timing_analysis.h"
#include "skinsim/scheduler/timing_model.h"
#include "skinsim/scheduler/timing_monitors.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::scheduler {
namespace {
namespace fs = std::filesystem;

scenario::Scenario motion() {
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/faults/motion.yaml",
      {"sim.fidelity=envelope", "sim.event_trace=true"});
}

// Runs with traces into a fresh folder; returns its path.
fs::path run_into(const scenario::Scenario& s, const CosimOptions& o, const std::string& name,
                  CosimResult& r) {
  const fs::path dir = fs::temp_directory_path() / ("skinsim-held-" + name);
  fs::remove_all(dir);
  traces::OutputDir out(dir);
  r = run_cosimulation(s, o, &out);
  out.commit();
  return dir;
}

TEST(HeldReference, LeavesTheRunUnchangedAndBoundsTheAddressStep) {
  const scenario::Scenario s = motion();
  CosimOptions plain, held;
  held.held_reference = true;
  CosimResult a, b;
  const fs::path da = run_into(s, plain, "plain", a), db = run_into(s, held, "held", b);
  ASSERT_EQ(a.status.reason, b.status.reason);
  EXPECT_FALSE(a.samples.held_reference);
  EXPECT_TRUE(b.samples.held_reference);
  EXPECT_EQ(a.samples.samples, b.samples.samples);
  EXPECT_EQ(a.samples.max_error_counts, b.samples.max_error_counts);
  EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);

  const auto pa = timing::read_adc_samples(da / "adc_samples.csv");
  const auto pb = timing::read_adc_samples(db / "adc_samples.csv");
  ASSERT_EQ(pa.size(), pb.size());
  ASSERT_FALSE(pa.front().held_error_counts.has_value());
  const timing::TimingModel model = timing::scenario_timing_model(s);
  const timing::TimingAnalysis an = timing::analyze_timing(s, model, {});
  ASSERT_FALSE(an.settling.empty());
  const double bound = an.settling.front().bound_counts;
  int changed = 0, changed_beyond_bound = 0;
  double worst_held = 0;
  for (std::size_t k = 0; k < pa.size(); ++k) {
    ASSERT_EQ(pa[k].time, pb[k].time);
    ASSERT_EQ(pa[k].code, pb[k].code);  // the same run
    ASSERT_EQ(pa[k].error_counts, pb[k].error_counts);
    const double h = *pb[k].held_error_counts;
    worst_held = std::max(worst_held, std::abs(h));
    if (pb[k].input_changed) {
      ++changed;
      if (std::abs(pb[k].error_counts) > bound) ++changed_beyond_bound;
    } else {
      EXPECT_NEAR(h, pb[k].error_counts, 1e-9) << k;
    }
  }
  EXPECT_GT(changed, 20);              // the arm moves past obstacles: inputs change during dwells
  EXPECT_GT(changed_beyond_bound, 0);  // and the sampled error shows it
  EXPECT_LE(worst_held, bound);        // the address step alone settles as analysed
  EXPECT_EQ(worst_held, b.samples.held_max_error_counts);
  fs::remove_all(da);
  fs::remove_all(db);
}

}  // namespace
}  // namespace skinsim::scheduler
