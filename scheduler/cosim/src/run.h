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
#include "skinsim/scheduler/cosim_session.h"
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

using scheduler::refuse_beyond_limits;

class Run {
 public:
  // `model`: the scenario's compiled model (null: compiled here). `sc` must outlive the run;
  // its world, targets, faults and expectations may change between steps (the set_* calls).
  Run(const scenario::Scenario& sc, const CosimOptions& options, traces::OutputDir* out,
      std::shared_ptr<const CompiledModel> model);
  // The batch: start(), the kernel to sim.max_time in 1 s chunks (progress after each),
  // finish().
  CosimResult execute();
  const Kernel& kernel() const { return kernel_; }
  Kernel& kernel() { return kernel_; }

  // --- The steps execute() takes, for stepping (CosimSession) ---
  // Schedules the processes' first events, in their fixed order.
  void start();
  // Runs the kernel to min(until, sim.max_time), stopping after the first event `after`
  // matches when given; then over() says whether the run has ended.
  RunStatus advance(SimTime until, const Kernel::EventFilter* after = nullptr);
  bool over() const { return over_; }
  const RunStatus& status() const { return status_; }
  // Ends the run: what the host reports at its end, the sample means, the traces closed.
  // Before over(): the run stops now, the active leg "aborted" by the caller.
  CosimResult finish();
  CosimProbe probe() const;
  // The scenario's world changed: the plant, the watchdog, the lit pairs follow.
  void world_changed();
  // The active leg's target changed in the scenario.
  void target_changed() { host_.retarget(); }
  // The scenario's fault `index` (appended) is injected from its window on.
  void fault_added(std::size_t index);
  // The host's state, for the checks of set_targets.
  bool leg_active() const { return buses_.leg_active; }
  std::size_t leg() const { return buses_.leg; }
  std::size_t legs_started() const { return report_.legs.size(); }
  bool host_finished_legs() const { return host_.legs_done(); }

 private:
  // Builds the fault injector (first fault) and hooks it into the processes and traces.
  void make_fault_injector();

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
  RunStatus status_;
  bool started_ = false, over_ = false;
  mutable std::unique_ptr<models::World> probe_world_;  // the probe's own true geometry
};

}  // namespace skinsim::scheduler::cosim
