// The compiled hardware of one scenario (MuJoCo's model/data split): what the parameters
// and the seed fix and the co-simulation only reads: the ray bundle, the optical
// calibration with its range table, and every module's receiver model (calibrated gain,
// envelope tables). Built once by compile_hardware and shared read-only, also between
// threads; each run's receivers, optics scratch and world are its own data.
#pragma once

#include <cstdint>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/models/arm_params.h"

namespace skinsim::hardware_models {

struct HardwareModel {
  Optics optics;                         // the LED's ray bundle (seeded)
  OpticsCalibration calibration;         // of module 0, with the range table
  std::vector<ReceiverModel> receivers;  // one per module, from calibration.receiver
};

// Builds the bundle once, calibrates the optical scale and IC4's gain on module 0, compiles
// each module's receiver at `fidelity` and measures the range table with module 0's.
// Throws InputError for bad parameters (hw.modules must have hw.layout.modules entries).
// max_ambient_a: the brightest ambient a detector can get beyond hw's own (lamps of faults);
// the receivers' tables reach it and hw's ambient DC + ripple. Their pulse grids reach
// each module's pulse_light_ceilings_a (the layout on `arm`).
HardwareModel compile_hardware(const HardwareParams& hw, const models::ArmGeometryParams& arm,
                               Fidelity fidelity, std::uint64_t seed, double max_ambient_a = 0);

// The brightest pulse photocurrent a detector of each module can receive from its own LED,
// whatever the scene: module_light_ceilings (optics_bound.h) with every surface white
// (albedo 1, the largest a scenario accepts) and no clearance (an obstacle may touch the
// arm), times the calibrated responsivity. Faults only take light away (a degraded LED's
// factor and a detector's gain are at most 1).
std::vector<double> pulse_light_ceilings_a(const Optics& optics, const HardwareParams& hw,
                                           const models::ArmGeometryParams& arm,
                                           double responsivity_a_m2);

}  // namespace skinsim::hardware_models
