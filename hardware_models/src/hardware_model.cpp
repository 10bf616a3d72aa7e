// The compile step of the hardware (see hardware_model.h).
#include "skinsim/hardware_models/hardware_model.h"

#include <string>

#include "skinsim/core/error.h"

namespace skinsim::hardware_models {

HardwareModel compile_hardware(const HardwareParams& hw, Fidelity fidelity, std::uint64_t seed) {
  if (hw.modules.size() != static_cast<std::size_t>(hw.layout.modules) || hw.modules.empty())
    throw InputError("hardware.modules: expected one entry per module (" +
                     std::to_string(hw.layout.modules) + ")");
  HardwareModel m{Optics(hw.optics, hw.layout, seed), {}, {}};
  m.calibration = calibrate_optical_scale(hw, hw.modules.front(), m.optics);
  for (const ModuleParams& module : hw.modules)
    m.receivers.push_back(compile_receiver(m.calibration.receiver, module, fidelity));
  m.calibration.range_table = range_table(hw, m.calibration, m.receivers.front(), m.optics);
  return m;
}

}  // namespace skinsim::hardware_models
