// Injected faults (docs/faults.md) in the co-simulation: each kind does what it says, checked
// against an independent expectation: the fault-free run of the same scenario (identical
// before the window, and for a while inside it, before the fault can have moved the arm),
// the same pair in a world without obstacles (no light), the kernel's own event trace.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/traces/event_trace.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::scheduler {
namespace {

namespace fs = std::filesystem;
using scenario::FaultKind;
using scenario::FaultParams;

// The reference system with a box the forearm rotates into (module 2's pairs 7-11 see it).
scenario::Scenario motion(const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all{"sim.max_time=1.5"};
  all.insert(all.end(), sets.begin(), sets.end());
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/faults/motion.yaml", all);
}

struct Traces {
  CosimResult result;
  traces::SignalTrace samples, signals, planner;
  std::vector<traces::EventRecord> events;
  std::string hash;
};

Traces run(const scenario::Scenario& s, const std::string& name) {
  // One folder per process: CTest runs the cases of this file in parallel processes.
  const fs::path dir =
      fs::temp_directory_path() / ("skinsim_faults_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  Traces t;
  {
    traces::OutputDir o(dir);
    t.result = run_cosimulation(s, {}, &o);
    o.commit();
  }
  t.samples = traces::read_signal_trace(dir / "adc_samples.csv");
  t.signals = traces::read_signal_trace(dir / "signals.csv");
  t.planner = traces::read_signal_trace(dir / "planner.csv");
  t.events = traces::read_event_trace(dir / "trace.events");
  t.hash = traces::trace_sha256(dir);
  fs::remove_all(dir);
  return t;
}

// The fault-free run, made once for all tests.
const Traces& sound() {
  static const Traces t = run(motion(), "normal");
  return t;
}

double at(const traces::SignalTrace& t, std::string_view column, std::size_t row) {
  const int c = t.find(column);
  EXPECT_GE(c, 0) << column;
  return t.columns[static_cast<std::size_t>(c)].number(row);
}
std::int64_t time_ns(const traces::SignalTrace& t, std::size_t row) {
  return static_cast<std::int64_t>(at(t, "time_ns", row));
}
bool of_pair(const traces::SignalTrace& t, std::size_t row, int module, int pair) {
  return at(t, "module", row) == module && at(t, "pair", row) == pair;
}

constexpr std::int64_t kMs = 1000000;

FaultParams fault(FaultKind kind, std::int64_t from_ms, std::int64_t until_ms) {
  FaultParams f;
  f.kind = kind;
  f.from = SimTime::ms(from_ms);
  f.until = SimTime::ms(until_ms);
  return f;
}

// Rows of the sample trace are the same sample (time, module, pair, code) in both runs up to
// `until_ns`; returns how many rows that is.
std::size_t same_samples_until(const Traces& a, const Traces& b, std::int64_t until_ns) {
  std::size_t i = 0;
  for (; i < a.samples.rows() && i < b.samples.rows() && time_ns(a.samples, i) < until_ns; ++i) {
    EXPECT_EQ(time_ns(a.samples, i), time_ns(b.samples, i)) << "row " << i;
    EXPECT_EQ(at(a.samples, "code_count", i), at(b.samples, "code_count", i)) << "row " << i;
  }
  return i;
}

TEST(Faults, ADeadDetectorReadsTheNoLightCodeInItsWindowOnly) {
  const Traces& normal = sound();
  // No light: the same pair in a world without obstacles sees nothing (its usual code).
  const Traces empty = run(motion({"world.obstacles=[]"}), "empty");
  std::map<double, int> empty_codes;
  for (std::size_t i = 0; i < empty.samples.rows(); ++i)
    if (of_pair(empty.samples, i, 2, 9)) ++empty_codes[at(empty.samples, "code_count", i)];
  ASSERT_EQ(empty_codes.size(), 1u) << "the pair sees something without obstacles";
  const double dark = empty_codes.begin()->first;

  for (FaultKind kind : {FaultKind::kDeadDetector, FaultKind::kDeadLed}) {
    scenario::Scenario s = motion();
    FaultParams f = fault(kind, 500, 1200);
    f.module = 2;
    f.pair = 9;
    s.faults = {f};
    const Traces faulty = run(s, "dead");
    EXPECT_GT(same_samples_until(normal, faulty, 500 * kMs), 100u);
    int in_window = 0, sensing_before = 0, sensing_after = 0;
    for (std::size_t i = 0; i < faulty.samples.rows(); ++i) {
      if (!of_pair(faulty.samples, i, 2, 9)) continue;
      const std::int64_t t = time_ns(faulty.samples, i);
      const double code = at(faulty.samples, "code_count", i);
      if (t >= 500 * kMs && t < 1200 * kMs) {
        ++in_window;
        EXPECT_EQ(at(faulty.samples, "settled_code_count", i), dark) << "t " << t;
        EXPECT_LE(std::abs(code - dark), 1.0) << "t " << t;
      } else {
        (t < 500 * kMs ? sensing_before : sensing_after) += code < dark - 10 ? 1 : 0;
      }
    }
    // Senscon's timing does not depend on the codes: as many samples as in the sound run.
    int normal_in_window = 0;
    for (std::size_t i = 0; i < normal.samples.rows(); ++i)
      normal_in_window += of_pair(normal.samples, i, 2, 9) &&
                          time_ns(normal.samples, i) >= 500 * kMs &&
                          time_ns(normal.samples, i) < 1200 * kMs;
    EXPECT_EQ(in_window, normal_in_window);
    EXPECT_NEAR(in_window, 700 / 22.04, 1);  // one sample per poll of 22.04 ms
    EXPECT_GT(sensing_before, 10);
    EXPECT_GT(sensing_after, 5);  // the box is seen again once the window closes
    ASSERT_EQ(faulty.result.faults.size(), 1u);
    EXPECT_EQ(faulty.result.faults[0].acted, in_window);
    EXPECT_TRUE(faulty.result.faults[0].opened && faulty.result.faults[0].closed);
  }
}

TEST(Faults, ADegradedLedGivesLessLightThanTheSoundOne) {
  const Traces& normal = sound();
  scenario::Scenario s = motion();
  FaultParams f = fault(FaultKind::kDegradedLed, 200, 0);
  f.module = 2;
  f.pair = 9;
  f.factor = 0.3;
  s.faults = {f};
  const Traces faulty = run(s, "degraded");
  // The first samples of the pair in the window, before the fault has changed any motion.
  const std::size_t same = same_samples_until(normal, faulty, 200 * kMs);
  int checked = 0;
  for (std::size_t i = same; i < faulty.samples.rows() && time_ns(faulty.samples, i) < 230 * kMs;
       ++i) {
    ASSERT_EQ(time_ns(faulty.samples, i), time_ns(normal.samples, i));
    if (!of_pair(faulty.samples, i, 2, 9)) {
      EXPECT_EQ(at(faulty.samples, "code_count", i), at(normal.samples, "code_count", i));
      continue;
    }
    ++checked;
    // Less light: a higher code, but still more light than none (255).
    EXPECT_GT(at(faulty.samples, "code_count", i), at(normal.samples, "code_count", i) + 5);
    EXPECT_LT(at(faulty.samples, "code_count", i), 250);
  }
  EXPECT_EQ(checked, 1);
}

TEST(Faults, AStuckOrFlippedAdcBitShowsInTheSampleTrace) {
  const Traces& normal = sound();
  FaultParams stuck = fault(FaultKind::kAdcBitStuck, 300, 400);
  stuck.bit = 0;
  stuck.value = 0;
  FaultParams flip = fault(FaultKind::kAdcBitFlip, 600, 650);
  flip.bit = 7;
  scenario::Scenario s = motion();
  s.faults = {stuck, flip};
  const Traces faulty = run(s, "adc");
  const std::size_t same = same_samples_until(normal, faulty, 300 * kMs);
  // For the first 30 ms of the window the arm has not moved differently: the byte is the
  // fault-free byte with its bit forced.
  int forced = 0, changed = 0;
  for (std::size_t i = same; time_ns(faulty.samples, i) < 330 * kMs; ++i) {
    ASSERT_EQ(time_ns(faulty.samples, i), time_ns(normal.samples, i));
    const auto code = static_cast<int>(at(normal.samples, "code_count", i));
    EXPECT_EQ(at(faulty.samples, "code_count", i), code & ~1);
    ++forced;
    changed += code & 1;
  }
  EXPECT_GT(forced, 50);
  EXPECT_GT(changed, 0);
  int odd_in = 0, odd_after = 0, flipped = 0, high_outside = 0;
  for (std::size_t i = 0; i < faulty.samples.rows(); ++i) {
    const std::int64_t t = time_ns(faulty.samples, i);
    const auto code = static_cast<int>(at(faulty.samples, "code_count", i));
    const auto settled = static_cast<int>(at(faulty.samples, "settled_code_count", i));
    if (t >= 300 * kMs && t < 400 * kMs) odd_in += code & 1;
    if (t >= 400 * kMs && t < 600 * kMs) odd_after += code & 1;
    // Flipped bit 7: sampled and settled codes (the fault-free analog value) 128 apart.
    if (t >= 600 * kMs && t < 650 * kMs) flipped += std::abs(code - settled) >= 120 ? 1 : 0;
    if (t >= 650 * kMs) high_outside += std::abs(code - settled) >= 120 ? 1 : 0;
  }
  EXPECT_EQ(odd_in, 0);
  EXPECT_GT(odd_after, 10);
  EXPECT_GT(flipped, 100);
  EXPECT_EQ(high_outside, 0);
  ASSERT_EQ(faulty.result.faults.size(), 2u);
  EXPECT_GT(faulty.result.faults[0].acted, changed - 1);
  EXPECT_EQ(faulty.result.faults[1].acted, flipped);
}

// Events of `name` with time in [from, until) ms.
int count_events(const Traces& t, const std::string& name, std::int64_t from_ms,
                 std::int64_t until_ms) {
  int n = 0;
  for (const auto& e : t.events)
    n += e.name == name && e.time_ns >= from_ms * kMs && e.time_ns < until_ms * kMs;
  return n;
}

TEST(Faults, SkippedPlannerStepsWriteNothingAndLateOnesWriteLate) {
  scenario::Scenario s = motion();
  FaultParams late = fault(FaultKind::kPlannerStepLate, 1200, 1300);
  late.delay = SimTime::ms(3);
  s.faults = {fault(FaultKind::kPlannerStepSkipped, 1000, 1100), late};
  const Traces faulty = run(s, "planner");
  const int activations = count_events(faulty, "planner.step", 1000, 1100);
  EXPECT_EQ(activations, 63);  // 1000, 1001.6, ..., 1099.2 ms
  EXPECT_EQ(count_events(faulty, "planner.write_bytes", 1001, 1100), 0);
  EXPECT_EQ(count_events(faulty, "planner.overrun", 1000, 1100), 0);
  EXPECT_GT(count_events(faulty, "planner.write_bytes", 900, 1000), 50);
  for (std::size_t i = 0; i < faulty.planner.rows(); ++i) {
    const std::int64_t t = time_ns(faulty.planner, i);
    EXPECT_FALSE(t >= 1000 * kMs && t < 1100 * kMs) << "planner.csv row at " << t;
  }
  // Late: every write in the window comes at least 3 ms after the step that made it, so the
  // Planner is busy through the next activation: each step is followed by overruns.
  std::int64_t last_step = -1;
  int late_writes = 0;
  for (const auto& e : faulty.events) {
    if (e.time_ns < 1200 * kMs || e.time_ns >= 1310 * kMs) continue;
    if (e.name == "planner.step") last_step = e.time_ns;
    if (e.name == "planner.write_bytes" && e.scheduled_at_ns >= 1200 * kMs &&
        e.scheduled_at_ns < 1300 * kMs) {
      ++late_writes;
      EXPECT_GE(e.time_ns - e.scheduled_at_ns, 3 * kMs);
      EXPECT_LE(e.time_ns - e.scheduled_at_ns, 3 * kMs + 2 * kMs);  // + the step's cost
    }
  }
  EXPECT_GT(last_step, 0);
  EXPECT_GT(late_writes, 15);
  EXPECT_GT(count_events(faulty, "planner.overrun", 1200, 1310), 2 * late_writes - 2);
  ASSERT_EQ(faulty.result.faults.size(), 2u);
  EXPECT_EQ(faulty.result.faults[0].acted, activations);
  EXPECT_EQ(faulty.result.faults[1].acted, late_writes);
}

TEST(Faults, DroppedServoCommandsLeaveTheArmWhereItIs) {
  const Traces& normal = sound();
  scenario::Scenario s = motion();
  s.faults = {fault(FaultKind::kServoCommandDropped, 0, 400)};
  const Traces faulty = run(s, "dropped");
  const int ticks = count_events(faulty, "puma.command_tick", 0, 400);
  EXPECT_EQ(ticks, 12);  // 0, 36, ..., 396 ms
  EXPECT_EQ(faulty.result.faults[0].acted, ticks);
  // signals.csv rows every 36 ms: the arm is at rest at its start through the window (the
  // last dropped command's cycle ends at 432 ms), and moves afterwards.
  const double start1 = at(faulty.signals, "theta1_rad", 0);
  double moved_normal = 0;
  for (std::size_t i = 0; i < faulty.signals.rows() && time_ns(faulty.signals, i) <= 432 * kMs;
       ++i) {
    EXPECT_NEAR(at(faulty.signals, "theta1_rad", i), start1, 1e-4) << "row " << i;
    moved_normal = std::abs(at(normal.signals, "theta1_rad", i) - start1);
  }
  EXPECT_GT(moved_normal, 0.02);
  EXPECT_GT(std::abs(at(faulty.signals, "theta1_rad", 20) - start1), 0.01);  // 720 ms
}

TEST(Faults, ADuplicatedServoCommandDrivesTwoCyclesOneCycleEarly) {
  const Traces& normal = sound();
  scenario::Scenario s = motion();
  s.faults = {fault(FaultKind::kServoCommandDuplicated, 0, 100)};
  const Traces faulty = run(s, "duplicated");
  // Each command tick in the window shows twice in the event trace.
  const int ticks = count_events(faulty, "puma.command_tick", 0, 100);
  EXPECT_EQ(ticks, 3);  // 0, 36, 72 ms
  EXPECT_EQ(count_events(faulty, "puma.command_duplicate", 0, 100), ticks);
  EXPECT_EQ(count_events(faulty, "puma.command_duplicate", 100, 1500), 0);
  for (const auto& e : faulty.events) {
    if (e.name == "puma.command_duplicate") {
      EXPECT_EQ(e.time_ns % (36 * kMs), 0);
    }
  }
  EXPECT_EQ(faulty.result.faults[0].acted, ticks);
  // The leg's first command (latched at 36 ms) drives the cycle of its own tick instead of
  // the next one, so the arm starts one 36 ms cycle early and, the planner commanding its
  // top speed on free motion, stays one cycle ahead of the sound run (signal rows are 36 ms
  // apart): within a tenth of a cycle's motion.
  for (std::size_t i = 5; i <= 10; ++i) {  // 180 .. 360 ms, before the arm slows at the box
    const double ahead = at(normal.signals, "theta1_rad", i + 1);
    const double step = ahead - at(normal.signals, "theta1_rad", i);
    ASSERT_GT(std::abs(step), 1e-3) << "row " << i;
    EXPECT_NEAR(at(faulty.signals, "theta1_rad", i), ahead, 0.1 * std::abs(step)) << "row " << i;
  }
}

TEST(Faults, WindowsAreRecordedInTheEventTraceAndNoFaultsMeansNoFaultEvent) {
  scenario::Scenario s = motion();
  FaultParams f = fault(FaultKind::kDeadLed, 250, 0);
  f.module = 3;
  f.pair = 4;
  s.faults = {fault(FaultKind::kPlannerStepSkipped, 100, 120), f};
  const Traces faulty = run(s, "windows");
  std::vector<std::string> seen;
  for (const auto& e : faulty.events) {
    if (e.owner != "faults") continue;
    std::string line = std::to_string(e.time_ns / kMs) + " " + e.name;
    for (const auto& [k, v] : e.payload) line += " " + k + "=" + v;
    seen.push_back(line);
  }
  EXPECT_EQ(seen, (std::vector<std::string>{
                      "100 fault.open fault=0 kind=planner_step_skipped target=planner",
                      "120 fault.close fault=0 kind=planner_step_skipped target=planner",
                      "250 fault.open fault=1 kind=dead_led target=module_3_pair_4"}));
  ASSERT_EQ(faulty.result.faults.size(), 2u);
  EXPECT_EQ(faulty.result.faults[1].target, "module 3 pair 4");
  EXPECT_TRUE(faulty.result.faults[1].opened);
  EXPECT_FALSE(faulty.result.faults[1].closed);
  // No fault: no owner, no event (the paper goldens, tests/apps/golden_check.sh, check that
  // the traces are those of before fault injection).
  const Traces plain = run(motion(), "plain");
  for (const auto& e : plain.events) EXPECT_NE(e.owner, "faults");
  EXPECT_TRUE(plain.result.faults.empty());
}

}  // namespace
}  // namespace skinsim::scheduler

namespace skinsim::scheduler {
namespace {

// The kinds of the second part, each against the fault-free run: a stuck select bit samples
// the pair the stuck address names (bit 0 at 1: pair 2k+1 in place of 2k) and the verdict's
// bus check counts it; a held reset reads the no-light code 255 of the module in its window;
// a clock fault changes the activation intervals by its drift (the verdict's clock check
// measures it); a VCO drift changes no sample at all (no light between modules here).
TEST(Faults, SelectResetClockAndVcoFaultsActWhereTheHardwareWould) {
  FaultParams sel = fault(FaultKind::kSelectBitStuck, 300, 600);
  sel.bit = 0;
  sel.value = 1;
  scenario::Scenario s = motion();
  s.faults = {sel};
  const Traces a = run(s, "select");
  std::size_t in_window = 0;
  for (std::size_t i = 0; i < a.samples.rows(); ++i) {
    const std::int64_t t = time_ns(a.samples, i);
    if (t < 300 * kMs + 2 * kMs || t >= 600 * kMs) continue;
    ++in_window;
    EXPECT_EQ(static_cast<int>(at(a.samples, "pair", i)) % 2, 1) << "row " << i;
  }
  EXPECT_GT(in_window, 100u);
  EXPECT_GT(a.result.select_mismatch.count, 0);
  EXPECT_EQ(sound().result.select_mismatch.count, 0);

  FaultParams reset = fault(FaultKind::kModuleReset, 300, 600);
  reset.module = 2;
  s.faults = {reset};
  const Traces b = run(s, "reset");
  std::size_t module2 = 0, module2_sound_below = 0;
  for (std::size_t i = 0; i < b.samples.rows(); ++i) {
    const std::int64_t t = time_ns(b.samples, i);
    if (t < 300 * kMs || t >= 600 * kMs || at(b.samples, "module", i) != 2) continue;
    ++module2;
    EXPECT_EQ(at(b.samples, "code_count", i), 255) << "row " << i;
  }
  for (std::size_t i = 0; i < sound().samples.rows(); ++i) {
    const std::int64_t t = time_ns(sound().samples, i);
    if (t >= 300 * kMs && t < 600 * kMs && at(sound().samples, "module", i) == 2 &&
        at(sound().samples, "code_count", i) < 255)
      ++module2_sound_below;
  }
  EXPECT_GT(module2, 100u);
  EXPECT_GT(module2_sound_below, 0u);  // the fault-free module sees the box in that window

  FaultParams clock = fault(FaultKind::kClockDrift, 300, 600);
  clock.computer = scenario::FaultComputer::kPuma;
  clock.drift_ppm = 20000;
  s.faults = {clock};
  const Traces c = run(s, "clock");
  EXPECT_NEAR(c.result.puma_clock.max_deviation_ppm, 20000, 1);
  EXPECT_NEAR(c.result.puma_clock.worst_interval_s, 0.036 * (1 - 0.02), 1e-9);
  EXPECT_LT(sound().result.puma_clock.max_deviation_ppm, 1.0);
  EXPECT_LT(sound().result.planner_clock.max_deviation_ppm, 1.0);

  FaultParams vco = fault(FaultKind::kVcoDrift, 300, 600);
  vco.module = 2;
  vco.offset_hz = 2000;
  s.faults = {vco};
  const Traces d = run(s, "vco");
  EXPECT_EQ(same_samples_until(d, sound(), 1500 * kMs), sound().samples.rows());
  EXPECT_GT(d.result.faults.at(0).acted, 0);
}

// Lamps on a pair that sees the box, at envelope and circuit fidelity (the independent
// model) in the same run: at 10 uA, just past the circuit's loss of lock near 9-10 uA, which
// the tables' base grid interpolated across (the envelope read 235 -> 182 where the circuit
// reads 255 -> 253), and at 40 uA, beyond the base grid's 16 uA (its grid doubles on to 64
// uA; before, the envelope held the 16 uA edge).
TEST(Faults, LampsReadAtEnvelopeFidelityAsAtCircuitFidelity) {
  for (double lamp_a : {10e-6, 40e-6}) {
    std::map<std::string, std::vector<double>> codes;
    for (const char* fidelity : {"envelope", "circuit"}) {
      scenario::Scenario s = motion({"sim.max_time=0.4", std::string("sim.fidelity=") + fidelity});
      FaultParams f = fault(FaultKind::kDetectorBlinded, 0, 0);
      f.module = 2;
      f.pair = 9;
      f.ambient_a = lamp_a;
      s.faults = {f};
      const Traces t = run(s, std::string("lamp_") + fidelity);
      EXPECT_TRUE(t.result.status.ok()) << t.result.status.message;
      for (std::size_t i = 0; i < t.samples.rows(); ++i)
        if (of_pair(t.samples, i, 2, 9)) codes[fidelity].push_back(at(t.samples, "code_count", i));
    }
    ASSERT_EQ(codes["envelope"].size(), codes["circuit"].size());
    ASSERT_GT(codes["envelope"].size(), 10u);
    double worst = 0;
    for (std::size_t i = 0; i < codes["envelope"].size(); ++i)
      worst = std::max(worst, std::abs(codes["envelope"][i] - codes["circuit"][i]));
    EXPECT_LE(worst, 3.0) << lamp_a * 1e6 << " uA";
  }
}

}  // namespace
}  // namespace skinsim::scheduler
