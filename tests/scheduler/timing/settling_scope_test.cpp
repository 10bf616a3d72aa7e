// The settling bound's scope at circuit fidelity (docs/timing.md, "The scope"): the sample
// the old bound missed (rectangle, 10 s: module 4 pair 8 at t = 8.938 s, 14.34 counts against
// 10.10), rebuilt from its causes. The optics: a tail pair of module 4 looking along the upper
// arm at theta2 near 50 deg gets far more light than any range-table target, obstacle or no
// obstacle. The receiver: module 4's circuit from a dark pair to that light sat, in the window
// and in steady state alike, 14.5 counts from the tables' flat value beyond their old top
// (64x lock). The tables now reach the module's light ceiling, so the circuit's settled value
// follows it there; the bound must cover what is left.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/hardware_model.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/timing_settling.h"

namespace skinsim::scheduler::timing {
namespace {

namespace hw = skinsim::hardware_models;

TEST(SettlingScope, SelfViewOfTheTailPairStaysWithinTheCircuitBound) {
  auto sc = scenario::load_scenario_or_throw(std::string(SKINSIM_SOURCE_DIR) +
                                             "/scenarios/paper/rectangle.yaml");
  sc.sim.fidelity = hw::Fidelity::kCircuit;
  const hw::HardwareModel hwm =
      hw::compile_hardware(sc.hardware, sc.arm.geometry, sc.sim.fidelity, sc.sim.seed);
  const double lsb = hw::Adc(sc.hardware.adc).lsb_v(), lock = hwm.calibration.lock_threshold_a;

  // The pose of the run at that sample, the box far away: the light is the arm's own.
  sc.world.obstacles.at(0).x_m = 5.0;
  models::World world(sc.world, sc.arm.geometry);
  const hw::SkinLayout layout(sc.hardware.layout, sc.arm.geometry);
  const models::JointAngles q{0.7638, 0.8687};
  const double pulse_a =
      hw::pulse_photocurrents(hwm.optics, layout, world, q, hwm.calibration.responsivity_a)
          .at(static_cast<std::size_t>(layout.site(4, 8).index));
  double range_top = 0;
  for (const auto& row : hwm.calibration.range_table)
    range_top = std::max(range_top, row.photocurrent_a / sc.hardware.optics.calibration_albedo);
  const hw::ReceiverModel& model = hwm.receivers.at(4);
  std::printf(
      "module 4 pair 8 at theta2 %.2f deg: %.4g uA = %.0f x lock (range table's "
      "strongest at albedo 1 %.3g uA, tables' top %.3g uA)\n",
      q.theta2_rad * 180 / std::numbers::pi, pulse_a * 1e6, pulse_a / lock, range_top * 1e6,
      model.tables->pulse_grid_a.back() * 1e6);
  // Beyond everything the old scope held (64 x lock, the range table), within the tables.
  EXPECT_GT(pulse_a, 2 * std::max(64 * lock, range_top));
  EXPECT_GE(model.tables->pulse_grid_a.back(), pulse_a);

  // The module bench: dark (the pair before saw nothing) for a poll's worth, then that light.
  const hw::OpticsParams& op = sc.hardware.optics;
  auto rx = hw::make_receiver(model, hw::receiver_input(op, 0.0));
  const double latch_s = 0.0224;
  rx->advance_to(latch_s);
  rx->set_input(hw::receiver_input(op, pulse_a));
  const double settled = rx->settled_analog_out_v();
  double in_window = 0, steady = 0;
  for (double u = 1.252e-3; u <= 20e-3; u += 5e-6) {
    rx->advance_to(latch_s + u);
    const double e = std::abs(rx->analog_out_v() - settled) / lsb;
    if (u <= 2.252e-3) in_window = std::max(in_window, e);
    if (u >= 10e-3) steady = std::max(steady, e);
  }
  const SettlingBound b = settling_bound(sc, SimTime::us(1252), "window", 2.0, 2);
  std::printf(
      "worst |out - settled| 1252-2252 us after the latch %.2f counts, 10-20 ms after "
      "%.2f counts; bound %.2f (steady %.2f)\n",
      in_window, steady, b.bound_counts, b.steady_counts);
  // The tables' settled value is the circuit's own there now: within 2 counts in the window
  // and in steady state (14.45 and 14.58 against the old tables' flat end).
  EXPECT_LT(in_window, 2.0);
  EXPECT_LT(steady, 2.0);
  EXPECT_LE(in_window, b.bound_counts);
  EXPECT_LE(steady, b.steady_counts);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
