// The compile step of the hardware (see hardware_model.h).
#include "skinsim/hardware_models/hardware_model.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <string>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/hardware_models/optics_bound.h"
#include "skinsim/hardware_models/skin_layout.h"

namespace skinsim::hardware_models {

std::vector<double> pulse_light_ceilings_a(const Optics& optics, const HardwareParams& hw,
                                           const models::ArmGeometryParams& arm,
                                           double responsivity_a_m2) {
  const SkinLayout layout(hw.layout, arm);
  std::vector<double> out;
  for (const ModuleCeiling& c : module_light_ceilings(optics, layout, arm, 1.0, 1.0, 0.0))
    out.push_back(responsivity_a_m2 * c.per_m2);
  return out;
}

HardwareModel compile_hardware(const HardwareParams& hw, const models::ArmGeometryParams& arm,
                               Fidelity fidelity, std::uint64_t seed, double max_ambient_a) {
  if (hw.modules.size() != static_cast<std::size_t>(hw.layout.modules) || hw.modules.empty())
    throw InputError("hardware.modules: expected one entry per module (" +
                     std::to_string(hw.layout.modules) + ")");
  HardwareModel m{Optics(hw.optics, hw.layout, seed), {}, {}};
  m.calibration = calibrate_optical_scale(hw, hw.modules.front(), m.optics);
  const double ambient_a =
      std::max(max_ambient_a, hw.optics.ambient_dc_a + std::abs(hw.optics.ambient_ripple_a));
  // The modules' receivers (their tables: circuit runs on a cache miss) on threads of their
  // own; each is independent of the others, and they are taken in module order.
  // Each module's tables reach its light ceiling and the range table's strongest row (read
  // by the range table itself and the analyses; module 0's receiver makes the table).
  std::vector<double> pulse_a =
      pulse_light_ceilings_a(m.optics, hw, arm, m.calibration.responsivity_a);
  const double range_top_a = range_table_top_a(hw, m.calibration, m.optics);
  for (double& p : pulse_a) p = std::max(p, range_top_a);
  if (pulse_a.size() != hw.modules.size())
    throw InputError("hardware.layout: its modules do not match hardware.modules");
  std::vector<std::future<ReceiverModel>> receivers;
  for (std::size_t k = 0; k < hw.modules.size(); ++k)
    receivers.push_back(std::async(std::launch::async, [&m, &hw, &pulse_a, k, fidelity, ambient_a] {
      return compile_receiver(m.calibration.receiver, hw.modules[k], fidelity, ambient_a,
                              pulse_a[k]);
    }));
  for (auto& r : receivers) m.receivers.push_back(r.get());
  m.calibration.range_table = range_table(hw, m.calibration, m.receivers.front(), m.optics);
  return m;
}

}  // namespace skinsim::hardware_models
