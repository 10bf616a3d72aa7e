// The interference bench with a calibration computed once by the caller (a study's) gives
// the bench's own result bit for bit, and the calibration follows the victim module.
#include <gtest/gtest.h>

#include "skinsim/hardware_models/interference_calibration.h"

namespace skinsim::hardware_models {
namespace {

// A short bench whose victim reads a white target and whose aggressor couples through the
// optics at a facing elbow angle (every input of the result enters).
InterferenceParams facing_bench() {
  InterferenceParams p;
  p.victim_signal.source = SignalSource::kTarget;
  p.theta2_deg = 153.0;
  p.coupling_scale = 0.01;
  p.rates = RateSource::kDf;
  p.df_hz = 1200.0;
  p.settle = SimTime::ms(3);
  p.duration = SimTime::ms(5);
  return p;
}

TEST(InterferenceCalibration, GivenCalibrationGivesTheBenchsOwnResult) {
  const HardwareParams hw;
  const models::ArmParams arm;
  const models::WorldParams world;
  const InterferenceParams p = facing_bench();
  const InterferenceResult own = run_interference(p, hw, arm, world, 5);
  const OpticsCalibration cal = calibrate_interference(p, hw, 5);
  const InterferenceResult given = run_interference(p, hw, arm, world, 5, cal);
  EXPECT_EQ(given.responsivity_a, own.responsivity_a);
  EXPECT_EQ(given.receiver.out_gain, own.receiver.out_gain);
  EXPECT_EQ(given.foreign_photocurrent_a, own.foreign_photocurrent_a);
  EXPECT_EQ(given.own_photocurrent_a, own.own_photocurrent_a);
  ASSERT_EQ(given.with_aggressor.analog_out_v.size(), own.with_aggressor.analog_out_v.size());
  for (std::size_t i = 0; i < own.with_aggressor.analog_out_v.size(); ++i)
    EXPECT_EQ(given.with_aggressor.analog_out_v[i], own.with_aggressor.analog_out_v[i]) << i;
  EXPECT_GT(own.foreign_photocurrent_a, 0.0);  // the aggressor's light does enter
}

TEST(InterferenceCalibration, DependsOnTheVictimModule) {
  HardwareParams hw;
  hw.modules[1].f0_hz = 0.8 * hw.modules[0].f0_hz;  // another loop, another IC4 gain
  InterferenceParams p = facing_bench();
  p.victim_module = 0;
  const OpticsCalibration m0 = calibrate_interference(p, hw, 5);
  p.victim_module = 1;
  p.aggressor_module = 2;
  const OpticsCalibration m1 = calibrate_interference(p, hw, 5);
  EXPECT_TRUE(m0.responsivity_a != m1.responsivity_a || m0.out_gain != m1.out_gain);
}

}  // namespace
}  // namespace skinsim::hardware_models
