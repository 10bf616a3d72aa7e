// The compile step of a co-simulation (see compiled_model.h).
#include "skinsim/scheduler/compiled_model.h"

#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"

namespace skinsim::scheduler {
namespace {

// The defaults, but for what compile_hardware reads.
scenario::Scenario hardware_inputs(const scenario::Scenario& sc,
                                   hardware_models::Fidelity fidelity) {
  scenario::Scenario inputs;
  inputs.hardware = sc.hardware;
  inputs.sim.seed = sc.sim.seed;
  inputs.sim.fidelity = fidelity;
  return inputs;
}

}  // namespace

std::string hardware_key(const scenario::Scenario& sc, hardware_models::Fidelity fidelity) {
  return scenario::to_yaml(hardware_inputs(sc, fidelity));
}

std::string compile_key(const scenario::Scenario& sc, hardware_models::Fidelity fidelity) {
  scenario::Scenario inputs = hardware_inputs(sc, fidelity);
  inputs.world = sc.world;
  inputs.arm.geometry = sc.arm.geometry;
  return scenario::to_yaml(inputs);
}

std::shared_ptr<const CompiledModel> compile(const scenario::Scenario& sc,
                                             hardware_models::Fidelity fidelity,
                                             HardwareCache* cache) {
  auto hardware = cache
                      ? cache->get(sc, fidelity)
                      : std::make_shared<const hardware_models::HardwareModel>(
                            hardware_models::compile_hardware(sc.hardware, fidelity, sc.sim.seed));
  return std::make_shared<const CompiledModel>(
      CompiledModel{compile_key(sc, fidelity), std::move(hardware),
                    hardware_models::OpticsScene(models::World(sc.world, sc.arm.geometry))});
}

std::shared_ptr<const hardware_models::HardwareModel> HardwareCache::get(
    const scenario::Scenario& sc, hardware_models::Fidelity fidelity) {
  return hardware_.get(hardware_key(sc, fidelity), [&] {
    return hardware_models::compile_hardware(sc.hardware, fidelity, sc.sim.seed);
  });
}

}  // namespace skinsim::scheduler
