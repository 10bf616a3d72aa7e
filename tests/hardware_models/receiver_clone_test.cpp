// Receiver::clone: an envelope copy continues exactly as the original would, and is
// independent of it afterwards (the co-simulation's held-input reference relies on both).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "skinsim/hardware_models/receiver.h"

namespace skinsim::hardware_models {
namespace {

// Twice the lock threshold under the reference ambient with the lamp ripple.
ReceiverInput lit_input(const ReceiverParams& p) {
  ReceiverInput in;
  in.ambient_a = 2e-6;
  in.ambient_ripple_a = 4e-8;
  in.ambient_ripple_hz = 120;
  in.pulse_photocurrent_a = 2.0 * lock_threshold_photocurrent_a(p);
  return in;
}

TEST(ReceiverClone, EnvelopeCopyContinuesBitForBitAndIsIndependent) {
  const ReceiverParams p = with_calibrated_gain(ReceiverParams{}, ModuleParams{});
  const ReceiverInput in = lit_input(p);
  auto a = make_receiver(p, ModuleParams{}, Fidelity::kEnvelope, in);
  a->advance_to(3e-4);  // mid-settling
  auto b = a->clone();
  ASSERT_NE(b, nullptr);
  for (int k = 0; k < 10; ++k) {
    const double t = 3.5e-4 + 1.7e-4 * k;
    a->advance_to(t);
    b->advance_to(t);
    ASSERT_EQ(a->analog_out_v(), b->analog_out_v()) << t;
    ASSERT_EQ(a->settled_analog_out_v(), b->settled_analog_out_v());
  }
  const double before = b->analog_out_v();
  ReceiverInput dark = in;
  dark.pulse_photocurrent_a = 0.0;
  a->set_input(dark);  // only the original sees the new input
  a->advance_to(3e-3);
  b->advance_to(3e-3);
  EXPECT_GT(a->analog_out_v() - b->analog_out_v(), 0.05);  // dark reads farther (higher)
  EXPECT_NEAR(b->analog_out_v(), before, 0.05);            // b is settled on its input
}

// A circuit copy restarts its integrator: it continues within the solver's tolerance of
// the original (sub-millivolt on analog out over 2 ms of pulses), and is independent.
TEST(ReceiverClone, CircuitCopyContinuesWithinToleranceAndIsIndependent) {
  const ReceiverParams p = with_calibrated_gain(ReceiverParams{}, ModuleParams{});
  const ReceiverInput in = lit_input(p);
  auto a = make_receiver(p, ModuleParams{}, Fidelity::kCircuit, in);
  a->advance_to(4.03e-4);  // mid-settling, between pulses or within one
  auto b = a->clone();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->time_s(), a->time_s());
  EXPECT_EQ(b->analog_out_v(), a->analog_out_v());
  double worst = 0;
  for (int k = 0; k < 40; ++k) {
    const double t = 4.5e-4 + 5e-5 * k;
    a->advance_to(t);
    b->advance_to(t);
    worst = std::max(worst, std::abs(a->analog_out_v() - b->analog_out_v()));
  }
  EXPECT_LT(worst, 1e-3);
  ReceiverInput dark = in;
  dark.pulse_photocurrent_a = 0.0;
  a->set_input(dark);
  a->advance_to(4e-3);
  b->advance_to(4e-3);
  EXPECT_GT(a->analog_out_v() - b->analog_out_v(), 0.05);
}

}  // namespace
}  // namespace skinsim::hardware_models
