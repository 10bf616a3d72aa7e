// The compile step of a co-simulation, MuJoCo-style: an immutable model built once from the
// scenario, and mutable data that each run owns. The model holds what the parameters and
// the seed fix and a run only reads: the compiled hardware (ray bundle, optical
// calibration and range table, each module's receiver model with its calibrated gain and
// envelope tables) and the optics' culling scene of the scenario's world. A run's data is
// everything else: the arm's state, the receivers' states, its worlds at the arm's pose,
// the optics scratch, the event queue, the recorders (docs/architecture.md, "Model and
// data").
#pragma once

#include <memory>
#include <string>

#include "skinsim/core/once_map.h"
#include "skinsim/hardware_models/hardware_model.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::scheduler {

struct CompiledModel {
  std::string key;  // compile_key of what it was compiled from
  // The costly part (calibration circuit runs, tables), shareable between models whose
  // hardware, seed and fidelity agree.
  std::shared_ptr<const hardware_models::HardwareModel> hardware;
  hardware_models::OpticsScene scene;  // of models::World(sc.world, sc.arm.geometry)
};

// What compile_hardware reads of `sc` at `fidelity` (hardware, arm geometry, seed, fidelity)
// and what a whole compile reads (also the world), as the scenario printer's
// text of those keys: equal keys compile equal models.
std::string hardware_key(const scenario::Scenario& sc, hardware_models::Fidelity fidelity);
std::string compile_key(const scenario::Scenario& sc, hardware_models::Fidelity fidelity);

class HardwareCache;

// Compiles `sc` at `fidelity`; the hardware from `cache` when given. Throws InputError for
// bad parameters.
std::shared_ptr<const CompiledModel> compile(const scenario::Scenario& sc,
                                             hardware_models::Fidelity fidelity,
                                             HardwareCache* cache = nullptr);

// Compiled hardware by hardware_key, each compiled once, for a caller that runs many
// scenarios sharing it (a study's cases: the calibration's circuit runs and, without the
// disk cache, the envelope tables' are most of a compile). Owned by that caller;
// thread-safe; keeps every hardware it compiled until it is destroyed.
class HardwareCache {
 public:
  // The hardware of `sc` at `fidelity`: compiled now, or the one compiled before for the
  // same key (a thread asking for a key being compiled waits for it).
  std::shared_ptr<const hardware_models::HardwareModel> get(const scenario::Scenario& sc,
                                                            hardware_models::Fidelity fidelity);

 private:
  OnceMap<hardware_models::HardwareModel> hardware_;
};

}  // namespace skinsim::scheduler
