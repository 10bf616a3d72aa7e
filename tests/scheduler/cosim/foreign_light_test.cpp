// Light between modules in the co-simulation at circuit fidelity (docs/interference.md, "In
// the co-simulation"), against the interference bench's own implementation as the oracle:
// scenarios/interference/shared_obstacle.yaml, where module 2's pair 9 lights module 0's pair 9
// through a box, with module 2's detector dead (its VCO runs free: one-way light, as on the
// bench) and its rate moved by a vco_drift fault. The victim's samples must follow the bench
// victim run with the aggressor's pulse train (the aggressor run alone, its firing times
// from its phase) at the same instants, with the same optics coupling and rates; with the
// aggressor's LED dead they must follow the bench's baseline.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/compiled_model.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::scheduler {
namespace {

namespace fs = std::filesystem;
namespace hw = hardware_models;

constexpr double kLsbV = 5.0 / 256.0;
constexpr int kVictim = 0, kAggressor = 2, kPair = 9;
constexpr double kFromS = 10e-3;  // compared from here on (the start's transients are over)

scenario::Scenario shared(const std::vector<std::string>& sets) {
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/interference/shared_obstacle.yaml", sets);
}

// The faults of a case: the aggressor's detector dead, its VCO moved by `offset_hz`, its
// LED alive (emitting `led` of its light) or dead.
std::string faults(double offset_hz, bool aggressor_lit, double led = 1.0) {
  std::string f =
      "faults=[{kind: dead_detector, module: 2, pair: 9}, {kind: vco_drift, "
      "module: 2, offset_hz: " +
      std::to_string(offset_hz) + "}";
  if (!aggressor_lit) f += ", {kind: dead_led, module: 2, pair: 9}";
  if (led != 1.0)
    f += ", {kind: degraded_led, module: 2, pair: 9, factor: " + std::to_string(led) + "}";
  return f + "]";
}

struct Victim {
  std::vector<double> t_s, v;
  std::string hash;
};

// The victim's ADC samples of a run (time, sampled analog out).
Victim run(const scenario::Scenario& s, const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("skinsim_foreign_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    traces::OutputDir o(dir);
    run_cosimulation(s, {}, &o);
    o.commit();
  }
  const traces::SignalTrace t = traces::read_signal_trace(dir / "adc_samples.csv");
  Victim out;
  const auto col = [&](const char* c) { return t.columns[static_cast<std::size_t>(t.find(c))]; };
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (col("module").number(r) == kVictim && col("pair").number(r) == kPair) {
      out.t_s.push_back(col("time_ns").number(r) * 1e-9);
      out.v.push_back(col("sampled_V").number(r));
    }
  out.hash = traces::trace_sha256(dir);
  fs::remove_all(dir);
  return out;
}

// The bench's victim at `t_s`: its own light and module 2's through the box at the start
// pose (the run's optics and calibration), module 2 dark and free-running at its f0 +
// offset_hz, its LED lit (emitting `led` of its light) or not.
std::vector<double> bench(const scenario::Scenario& s, double offset_hz, bool aggressor_lit,
                          const std::vector<double>& t_s, double led = 1.0) {
  const auto model = compile(s, s.sim.fidelity);
  const hw::HardwareModel& h = *model->hardware;
  const hw::SkinLayout layout(s.hardware.layout, s.arm.geometry);
  models::World world(s.world, s.arm.geometry);
  const models::JointAngles q =
      models::from_degrees(s.host.start_theta1_deg, s.host.start_theta2_deg);
  world.set_arm_pose(q);
  const auto pose = [&](int module) {
    return layout.pose(world.kinematics(), q, layout.site(module, kPair).index);
  };
  const hw::PairPose v = pose(kVictim), a = pose(kAggressor);
  const double r = h.calibration.responsivity_a;
  const double own_a =
      r * h.optics.coupling(world, v.led, v.detector, models::kRayAll, false).total();
  const double full_a = r * h.optics.coupling(world, a.led, v.detector).total();
  EXPECT_GT(full_a, 2.0 * h.calibration.lock_threshold_a);  // the scenario's premise
  const double foreign_a = led * full_a;
  hw::ModuleParams agg = h.receivers[kAggressor].module;
  agg.f0_hz += offset_hz;
  const hw::ReceiverParams& p = h.receivers[kVictim].params;
  hw::ReceiverInput in = hw::receiver_input(s.hardware.optics, own_a);
  if (aggressor_lit)
    for (double t : hw::circuit_pulse_times_s(h.receivers[kAggressor].params, agg, {}, t_s.back()))
      in.foreign.push_back({t, t + p.pulse_width_s, foreign_a});
  return hw::circuit_victim_trace(p, h.receivers[kVictim].module, in, t_s).analog_out_v;
}

// Largest |a - b| over the samples from kFromS on, in counts.
double worst_counts(const std::vector<double>& t_s, const std::vector<double>& a,
                    const std::vector<double>& b) {
  double w = 0.0;
  for (std::size_t i = 0; i < t_s.size(); ++i)
    if (t_s[i] >= kFromS) w = std::max(w, std::abs(a[i] - b[i]) / kLsbV);
  return w;
}

// (a) Module 2 drifted to 50 Hz above module 0's 9.0 kHz, inside the capture range: the
// run's victim differs from the run with module 2's LED dead by what the bench says.
TEST(ForeignLight, RatesInsideTheCaptureRangeFollowTheBench) {
  const double offset = -1150.0;  // 10.2 kHz -> 9.05 kHz
  const scenario::Scenario lit = shared({faults(offset, true)}),
                           dark = shared({faults(offset, false)});
  const Victim run_lit = run(lit, "a_lit"), run_dark = run(dark, "a_dark");
  ASSERT_GT(run_lit.t_s.size(), 20u);
  ASSERT_EQ(run_lit.t_s, run_dark.t_s);
  const std::vector<double> bench_lit = bench(lit, offset, true, run_lit.t_s),
                            bench_dark = bench(dark, offset, false, run_lit.t_s);
  const double effect = worst_counts(run_lit.t_s, bench_lit, bench_dark);
  const double cosim_effect = worst_counts(run_lit.t_s, run_lit.v, run_dark.v);
  const double lit_err = worst_counts(run_lit.t_s, run_lit.v, bench_lit);
  const double dark_err = worst_counts(run_lit.t_s, run_dark.v, bench_dark);
  // Measured: the light moves the victim by 32.7 counts in both; the co-simulation is within
  // 0.0005 count of the bench lit and 0.006 dark.
  EXPECT_GT(effect, 10.0);
  EXPECT_NEAR(cosim_effect, effect, 0.2);
  EXPECT_LT(lit_err, 0.1);
  EXPECT_LT(dark_err, 0.1);
}

// (b) Module 2 drifted 6.2 kHz above module 0: the light changes the victim's samples by
// what the bench says and no more: at the full 2.3 times the lock threshold still about 11
// counts (the beat's harmonics: docs/interference.md), with the LED at 5 % (0.12 times the
// lock threshold) under 1 count. Within 1 count of the bench (the aggressor's detector goes
// dark at the first select latch, not at t = 0 as on the bench: the step shifts its VCO's
// phase a little, and at 6.2 kHz from the victim the beat's phase with it).
TEST(ForeignLight, RatesFarApartChangeWhatTheBenchSays) {
  const double offset = 5000.0;  // 10.2 kHz -> 15.2 kHz
  for (double led : {1.0, 0.05}) {
    const scenario::Scenario lit = shared({faults(offset, true, led)}),
                             dark = shared({faults(offset, false, led)});
    const Victim run_lit = run(lit, "b_lit"), run_dark = run(dark, "b_dark");
    const std::vector<double> bench_lit = bench(lit, offset, true, run_lit.t_s, led),
                              bench_dark = bench(dark, offset, false, run_lit.t_s, led);
    const double effect = worst_counts(run_lit.t_s, bench_lit, bench_dark);
    const double cosim_effect = worst_counts(run_lit.t_s, run_lit.v, run_dark.v);
    const double err = worst_counts(run_lit.t_s, run_lit.v, bench_lit);
    // Measured: full light 11.50 counts on the bench, 11.31 in the run, 0.67 apart; at 5 %
    // 0.55 and 0.55, 0.05 apart.
    EXPECT_LT(cosim_effect, effect + 0.5) << "LED x " << led;
    EXPECT_LT(err, 1.0) << "LED x " << led;
    if (led < 1.0) {
      EXPECT_LT(cosim_effect, 1.0);
    }
  }
}

// (c) Light both ways (no fault: module 0 also lights module 2), run twice: the same traces;
// the victim's samples are not those with module 2's LED dead.
TEST(ForeignLight, MutualLightIsDeterministic) {
  const scenario::Scenario both = shared({"sim.max_time=15 ms"});
  const Victim first = run(both, "c1"), again = run(both, "c2");
  EXPECT_EQ(first.hash, again.hash);
  const scenario::Scenario dark =
      shared({"sim.max_time=15 ms", "faults=[{kind: dead_led, module: 2, pair: 9}]"});
  const Victim without = run(dark, "c3");
  ASSERT_EQ(first.t_s, without.t_s);
  EXPECT_GT(worst_counts(first.t_s, first.v, without.v), 1.0);
}

}  // namespace
}  // namespace skinsim::scheduler
