// The envelope tables' node slopes kept per table: rises_at_ambients with them gives the
// same bits as the slope-free interpolation (v1_rise / v2_rise), and they follow the table
// when prepared again after a change.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "skinsim/hardware_models/envelope_tables.h"

namespace env = skinsim::hardware_models::envelope;

namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// A table shaped like the real ones (rising in pulse, with a knee and a flat part, falling
// with ambient) with random wiggles, so that some node slopes are clamped to 0.
env::EnvelopeTables synthetic_tables(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> wiggle(-0.02, 0.02);
  env::EnvelopeTables t;
  t.lock_threshold_a = 3e-8;
  for (double r : {0.0, 0.125, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 8.0, 16.0, 64.0})
    t.pulse_grid_a.push_back(r * t.lock_threshold_a);
  t.ambient_grid_a = {0.0, 1e-6, 2e-6, 4e-6, 8e-6, 16e-6};
  for (double amb : t.ambient_grid_a)
    for (double ip : t.pulse_grid_a) {
      const double x = ip / t.lock_threshold_a;
      const double knee = x < 1.0 ? 0.1 * x : 0.1 + 0.8 * (1.0 - 1.0 / x);
      t.v1_rise_v.push_back(knee / (1.0 + amb * 1e5) + wiggle(rng));
      t.v2_rise_v.push_back(2.0 * knee - amb * 1e4 + wiggle(rng));
    }
  return t;
}

// rises_at_ambients against v1_rise / v2_rise, bit for bit, at random points (on and off
// the grid, outside it, and with the ripple's three ambients).
void expect_same_as_interpolation(const env::EnvelopeTables& t, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pulse(-0.1 * t.pulse_grid_a.back(),
                                               1.1 * t.pulse_grid_a.back());
  std::uniform_real_distribution<double> ambient(-1e-6, 18e-6);
  for (int k = 0; k < 3000; ++k) {
    double ip = pulse(rng);
    if (k % 7 == 0) ip = t.pulse_grid_a[static_cast<std::size_t>(k) % t.pulse_grid_a.size()];
    if (k % 11 == 0) ip = 0.3 * ip;  // the low end, where the knee is
    const double amb = ambient(rng), r = 0.25e-6;
    const double ambients[3] = {amb, amb + r, amb - r};
    double e1[3], e2[3];
    t.rises_at_ambients(ip, ambients, 3, e1, e2);
    for (int j = 0; j < 3; ++j) {
      ASSERT_EQ(bits(e1[j]), bits(t.v1_rise(ip, ambients[j]))) << ip << " " << ambients[j];
      ASSERT_EQ(bits(e2[j]), bits(t.v2_rise(ip, ambients[j]))) << ip << " " << ambients[j];
    }
  }
}

}  // namespace

TEST(EnvelopeTables, KeptSlopesGiveTheInterpolationsBits) {
  std::mt19937_64 rng(17);
  for (int table = 0; table < 5; ++table) {
    env::EnvelopeTables t = synthetic_tables(rng);
    expect_same_as_interpolation(t, rng);  // no slopes kept: computed at each node
    t.prepare_slopes();
    ASSERT_EQ(t.v1_pulse_slope_v.size(), t.v1_rise_v.size());
    ASSERT_EQ(t.v2_pulse_slope_v.size(), t.v2_rise_v.size());
    expect_same_as_interpolation(t, rng);
  }
}

TEST(EnvelopeTables, SlopesFollowTheTableWhenPreparedAgain) {
  std::mt19937_64 rng(23);
  env::EnvelopeTables t = synthetic_tables(rng);
  t.prepare_slopes();
  const std::vector<double> before = t.v1_pulse_slope_v;
  for (double& v : t.v1_rise_v) v *= 1.5;  // a new table
  for (double& v : t.v2_rise_v) v -= 0.1;
  t.prepare_slopes();
  EXPECT_NE(before, t.v1_pulse_slope_v);
  expect_same_as_interpolation(t, rng);
}
