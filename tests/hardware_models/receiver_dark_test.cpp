// A receiver whose own pair sees nothing (pulse photocurrent exactly 0, no foreign light)
// does not restart CVODE at its LED edges (nothing in its right-hand side jumps there);
// its waveform must still be the circuit's: against a run with a vanishing but non-zero
// pulse current, which stops and restarts at every edge, analog out and v1 agree to solver
// tolerance, and the one-shot fires on the same VCO edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "skinsim/hardware_models/receiver_circuit.h"

namespace hm = skinsim::hardware_models;

TEST(ReceiverDark, NoRestartsWithoutLightAndSameWaveform) {
  hm::ReceiverParams p;
  p.out_gain = 114.0;  // fixed IC4 gain: no calibration runs
  const hm::ModuleParams m;
  hm::ReceiverInput dark;
  dark.ambient_a = p.calibration_ambient_a;
  dark.ambient_ripple_a = 0.04e-6;
  hm::ReceiverInput faint = dark;
  faint.pulse_photocurrent_a = 1e-15;  // 1e-8 of the lock threshold: no visible effect
  hm::CircuitReceiver a(p, m, dark), b(p, m, faint);
  double worst_out_v = 0.0, worst_v1_v = 0.0;
  for (int k = 1; k <= 300; ++k) {  // 3 ms, 10 us apart
    a.advance_to(k * 10e-6);
    b.advance_to(k * 10e-6);
    worst_out_v = std::max(worst_out_v, std::abs(a.analog_out_v() - b.analog_out_v()));
    worst_v1_v = std::max(worst_v1_v, std::abs(a.v1_v() - b.v1_v()));
  }
  EXPECT_GT(a.pulses_fired(), 25);
  EXPECT_EQ(a.pulses_fired(), b.pulses_fired());
  EXPECT_EQ(a.restarts(), 0);
  EXPECT_GE(b.restarts(), 2 * (b.pulses_fired() - 1));  // faint: stops at both edges
  EXPECT_LT(worst_out_v, 1e-3);
  EXPECT_LT(worst_v1_v, 1e-4);
  RecordProperty("worst_out_uv", std::to_string(1e6 * worst_out_v));
}
