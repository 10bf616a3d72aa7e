// skinsim::Simulation against independent references: a stepped run (1 ms steps with a
// probe at each, steps to events of a kind) writes the batch run's trace files byte for
// byte; a probe at a recorder tick reads what signals.csv records there; changes between
// steps act (a moved obstacle in the clearance of an independent world, a new target
// reached, an added fault acting) and bad changes are refused with the checker's text.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/simulation/simulation.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim {
namespace {

namespace fs = std::filesystem;

const std::string kRectangle = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml";
const std::vector<std::string> kTraceFiles{"signals.csv", "adc_samples.csv.gz", "planner.csv",
                                           "trace.events.gz", "digital.vcd.gz"};

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("skinsim_simulation_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

// The batch: run_cosimulation into `dir`, as before the stepping API existed.
void batch_run(const scenario::Scenario& s, const fs::path& dir) {
  traces::OutputDir o(dir);
  scheduler::run_cosimulation(s, {}, &o);
  o.commit();
}

void expect_same_traces(const fs::path& a, const fs::path& b) {
  for (const auto& f : kTraceFiles) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_TRUE(file_text(a / f) == file_text(b / f)) << f << " differs";
  }
  EXPECT_EQ(traces::trace_sha256(a), traces::trace_sha256(b));
}

SimulationOptions to(const fs::path& dir) {
  SimulationOptions o;
  o.out = dir;
  o.plots = false;
  return o;
}

// Through the obstacle's contour (the first contact is at about 2.5 s) and a little beyond.
const std::vector<std::string> kShort{"sim.max_time=4"};

TEST(Simulation, OneMillisecondStepsWithProbesGiveTheBatchTraces) {
  const fs::path batch = temp_dir("batch"), stepped = temp_dir("stepped");
  batch_run(scenario::load_scenario_or_throw(kRectangle, kShort), batch);
  Simulation sim(kRectangle, kShort, to(stepped));
  int probes = 0;
  for (std::int64_t ms = 1; !sim.over(); ++ms) {
    sim.advance_to(SimTime::ms(ms));
    const scheduler::CosimProbe p = sim.probe();
    ASSERT_EQ(p.time, std::min(SimTime::ms(ms), sim.max_time()));
    ++probes;
  }
  EXPECT_EQ(probes, 4000);
  const SimulationResult& r = sim.finish();
  ASSERT_FALSE(r.failed());
  expect_same_traces(batch, stepped);
  EXPECT_EQ(r.summary["trace_sha256"], traces::trace_sha256(batch));
  fs::remove_all(batch);
  fs::remove_all(stepped);
}

TEST(Simulation, StepsToEventsGiveTheBatchTraces) {
  const fs::path batch = temp_dir("batch2"), stepped = temp_dir("stepped2");
  const std::vector<std::string> sets{"sim.max_time=1.5"};
  batch_run(scenario::load_scenario_or_throw(kRectangle, sets), batch);
  Simulation sim(kRectangle, sets, to(stepped));
  // Every single event up to 0.2 s, then planner steps, then the rest in one go.
  SimTime last;
  int events = 0;
  while (sim.now() < SimTime::ms(200)) {
    const scheduler::StepResult s = sim.step();
    ASSERT_TRUE(s.found);
    ASSERT_GE(s.time, last);
    last = s.time;
    ++events;
  }
  int steps = 0;
  while (sim.now() < SimTime::ms(800)) {
    const scheduler::StepResult s = sim.step("planner.step");
    ASSERT_TRUE(s.found);
    EXPECT_EQ(s.event, "planner.step");
    EXPECT_EQ(s.owner, "planner");
    ++steps;
  }
  // The planner's clock: 1.6 ms apart (no drift in the rectangle).
  EXPECT_NEAR(steps, 600.0 / 1.6, 2.0);
  EXPECT_GT(events, 2000);  // ~15 000 events per simulated second
  const scheduler::StepResult s = sim.step("senscon");
  EXPECT_TRUE(s.found);
  EXPECT_EQ(s.owner, "senscon");
  sim.finish();
  expect_same_traces(batch, stepped);
  fs::remove_all(batch);
  fs::remove_all(stepped);
}

TEST(Simulation, ProbeAtARecorderTickReadsTheSignalsRow) {
  const fs::path dir = temp_dir("probe");
  Simulation sim(kRectangle, kShort, to(dir));
  std::vector<scheduler::CosimProbe> probes;
  while (probes.size() < 40) {  // the recorder's ticks (every trace_signal_period)
    ASSERT_TRUE(sim.step("recorder.sample").found);
    probes.push_back(sim.probe());
  }
  sim.finish();
  const traces::SignalTrace sig = traces::read_signal_trace(dir / "signals.csv");
  const auto col = [&](const char* name) { return sig.columns[sig.find(name)]; };
  const auto t = col("time_ns"), th1 = col("theta1_rad"), w2 = col("omega2_rad_s"),
             r1 = col("reported1_rad"), c1 = col("cmd1_count"), mode = col("mode");
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const scheduler::CosimProbe& p = probes[i];
    ASSERT_EQ(static_cast<std::int64_t>(t.number(i)), p.time.count_ns());
    EXPECT_DOUBLE_EQ(th1.number(i), p.theta1_rad);
    EXPECT_DOUBLE_EQ(w2.number(i), p.omega2_rad_s);
    EXPECT_DOUBLE_EQ(r1.number(i), p.reported1_rad);
    EXPECT_EQ(c1.number(i), p.cmd1_count);
    EXPECT_EQ(mode.text(i), p.mode);
  }
  // The ADC codes a probe reports are the samples' (adc_samples.csv's last row per pair).
  const scheduler::CosimProbe& last = probes.back();
  const traces::SignalTrace smp = traces::read_signal_trace(dir / "adc_samples.csv");
  const auto st = smp.columns[smp.find("time_ns")], sm = smp.columns[smp.find("module")],
             sp = smp.columns[smp.find("pair")], sc = smp.columns[smp.find("code_count")];
  std::vector<int> code(last.pairs.size(), -1);
  for (std::size_t i = 0; i < smp.rows(); ++i)
    if (static_cast<std::int64_t>(st.number(i)) <= last.time.count_ns())
      code[static_cast<std::size_t>(sm.number(i) * 16 + sp.number(i))] =
          static_cast<int>(sc.number(i));
  for (std::size_t k = 0; k < code.size(); ++k) EXPECT_EQ(last.pairs[k].code, code[k]) << k;
  fs::remove_all(dir);
}

TEST(Simulation, MovedObstacleIsWhatTheProbeAndTheWatchdogSee) {
  Simulation sim(kRectangle, {"sim.max_time=3"});
  sim.advance_to(SimTime::ms(500));
  sim.set({"world.obstacles[0].x_m=0.3", "world.obstacles[0].y_m=-0.4"});
  const scheduler::CosimProbe p = sim.probe();
  models::WorldParams w = sim.initial_scenario().world;
  w.obstacles[0].x_m = 0.3;
  w.obstacles[0].y_m = -0.4;
  const models::World independent(w, sim.scenario().arm.geometry);
  EXPECT_DOUBLE_EQ(p.clearance_m, independent.clearance_m({p.theta1_rad, p.theta2_rad}));
  EXPECT_EQ(sim.scenario().world.obstacles[0].x_m, 0.3);
  // The box is out of the way: the first leg gets to (70, 70) without the contour.
  const SimulationResult& r = sim.finish();
  ASSERT_EQ(r.summary["edits"].size(), 1u);
  EXPECT_DOUBLE_EQ(r.summary["edits"][0]["t_s"].get<double>(), 0.5);
}

TEST(Simulation, ObstacleMovedOntoTheArmIsAContact) {
  // The second target (0, 0) is then inside the box: asked for on purpose.
  Simulation sim(kRectangle, {"sim.max_time=3", "host.allow_target_in_obstacle=true"});
  sim.advance_to(SimTime::ms(100));
  // Onto the upper arm at (0, 0): the watchdog's next check finds the contact.
  sim.set({"world.obstacles[0].x_m=0.3", "world.obstacles[0].y_m=0"});
  const SimulationResult& r = sim.finish();
  EXPECT_EQ(r.run.result, scenario::LegOutcome::kCollision);
  EXPECT_GT(r.run.contact_count, 0);
  EXPECT_LT(r.run.sim_time, SimTime::ms(150));
}

TEST(Simulation, ChangedTargetOfTheActiveLegIsReached) {
  Simulation sim(kRectangle, {"sim.max_time=40", "world.obstacles=[]",
                              "host.targets=[{theta1_deg: 70, theta2_deg: 70}]",
                              "expect.leg_results=[reached]"});
  sim.advance_to(SimTime::ms(300));
  sim.set({"host.targets[0].theta1_deg=-30", "host.targets[0].theta2_deg=20"});
  const SimulationResult& r = sim.finish();
  ASSERT_EQ(r.run.legs.size(), 1u);
  EXPECT_EQ(r.run.legs[0].result, scenario::LegOutcome::kReached);
  EXPECT_EQ(r.run.legs[0].target_theta1_deg, -30);
  const scheduler::CosimProbe end = sim.probe();
  EXPECT_NEAR(end.theta1_rad, -30 * M_PI / 180, 0.05);
  EXPECT_NEAR(end.theta2_rad, 20 * M_PI / 180, 0.05);
}

TEST(Simulation, AddedFaultActsFromItsWindow) {
  Simulation sim(kRectangle, {"sim.max_time=1"});
  sim.advance_to(SimTime::ms(200));
  EXPECT_THROW(sim.set({"faults=[{kind: planner_step_skipped, from: 0.1 s}]"}), InputError);
  sim.set({"faults=[{kind: planner_step_skipped, from: 0.3 s, until: 0.4 s}]"});
  const std::int64_t steps_before = sim.probe().planner_steps;
  sim.advance_to(SimTime::ms(300));
  const std::int64_t at_open = sim.probe().planner_steps;
  sim.advance_to(SimTime::ms(399));               // (a step at 0.4 s, the window's end, runs)
  EXPECT_EQ(sim.probe().planner_steps, at_open);  // skipped: none in the window
  EXPECT_GT(at_open, steps_before);
  const SimulationResult& r = sim.finish();
  ASSERT_EQ(r.run.faults.size(), 1u);
  EXPECT_TRUE(r.run.faults[0].opened && r.run.faults[0].closed);
  EXPECT_NEAR(static_cast<double>(r.run.faults[0].acted), 100.0 / 1.6, 1.0);
}

TEST(Simulation, RefusedChangesSayWhyWithTheCheckersText) {
  Simulation sim(kRectangle, {"sim.max_time=1"});
  sim.advance_to(SimTime::ms(100));
  try {
    sim.set({"sim.seed=3"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set sim.seed=3: error: sim.seed: cannot change during a run (world, "
              "host.targets, faults and expect can)");
  }
  // A bad value: the message of `skinsim validate FILE --set ...` for the same key.
  const auto loaded = scenario::load_scenario(kRectangle, {"world.obstacles[0].albedo=2"});
  ASSERT_FALSE(loaded.ok());
  try {
    sim.set({"world.obstacles[0].albedo=2"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), scenario::format(loaded.diagnostics));
  }
  EXPECT_EQ(sim.scenario().world.obstacles[0].albedo, 0.8);  // nothing applied
  EXPECT_TRUE(sim.edits().empty());
}

TEST(Simulation, BadScenarioGivesTheLoadersDiagnostics) {
  const auto loaded = scenario::load_scenario(kRectangle, {"sim.max_time=-1", "arm.nope=1"});
  ASSERT_FALSE(loaded.ok());
  try {
    Simulation sim(kRectangle, {"sim.max_time=-1", "arm.nope=1"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), scenario::format(loaded.diagnostics));
  }
}

TEST(Simulation, FromAStructIsCheckedLikeAFile) {
  scenario::Scenario s = scenario::load_scenario_or_throw(kRectangle, {"sim.max_time=0.5"});
  Simulation ok(s);
  EXPECT_EQ(ok.run().run.sim_time, SimTime::ms(500));
  s.hardware.adc.bits = 0;
  EXPECT_THROW(Simulation bad(s), InputError);
}

TEST(Simulation, StoppedNowEndsTheLegAborted) {
  Simulation sim(kRectangle, {"sim.max_time=3"});
  sim.advance_to(SimTime::ms(700));
  const SimulationResult& r = sim.finish(false);
  EXPECT_EQ(r.run.sim_time, SimTime::ms(700));
  ASSERT_EQ(r.run.legs.size(), 1u);
  EXPECT_EQ(r.run.legs[0].result, scenario::LegOutcome::kAborted);
  EXPECT_EQ(r.run.status.reason, scheduler::RunStatus::kStopped);
  EXPECT_FALSE(r.expectation.met);
  EXPECT_THROW(sim.advance_to(SimTime::s(1)), InputError);
  EXPECT_THROW(sim.step(), InputError);
  EXPECT_THROW(sim.step("planner.stpe"), InputError);
}

TEST(Simulation, UnknownEventKindSuggestsTheNearest) {
  Simulation sim(kRectangle, {"sim.max_time=0.1"});
  try {
    sim.step("planner.stpe");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'planner.step'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace skinsim
