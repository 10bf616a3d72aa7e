// The envelope tables' pulse grid reaches a module's light ceiling: above the base 64x lock it
// is doubled on, the extended tables hold the circuit's own steady state there (against
// circuit_steady_state at seeded random points off the grid, on module 4's tables and
// module 0's), and a receiver given a pulse beyond its tables refuses it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver_model.h"

namespace hm = skinsim::hardware_models;
namespace env = skinsim::hardware_models::envelope;

namespace {

hm::ReceiverParams params() {
  hm::ReceiverParams p;
  p.out_gain = 114.0;  // fixed IC4 gain: no calibration runs
  return p;
}

hm::ModuleParams module_at(double f0_hz) {
  hm::ModuleParams m;
  m.f0_hz = f0_hz;
  return m;
}

}  // namespace

TEST(EnvelopePulseRange, GridDoublesOnToTheBrightestLight) {
  const std::vector<double> base = env::pulse_grid_rel_for(0);
  EXPECT_EQ(base.back(), env::kBaseTablePulseRel);
  EXPECT_EQ(env::pulse_grid_rel_for(64), base);
  std::vector<double> to256 = base;
  to256.push_back(128);
  to256.push_back(256);
  EXPECT_EQ(env::pulse_grid_rel_for(213), to256);  // module 4's self view in the rectangle
  EXPECT_EQ(env::pulse_grid_rel_for(env::kMaxTablePulseRel).back(), env::kMaxTablePulseRel);
  EXPECT_THROW(env::pulse_grid_rel_for(2 * env::kMaxTablePulseRel), skinsim::InputError);
  EXPECT_THROW(env::pulse_grid_rel_for(std::nan("")), skinsim::InputError);
}

// The tables against the circuit's own periodic steady state at random pulses from 64x to
// 256x lock (log-uniform) and random ambients over the base grid (seeded), on the tables of
// module 4 (the tips: their self view reaches 213x lock) and module 0: within two ADC counts
// at analog out, except inside ambient intervals refined to the minimum width (a loss of lock
// within them), where the miss stays within the ends' difference. The base tables held their
// 64x value there: 14-32 counts off.
TEST(EnvelopePulseRange, TablesFollowTheCircuitFrom64To256TimesLock) {
  const hm::ReceiverParams p = params();
  const double lsb = hm::Adc(hm::AdcParams{}).lsb_v();
  const double gain = std::abs(p.out_gain);
  for (double f0 : {11400.0, 9000.0}) {
    const hm::ModuleParams m = module_at(f0);
    const double lock = hm::lock_threshold_photocurrent_a(p, m);
    const auto wide = env::load_tables(p, m, 0, 256 * lock);
    const auto base = env::load_tables(p, m, 0, 0);
    ASSERT_EQ(wide->pulse_grid_a.back(), 256 * lock);
    std::mt19937_64 rng(20261225 + static_cast<std::uint64_t>(f0));
    std::uniform_real_distribution<double> log2_rel(6.0, 8.0), ambient(0.0, 16e-6);
    double worst = 0, worst_base = 0;
    int in_cliffs = 0;
    for (int k = 0; k < 24; ++k) {
      const double ip = std::exp2(log2_rel(rng)) * lock, amb = ambient(rng);
      const env::CircuitSteadyState s = env::circuit_steady_state(p, m, ip, amb);
      const double rise = s.v1_mean_v - p.v1_quiescent_v;
      const double miss = gain * std::abs(wide->v1_rise(ip, amb) - rise) / lsb;
      worst_base = std::max(worst_base, gain * std::abs(base->v1_rise(ip, amb) - rise) / lsb);
      // Within an ambient interval refined down to the minimum width (the loss of lock near
      // 9-10 uA) the cubic can miss by up to the ends' difference (envelope_tables.h).
      const std::vector<double>& grid = wide->ambient_grid_a;
      const auto i = static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), amb) -
                                              grid.begin() - 1);
      const double ends =
          gain * std::abs(wide->v1_rise(ip, grid[i]) - wide->v1_rise(ip, grid[i + 1])) / lsb;
      if (grid[i + 1] - grid[i] <= 1.001 * env::kTableMinAmbientStep_a &&
          ends > env::kTableRefineOut_v / lsb) {
        ++in_cliffs;
        EXPECT_LE(miss, ends + 2.0) << f0 << " Hz: " << ip / lock << " x lock, " << amb * 1e6;
        continue;
      }
      worst = std::max(worst, miss);
      EXPECT_LE(miss, 2.0) << f0 << " Hz: " << ip / lock << " x lock, " << amb * 1e6 << " uA";
    }
    std::printf(
        "f0 %.0f Hz: pulse grid %zu nodes to %.0f x lock, ambient grid %zu nodes; worst "
        "%.3f counts outside the %d points in loss-of-lock intervals (base tables' flat "
        "edge: %.2f)\n",
        f0, wide->pulse_grid_a.size(), wide->pulse_grid_a.back() / lock,
        wide->ambient_grid_a.size(), worst, in_cliffs, worst_base);
    RecordProperty("worst_counts_" + std::to_string(static_cast<int>(f0)), std::to_string(worst));
  }
}

TEST(EnvelopePulseRange, ReceiverRefusesPulseBeyondItsTables) {
  const hm::ReceiverParams p = params();
  const hm::ModuleParams m = module_at(11400.0);
  const double lock = hm::lock_threshold_photocurrent_a(p, m);
  auto rx = env::make_envelope_receiver(p, m, env::load_tables(p, m, 0));
  hm::ReceiverInput in;
  in.ambient_a = 2e-6;
  in.pulse_photocurrent_a = 60 * lock;
  EXPECT_NO_THROW(rx->set_input(in));
  in.pulse_photocurrent_a = 100 * lock;
  try {
    rx->set_input(in);
    ADD_FAILURE() << "no error beyond the tables";
  } catch (const skinsim::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pulse photocurrent"), std::string::npos) << what;
    EXPECT_NE(what.find("11400"), std::string::npos) << what;  // which module
    EXPECT_NE(what.find("x lock"), std::string::npos) << what;
  }
  auto wide = env::make_envelope_receiver(p, m, env::load_tables(p, m, 0, 100 * lock));
  EXPECT_NO_THROW(wide->set_input(in));
  // A bench receiver's tables reach its own initial input.
  EXPECT_NO_THROW(hm::make_receiver(p, m, hm::Fidelity::kEnvelope, in));
}
