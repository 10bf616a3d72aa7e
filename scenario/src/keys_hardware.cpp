// Scenario keys of the skin hardware (hardware_models/hardware_params.h).
#include <algorithm>
#include <set>
#include <string>

#include "interval_check.h"
#include "skinsim/scenario/keys.h"
#include "text_util.h"

namespace skinsim::hardware_models {
using scenario::ParamVisitor;
using scenario::Range;
using scenario::detail::check_less;
using scenario::detail::format_number;

namespace {
// A cone half angle: [0.1, 90) deg (hardware_models::kMinConeHalfAngleDeg).
const Range kCone{hardware_models::kMinConeHalfAngleDeg, 90.0, false, true};
// Receiver voltages (offsets, clamps, quiescent levels): a 5 V board, with room to spare.
const Range kVoltage = Range::closed(-1000, 1000);
}  // namespace

// Section 3: modules, pairs and their beams.
void visit(ParamVisitor& v, SkinLayoutParams& p) {
  v.integer("modules", p.modules, Range::closed(5, 5),
            "sensor modules (3-bit module select; the paper's layout and Senscon have 5)");
  v.integer("pairs_per_module", p.pairs_per_module, Range::closed(16, 16),
            "pairs per module (4-bit pair address; Senscon's sensor map has 16)");
  v.number("beam_half_angle_deg", p.beam_half_angle_deg, kCone, "deg",
           "emitter and detector cone half angle");
  v.number("standoff_m", p.standoff_m, Range::closed(0, 1), "m", "sensor face above the link");
  v.number("led_detector_gap_m", p.led_detector_gap_m, Range::closed(0, 1), "m",
           "LED to phototransistor spacing");
  v.integer("tip_fan_pairs", p.tip_fan_pairs, Range::closed(1, 8),
            "module 4: pairs fanned round each link end");
  v.number("tip_fan_span_deg", p.tip_fan_span_deg, Range::closed(0, 360), "deg", "span of a fan");
  if (v.reading() && 2 * p.tip_fan_pairs != p.pairs_per_module)
    v.error("tip_fan_pairs", "expected half of pairs_per_module (" +
                                 std::to_string(p.pairs_per_module) +
                                 "): module 4 fans that many pairs round each link end, got " +
                                 std::to_string(p.tip_fan_pairs));
}

// Section 4: ray bundles, ambient light and the optical calibration target.
void visit(ParamVisitor& v, OpticsParams& p) {
  v.integer("rays_per_beam", p.rays_per_beam, Range::closed(1, kMaxRaysPerBeam),
            "rays sampled per beam");
  v.number("beam_profile_sigma_deg", p.beam_profile_sigma_deg, {0.0, 180.0, true, false}, "deg",
           "Gaussian LED profile off axis");
  v.number("detector_half_angle_deg", p.detector_half_angle_deg, kCone, "deg",
           "acceptance half-angle of the phototransistor");
  v.number("specular_tolerance_deg", p.specular_tolerance_deg, {0.0, 90.0, false, true}, "deg",
           "a mirror returns light only this close to normal");
  v.number("ambient_dc_a", p.ambient_dc_a, Range::closed(0, 1), "A", "ambient photocurrent (DC)");
  v.number("ambient_ripple_a", p.ambient_ripple_a, Range::closed(0, 1), "A",
           "ambient ripple amplitude");
  v.number("ambient_ripple_hz", p.ambient_ripple_hz, Range::closed(0, 1e8), "Hz",
           "ambient ripple frequency");
  v.number("calibration_albedo", p.calibration_albedo, {0.0, 1.0, true, false}, "",
           "calibration target reflectance");
  v.number("calibration_size_in", p.calibration_size_in, {0.0, 1000.0, true, false}, "in",
           "calibration square side");
  v.number("detection_distance_in", p.detection_distance_in, {0.0, 1000.0, true, false}, "in",
           "calibration square just detected here");
  v.number("nominal_distance_in", p.nominal_distance_in, {0.0, 1000.0, true, false}, "in",
           "following distance (analog out 3 V)");
  v.number("responsivity_a", p.responsivity_a, Range::closed(0, 1e6), "A",
           "photocurrent per unit collected light; 0 = calibrate");
  check_less(v, "nominal_distance_in", p.nominal_distance_in, "detection_distance_in",
             p.detection_distance_in);
}

// Section 5: the receiver chain, blocks 1-11 in signal order.
void visit(ParamVisitor& v, ReceiverParams& p) {
  v.number("is_a", p.is_a, {0.0, 1e-6, true, false}, "A", "phototransistor saturation current");
  v.number("beta_f", p.beta_f, {0.0, 1e5, true, false}, "", "forward current gain");
  v.number("beta_r", p.beta_r, {0.0, 1e5, true, false}, "", "reverse current gain");
  v.number("cje_f", p.cje_f, {0.0, 1e-6, true, false}, "F", "base-emitter junction capacitance");
  v.number("cjc_f", p.cjc_f, {0.0, 1e-6, true, false}, "F", "base-collector junction capacitance");
  v.number("dark_current_a", p.dark_current_a, Range::closed(0, 1e-3), "A", "dark current");
  v.number("vcc_v", p.vcc_v, {0.0, 1000.0, true, false}, "V", "collector supply");
  v.number("thermal_voltage_v", p.thermal_voltage_v, {0.0, 1.0, true, false}, "V", "kT/q");
  v.number("load_ohm", p.load_ohm, {0.0, 1e9, true, false}, "ohm", "emitter load resistor");
  v.number("highpass_hz", p.highpass_hz, {0.0, 1e8, true, false}, "Hz", "high-pass corner");
  v.number("amp_gain", p.amp_gain, {0.0, 1e6, true, false}, "", "receiver amplifier gain");
  v.number("amp_pole_hz", p.amp_pole_hz, {0.0, 1e9, true, false}, "Hz", "amplifier pole");
  v.number("amp_rail_v", p.amp_rail_v, {0.0, 1000.0, true, false}, "V", "amplifier rails (+-)");
  v.number("limiter_v", p.limiter_v, {0.0, 100.0, true, false}, "V", "PLL input limiter V_L");
  v.number("kv_per_v", p.kv_per_v, Range::closed(0, 100), "1/V", "VCO gain k_v");
  v.number("vco_clamp", p.vco_clamp, {0.0, 1.0, true, true}, "",
           "VCO frequency clamp, fraction of f0");
  v.number("pulse_width_s", p.pulse_width_s, {0.0, 1.0, true, false}, "s", "one-shot pulse width");
  v.number("led_current_a", p.led_current_a, {0.0, 100.0, true, false}, "A", "LED pulse current");
  v.number("gm_a_v", p.gm_a_v, {0.0, 1.0, true, false}, "A/V", "detector transconductance");
  v.number("r2_ohm", p.r2_ohm, {0.0, 1e9, true, false}, "ohm", "loop filter R2 (pin 2)");
  v.number("c2_f", p.c2_f, {0.0, 1.0, true, false}, "F", "loop filter C2 (pin 2)");
  v.number("r3_ohm", p.r3_ohm, {0.0, 1e9, true, false}, "ohm", "output filter R3 (pin 1)");
  v.number("c3_f", p.c3_f, {0.0, 1.0, true, false}, "F", "output filter C3 (pin 1)");
  v.number("out_corner_hz", p.out_corner_hz, {0.0, 1e8, true, false}, "Hz", "IC4 low-pass corner");
  v.integer("out_order", p.out_order, Range::closed(1, 2), "IC4 low-pass order (1 or 2)");
  v.number("out_gain", p.out_gain, Range::closed(0, 1e9), "", "IC4 gain; 0 = calibrate");
  v.number("out_offset_v", p.out_offset_v, kVoltage, "V", "IC4 offset");
  v.number("out_min_v", p.out_min_v, kVoltage, "V", "analog out lower clamp");
  v.number("out_max_v", p.out_max_v, kVoltage, "V", "analog out upper clamp");
  v.number("lock_input_vrms", p.lock_input_vrms, {0.0, 100.0, true, false}, "V",
           "PLL lock threshold at the limiter input (rms)");
  v.number("v2_quiescent_v", p.v2_quiescent_v, kVoltage, "V",
           "quiescent level of pin 2 (loop filter)");
  v.number("v1_quiescent_v", p.v1_quiescent_v, kVoltage, "V",
           "quiescent level of pin 1 (quadrature)");
  v.number("nominal_photocurrent_a", p.nominal_photocurrent_a, Range::closed(0, 1), "A",
           "pulse photocurrent for calibrating out_gain; 0 = 4x the lock threshold");
  v.number("calibration_ambient_a", p.calibration_ambient_a, Range::closed(0, 1), "A",
           "ambient DC under which lock threshold and 3 V are defined");
  v.number("digital_hysteresis", p.digital_hysteresis, {0.0, 1.0, false, true}, "",
           "comparator hysteresis, fraction of threshold");
  v.number("rel_tol", p.rel_tol, {0.0, 1.0, true, true}, "", "integrator relative tolerance");
  v.number("abs_tol", p.abs_tol, {0.0, 1.0, true, false}, "", "integrator absolute tolerance");
  v.choice("circuit_solver", p.circuit_solver, kCircuitSolverNames,
           "circuit fidelity's integrator (cvode: the reference, docs/receiver.md)");
  check_less(v, "out_min_v", p.out_min_v, "out_max_v", p.out_max_v);
  // Calibration sets IC4's gain so that analog out falls from out_offset_v to 3 V.
  if (v.reading() && p.out_gain == 0.0 && !(p.out_offset_v > 3.0))
    v.error("out_offset_v",
            "expected more than 3 V when out_gain is 0 (calibrated to 3 V at the nominal "
            "distance), got " +
                format_number(p.out_offset_v));
}

// One module's PLL: its free-running VCO frequency and initial phase.
void visit(ParamVisitor& v, ModuleParams& p) {
  v.number("f0_hz", p.f0_hz, Range::closed(10, 1e7), "Hz", "free-running VCO frequency");
  v.number("phase0", p.phase0, {0.0, 1.0, false, true}, "cycles", "initial VCO phase");
}

// Section 6.
void visit(ParamVisitor& v, AdcParams& p) {
  v.integer("bits", p.bits, Range::closed(1, kMaxAdcBits), "ADC resolution");
  v.number("vref_v", p.vref_v, {0.0, 1000.0, true, false}, "V", "ADC full scale");
  v.number("conversion_s", p.conversion_s, Range::closed(1e-9, 1), "s", "conversion time");
}

// Section 7: one operation of the 68020/68881 cost table.
void visit(ParamVisitor& v, CostEntry& p) {
  v.require("op");
  v.text("op", p.op, {}, "operation name (used by timing.tasks operations)");
  if (v.reading() && p.op.empty()) v.error("op", "expected an operation name, got ''");
  v.number("best_s", p.best_s, Range::closed(0, 1), "s", "best-case execution time");
  v.number("worst_s", p.worst_s, Range::closed(0, 1), "s", "worst-case execution time");
  if (v.reading() && p.worst_s < p.best_s)
    v.error("worst_s", "expected at least best_s (" + format_number(p.best_s) + "), got " +
                           format_number(p.worst_s));
}

void visit(ParamVisitor& v, HardwareParams& p) {
  v.section("layout", [&] { visit(v, p.layout); });
  v.section("optics", [&] { visit(v, p.optics); });
  v.section("receiver", [&] { visit(v, p.receiver); });
  v.list("modules", p.modules, [&](ModuleParams& m) { visit(v, m); });
  v.section("adc", [&] { visit(v, p.adc); });
  v.list("costs", p.costs, [&](CostEntry& c) { visit(v, c); });
  if (!v.reading()) return;
  if (p.modules.size() != static_cast<std::size_t>(p.layout.modules))
    v.error("modules", "expected one entry per layout module (layout.modules = " +
                           std::to_string(p.layout.modules) + "), got " +
                           std::to_string(p.modules.size()));
  // The one-shot must end before the next VCO edge of the fastest module (clamped).
  std::size_t fastest = 0;
  for (std::size_t i = 1; i < p.modules.size(); ++i)
    if (p.modules[i].f0_hz > p.modules[fastest].f0_hz) fastest = i;
  if (!p.modules.empty()) {
    const double period_s = 1.0 / (p.modules[fastest].f0_hz * (1.0 + p.receiver.vco_clamp));
    if (!(p.receiver.pulse_width_s < period_s))
      v.error("receiver.pulse_width_s",
              "expected less than the shortest VCO period, of modules[" + std::to_string(fastest) +
                  "]: 1/(f0_hz (1 + vco_clamp)) = " + scenario::detail::format_short(period_s) +
                  " s, got " + format_number(p.receiver.pulse_width_s));
  }
  std::set<std::string> ops;
  for (std::size_t i = 0; i < p.costs.size(); ++i)
    if (!ops.insert(p.costs[i].op).second)
      v.error("costs[" + std::to_string(i) + "].op", "duplicate operation '" + p.costs[i].op + "'");
}

}  // namespace skinsim::hardware_models
