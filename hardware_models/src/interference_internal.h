// The interference bench's geometry with the bundle the bench already built (internal to
// hardware_models: interference_bench.cpp, interference_geometry.cpp).
#pragma once

#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/optics.h"

namespace skinsim::hardware_models::detail {

// interference_geometry with the LEDs' `optics` (hw.optics, hw.layout).
InterferenceGeometry interference_geometry(const InterferenceParams& p, const HardwareParams& hw,
                                           const models::ArmParams& arm,
                                           const models::WorldParams& world, const Optics& optics);

}  // namespace skinsim::hardware_models::detail
