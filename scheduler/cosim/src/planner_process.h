// The Planner computer: its periodic step (DPP + the step planner) and the leg's DPP state.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "buses.h"
#include "cosim_parts.h"
#include "faults.h"
#include "run_traces.h"
#include "skinsim/controller/dpp.h"
#include "skinsim/controller/planner.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/periodic_task.h"

namespace skinsim::scheduler::cosim {

class PlannerProcess {
 public:
  PlannerProcess(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc,
                 const CosimOptions& options, const hardware_models::CostModel& costs, Buses& buses,
                 CosimResult& report);

  // Called when a step ends the current leg: (result, the planner's reason).
  std::function<void(scenario::LegOutcome, const std::string&)> on_leg_over;
  void trace_to(RunTraces* traces) { traces_ = traces; }
  // Null: no injected faults.
  void inject(FaultInjector* faults) { faults_ = faults; }
  void start() { task_.start(kernel_); }
  // Its clock drifts `extra_ppm` more than the scenario's from now on (a clock_drift fault).
  void retime(double extra_ppm);
  // A new leg: DPP with parameters `p` from the reported position to `goal`.
  void start_leg(const controller::PlannerParams& p, const Eigen::Vector2d& goal);
  const controller::DppState& dpp_state() const { return dpp_state_; }
  bool busy() const { return busy_; }
  // planner.step -> its planner.write_bytes, the last and the longest (probes).
  SimTime last_response() const { return last_response_; }
  SimTime max_response() const { return max_response_; }

 private:
  void activation(std::int64_t k);
  void write_bytes(controller::VelocityBytes bytes, controller::DppMode mode, std::uint64_t leg);
  void note_contact_loss(SimTime now);

  Kernel& kernel_;
  OwnerId owner_;
  bool record_path_;  // CosimOptions::record_path
  Buses& buses_;
  CosimResult& report_;
  RunTraces* traces_ = nullptr;
  FaultInjector* faults_ = nullptr;
  CostSampler cost_;
  std::unique_ptr<controller::Dpp> dpp_;
  controller::DppState dpp_state_;
  bool busy_ = false;
  SimTime step_start_, last_response_, max_response_;
  PeriodicTask task_;
  SimTime period_;
  double drift_ppm_;  // the scenario's
};

}  // namespace skinsim::scheduler::cosim
