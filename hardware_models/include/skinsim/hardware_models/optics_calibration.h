// Calibration of the optical scale (SYSTEM.md sections 4-5) and the paper's Fig. 5 bench.
//
// Bench: one pair (LED and detector led_detector_gap_m apart) facing +x, far from the arm;
// a square target of side `size_m` (a 1 mm thick box, `size_m` also along z) whose front
// face crosses the beam axis at `distance_m`, tilted by `tilt_deg` about z.
// Calibration: when optics.responsivity_a == 0 the responsivity is chosen so that the
// calibration target (calibration_size_in white paper of calibration_albedo at
// detection_distance_in) gives exactly the receiver's lock threshold photocurrent with the
// reference 1 A LED; receiver.led_current_a scales the light from there (led_light_scale,
// hardware_params.h: half the current, half the photocurrent at every distance); the
// photocurrent of the same target at nominal_distance_in then sets the IC4 gain for 3 V
// (calibrate_output_gain) unless receiver.out_gain is non-zero.
#pragma once

#include <cstdint>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_model.h"

namespace skinsim::hardware_models {

// A square target on (or tilted about) the axis of a bench pair.
struct BenchTarget {
  double distance_m = 0.127;
  double size_m = 0.0508;
  double albedo = 0.8;
  double tilt_deg = 0.0;
  bool specular = false;
};

// Coupling of the bench pair with `target`.
Coupling bench_coupling(const Optics& optics, const SkinLayoutParams& layout,
                        const BenchTarget& target);

// One row of the response table / Fig. 5.
struct ResponseRow {
  double distance_m = 0;
  double photocurrent_a = 0;  // pulse photocurrent
  double vout_v = 0;          // settled analog out
  int code = 0;               // ADC code of vout_v
};

struct OpticsCalibration {
  double calibration_coupling_per_m2 = 0;  // calibration target at the detection distance
  double nominal_coupling_per_m2 = 0;      // the same target at the nominal distance
  double lock_threshold_a = 0;             // the receiver's lock threshold
  // A m^2: pulse photocurrent per unit coupling at the LED's current, i.e. the responsivity
  // (given, or calibrated for the reference 1 A LED) times led_scale.
  double responsivity_a = 0;
  double led_scale = 1;  // receiver.led_current_a / kReferenceLedCurrentA
  double nominal_photocurrent_a = 0;
  double out_gain = 0;  // IC4 gain (given or calibrated)
  bool responsivity_calibrated = false, gain_calibrated = false;
  ReceiverParams receiver;               // receiver params with out_gain filled in
  std::vector<ResponseRow> range_table;  // white paper, on axis: code vs distance
};

// Distances of the range table: 0.25 in to 8 in in 0.125 in steps.
std::vector<double> range_table_distances_m();

// The optical scale and IC4 gain of calibrate_optics (everything but the range table) for
// a module with parameters `module`, with the bench pair's `optics` (hw.optics,
// hw.layout); the interference bench needs no range table.
OpticsCalibration calibrate_optical_scale(const HardwareParams& hw, const ModuleParams& module,
                                          const Optics& optics);

// The strongest pulse photocurrent of the range table's target (calibration target
// at albedo 1, range_table_distances_m()): what a receiver's tables must reach for the
// range table and the analyses that read it (the envelope refuses light beyond its tables).
double range_table_top_a(const HardwareParams& hw, const OpticsCalibration& cal,
                         const Optics& optics);

// The range table of `cal`: the calibration target (white paper, on axis) at
// range_table_distances_m(), seen by `receiver` (compiled from cal.receiver).
std::vector<ResponseRow> range_table(const HardwareParams& hw, const OpticsCalibration& cal,
                                     const ReceiverModel& receiver, const Optics& optics);

// Calibrates as described above for `module` at `fidelity` (its own ray bundle and
// receiver model, both built once).
OpticsCalibration calibrate_optics(const HardwareParams& hw, int module, Fidelity fidelity,
                                   std::uint64_t seed = kDefaultOpticsSeed);

// Settled analog out and ADC code of `receiver` (compiled from cal.receiver) for each
// target (Fig. 5).
std::vector<ResponseRow> response_curve(const HardwareParams& hw, const OpticsCalibration& cal,
                                        const ReceiverModel& receiver,
                                        const std::vector<BenchTarget>& targets,
                                        const Optics& optics);

}  // namespace skinsim::hardware_models
