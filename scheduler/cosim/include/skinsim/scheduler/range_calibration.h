// Senscon's range table and detection threshold, as a run builds them from the compiled
// white-paper response (public so that the timing analysis reads the very same threshold).
#pragma once

#include "skinsim/controller/controller_params.h"
#include "skinsim/controller/range_conversion.h"
#include "skinsim/hardware_models/optics_calibration.h"

namespace skinsim::scheduler::cosim {

// The range table for Senscon from the white-paper response (codes strictly increasing).
controller::RangeCalibration range_calibration_from(const hardware_models::OpticsCalibration& cal,
                                                    const controller::SensconParams& p,
                                                    double detect_distance_m);

}  // namespace skinsim::scheduler::cosim
