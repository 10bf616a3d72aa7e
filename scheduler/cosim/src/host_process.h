// The host workstation: sends the targets in sequence, times legs out, aborts on request,
// and ends the run.
#pragma once

#include <cstddef>
#include <string>

#include "buses.h"
#include "planner_process.h"
#include "puma_process.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler::cosim {

class HostProcess {
 public:
  HostProcess(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc, Buses& buses,
              PlannerProcess& planner, PumaProcess& puma, CosimResult& report);

  // Schedules the first leg (or the end, without targets) and the abort.
  void start();
  // Ends the current leg with `result`; a collision, timeout or abort also ends the run.
  void end_leg(scenario::LegOutcome result, const std::string& reason);
  // Ends the current leg with `result`, or the run when no leg is running.
  void stop(scenario::LegOutcome result, const std::string& reason);
  // The run ended at sim.max_time or with an error: what the host reports then.
  void run_ended(const RunStatus& status);
  // The active leg's target changed in the scenario: the planner restarts toward it.
  void retarget();
  // The last leg has ended (the host is waiting to finish or has finished).
  bool legs_done() const { return legs_done_ || finished_; }

  void trace_to(RunTraces* traces) { traces_ = traces; }

 private:
  void start_leg(std::size_t leg);
  controller::PlannerParams planner_params(const scenario::TargetParams& target) const;
  // Ends the run. `forced` (other than kNone) overrides the result computed from the legs.
  void finish(scenario::LegOutcome forced, const std::string& why);

  Kernel& kernel_;
  OwnerId owner_;
  const scenario::Scenario& sc_;
  Buses& buses_;
  PlannerProcess& planner_;
  RunTraces* traces_ = nullptr;
  PumaProcess& puma_;
  CosimResult& report_;
  EventHandle leg_timeout_;
  bool finished_ = false;
  bool legs_done_ = false;
};

}  // namespace skinsim::scheduler::cosim
