// One co-simulation run: the kernel, the plant, the buses and the processes that share them
// (Senscon, Planner, PUMA, host, watchdog, recorder), each in its own file; Run wires them.
#pragma once

#include <memory>

#include "buses.h"
#include "faults.h"
#include "host_process.h"
#include "planner_process.h"
#include "plant.h"
#include "puma_process.h"
#include "recorder.h"
#include "run_traces.h"
#include "senscon_process.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/event_kernel.h"
#include "watchdog.h"

namespace skinsim::scheduler::cosim {

// The event owners, registered in this order (it orders simultaneous events of equal
// priority outside --shuffle).
struct Owners {
  explicit Owners(Kernel& k)
      : puma(k.register_owner("puma")),
        servo(k.register_owner("servo")),
        senscon(k.register_owner("senscon")),
        planner(k.register_owner("planner")),
        host(k.register_owner("host")),
        recorder(k.register_owner("recorder")) {}
  OwnerId puma, servo, senscon, planner, host, recorder;
};

// Throws InputError when estimate_run() exceeds CosimOptions::max_output_bytes or max_events.
void refuse_beyond_limits(const scenario::Scenario& sc, const CosimOptions& options,
                          bool with_output);

class Run {
 public:
  // `model`: the scenario's compiled model (null: compiled here).
  Run(const scenario::Scenario& sc, const CosimOptions& options, traces::OutputDir* out,
      std::shared_ptr<const CompiledModel> model);
  CosimResult execute();
  const Kernel& kernel() const { return kernel_; }

 private:
  const scenario::Scenario& sc_;
  CosimOptions options_;
  Kernel kernel_;
  hardware_models::CostModel cost_model_;
  Owners owners_;
  CosimResult report_;
  Buses buses_;
  Plant plant_;
  SensconProcess senscon_;
  PlannerProcess planner_;
  PumaProcess puma_;
  HostProcess host_;
  Watchdog watchdog_;
  Recorder recorder_;
  std::unique_ptr<FaultInjector> faults_;  // with scenario faults
  std::unique_ptr<RunTraces> traces_;      // with an output folder
};

}  // namespace skinsim::scheduler::cosim
