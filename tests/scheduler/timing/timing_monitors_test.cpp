// Monitors on synthetic event traces built here with known answers, and the judge that
// flags a measured value above its analytic bound.
#include <gtest/gtest.h>

#include "skinsim/core/error.h"
#include "skinsim/scheduler/timing_monitors.h"
#include "skinsim/scheduler/timing_verify.h"

namespace skinsim::scheduler::timing {
namespace {

using traces::EventRecord;

struct TraceBuilder {
  std::vector<EventRecord> ev;
  std::vector<AdcSampleRow> samples;
  void add(std::int64_t t_us, const std::string& owner, const std::string& name) {
    EventRecord e;
    e.time_ns = t_us * 1000;
    e.owner = owner;
    e.name = name;
    e.sequence = ev.size();
    ev.push_back(e);
  }
  // An address latch plus one sample of (module 0, pair) with the given codes.
  void sample(std::int64_t t_us, int pair, int code, int settled, double err) {
    add(t_us, "senscon", "select");
    add(t_us + 5, "senscon", "adc_start");
    samples.push_back({SimTime::us(t_us + 5), 0, pair, code, settled, err, code <= 100});
    add(t_us + 20, "senscon", "adc_read");
  }
};

// Two pairs polled alternately every 10 us (poll = 2 groups of one sample, 20 us); pair 1
// starts sensing at its sample of t = 45 us.
TraceBuilder synthetic() {
  TraceBuilder b;
  // Time-ordered by hand: the sample's record is committed 8 us after the next latch.
  b.sample(0, 0, 200, 200, 0.5);        // s0 @5
  b.sample(10, 1, 200, 200, 0.2);       // s1 @15
  b.add(18, "senscon", "shm_commit");   // s0
  b.sample(20, 0, 200, 200, 0.1);       // s2 @25
  b.add(28, "senscon", "shm_commit");   // s1
  b.add(30, "planner", "step");         // sees s0 (5), s1 (15)
  b.sample(30, 1, 200, 80, 0.3);        // s3 @35: settled senses, the sample does not
  b.add(38, "senscon", "shm_commit");   // s2
  b.sample(40, 0, 200, 200, 0.0);       // s4 @45
  b.add(44, "planner", "write_bytes");  // response 14
  b.add(46, "planner", "step");         // accepted: sees s1 (15), s2 (25) -> oldest age 31
  b.add(47, "planner", "step");         // overrun (busy)
  b.add(47, "planner", "overrun");
  b.add(48, "senscon", "shm_commit");   // s3
  b.sample(50, 1, 90, 80, 3.0);         // s5 @55: onset of pair 1 (previous s3 clear)
  b.add(52, "planner", "write_bytes");  // response 6
  b.add(58, "senscon", "shm_commit");   // s4
  b.add(60, "puma", "command_tick");
  b.add(60, "servo", "inner_tick");
  b.add(61, "planner", "step");
  b.sample(62, 0, 200, 200, 0.0);      // s6 @67
  b.add(68, "senscon", "shm_commit");  // s5 -> next accepted step after it
  b.add(70, "planner", "write_bytes");
  b.add(71, "planner", "step");         // the step that reads s5
  b.add(75, "planner", "write_bytes");  // its bytes
  b.add(80, "puma", "command_tick");    // latch
  b.add(80, "servo", "inner_tick");
  b.add(100, "puma", "command_tick");  // the cycle they drive
  b.add(100, "servo", "inner_tick");   // joint motion
  return b;
}

TEST(TimingMonitors, MeasureTheSyntheticTrace) {
  const TraceBuilder b = synthetic();
  const MonitorResult r = monitor_trace(b.ev, b.samples, MonitorConfig{2, 16});
  EXPECT_EQ(r.planner_response.count, 4);
  EXPECT_EQ(r.planner_response.worst, 14000);  // 30 -> 44
  EXPECT_EQ(r.planner_response.best, 4000);    // 71 -> 75
  EXPECT_EQ(r.overruns.count, 1);
  // Poll: latch of group 0 every 20 us, except 40 -> 62.
  EXPECT_EQ(r.poll_duration.worst, 22000);
  EXPECT_EQ(r.poll_duration.best, 20000);
  // Data age at the step of 46 us: records s1 (15) and s2 (25): oldest 31 us, newest 21 us.
  // Step 30 sees s0 (5), s1 (15): oldest 25. Step 61: s3 (35), s4 (45): 26. Step 71: s4 (45),
  // s5 (55): 26.
  EXPECT_EQ(r.data_age_oldest.worst, 31000);
  EXPECT_EQ(r.data_age_newest.best, 15000);  // step 30: 30 - 15
  // Reaction: from s3 (35 us, pair 1's previous sample, even though its settled code
  // already sensed) to the servo tick at 100 us.
  EXPECT_EQ(r.reaction.count, 1);
  EXPECT_EQ(r.reaction.worst, 65000);
  EXPECT_EQ(r.settling_error.worst, 3.0);
  EXPECT_EQ(r.settling_error.worst_at, SimTime::us(55));
  EXPECT_FALSE(r.reaction.evidence.empty());
}

// With held-input references, settling is measured on them and the sampled error is
// reported as tracking; without them both are the sampled error.
TEST(TimingMonitors, SettlingUsesTheHeldReferenceWhenPresent) {
  TraceBuilder b = synthetic();
  const MonitorResult plain = monitor_trace(b.ev, b.samples, MonitorConfig{2, 16});
  EXPECT_FALSE(plain.settling_on_held_reference);
  EXPECT_EQ(plain.settling_error.worst, 3.0);
  EXPECT_EQ(plain.tracking_error.worst, 3.0);
  for (std::size_t k = 0; k < b.samples.size(); ++k) b.samples[k].held_error_counts = 0.01 * k;
  b.samples[5].input_changed = true;  // the 3-count sample: the optics changed in its dwell
  const MonitorResult held = monitor_trace(b.ev, b.samples, MonitorConfig{2, 16});
  EXPECT_TRUE(held.settling_on_held_reference);
  EXPECT_DOUBLE_EQ(held.settling_error.worst, 0.06);  // sample 6's held error
  EXPECT_EQ(held.settling_error.worst_at, SimTime::us(67));
  EXPECT_EQ(held.tracking_error.worst, 3.0);
  EXPECT_EQ(held.tracking_error.worst_at, SimTime::us(55));
}

TEST(TimingMonitors, SamplesMustMatchTheEvents) {
  TraceBuilder b = synthetic();
  b.samples[2].time = SimTime::us(26);
  EXPECT_THROW(monitor_trace(b.ev, b.samples, MonitorConfig{2, 16}), InputError);
}

TEST(TimingJudge, MeasuredAboveBoundIsAnAnalysisError) {
  scenario::Scenario sc;
  scenario::TaskParams t;
  t.name = "planner.step";
  t.resource = scenario::Resource::kPlanner;
  t.period = SimTime::us(1600);
  t.operations = {"planner_step"};  // worst 1100 us
  t.end_event = "planner.write_bytes";
  sc.timing.tasks.push_back(t);
  scenario::ConstraintParams c;
  c.name = "d";
  c.kind = scenario::ConstraintKind::kDeadline;
  c.target = "planner.step";
  c.bound = SimTime::us(1600);
  sc.timing.constraints.push_back(c);
  const TimingModel m = build_timing_model(sc, sc.timing);
  const TimingAnalysis a = analyze_timing(sc, m);
  RunOutcome run;
  run.ok = true;
  run.measured.planner_response.count = 1;
  run.measured.planner_response.worst = 1200e3;  // above the 1100 us bound, below 1600 us
  auto v = judge(m, a, {run});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(v[0].pass);
  EXPECT_TRUE(v[0].analysis_error);
  run.measured.planner_response.worst = 1700e3;
  v = judge(m, a, {run});
  EXPECT_FALSE(v[0].pass);
  run.measured.planner_response.worst = 1000e3;
  v = judge(m, a, {run});
  EXPECT_TRUE(v[0].pass);
  EXPECT_FALSE(v[0].analysis_error);
  EXPECT_DOUBLE_EQ(v[0].slack, 500e3);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
