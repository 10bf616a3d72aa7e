// The module-interference bench (hardware_models/interference.h) against independent
// references: closed-form VCO edges, bit-exact reproduction without foreign light, the
// linearity of a small interferer, the detector's and IC4's filter responses for the beat,
// and the receiver driven directly with the summed photocurrent for an in-phase aggressor.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/optics.h"

namespace skinsim::hardware_models {
namespace {

constexpr double kLsbV = 5.0 / 256.0;

// A bench with a given foreign photocurrent and a given own photocurrent of the victim.
InterferenceParams given_light(double own_a, double foreign_a, double df_hz) {
  InterferenceParams p;
  p.coupling = CouplingSource::kPhotocurrent;
  p.foreign_photocurrent_a = foreign_a;
  p.victim_signal.source = own_a > 0.0 ? SignalSource::kPhotocurrent : SignalSource::kNone;
  p.victim_signal.photocurrent_a = own_a;
  p.rates = RateSource::kDf;
  p.df_hz = df_hz;
  return p;
}

// Amplitude of the component at f_hz of (with - baseline) analog out over samples in
// [t0, t0 + whole periods of f_hz], by a direct DFT (volts).
double component_v(const InterferenceResult& r, double f_hz, double t0_s, double window_s) {
  const double periods = std::floor(window_s * f_hz);
  const double t1 = t0_s + periods / f_hz;
  std::complex<double> sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < r.baseline.t_s.size(); ++i) {
    const double t = r.baseline.t_s[i];
    if (t < t0_s || t >= t1) continue;
    const double d = r.with_aggressor.analog_out_v[i] - r.baseline.analog_out_v[i];
    sum += d * std::polar(1.0, -2.0 * std::numbers::pi * f_hz * t);
    ++n;
  }
  return 2.0 * std::abs(sum) / n;
}

TEST(InterferenceBench, PulseTimesOfAFreeRunningVcoAreClosedForm) {
  // No light at all: the loop filter stays at rest, so the VCO runs at exactly f0 and its
  // rising edges are at (k - phase0) / f0.
  ReceiverParams rp;
  rp.out_gain = 100.0;
  const ModuleParams m{10300.0, 0.3};
  const ReceiverInput none;
  const auto t = circuit_pulse_times_s(rp, m, none, 2e-3);
  ASSERT_EQ(t.size(), static_cast<std::size_t>(std::floor(2e-3 * m.f0_hz + m.phase0)));
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(t[k], (static_cast<double>(k + 1) - m.phase0) / m.f0_hz, 1e-9) << k;
  // Phase 0 fires at t = 0 too.
  const auto t0 = circuit_pulse_times_s(rp, {10300.0, 0.0}, none, 1e-3);
  ASSERT_FALSE(t0.empty());
  EXPECT_EQ(t0.front(), 0.0);
  EXPECT_NEAR(t0[5], 5.0 / 10300.0, 1e-9);
}

TEST(InterferenceBench, ZeroCouplingGivesZeroErrorBitExactly) {
  HardwareParams hw;
  const models::ArmParams arm;
  const models::WorldParams world;
  // A pose where nothing faces (optics coupling 0) and a facing pose scaled to 0.
  InterferenceParams a;
  a.theta2_deg = 90.0;
  a.victim_signal.source = SignalSource::kTarget;
  a.duration = SimTime::ms(8);
  a.settle = SimTime::ms(3);
  InterferenceParams b = a;
  b.theta2_deg = 153.0;
  b.coupling_scale = 0.0;
  b.rates = RateSource::kDf;
  b.df_hz = 700.0;
  for (const InterferenceParams& p : {a, b}) {
    const InterferenceResult r = run_interference(p, hw, arm, world, 1);
    EXPECT_EQ(r.foreign_photocurrent_a, 0.0);
    EXPECT_EQ(r.with_aggressor.analog_out_v, r.baseline.analog_out_v);
    EXPECT_EQ(r.with_aggressor.vco_hz, r.baseline.vco_hz);
    EXPECT_EQ(r.with_aggressor.digital_out, r.baseline.digital_out);
    const InterferenceMetrics m = interference_metrics(r, hw.adc);
    EXPECT_EQ(m.error_counts_max, 0.0);
    EXPECT_EQ(m.vco_pull_hz, 0.0);
    EXPECT_EQ(m.false_digital + m.missed_digital + m.false_analog + m.missed_analog, 0);
    // The victim does read its target (the baseline is not trivially empty).
    EXPECT_LT(m.baseline_code_mean, 200.0);
  }
}

TEST(InterferenceBench, FacingPairsAreFoundAndCoupleAboveTheLockThreshold) {
  HardwareParams hw;
  const models::ArmParams arm;
  models::WorldParams world;
  InterferenceParams p;
  p.theta2_deg = 153.0;
  const InterferenceGeometry g = interference_geometry(p, hw, arm, world, 1);
  // Brute force over all 16 x 16 pairs with the optics directly.
  const Optics optics(hw.optics, hw.layout, 1);
  const SkinLayout layout(hw.layout, arm.geometry);
  models::World w(world, arm.geometry);
  const auto q = models::from_degrees(0.0, 153.0);
  double best = 0.0;
  int bv = -1, ba = -1;
  for (int vp = 0; vp < 16; ++vp)
    for (int ap = 0; ap < 16; ++ap) {
      std::vector<int> lit(5, -1);
      lit[2] = ap;
      const double c =
          foreign_couplings(optics, layout, w, q, layout.site(0, vp).index, lit)[2].total();
      if (c > best) best = c, bv = vp, ba = ap;
    }
  ASSERT_GT(best, 0.0);
  EXPECT_EQ(g.victim_pair, bv);
  EXPECT_EQ(g.aggressor_pair, ba);
  EXPECT_DOUBLE_EQ(g.coupling_direct_per_m2 + g.coupling_reflected_per_m2, best);
  EXPECT_FALSE(g.within_joint_limits);  // 153 deg is past the 135 deg elbow limit
  // The direct view follows the optics' closed form I(theta_a) cos(beta) / r^2.
  const PairPose led = layout.pose(w.kinematics(), q, layout.site(2, ba).index);
  const PairPose det = layout.pose(w.kinematics(), q, layout.site(0, bv).index);
  const Eigen::Vector3d v = det.detector.position - led.led.position;
  const double r = v.norm();
  const double cos_a = led.led.normal.dot(v / r), cos_b = -det.detector.normal.dot(v / r);
  EXPECT_NEAR(g.coupling_direct_per_m2, optics.intensity_per_sr(std::acos(cos_a)) * cos_b / (r * r),
              1e-9 * g.coupling_direct_per_m2);
}

TEST(InterferenceBench, ErrorGrowsWithCouplingAndIsLinearWhenSmall) {
  HardwareParams hw;
  const models::ArmParams arm;
  const models::WorldParams world;
  std::vector<double> amp;
  const double df = 1000.0;
  for (double foreign_a : {2.5e-9, 5e-9, 10e-9, 20e-9, 80e-9}) {
    InterferenceParams p = given_light(200e-9, foreign_a, df);
    p.settle = SimTime::ms(3);
    p.duration = SimTime::ms(9);
    p.sample_period = SimTime::us(5);
    const InterferenceResult r = run_interference(p, hw, arm, world, 1);
    const double fb = r.aggressor_mean_hz - r.with_aggressor.mean_vco_hz;
    amp.push_back(component_v(r, fb, 3e-3, 6e-3));
    const InterferenceMetrics m = interference_metrics(r, hw.adc);
    if (amp.size() > 1) {
      EXPECT_GT(m.error_counts_max, 0.5 * amp.back() / kLsbV);
    }
  }
  for (std::size_t i = 1; i < amp.size(); ++i) EXPECT_GT(amp[i], amp[i - 1]) << i;
  // Small interferers superpose linearly: doubling the light doubles the beat.
  EXPECT_NEAR(amp[1] / amp[0], 2.0, 0.1);
  EXPECT_NEAR(amp[2] / amp[1], 2.0, 0.1);
}

// The beat at f_b = f_aggressor - f_victim reaches analog out through the quadrature
// detector's RC (pin 1: C3 de1/dt = gm v_in r_O - e1/R3, corner 1/(2 pi R3 C3)) and IC4's
// second-order Butterworth (|H|^2 = 1/(1 + (f/fc)^4)). The victim sees only the foreign
// light (no own signal), which is linear at this level: the fundamental of the pulse train
// at f_a times the fundamental 4/pi of r_O at f_v gives a term at f_b of fixed amplitude,
// so the beat's amplitude ratio between two df is the ratio of the two filters' magnitudes
// at the two beat frequencies (with the aggressor's frequency fixed). IC4's offset is moved to 2.5
// V (gain fixed) so the beat is not clipped by the 5 V clamp. Checked for two IC4 corners.
TEST(InterferenceBench, BeatAmplitudeFollowsTheOutputFilters) {
  const models::ArmParams arm;
  const models::WorldParams world;
  for (double corner_hz : {1600.0, 800.0}) {
    HardwareParams hw;
    hw.receiver.out_offset_v = 2.5;
    hw.receiver.out_gain = 114.0;
    hw.receiver.out_corner_hz = corner_hz;
    const ReceiverParams& rp = hw.receiver;
    const double f_rc = 1.0 / (2.0 * std::numbers::pi * rp.r3_ohm * rp.c3_f);
    auto filters = [&](double f) {
      return 1.0 / std::sqrt(1.0 + std::pow(f / f_rc, 2)) /
             std::sqrt(1.0 + std::pow(f / rp.out_corner_hz, 4));
    };
    std::vector<double> measured, predicted;
    for (double df : {400.0, 1000.0, 1600.0, 2400.0, 3200.0}) {
      // The aggressor stays at 10.2 kHz (the victim's f0 moves), so the front end sees the
      // same pulse train in every case.
      hw.modules[0].f0_hz = 10200.0 - df;
      InterferenceParams p = given_light(0.0, 12e-9, df);
      p.settle = SimTime::ms(3);
      p.duration = SimTime::ms(13);
      p.sample_period = SimTime::us(5);
      const InterferenceResult r = run_interference(p, hw, arm, world, 1);
      const double fb = r.aggressor_mean_hz - r.with_aggressor.mean_vco_hz;
      EXPECT_NEAR(fb, df, 0.01 * df);  // this weak light barely pulls the victim
      measured.push_back(component_v(r, fb, 3e-3, 10e-3));
      predicted.push_back(filters(fb));
    }
    for (std::size_t i = 1; i < measured.size(); ++i)
      EXPECT_NEAR(measured[i] / measured[0], predicted[i] / predicted[0],
                  0.03 * predicted[i] / predicted[0])
          << "corner " << corner_hz << " Hz, case " << i;
  }
}

// df = 0 and the aggressor in phase: its pulses coincide with the victim's own LED pulses,
// so the victim must read exactly what a receiver sees whose own pulse carries the sum.
// The aggressor is given that summed light as its own signal so that its VCO follows the
// same trajectory as the reference receiver.
TEST(InterferenceBench, InPhaseAtEqualRateEqualsAddingThePhotocurrent) {
  HardwareParams hw;
  const models::ArmParams arm;
  const models::WorldParams world;
  const double own_a = 100e-9, foreign_a = 60e-9;
  InterferenceParams p = given_light(own_a, foreign_a, 0.0);
  p.aggressor_signal.source = SignalSource::kPhotocurrent;
  p.aggressor_signal.photocurrent_a = own_a + foreign_a;
  p.settle = SimTime::ms(1);
  p.duration = SimTime::ms(6);
  p.sample_period = SimTime::us(25);
  const InterferenceResult r = run_interference(p, hw, arm, world, 1);
  const ReceiverInput summed = receiver_input(hw.optics, own_a + foreign_a);
  const VictimTrace ref = circuit_victim_trace(r.receiver, hw.modules[0], summed, r.baseline.t_s);
  double worst = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < ref.t_s.size(); ++i) {
    worst = std::max(worst, std::fabs(r.with_aggressor.analog_out_v[i] - ref.analog_out_v[i]));
    moved =
        std::max(moved, std::fabs(r.with_aggressor.analog_out_v[i] - r.baseline.analog_out_v[i]));
  }
  EXPECT_LT(worst / kLsbV, 0.05);
  EXPECT_GT(moved / kLsbV, 20.0);  // the added light does move the reading a lot
  EXPECT_NEAR(r.with_aggressor.mean_vco_hz, ref.mean_vco_hz, 0.05);
}

// rates modules: the aggressor's free-running rate is the module table's, measured on its
// pulse train (no own signal: it runs at f0); rates df: victim f0 + df.
TEST(InterferenceBench, AggressorRateFromTheModuleTableOrFromDf) {
  HardwareParams hw;
  hw.modules[2].f0_hz = 10350.0;
  const models::ArmParams arm;
  const models::WorldParams world;
  InterferenceParams p = given_light(0.0, 1e-9, 700.0);
  p.settle = SimTime::ms(1);
  p.duration = SimTime::ms(4);
  const InterferenceResult by_df = run_interference(p, hw, arm, world, 1);
  EXPECT_EQ(by_df.aggressor_f0_hz, 9700.0);
  EXPECT_NEAR(by_df.aggressor_mean_hz, 9700.0, 1.0);
  p.df_hz = 0.0;
  p.rates = RateSource::kModules;
  const InterferenceResult table = run_interference(p, hw, arm, world, 1);
  EXPECT_EQ(table.aggressor_f0_hz, 10350.0);
  EXPECT_NEAR(table.aggressor_mean_hz, 10350.0, 1.0);
  p.df_hz = 5.0;  // the schema refuses df with the table's rates
  EXPECT_THROW(validate_interference(p, hw), InternalError);
}

// Parameters the schema refuses break the bench's invariants (an internal error).
TEST(InterferenceBench, BadParametersBreakInvariants) {
  HardwareParams hw;
  InterferenceParams p;
  p.aggressor_module = 0;
  EXPECT_THROW(validate_interference(p, hw), InternalError);
  p = {};
  p.victim_pair = 16;
  EXPECT_THROW(validate_interference(p, hw), InternalError);
  p = {};
  p.df_hz = -9000.0;
  EXPECT_THROW(validate_interference(p, hw), InternalError);
  p = {};
  p.duration = p.settle;
  EXPECT_THROW(validate_interference(p, hw), InternalError);
}

}  // namespace
}  // namespace skinsim::hardware_models
