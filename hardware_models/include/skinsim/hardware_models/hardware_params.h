// Parameters of the sensitive skin: layout, optics, the module electronics, the sensor
// interface and ADC, and the 68020/68881 cost table (SYSTEM.md sections 3-7).
// Defaults are the spec's reference design.
#pragma once

#include <string>
#include <vector>

#include "skinsim/core/names.h"

namespace skinsim::hardware_models {

// The receiver model: waveform-resolving circuit, or the envelope calibrated from it.
enum class Fidelity { kCircuit, kEnvelope };
inline constexpr NameTable<Fidelity, 2> kFidelityNames{
    {{"circuit", Fidelity::kCircuit}, {"envelope", Fidelity::kEnvelope}}};

// The circuit receiver's integrator: the Rosenbrock method, or CVODE (the reference, which
// also builds the envelope tables and the calibration).
enum class CircuitSolver { kRosenbrock, kCvode };
inline constexpr NameTable<CircuitSolver, 2> kCircuitSolverNames{
    {{"rosenbrock", CircuitSolver::kRosenbrock}, {"cvode", CircuitSolver::kCvode}}};

// Section 3: 5 modules x 16 pairs.
struct SkinLayoutParams {
  int modules = 5;
  int pairs_per_module = 16;
  double beam_half_angle_deg = 15.0;
  double standoff_m = 0.0;            // sensor face above the link surface
  double led_detector_gap_m = 0.006;  // LED and phototransistor side by side
  int tip_fan_pairs = 8;              // module 4: 8 at the wrist end, 8 at the elbow tail
  double tip_fan_span_deg = 180.0;
};

// Section 4.
struct OpticsParams {
  // Rays of the beam's bundle (the profile spiral, optics.h; docs/optics.md: why 48).
  int rays_per_beam = 48;
  double beam_profile_sigma_deg = 7.5;    // Gaussian profile of LED intensity off axis
  double specular_tolerance_deg = 2.0;    // a mirror returns light only this close to normal
  double detector_half_angle_deg = 20.0;  // phototransistor acceptance cone (half-angle)
  double ambient_dc_a = 2e-6;             // ambient photocurrent (DC)
  // 120 Hz ripple amplitude: 2 % of the DC (a few % is typical of lamps; the reference
  // 10 % left analog out wobbling +-8 counts near 3 V, docs/receiver.md).
  double ambient_ripple_a = 4e-8;
  double ambient_ripple_hz = 120.0;
  // Calibration target (reference scale): 2x2 in white paper at 5 in is just detected;
  // at the nominal following distance analog out is 3 V.
  double calibration_albedo = 0.8;
  double calibration_size_in = 2.0;
  double detection_distance_in = 5.0;
  double nominal_distance_in = 2.5;
  // Photocurrent per unit collected light; 0 = calibrate from the detection distance.
  double responsivity_a = 0.0;
};

// Section 5: one transmitter and one receiver per module.
struct ReceiverParams {
  // 1 phototransistor (Ebers-Moll, constant junction capacitances)
  double is_a = 1e-14, beta_f = 500.0, beta_r = 1.0;
  double cje_f = 10e-12, cjc_f = 20e-12;
  double dark_current_a = 0.02e-6;
  double vcc_v = 5.0;
  double thermal_voltage_v = 0.025852;
  // 2 load
  double load_ohm = 1000.0;
  // 3 high-pass
  // Raised from the spec's 1.6 kHz (docs/receiver.md): 120 Hz ripple
  // through a 1.6 kHz first-order high-pass shifts the saturated pulses on the limiter
  // and moves analog out by ~10 counts per 2 % ripple.
  double highpass_hz = 6400.0;
  // 4 amplifier
  double amp_gain = 20.0, amp_pole_hz = 1e6, amp_rail_v = 5.0;
  // 5 limiter
  double limiter_v = 0.3;
  // 6 VCO
  double kv_per_v = 0.5;
  double vco_clamp = 0.14;  // +-14 % of f0
  // 7 one-shot
  double pulse_width_s = 5e-6;
  double led_current_a = 1.0;
  // 8 phase detector + loop filter (pin 2)
  double gm_a_v = 60e-6;
  double r2_ohm = 3900.0, c2_f = 13e-9;
  // 9 quadrature detector + output filter (pin 1)
  double r3_ohm = 4700.0, c3_f = 26e-9;
  // 10 output stage (IC4): second-order Butterworth, clamp 0-5 V; gain/offset calibrated
  double out_corner_hz = 1600.0;
  int out_order = 2;      // 1 or 2
  double out_gain = 0.0;  // 0 = calibrate (white paper on axis at nominal -> 3 V)
  double out_offset_v = 5.0;
  double out_min_v = 0.0, out_max_v = 5.0;
  // 11 digital out: comparator on v1 with hysteresis
  double digital_hysteresis = 0.10;
  // Lock criterion (docs/receiver.md): the LM567-type input threshold, an in-phase
  // fundamental of this rms value at the detector input trips the comparator; the v1 rise
  // it gives is the comparator threshold (docs/receiver.md).
  double lock_input_vrms = 0.020;
  // Quiescent levels of pin 2 (loop filter) and pin 1 (quadrature detector).
  double v2_quiescent_v = 2.5, v1_quiescent_v = 2.5;
  // Nominal pulse photocurrent for calibrating out_gain when out_gain == 0; 0 = 4x the
  // lock threshold (1/d^2 from 5 in to 2.5 in, until the optics set it).
  double nominal_photocurrent_a = 0.0;
  // Ambient DC photocurrent under which the lock threshold and the 3 V level are defined
  // (the phototransistor is faster in more light); keep equal to optics.ambient_dc_a.
  double calibration_ambient_a = 2e-6;
  // Circuit integrator tolerances (deviation states): analog out within 1 mV of a run
  // 100x tighter (bench/hardware_models/receiver_bench, docs/receiver.md).
  double rel_tol = 1e-5, abs_tol = 1e-7;
  CircuitSolver circuit_solver = CircuitSolver::kRosenbrock;
};

// The LED current the optical scale refers to (SYSTEM.md section 5: 1 A pulses). The
// emitted light, and so every pulse photocurrent, is proportional to the LED current: the
// responsivity (optics.responsivity_a, or the one calibrated on the calibration square) is
// that of an LED at this current, and receiver.led_current_a scales it.
inline constexpr double kReferenceLedCurrentA = 1.0;
inline double led_light_scale(const ReceiverParams& r) {
  return r.led_current_a / kReferenceLedCurrentA;
}

struct ModuleParams {
  double f0_hz = 10000.0;  // free-running VCO frequency, 1/(1.1 R1 C1)
  double phase0 = 0.0;     // initial VCO phase (cycles)
};

// The one bound of optics.rays_per_beam (the scenario key and the optics model).
inline constexpr int kMaxRaysPerBeam = 100000;
// The narrowest cone half angle (deg) of an LED or a detector: below it the ray bundle's
// directions lose their precision (a 5e-9 deg cone gave non-finite rays).
inline constexpr double kMinConeHalfAngleDeg = 0.1;
// The ADC's widest code: Senscon reads the conversion as one byte (controller/senscon.cpp).
inline constexpr int kMaxAdcBits = 8;

// Section 6.
struct AdcParams {
  int bits = 8;
  double vref_v = 5.0;
  double conversion_s = 10e-6;
};

// Section 7: costs of 68020/68881 operations, best and worst case, in seconds.
struct CostEntry {
  std::string op;
  double best_s = 0.0, worst_s = 0.0;
};

struct HardwareParams {
  SkinLayoutParams layout;
  OpticsParams optics;
  ReceiverParams receiver;
  std::vector<ModuleParams> modules = {
      {9000.0, 0.0}, {9600.0, 0.0}, {10200.0, 0.0}, {10800.0, 0.0}, {11400.0, 0.0}};
  AdcParams adc;
  std::vector<CostEntry> costs = {
      {"port_write", 2e-6, 3e-6},        // select byte to the sensor interface
      {"port_read", 2e-6, 3e-6},         // ADC byte
      {"table_lookup", 8e-6, 12e-6},     // ADC code -> distance
      {"tangent", 90e-6, 140e-6},        // contact type and local tangent (68881 trig)
      {"shm_write", 3e-6, 5e-6},         // one pair's record to shared memory
      {"planner_step", 600e-6, 1100e-6}  // DPP + step planner, one step
  };
};

}  // namespace skinsim::hardware_models
