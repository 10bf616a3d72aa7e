// The compile step of a co-simulation (see compiled_model.h).
#include "skinsim/scheduler/compiled_model.h"

#include <cmath>

#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"

namespace skinsim::scheduler {
namespace {

// The brightest lamp light the scenario's faults can put on one detector at once: every
// detector_blinded lamp (DC + ripple) summed, as if all shone on one pair together.
double fault_lamps_a(const scenario::Scenario& sc) {
  double sum = 0;
  for (const scenario::FaultParams& f : sc.faults)
    if (f.kind == scenario::FaultKind::kDetectorBlinded)
      sum += std::abs(f.ambient_a) + std::abs(f.ripple_a);
  return sum;
}

// What compile_hardware is given besides the hardware: the ambient its tables must reach.
double max_ambient_a(const scenario::Scenario& sc) {
  return sc.hardware.optics.ambient_dc_a + std::abs(sc.hardware.optics.ambient_ripple_a) +
         fault_lamps_a(sc);
}

hardware_models::HardwareModel compile_hardware_of(const scenario::Scenario& sc,
                                                   hardware_models::Fidelity fidelity) {
  return hardware_models::compile_hardware(sc.hardware, sc.arm.geometry, fidelity, sc.sim.seed,
                                           max_ambient_a(sc));
}

// The defaults, but for what compile_hardware reads (the arm's geometry places the pairs,
// whose light ceilings the tables' pulse grids reach).
scenario::Scenario hardware_inputs(const scenario::Scenario& sc,
                                   hardware_models::Fidelity fidelity) {
  scenario::Scenario inputs;
  inputs.hardware = sc.hardware;
  inputs.arm.geometry = sc.arm.geometry;
  inputs.sim.seed = sc.sim.seed;
  inputs.sim.fidelity = fidelity;
  return inputs;
}

}  // namespace

std::string hardware_key(const scenario::Scenario& sc, hardware_models::Fidelity fidelity) {
  std::string key = scenario::to_yaml(hardware_inputs(sc, fidelity));
  // Lamps only matter where they widen the tables' ambient grid beyond what the hardware's
  // own ambient (in the text already) gives: otherwise the same model as without them.
  namespace env = hardware_models::envelope;
  const double top = env::ambient_grid_for(max_ambient_a(sc)).back();
  if (top != env::ambient_grid_for(max_ambient_a(sc) - fault_lamps_a(sc)).back())
    key += "# ambient grid to " + std::to_string(top) + "\n";
  return key;
}

std::string compile_key(const scenario::Scenario& sc, hardware_models::Fidelity fidelity) {
  scenario::Scenario inputs = hardware_inputs(sc, fidelity);
  inputs.world = sc.world;
  return scenario::to_yaml(inputs);
}

std::shared_ptr<const CompiledModel> compile(const scenario::Scenario& sc,
                                             hardware_models::Fidelity fidelity,
                                             HardwareCache* cache) {
  auto hardware = cache ? cache->get(sc, fidelity)
                        : std::make_shared<const hardware_models::HardwareModel>(
                              compile_hardware_of(sc, fidelity));
  return std::make_shared<const CompiledModel>(
      CompiledModel{compile_key(sc, fidelity), std::move(hardware),
                    hardware_models::OpticsScene(models::World(sc.world, sc.arm.geometry))});
}

std::shared_ptr<const hardware_models::HardwareModel> HardwareCache::get(
    const scenario::Scenario& sc, hardware_models::Fidelity fidelity) {
  return hardware_.get(hardware_key(sc, fidelity),
                       [&] { return compile_hardware_of(sc, fidelity); });
}

}  // namespace skinsim::scheduler
