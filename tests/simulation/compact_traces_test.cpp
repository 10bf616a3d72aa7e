// The compact run outputs (the default) against the full ones (--full-traces) of the same
// run: every trace reads back as the same records, the timing monitors measure the same
// from either, and two compact runs give the same bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "skinsim/simulation/simulation.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/event_trace.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/signal_trace.h"
#include "skinsim/traces/vcd.h"

#include "short_run.h"

namespace skinsim {
namespace {

namespace fs = std::filesystem;

using testing::kRectangle;
using testing::kShort;

fs::path temp_dir(const std::string& name) {
  return testing::run_dir("skinsim_compact_traces_test", name);
}

struct RunDir {
  fs::path dir;
  scheduler::timing::MonitorResult monitors;
};

RunDir run(const std::string& name, bool full) {
  SimulationOptions o;
  o.out = temp_dir(name);
  o.plots = false;
  o.viewer = false;
  o.cosim.full_traces = full;
  Simulation sim(kRectangle, kShort, o);
  sim.run();
  return {*o.out, sim.timing_monitors()};
}

void expect_same_measurement(const scheduler::timing::Measurement& a,
                             const scheduler::timing::Measurement& b) {
  EXPECT_EQ(a.quantity, b.quantity);
  EXPECT_EQ(a.count, b.count) << a.quantity;
  EXPECT_EQ(a.worst, b.worst) << a.quantity;
  EXPECT_EQ(a.best, b.best) << a.quantity;
  EXPECT_EQ(a.worst_at, b.worst_at) << a.quantity;
  EXPECT_EQ(a.evidence, b.evidence) << a.quantity;
  EXPECT_EQ(a.window_start, b.window_start) << a.quantity;
  EXPECT_EQ(a.window_end, b.window_end) << a.quantity;
}

TEST(CompactTraces, SameRecordsAndMonitorsAsTheFullTraces) {
  const RunDir full = run("full", true), compact = run("compact", false);
  for (const char* f : {"trace.events", "adc_samples.csv", "digital.vcd", "digital.fst"})
    EXPECT_FALSE(fs::exists(compact.dir / f)) << f;
  for (const char* f : {"trace.events.gz", "adc_samples.csv.gz", "digital.vcd.gz"}) {
    EXPECT_TRUE(fs::exists(compact.dir / f)) << f;
    EXPECT_FALSE(fs::exists(full.dir / f)) << f;
  }
  // The same records (the readers find the .gz under the plain name).
  const auto ef = traces::read_event_trace(full.dir / "trace.events");
  const auto ec = traces::read_event_trace(compact.dir / "trace.events");
  ASSERT_GT(ef.size(), 10000u);
  EXPECT_TRUE(ef == ec);
  EXPECT_EQ(
      traces::format_signal_trace(traces::read_signal_trace(full.dir / "adc_samples.csv")),
      traces::format_signal_trace(traces::read_signal_trace(compact.dir / "adc_samples.csv")));
  const auto vf = traces::read_vcd(full.dir / "digital.vcd");
  const auto vc = traces::read_vcd(compact.dir / "digital.vcd");
  ASSERT_EQ(vf.vars.size(), vc.vars.size());
  for (const auto& [name, var] : vf.vars) {
    ASSERT_TRUE(vc.vars.count(name)) << name;
    EXPECT_EQ(var.changes, vc.vars.at(name).changes) << name;
  }
  EXPECT_EQ(vf.end_time_ns, vc.end_time_ns);
  for (const char* f : {"signals.csv", "planner.csv"})
    EXPECT_EQ(traces::read_file(full.dir / f), traces::read_file(compact.dir / f)) << f;
  // The timing monitors: the same measurements, the same evidence lines.
  const auto &a = full.monitors, &b = compact.monitors;
  ASSERT_GT(a.poll_duration.count, 0);
  expect_same_measurement(a.planner_response, b.planner_response);
  expect_same_measurement(a.poll_duration, b.poll_duration);
  expect_same_measurement(a.data_age_oldest, b.data_age_oldest);
  expect_same_measurement(a.data_age_newest, b.data_age_newest);
  expect_same_measurement(a.reaction, b.reaction);
  expect_same_measurement(a.settling_error, b.settling_error);
  expect_same_measurement(a.tracking_error, b.tracking_error);
  expect_same_measurement(a.overruns, b.overruns);
  EXPECT_EQ(a.trace_end, b.trace_end);
  fs::remove_all(full.dir);
  fs::remove_all(compact.dir);
}

TEST(CompactTraces, TwoRunsGiveTheSameBytes) {
  const RunDir a = run("det_a", false), b = run("det_b", false);
  const auto files = traces::trace_files(a.dir);
  ASSERT_EQ(files, traces::trace_files(b.dir));
  ASSERT_EQ(files.size(), 5u);
  for (const auto& f : files)
    EXPECT_TRUE(traces::read_file(a.dir / f) == traces::read_file(b.dir / f)) << f;
  EXPECT_EQ(traces::trace_sha256(a.dir), traces::trace_sha256(b.dir));
  fs::remove_all(a.dir);
  fs::remove_all(b.dir);
}

}  // namespace
}  // namespace skinsim
