// Foreign light (ReceiverInput.foreign) in the circuit receiver, against independent
// references: a foreign train coincident with the module's own pulses must act exactly
// like a larger own pulse photocurrent (the phototransistor only sees the sum), and a
// train whose harmonics cannot mix to DC with the detector's reference must leave the
// output almost unchanged (bound from the filters' attenuation at the mixing frequencies).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"

namespace hm = skinsim::hardware_models;

namespace {

// Reference parameters with a fixed IC4 gain (no calibration runs needed).
hm::ReceiverParams params() {
  hm::ReceiverParams p;
  p.out_gain = 114.0;
  return p;
}

}  // namespace

TEST(ReceiverForeign, CoincidentTrainEqualsLargerOwnPulse) {
  const hm::ReceiverParams p = params();
  const hm::ModuleParams m;
  const double own_a = 1.76e-7, extra_a = 0.5 * own_a;  // nominal level: limiter saturated
  hm::ReceiverInput bigger;
  bigger.pulse_photocurrent_a = own_a + extra_a;
  bigger.ambient_a = p.calibration_ambient_a;
  // Run A: the own pulse carries own + extra; record when its one-shot fires.
  constexpr double kSampleS = 10e-6, kEndS = 3e-3;
  hm::CircuitReceiver a(p, m, bigger);
  std::vector<double> out_a, starts;
  if (a.pulses_fired() > 0) starts.push_back(a.last_pulse_start_s());  // fired at t = 0
  for (int k = 1; k * kSampleS <= kEndS + 1e-12; ++k) {
    const long before = a.pulses_fired();
    a.advance_to(k * kSampleS);
    ASSERT_LE(a.pulses_fired() - before, 1);
    if (a.pulses_fired() > before) starts.push_back(a.last_pulse_start_s());
    out_a.push_back(a.analog_out_v());
  }
  ASSERT_GT(starts.size(), 25u);
  // Run B: own pulse carries own only; the extra comes as foreign light at A's pulse times.
  hm::ReceiverInput split = bigger;
  split.pulse_photocurrent_a = own_a;
  for (double t : starts) split.foreign.push_back({t, t + p.pulse_width_s, extra_a});
  hm::CircuitReceiver b(p, m, split);
  // Run C: own only, no foreign light (shows the extra light matters).
  hm::ReceiverInput own = split;
  own.foreign.clear();
  hm::CircuitReceiver c(p, m, own);
  double worst_v = 0.0, effect_v = 0.0;
  for (std::size_t k = 0; k < out_a.size(); ++k) {
    b.advance_to((k + 1) * kSampleS);
    c.advance_to((k + 1) * kSampleS);
    worst_v = std::max(worst_v, std::abs(b.analog_out_v() - out_a[k]));
    effect_v = std::max(effect_v, std::abs(c.analog_out_v() - out_a[k]));
  }
  EXPECT_EQ(b.pulses_fired(), a.pulses_fired());
  EXPECT_GT(effect_v, 0.2) << "the extra light should move analog out by far more than the bound";
  // Same equations; only the integrator's stops differ (foreign edges): solver tolerance.
  EXPECT_LT(worst_v, 1e-3);
  RecordProperty("worst_mv", std::to_string(1e3 * worst_v));
}

TEST(ReceiverForeign, EvenHarmonicTrainLeavesOutputAlmostUnchanged) {
  // Weak light (a quarter of the lock level), so the chain is close to linear and the
  // foreign light's effect is the filters' response to its mixing products. A train at
  // 2 f0 has only even harmonics of f0 (2k f0); the detector reference r_O is a square
  // wave with odd harmonics only, so no product falls at DC; the nearest are at the VCO
  // frequency (~f0). There the pin-1 RC (corner 1 / (2 pi R3 C3)) and IC4's second-order
  // Butterworth pass |H_RC(f0)| |H_IC4(f0)|. Bound: that attenuation times the coherent
  // effect (the same light added to the own pulse), with a 10x allowance for the
  // remaining nonlinearity of the Ebers-Moll front end and the tanh stages.
  const hm::ReceiverParams p = params();
  const hm::ModuleParams m;
  const double own_a = 1.1e-8;
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = own_a;
  in.ambient_a = p.calibration_ambient_a;
  hm::ReceiverInput with_foreign = in;
  const double period_s = 1.0 / (2.0 * m.f0_hz);
  for (double t = 0.3e-3; t < 6e-3; t += period_s)
    with_foreign.foreign.push_back({t, t + p.pulse_width_s, own_a});
  hm::ReceiverInput coherent = in;
  coherent.pulse_photocurrent_a = 2.0 * own_a;
  hm::CircuitReceiver quiet(p, m, in), noisy(p, m, with_foreign), doubled(p, m, coherent);
  double mean_quiet = 0.0, mean_noisy = 0.0, mean_doubled = 0.0, worst_v = 0.0;
  int n = 0;
  for (int k = 1; k <= 1000; ++k) {
    const double t = 1e-3 + 5e-6 * k;  // after 1 ms of settling, 5 ms
    quiet.advance_to(t);
    noisy.advance_to(t);
    doubled.advance_to(t);
    mean_quiet += quiet.analog_out_v();
    mean_noisy += noisy.analog_out_v();
    mean_doubled += doubled.analog_out_v();
    worst_v = std::max(worst_v, std::abs(noisy.analog_out_v() - quiet.analog_out_v()));
    ++n;
  }
  mean_quiet /= n;
  mean_noisy /= n;
  mean_doubled /= n;
  const double coherent_v = std::abs(mean_doubled - mean_quiet);
  ASSERT_GT(coherent_v, 0.05);
  const double f_rc = 1.0 / (2.0 * std::numbers::pi * p.r3_ohm * p.c3_f);
  const double h_rc = 1.0 / std::sqrt(1.0 + std::pow(m.f0_hz / f_rc, 2));
  const double h_ic4 = 1.0 / std::sqrt(1.0 + std::pow(m.f0_hz / p.out_corner_hz, 4));
  const double bound_v = 10.0 * h_rc * h_ic4 * coherent_v;
  EXPECT_LT(std::abs(mean_noisy - mean_quiet), bound_v)
      << "coherent effect " << coherent_v << " V, attenuation " << h_rc * h_ic4;
  EXPECT_LT(worst_v, bound_v);
  RecordProperty("bound_mv", std::to_string(1e3 * bound_v));
  RecordProperty("worst_mv", std::to_string(1e3 * worst_v));
  RecordProperty("mean_mv", std::to_string(1e3 * (mean_noisy - mean_quiet)));
}
