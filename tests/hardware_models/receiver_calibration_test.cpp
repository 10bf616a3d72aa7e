// Calibration properties checked against independent circuit runs: the comparator
// threshold formula, the lock threshold (digital out switches there), the 3 V gain, and
// bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/receiver_model.h"

namespace hm = skinsim::hardware_models;

TEST(ReceiverCalibration, ThresholdIsTheRiseOfTheLockInputSine) {
  // Independent: average of gm R3 A cos(x) sign(cos x) over a cycle by quadrature.
  const hm::ReceiverParams p;
  const double amp = p.lock_input_vrms * std::numbers::sqrt2;
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = 2.0 * std::numbers::pi * (i + 0.5) / n;
    sum += amp * std::cos(x) * (std::cos(x) >= 0 ? 1.0 : -1.0);
  }
  EXPECT_NEAR(hm::digital_threshold_v(p), p.gm_a_v * p.r3_ohm * sum / n, 1e-9);
}

TEST(ReceiverCalibration, DigitalOutSwitchesAtTheLockThreshold) {
  const hm::ModuleParams m;
  const hm::ReceiverParams p = hm::with_calibrated_gain(hm::ReceiverParams{}, m);
  const double th = hm::lock_threshold_photocurrent_a(p, m);
  ASSERT_GT(th, 0.0);
  for (double factor : {0.8, 1.25}) {
    hm::ReceiverInput in;
    in.pulse_photocurrent_a = factor * th;
    in.ambient_a = p.calibration_ambient_a;
    hm::CircuitReceiver rx(p, m, in);
    // Count digital-high samples over 1 ms after 2 ms of settling.
    int high = 0;
    for (int k = 1; k <= 100; ++k) {
      rx.advance_to(2e-3 + 1e-5 * k);
      high += rx.digital_out() ? 1 : 0;
    }
    if (factor < 1.0) {
      EXPECT_LT(high, 50) << "below threshold the comparator should be mostly off";
    } else {
      EXPECT_GT(high, 50) << "above threshold the comparator should be mostly on";
    }
  }
}

TEST(ReceiverCalibration, NominalGivesThreeVolts) {
  const hm::ModuleParams m;
  const hm::ReceiverParams p = hm::with_calibrated_gain(hm::ReceiverParams{}, m);
  const double nominal = hm::nominal_photocurrent_a(p, m);
  EXPECT_NEAR(nominal, 4.0 * hm::lock_threshold_photocurrent_a(p, m), 1e-15);
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = nominal;
  in.ambient_a = p.calibration_ambient_a;
  hm::CircuitReceiver rx(p, m, in);
  // Mean of analog out over 1 ms of the settled waveform (an independent average).
  rx.advance_to(2.5e-3);
  double sum = 0.0;
  for (int k = 1; k <= 400; ++k) {
    rx.advance_to(2.5e-3 + 2.5e-6 * k);
    sum += rx.analog_out_v();
  }
  EXPECT_NEAR(sum / 400.0, 3.0, 0.02);
}

TEST(ReceiverCalibration, NoReflectionGivesFiveVoltsAndOutFallsWithSignal) {
  const hm::ModuleParams m;
  const hm::ReceiverCalibration cal = hm::calibrate_receiver(hm::ReceiverParams{}, m);
  const hm::ReceiverParams& p = cal.params;
  const double th = cal.lock_threshold_a;
  const auto tables = hm::envelope::load_tables(p, m);
  double last = 1e9;
  for (double r : {0.0, 1.0, 4.0, 16.0}) {
    const double v =
        hm::envelope::settled_analog_out_v(*tables, p, r * th, p.calibration_ambient_a);
    if (r == 0.0) {
      EXPECT_NEAR(v, 5.0, 0.01);
    }
    EXPECT_LT(v, last);
    last = v;
  }
}

// The schema refuses these (keys_hardware.cpp); handed to the model anyway, they break its
// invariants: an internal error, not a bad-input message.
TEST(ReceiverBadInput, NonPhysicalParametersBreakInvariants) {
  hm::ReceiverParams p;
  p.c3_f = -1e-9;
  EXPECT_THROW(hm::validate_receiver_params(p, {}), skinsim::InternalError);
  hm::ReceiverParams q;
  q.pulse_width_s = 200e-6;  // longer than the period
  EXPECT_THROW(hm::validate_receiver_params(q, {}), skinsim::InternalError);
  EXPECT_THROW(hm::parse_fidelity("spice"), skinsim::InputError);
}

TEST(ReceiverBadInput, SolverFailureNamesBlockTimeAndState) {
  hm::ReceiverParams p;
  p.out_gain = 100.0;
  p.rel_tol = 1e-30;  // unreachable accuracy: CVODE must give up
  p.abs_tol = 1e-300;
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = 1e-6;
  hm::CircuitReceiver rx(p, {}, in);
  try {
    rx.advance_to(1e-3);
    FAIL() << "expected a NumericalError";
  } catch (const skinsim::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block"), std::string::npos) << what;
    EXPECT_NE(what.find("vb_v="), std::string::npos) << what;
    EXPECT_NE(e.component().find("receiver circuit/"), std::string::npos) << e.component();
    EXPECT_GE(e.time_s(), 0.0);
    EXPECT_LT(e.time_s(), 1e-3);
  }
}
