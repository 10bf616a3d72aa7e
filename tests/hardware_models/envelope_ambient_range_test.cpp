// The envelope tables' ambient grid reaches the scene's brightest light: above the default
// 16 uA it is doubled on, the extended tables hold the circuit's own steady state there
// (against circuit_steady_state at ambients off the grid), the default tables' flat edge
// would not, and a receiver given more ambient than its tables hold refuses it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "skinsim/core/error.h"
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

}  // namespace

TEST(EnvelopeAmbientRange, GridDoublesOnToTheBrightestLight) {
  const std::vector<double> base = {0.0, 1e-6, 2e-6, 4e-6, 8e-6, 16e-6};
  EXPECT_EQ(env::ambient_grid_for(0), base);
  EXPECT_EQ(env::ambient_grid_for(16e-6), base);
  std::vector<double> to64 = base;
  to64.push_back(32e-6);
  to64.push_back(64e-6);
  EXPECT_EQ(env::ambient_grid_for(40e-6), to64);
  EXPECT_EQ(env::ambient_grid_for(env::kMaxTableAmbientA).back(), env::kMaxTableAmbientA);
  EXPECT_THROW(env::ambient_grid_for(2 * env::kMaxTableAmbientA), skinsim::InputError);
  EXPECT_THROW(env::ambient_grid_for(std::nan("")), skinsim::InputError);
}

// The tables against the circuit's own periodic steady state at random ambients over the
// whole extended range (seeded), at pulse nodes (the ambient direction is what is refined):
// within the refinement's tolerance at analog out, except in intervals refined down to the
// minimum width (a loss of lock within them), where the miss stays within the ends'
// difference. The base grid's cubic missed by about 1 V at 10 uA (module 2, 3x lock).
TEST(EnvelopeAmbientRange, TablesFollowTheCircuitAcrossTheAmbientRange) {
  const hm::ReceiverParams p = params();
  hm::ModuleParams m;
  m.f0_hz = 10200;  // module 2's rate
  const auto wide = env::load_tables(p, m, 60e-6);
  const std::vector<double>& grid = wide->ambient_grid_a;
  ASSERT_EQ(grid.back(), 64e-6);
  EXPECT_GT(grid.size(), 8u);  // refined between the base nodes
  const std::size_t np = wide->pulse_grid_a.size();
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> ambient(0.0, 64e-6), near_cliff(8e-6, 12e-6);
  const double gain = std::abs(p.out_gain);
  double worst_v = 0;
  int in_cliff_intervals = 0;
  for (int k = 0; k < 40; ++k) {
    const double amb = k % 2 ? ambient(rng) : near_cliff(rng);
    const std::size_t j = 4 + static_cast<std::size_t>(k) % 10;  // 0.75x to 11x lock
    const double ip = wide->pulse_grid_a[j];
    const env::CircuitSteadyState s = env::circuit_steady_state(p, m, ip, amb);
    const double miss = gain * std::abs(wide->v1_rise(ip, amb) - (s.v1_mean_v - p.v1_quiescent_v));
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), amb) - grid.begin()) -
        1;
    const double ends_v =
        gain * std::abs(wide->v1_rise_v[i * np + j] - wide->v1_rise_v[(i + 1) * np + j]);
    if (grid[i + 1] - grid[i] <= 1.001 * env::kTableMinAmbientStep_a &&
        ends_v > env::kTableRefineOut_v) {
      ++in_cliff_intervals;
      EXPECT_LE(miss, ends_v + env::kTableRefineOut_v) << amb * 1e6 << " uA, pulse node " << j;
    } else {
      worst_v = std::max(worst_v, miss);
      EXPECT_LE(miss, env::kTableRefineOut_v) << amb * 1e6 << " uA, pulse node " << j;
    }
  }
  RecordProperty("worst_outside_cliffs_mv", std::to_string(1e3 * worst_v));
  RecordProperty("points_in_cliff_intervals", std::to_string(in_cliff_intervals));
}

TEST(EnvelopeAmbientRange, ReceiverRefusesAmbientBeyondItsTables) {
  const hm::ReceiverParams p = params();
  const hm::ModuleParams m;
  auto rx = env::make_envelope_receiver(p, m, env::load_tables(p, m, 0));
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = 1e-7;
  in.ambient_a = 15e-6;
  in.ambient_ripple_a = 0.5e-6;
  EXPECT_NO_THROW(rx->set_input(in));
  in.ambient_ripple_a = 2e-6;  // 17 uA at the ripple's crest
  EXPECT_THROW(rx->set_input(in), skinsim::NumericalError);
  auto wide = env::make_envelope_receiver(p, m, env::load_tables(p, m, 20e-6));
  EXPECT_NO_THROW(wide->set_input(in));
}
