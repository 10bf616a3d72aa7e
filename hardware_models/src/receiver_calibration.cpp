// Calibration from circuit runs: steady states, the lock threshold and the IC4 gain.
#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/hardware_models/calibration_cache.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_blocks.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/receiver_model.h"

namespace skinsim::hardware_models {
namespace envelope {

CircuitSteadyState circuit_steady_state(const ReceiverParams& params, const ModuleParams& module,
                                        double pulse_photocurrent_a, double ambient_a) {
  work_step();  // progress for the stall watch; a signal stops a long table build here
  ReceiverInput in;
  in.pulse_photocurrent_a = pulse_photocurrent_a;
  in.ambient_a = ambient_a;
  // The reference integrator: the tables and the calibration (and so every envelope run)
  // stay what they were whichever integrator circuit runs use.
  ReceiverParams ref = params;
  ref.circuit_solver = CircuitSolver::kCvode;
  CircuitReceiver rx(ref, module, in);
  constexpr double kSettleS = 2.5e-3;
  rx.advance_to(kSettleS);
  // Average over 4 whole VCO cycles from the circuit's integral states: aim at 4 cycles,
  // then extend by the phase still missing (the VCO frequency ripples within a cycle).
  constexpr double kCycles = 4.0;
  const double q1 = rx.v1_rise_integral_vs(), q2 = rx.v2_rise_integral_vs();
  const double phase0 = rx.phase_cycles();
  rx.advance_to(kSettleS + kCycles / rx.vco_hz());
  for (int k = 0; k < 3; ++k) {
    const double missing = phase0 + kCycles - rx.phase_cycles();
    if (std::abs(missing) < 1e-6 || missing < 0.0) break;
    rx.advance_to(rx.time_s() + missing / rx.vco_hz());
  }
  const double window_s = rx.time_s() - kSettleS;
  const double v1 = params.v1_quiescent_v + (rx.v1_rise_integral_vs() - q1) / window_s;
  const double v2 = params.v2_quiescent_v + (rx.v2_rise_integral_vs() - q2) / window_s;
  CircuitSteadyState s;
  s.v1_mean_v = v1;
  s.v2_mean_v = v2;
  s.vco_hz = blocks::vco_hz(params, module.f0_hz, s.v2_mean_v);
  s.analog_out_v =
      blocks::output_clamp_v(params, blocks::output_stage_input_v(params, s.v1_mean_v));
  return s;
}

}  // namespace envelope
}  // namespace skinsim::hardware_models

namespace skinsim::hardware_models {
namespace {

// A parameter set with the IC4 calibration inputs neutralised (they do not change v1).
ReceiverParams without_output_calibration(ReceiverParams p) {
  p.out_gain = 0.0;
  p.nominal_photocurrent_a = 0.0;
  return p;
}

// The settled v1 rise above its quiescent level for a pulse photocurrent under the
// calibration ambient.
double settled_v1_rise_v(const ReceiverParams& p, const ModuleParams& m, double i_pulse_a) {
  return envelope::circuit_steady_state(p, m, i_pulse_a, p.calibration_ambient_a).v1_mean_v -
         p.v1_quiescent_v;
}

// The bisection behind lock_threshold_photocurrent_a (p without the output calibration).
double bisect_lock_threshold_a(const ReceiverParams& p, const ModuleParams& module) {
  const double th = digital_threshold_v(p);
  double lo = 0.0, hi = 1e-8;
  while (settled_v1_rise_v(p, module, hi) < th) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1.0)
      throw NumericalError("receiver calibration", 0.0,
                           "no pulse photocurrent up to 1 A reaches the lock threshold");
  }
  while (hi - lo > 1e-3 * hi) {
    const double mid = 0.5 * (lo + hi);
    (settled_v1_rise_v(p, module, mid) < th ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// IC4's gain for 3 V at nominal_a (p without the output calibration, params' offset).
double output_gain_for(const ReceiverParams& p, double nominal_a, const ModuleParams& module) {
  const double rise = settled_v1_rise_v(p, module, nominal_a);
  if (!(rise > 0.0))
    throw NumericalError("receiver calibration", 0.0,
                         "the nominal photocurrent gives no v1 rise; cannot set IC4's gain");
  constexpr double kNominalOutV = 3.0;
  const double gain = (p.out_offset_v - kNominalOutV) / rise;
  if (!(gain > 0.0) || !std::isfinite(gain))
    throw NumericalError("receiver calibration", 0.0,
                         "IC4's gain comes out " + std::to_string(gain) + " for a v1 rise of " +
                             std::to_string(rise) + " V; cannot set it");
  return gain;
}

}  // namespace

double lock_threshold_photocurrent_a(const ReceiverParams& params, const ModuleParams& module) {
  const ReceiverParams p = without_output_calibration(params);
  // Kept on disk (calibration_cache.h): each compile of the hardware needs it again.
  return cached_calibration(calibration_cache_key("lock-threshold", p, module, 0.0),
                            [&] { return bisect_lock_threshold_a(p, module); });
}

namespace {
// The nominal photocurrent given the lock threshold (1/d^2 from 5 in to 2.5 in).
double nominal_from(const ReceiverParams& params, double lock_threshold_a) {
  return params.nominal_photocurrent_a > 0.0 ? params.nominal_photocurrent_a
                                             : 4.0 * lock_threshold_a;
}
}  // namespace

double nominal_photocurrent_a(const ReceiverParams& params, const ModuleParams& module) {
  if (params.nominal_photocurrent_a > 0.0) return params.nominal_photocurrent_a;
  return nominal_from(params, lock_threshold_photocurrent_a(params, module));
}

ReceiverCalibration calibrate_receiver(const ReceiverParams& params, const ModuleParams& module) {
  ReceiverCalibration c;
  c.lock_threshold_a = lock_threshold_photocurrent_a(params, module);
  c.nominal_photocurrent_a = nominal_from(params, c.lock_threshold_a);
  c.params = params;
  if (params.out_gain == 0.0)
    c.params.out_gain = calibrate_output_gain(params, c.nominal_photocurrent_a, module);
  return c;
}

double calibrate_output_gain(const ReceiverParams& params, double nominal_a,
                             const ModuleParams& module) {
  const ReceiverParams p = without_output_calibration(params);
  return cached_calibration(calibration_cache_key("out-gain", p, module, nominal_a),
                            [&] { return output_gain_for(p, nominal_a, module); });
}

ReceiverParams with_calibrated_gain(const ReceiverParams& params, const ModuleParams& module) {
  if (params.out_gain != 0.0) return params;
  ReceiverParams p = params;
  p.out_gain = calibrate_output_gain(params, nominal_photocurrent_a(params, module), module);
  return p;
}

}  // namespace skinsim::hardware_models
