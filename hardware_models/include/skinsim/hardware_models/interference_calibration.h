// The interference bench's calibration, for a caller running the bench many times with the
// same hardware (a study sweeping the bench's own keys): the optical scale and the victim's
// IC4 gain (calibrate_optical_scale of the victim module, about half of a short bench
// run's CPU time) computed once by the caller and passed in.
#pragma once

#include <cstdint>

#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/optics_calibration.h"

namespace skinsim::hardware_models {

// calibrate_optical_scale(hw, victim module of p, the bench's ray bundle of `seed`).
// Depends only on hw, p.victim_module and seed. Throws InputError for bad parameters.
OpticsCalibration calibrate_interference(const InterferenceParams& p, const HardwareParams& hw,
                                         std::uint64_t seed);

// run_interference with `calibration` = calibrate_interference(p, hw, seed) (the same
// result, bit for bit).
InterferenceResult run_interference(const InterferenceParams& p, const HardwareParams& hw,
                                    const models::ArmParams& arm, const models::WorldParams& world,
                                    std::uint64_t seed, const OpticsCalibration& calibration);

}  // namespace skinsim::hardware_models
