// The static block equations of the receive chain (SYSTEM.md section 5), shared by the
// circuit model, its DC operating point, the envelope calibration and the SPICE writer so
// every representation uses the same formulas.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skinsim/hardware_models/hardware_params.h"

namespace skinsim::hardware_models::blocks {

// exp(x) - 1 continued linearly above x = 40 so Newton trial points cannot overflow.
inline double limited_expm1(double x) {
  constexpr double kMax = 40.0;
  // expm1 is exactly -1 in double below about -38 (e^x under half an ulp of 1); the
  // reverse-biased collector junction sits there always, so skip the call (same result).
  if (x < -45.0) return -1.0;
  if (x <= kMax) return std::expm1(x);
  return std::exp(kMax) * (1.0 + (x - kMax)) - 1.0;
}

// Ebers-Moll (transport form) terminal currents of the NPN phototransistor.
struct BjtCurrents {
  double ic = 0.0, ib = 0.0, ie = 0.0;
};
inline BjtCurrents bjt_currents(const ReceiverParams& p, double vbe, double vbc) {
  const double i_f = p.is_a * limited_expm1(vbe / p.thermal_voltage_v);
  const double i_r = p.is_a * limited_expm1(vbc / p.thermal_voltage_v);
  BjtCurrents c;
  c.ic = i_f - i_r * (1.0 + 1.0 / p.beta_r);
  c.ib = i_f / p.beta_f + i_r / p.beta_r;
  c.ie = c.ic + c.ib;
  return c;
}

// Phototransistor node equations with collector at vcc, emitter into the load:
//   CJC dvb/dt = i_ph + ic - ve/RL ;  CJE d(vb-ve)/dt = ve/RL - ie.
inline void phototransistor_rates(const ReceiverParams& p, double vb, double ve, double i_ph,
                                  double& dvb_dt, double& dve_dt) {
  const BjtCurrents c = bjt_currents(p, vb - ve, vb - p.vcc_v);
  const double i_load = ve / p.load_ohm;
  dvb_dt = (i_ph + c.ic - i_load) / p.cjc_f;
  const double dvbe_dt = (i_load - c.ie) / p.cje_f;
  dve_dt = dvb_dt - dvbe_dt;
}

// DC operating point of the phototransistor for a constant photocurrent (nested
// bisection on the two node equations; valid in the active and the saturated region).
struct PhototransistorDc {
  double vb = 0.0, ve = 0.0;
};
PhototransistorDc phototransistor_dc(const ReceiverParams& p, double i_ph);

// Receiver amplifier: gain with smooth saturation at the rails (the static part).
inline double amplifier_target_v(const ReceiverParams& p, double v_hp) {
  return p.amp_rail_v * std::tanh(p.amp_gain * v_hp / p.amp_rail_v);
}

// PLL input limiter.
inline double limiter_v(const ReceiverParams& p, double v) {
  return p.limiter_v * std::tanh(v / p.limiter_v);
}

// VCO frequency for a loop-filter voltage v2, clamped to +-vco_clamp of f0.
inline double vco_hz(const ReceiverParams& p, double f0_hz, double v2) {
  const double rel = 1.0 + p.kv_per_v * (v2 - p.v2_quiescent_v);
  return f0_hz * std::clamp(rel, 1.0 - p.vco_clamp, 1.0 + p.vco_clamp);
}

// IC4 before its low-pass: inverting gain and offset around the pin-1 quiescent level.
inline double output_stage_input_v(const ReceiverParams& p, double v1) {
  return p.out_offset_v - p.out_gain * (v1 - p.v1_quiescent_v);
}

// The 0-5 V clamp of analog out.
inline double output_clamp_v(const ReceiverParams& p, double y) {
  return std::clamp(y, p.out_min_v, p.out_max_v);
}

// Ambient photocurrent at time t: DC plus the lamp ripple.
inline double ambient_a(double dc_a, double ripple_a, double ripple_hz, double t_s) {
  return dc_a + ripple_a * std::sin(2.0 * std::numbers::pi * ripple_hz * t_s);
}

}  // namespace skinsim::hardware_models::blocks
