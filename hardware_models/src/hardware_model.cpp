// The compile step of the hardware (see hardware_model.h).
#include "skinsim/hardware_models/hardware_model.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <string>
#include <vector>

#include "skinsim/core/error.h"

namespace skinsim::hardware_models {

HardwareModel compile_hardware(const HardwareParams& hw, Fidelity fidelity, std::uint64_t seed,
                               double max_ambient_a) {
  if (hw.modules.size() != static_cast<std::size_t>(hw.layout.modules) || hw.modules.empty())
    throw InputError("hardware.modules: expected one entry per module (" +
                     std::to_string(hw.layout.modules) + ")");
  HardwareModel m{Optics(hw.optics, hw.layout, seed), {}, {}};
  m.calibration = calibrate_optical_scale(hw, hw.modules.front(), m.optics);
  const double ambient_a =
      std::max(max_ambient_a, hw.optics.ambient_dc_a + std::abs(hw.optics.ambient_ripple_a));
  // The modules' receivers (their tables: circuit runs on a cache miss) on threads of their
  // own; each is independent of the others, and they are taken in module order.
  std::vector<std::future<ReceiverModel>> receivers;
  for (const ModuleParams& module : hw.modules)
    receivers.push_back(std::async(std::launch::async, [&m, &module, fidelity, ambient_a] {
      return compile_receiver(m.calibration.receiver, module, fidelity, ambient_a);
    }));
  for (auto& r : receivers) m.receivers.push_back(r.get());
  m.calibration.range_table = range_table(hw, m.calibration, m.receivers.front(), m.optics);
  return m;
}

}  // namespace skinsim::hardware_models
