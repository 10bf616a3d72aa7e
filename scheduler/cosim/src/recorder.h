// The recorder: samples the run's signals every sim.trace_signal_period into signals.csv
// (its events run with or without trace files, so that a run's events do not depend on
// whether it writes them).
#pragma once

#include "buses.h"
#include "planner_process.h"
#include "plant.h"
#include "run_traces.h"
#include "skinsim/scheduler/periodic_task.h"
#include "watchdog.h"

namespace skinsim::scheduler::cosim {

class Recorder {
 public:
  Recorder(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc, Plant& plant,
           const Buses& buses, const PlannerProcess& planner, const Watchdog& watchdog);

  void trace_to(RunTraces* traces) { traces_ = traces; }
  void start() { task_.start(kernel_); }

 private:
  void sample();

  Kernel& kernel_;
  Plant& plant_;
  const Buses& buses_;
  const PlannerProcess& planner_;
  const Watchdog& watchdog_;
  RunTraces* traces_ = nullptr;
  PeriodicTask task_;
};

}  // namespace skinsim::scheduler::cosim
