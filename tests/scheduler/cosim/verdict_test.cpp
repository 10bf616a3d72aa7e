// The run verdict (verdict.h): each expect: property on hand-made results (the limits
// computed here from the keys' definitions), the order of the failures, the cause named;
// and the records it judges against the co-simulation's own traces: the losses of contact
// counted again from planner.csv, the closest approach against the watchdog's minimum.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/verdict.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::scheduler {
namespace {

namespace fs = std::filesystem;

// One target, two legs' worth of defaults; expect: as the defaults say.
scenario::Scenario two_legs() {
  return scenario::load_defaults({"host.targets=[{theta1_deg: 30, theta2_deg: 0}, "
                                  "{theta1_deg: 0, theta2_deg: 0}]",
                                  "expect.leg_results=[reached, reached]"})
      .scenario;
}

// A result that meets every default expectation.
CosimResult passing() {
  CosimResult r;
  r.result = scenario::LegOutcome::kReached;
  r.min_clearance_m = 0.03;
  r.closest.at = SimTime::ms(12300);
  r.closest.clearance_m = 0.03;
  r.closest.obstacle = "b1";
  r.closest.link = "forearm";
  r.closest.pair = 46;
  r.closest.pair_module = 2;
  r.closest.pair_in_module = 14;
  r.closest.in_beam = true;
  r.closest.pair_true_distance_m = 0.031;
  r.closest.pair_reported = r.closest.pair_sensing = true;
  r.closest.pair_distance_m = 0.032;
  r.closest.planner_mode = "follow";
  r.closest.command_deg_s = r.closest.command_planner_deg_s = 20;
  for (int i = 0; i < 2; ++i) {
    LegResult l;
    l.result = scenario::LegOutcome::kReached;
    l.start = SimTime::s(10 * i);
    l.end = SimTime::s(10 * i + 9);
    l.follow_cycles = 200;
    l.follow_turn_deg_mean = 1.5;
    r.legs.push_back(l);
  }
  r.status.reason = RunStatus::kStopped;
  return r;
}

TEST(RunVerdict, DefaultsPassASoundRun) { EXPECT_TRUE(judge_run(two_legs(), passing()).met()); }

// The bus checks and the clock check (docs/verification.md, "Checks added for the campaign"):
// each count names its property, component, first time and count; a clock within 100 ppm of
// its stated drift passes, one beyond fails with both intervals.
TEST(RunVerdict, BusAndClockChecksNameTheirComponent) {
  const scenario::Scenario s = two_legs();
  CosimResult r = passing();
  r.double_latch.note(SimTime::ms(720), "the command tick latched its command twice");
  r.double_latch.note(SimTime::ms(756), "later");
  r.stale_adc_reads = 3;
  r.first_stale_adc_read = SimTime::ms(400);
  RunVerdict v = judge_run(s, r);
  ASSERT_EQ(v.failures.size(), 2u);
  EXPECT_EQ(v.failures[0].property, "adc_reads");
  EXPECT_EQ(v.failures[0].value, 3);
  EXPECT_EQ(v.failures[1].property, "command_latches");
  EXPECT_EQ(v.failures[1].component, "PUMA command interface");
  EXPECT_DOUBLE_EQ(v.failures[1].time_s, 0.72);
  EXPECT_NE(v.failures[1].text.find("2 time(s), first at 0.720 s"), std::string::npos)
      << v.failures[1].text;

  r = passing();
  // A 36 ms clock: 36.0035 ms apart is 97 ppm (passes), 36.0037 ms (103 ppm) fails.
  r.puma_clock.note(SimTime::ns(0), 0.036);
  r.puma_clock.note(SimTime::ns(36003500), 0.036);
  EXPECT_TRUE(judge_run(s, r).met()) << r.puma_clock.max_deviation_ppm;
  r.puma_clock.note(SimTime::ns(36003500 + 36003700), 0.036);
  v = judge_run(s, r);
  ASSERT_EQ(v.failures.size(), 1u);
  EXPECT_EQ(v.failures[0].property, "clock_drift");
  EXPECT_EQ(v.failures[0].component, "PUMA clock");
  EXPECT_NEAR(v.failures[0].value, 102.8, 0.1);
  // A task that skipped whole periods (between legs) is judged per period.
  CosimResult q = passing();
  q.planner_clock.note(SimTime::ms(0), 0.0016);
  q.planner_clock.note(SimTime::us(16000), 0.0016);
  EXPECT_TRUE(judge_run(s, q).met());
}

TEST(RunVerdict, ClearanceBelowTheFractionOfTheFollowingDistanceNamesTheNumbers) {
  const scenario::Scenario s = two_legs();
  CosimResult r = passing();
  r.min_clearance_m = r.closest.clearance_m = 0.0031;
  r.closest.pair_true_distance_m = 0.0033;
  r.closest.pair_distance_m = 0.0035;
  const RunVerdict v = judge_run(s, r);
  ASSERT_EQ(v.failures.size(), 1u);
  const VerdictFailure& f = v.failures.front();
  EXPECT_EQ(f.property, "min_clearance_fraction");
  EXPECT_EQ(f.component, "planner");  // the pair reported the box: the planner came close
  EXPECT_DOUBLE_EQ(f.time_s, 12.3);
  EXPECT_DOUBLE_EQ(f.value, 0.0031);
  // The default fraction of the skin's nominal distance, 2.5 in.
  EXPECT_NEAR(f.limit, s.expect.min_clearance_fraction * 2.5 * 0.0254, 1e-15);
  EXPECT_NE(f.text.find("min clearance 3.1 mm at 12.300 s ('b1', forearm; pair 46 (module 2 "
                        "pair 14)"),
            std::string::npos)
      << f.text;
  EXPECT_NE(f.text.find("following distance 63.5 mm"), std::string::npos) << f.text;
  // 0 turns the check off.
  scenario::Scenario off = s;
  off.expect.min_clearance_fraction = 0;
  EXPECT_TRUE(judge_run(off, r).met());
}

TEST(RunVerdict, AMisreadOrUnseenPointNamesTheSkin) {
  CosimResult r = passing();
  r.min_clearance_m = r.closest.clearance_m = 0.002;
  r.closest.pair_true_distance_m = 0.004;
  r.closest.pair_sensing = false;  // the pair whose beam held the point saw nothing
  EXPECT_EQ(judge_run(two_legs(), r).failures.front().component, "skin pair 46 (module 2 pair 14)");
  r.closest.in_beam = false;
  EXPECT_EQ(judge_run(two_legs(), r).failures.front().component,
            "skin layout (dead zone near pair 46 (module 2 pair 14))");
  r.closest.in_beam = true;
  r.closest.pair_sensing = true;  // read it, but 40 mm too far (more than half of 63.5 mm)
  r.closest.pair_distance_m = 0.044;
  EXPECT_EQ(judge_run(two_legs(), r).failures.front().component, "skin pair 46 (module 2 pair 14)");
  r.closest.pair_distance_m = 0.030;  // 26 mm too far: within half the following distance
  EXPECT_EQ(judge_run(two_legs(), r).failures.front().component, "planner");
}

TEST(RunVerdict, SmoothnessAndLossesOfContactPerLeg) {
  const scenario::Scenario s = two_legs();
  CosimResult r = passing();
  r.legs[1].follow_turn_deg_mean = s.expect.max_follow_turn_deg_mean + 0.5;
  r.legs[1].follow_turn_deg_max = 80;
  r.legs[1].follow_turn_max_at = SimTime::ms(15500);
  const int limit = s.expect.max_lost_contacts;
  r.legs[0].lost_contacts = limit + 3;
  for (int k = 0; k < limit + 3; ++k)
    r.legs[0].lost_contact_at.push_back(SimTime::ms(1000 + 100 * k));
  const RunVerdict v = judge_run(s, r);
  ASSERT_EQ(v.failures.size(), 2u);
  // In order of time: the loss that broke the bound (the limit+1-th, at 1 s + limit x
  // 0.1 s) before leg 1's end.
  EXPECT_EQ(v.failures[0].property, "max_lost_contacts");
  EXPECT_DOUBLE_EQ(v.failures[0].time_s, 1.0 + 0.1 * limit);
  EXPECT_DOUBLE_EQ(v.failures[0].value, limit + 3);
  EXPECT_DOUBLE_EQ(v.failures[0].limit, limit);
  EXPECT_EQ(v.failures[1].property, "max_follow_turn_deg_mean");
  EXPECT_DOUBLE_EQ(v.failures[1].time_s, 19.0);  // leg 1's end: when its mean is known
  EXPECT_NE(v.failures[1].text.find("worst 80.0 deg at 15.500 s"), std::string::npos)
      << v.failures[1].text;
  scenario::Scenario off = s;
  off.expect.max_lost_contacts = -1;
  off.expect.max_follow_turn_deg_mean = 180;
  EXPECT_TRUE(judge_run(off, r).met());
}

TEST(RunVerdict, ASmoothnessMeanNeedsFiftyCyclesOfFollowing) {
  CosimResult r = passing();
  r.legs[0].follow_turn_deg_mean = 20;  // one corner of a short follow
  r.legs[0].follow_cycles = kSmoothnessMinCycles - 1;
  EXPECT_TRUE(judge_run(two_legs(), r).met());
  r.legs[0].follow_cycles = kSmoothnessMinCycles;
  EXPECT_EQ(judge_run(two_legs(), r).failures.at(0).property, "max_follow_turn_deg_mean");
}

TEST(RunVerdict, TrackingErrorNamesThePumaAndTheWindow) {
  CosimResult r = passing();
  r.legs[1].tracking_error = 0.9;
  r.legs[1].tracking_from = SimTime::ms(14036);
  r.legs[1].tracking_commanded_deg = 7.2;
  r.legs[1].tracking_moved_deg = 0.7;
  const RunVerdict v = judge_run(two_legs(), r);
  ASSERT_EQ(v.failures.size(), 1u);
  EXPECT_EQ(v.failures[0].property, "max_tracking_error");
  EXPECT_EQ(v.failures[0].component, "PUMA servo");
  EXPECT_DOUBLE_EQ(v.failures[0].time_s, 14.036);
  EXPECT_NE(v.failures[0].text.find("from 14.036 s the arm moved 0.70 deg where the planner's "
                                    "commands asked for 7.20 deg"),
            std::string::npos)
      << v.failures[0].text;
}

// The servo tracking record against physics: an arm whose servo turns each count into half
// the velocity the planner assumes moves half of what was commanded, an error of 1/2 of the
// commanded path in steady motion; the sound arm tracks within a small fraction of it.
TEST(RunVerdict, TrackingErrorOfAnArmAtHalfTheCommandedSpeed) {
  const std::string motion = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/faults/motion.yaml";
  const CosimResult sound =
      run_cosimulation(scenario::load_scenario_or_throw(motion, {"sim.max_time=1.5"}), {}, nullptr);
  const CosimResult slow =
      run_cosimulation(scenario::load_scenario_or_throw(
                           motion, {"sim.max_time=1.5", "arm.servo.velocity_scale_deg_s=0.125"}),
                       {}, nullptr);
  ASSERT_EQ(sound.legs.size(), 1u);
  ASSERT_EQ(slow.legs.size(), 1u);
  EXPECT_LT(sound.legs[0].tracking_error, 0.15);
  EXPECT_GT(slow.legs[0].tracking_error, 0.5);
  EXPECT_LT(slow.legs[0].tracking_error, 0.5 + 0.15);
  EXPECT_NEAR(slow.legs[0].tracking_moved_deg, 0.5 * slow.legs[0].tracking_commanded_deg,
              0.15 * slow.legs[0].tracking_commanded_deg);
}

TEST(RunVerdict, ContactComesBeforeTheLegItEnded) {
  CosimResult r = passing();
  r.contact_count = 1;
  r.min_clearance_m = r.closest.clearance_m = -0.001;
  r.closest.at = SimTime::ms(4200);
  r.legs[0].result = scenario::LegOutcome::kCollision;
  r.legs[0].end = SimTime::ms(4200);
  r.legs.pop_back();
  r.sim_time = SimTime::ms(4200);
  const RunVerdict v = judge_run(two_legs(), r);
  ASSERT_EQ(v.failures.size(), 3u);  // contact, leg 0 collision, leg 1 not run
  EXPECT_EQ(v.failures[0].property, "contact");
  EXPECT_EQ(v.failures[1].property, "leg_results");
  EXPECT_EQ(v.failures[1].component, "watchdog");
  EXPECT_DOUBLE_EQ(v.failures[0].time_s, 4.2);
  EXPECT_NE(v.failures[2].text.find("got not run"), std::string::npos);
}

TEST(RunVerdict, ARunErrorNamesItsComponent) {
  CosimResult r = passing();
  r.status.reason = RunStatus::kError;
  r.status.component = "receiver 3";
  r.status.time = SimTime::ms(2500);
  r.status.message = "non-finite state";
  r.legs[1].result = scenario::LegOutcome::kAborted;
  const RunVerdict v = judge_run(two_legs(), r);
  ASSERT_EQ(v.failures.size(), 2u);
  EXPECT_EQ(v.failures[0].component, "receiver 3");  // the run error at 2.5 s
  EXPECT_EQ(v.failures[0].property, "run_error");
  EXPECT_EQ(v.failures[1].component, "receiver 3");  // leg 1 aborted by it (ends at 19 s)
}

// The co-simulation's records: multi-contact loses contact while following (a convex corner
// of the C-space obstacle); the count must equal the one made again from planner.csv: a
// follow row choosing no contact right after one that chose one, reset at every hit.
TEST(RunVerdict, LossesOfContactAndClosestApproachMatchTheTraces) {
  const scenario::Scenario s = scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/multi-contact.yaml");
  const fs::path dir =
      fs::temp_directory_path() / ("skinsim_verdict_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CosimResult r;
  {
    traces::OutputDir o(dir);
    r = run_cosimulation(s, {}, &o);
    o.commit();
  }
  const traces::SignalTrace p = traces::read_signal_trace(dir / "planner.csv");
  fs::remove_all(dir);
  const auto col = [&](const char* name) {
    const int c = p.find(name);
    EXPECT_GE(c, 0) << name;
    return static_cast<std::size_t>(c);
  };
  const std::size_t leg = col("leg"), mode = col("mode"), chosen = col("chosen_pair"),
                    hit = col("hit");
  std::vector<int> losses(r.legs.size(), 0);
  bool held = false;
  for (std::size_t i = 0; i < p.rows(); ++i) {
    if (p.columns[hit].number(i) != 0) held = false;
    if (p.columns[mode].text(i) != "follow") continue;
    const bool has = p.columns[chosen].number(i) >= 0;
    if (held && !has) ++losses[static_cast<std::size_t>(p.columns[leg].number(i))];
    held = has;
  }
  int total = 0;
  for (std::size_t l = 0; l < r.legs.size(); ++l) {
    EXPECT_EQ(r.legs[l].lost_contacts, losses[l]) << "leg " << l;
    total += losses[l];
  }
  EXPECT_GT(total, 0);  // the test needs losses to count
  // The closest approach is the watchdog's minimum, within the run, next to the box.
  EXPECT_EQ(r.closest.clearance_m, r.min_clearance_m);
  EXPECT_GT(r.closest.at, SimTime::ns(0));
  EXPECT_LE(r.closest.at, r.sim_time);
  EXPECT_FALSE(r.closest.obstacle.empty());
  EXPECT_GE(r.closest.pair, 0);
  EXPECT_LT(r.closest.pair, 80);
  EXPECT_TRUE(judge_run(s, r).met());
}

}  // namespace
}  // namespace skinsim::scheduler
