// Optical calibration through the receiver: the calibration target at 5 in gives the lock
// threshold, 3 V at 2.5 in, a monotone range table, and black targets sensed closer.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/units.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/optics_calibration.h"

namespace hw = skinsim::hardware_models;
using skinsim::units::in_to_m;

namespace {
const hw::OpticsCalibration& reference() {
  static const hw::OpticsCalibration c =
      hw::calibrate_optics(hw::HardwareParams{}, 0, hw::Fidelity::kEnvelope);
  return c;
}
// Row of the range table at `inches` (the table is on a 1/8 in grid).
const hw::ResponseRow& row_at(double inches) {
  for (const auto& r : reference().range_table)
    if (std::fabs(r.distance_m - in_to_m(inches)) < 1e-9) return r;
  throw std::runtime_error("no row");
}
}  // namespace

TEST(OpticsCalibration, ThresholdAtFiveInchesAndThreeVoltsAtNominal) {
  const auto& c = reference();
  EXPECT_TRUE(c.responsivity_calibrated);
  EXPECT_TRUE(c.gain_calibrated);
  EXPECT_GT(c.lock_threshold_a, 0.0);
  EXPECT_NEAR(row_at(5.0).photocurrent_a / c.lock_threshold_a, 1.0, 1e-9);
  // The optics alone: 2.5 in gives about 4x the 5 in light (1/d^2, spot inside the target
  // at 2.5 in but not quite at 5 in: a little more than 4x).
  EXPECT_GT(c.nominal_coupling_per_m2 / c.calibration_coupling_per_m2, 3.5);
  EXPECT_LT(c.nominal_coupling_per_m2 / c.calibration_coupling_per_m2, 5.5);
}

// The response bench runs under the scenario's ambient light, the same ambient the IC4
// gain is calibrated at: the settled analog out at the nominal distance is 3 V.
TEST(OpticsCalibration, ThreeVoltsAtNominalEnvelope) {
  const hw::Adc adc(hw::AdcParams{});
  EXPECT_NEAR(row_at(2.5).vout_v, 3.0, 2 * adc.lsb_v());
}

// Monotone beyond the near-field peak (below ~0.75 in the spot leaves the detector's
// cone because of the 6 mm LED-detector gap; the table is used from 1 in on).
TEST(OpticsCalibration, RangeTableIsMonotoneBeyondOneInch) {
  const auto& t = reference().range_table;
  ASSERT_GT(t.size(), 10u);
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1].distance_m < in_to_m(1.0) - 1e-9) continue;
    EXPECT_GT(t[i].distance_m, t[i - 1].distance_m);
    EXPECT_LE(t[i].photocurrent_a, t[i - 1].photocurrent_a * (1 + 1e-12));
    EXPECT_GE(t[i].code, t[i - 1].code);  // analog out falls as the obstacle nears
  }
}

TEST(OpticsCalibration, BlackIsSensedCloserThanWhite) {
  const auto& c = reference();
  const hw::HardwareParams hp;
  std::vector<hw::BenchTarget> white, black;
  for (double in : {1.0, 2.0, 3.0, 4.0, 5.0}) {
    white.push_back({in_to_m(in), in_to_m(2.0), 0.8});
    black.push_back({in_to_m(in), in_to_m(2.0), 0.05});
  }
  const hw::Optics optics(hp.optics, hp.layout);
  const hw::ReceiverModel rx =
      hw::compile_receiver(c.receiver, hp.modules[0], hw::Fidelity::kEnvelope);
  const auto w = hw::response_curve(hp, c, rx, white, optics);
  const auto b = hw::response_curve(hp, c, rx, black, optics);
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(b[i].photocurrent_a / w[i].photocurrent_a, 0.05 / 0.8, 1e-12);
    EXPECT_GE(b[i].vout_v, w[i].vout_v);
  }
  // Black at 5 in is far below the threshold: not detected there.
  EXPECT_LT(b.back().photocurrent_a, 0.2 * c.lock_threshold_a);
}

TEST(OpticsCalibration, GivenResponsivityIsKept) {
  hw::HardwareParams hp;
  hp.optics.responsivity_a = 2.0 * reference().responsivity_a;
  const auto c = hw::calibrate_optics(hp, 0, hw::Fidelity::kEnvelope);
  EXPECT_FALSE(c.responsivity_calibrated);
  EXPECT_DOUBLE_EQ(c.responsivity_a, hp.optics.responsivity_a);
  EXPECT_NEAR(c.nominal_photocurrent_a / reference().nominal_photocurrent_a, 2.0, 1e-12);
}
