// The PUMA controller: its command tick (latch the command bytes, report the position) and
// the servo's inner joint-loop tick, which also relights the skin for the arm's new pose.
#pragma once

#include <Eigen/Core>
#include <deque>

#include "buses.h"
#include "planner_process.h"
#include "plant.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/periodic_task.h"

namespace skinsim::scheduler::cosim {

class PumaProcess {
 public:
  PumaProcess(Kernel& kernel, OwnerId puma_owner, OwnerId servo_owner, const scenario::Scenario& sc,
              const CosimOptions& options, Plant& plant, Buses& buses,
              const PlannerProcess& planner, CosimResult& report);

  // Null: no injected faults.
  void inject(FaultInjector* faults) { faults_ = faults; }
  // Starts the inner loop, then the command ticks.
  void start();
  // Its clock (command and inner ticks) drifts `extra_ppm` more than the scenario's from now
  // on (a clock_drift fault).
  void retime(double extra_ppm);
  // The host ended the leg: appends its last path point; following restarts from rest.
  void end_leg();

 private:
  void command_tick();
  void inner_tick();
  void duplicate_command(const models::CommandBytes& bytes);
  void note_follow_smoothness();
  void note_tracking();
  void record_path_point();

  Kernel& kernel_;
  OwnerId puma_owner_;
  Plant& plant_;
  Buses& buses_;
  const PlannerProcess& planner_;
  CosimResult& report_;
  FaultInjector* faults_ = nullptr;
  bool record_path_;             // CosimOptions::record_path
  double optics_reuse_below_m_;  // sim.optics_reuse_below_m
  Eigen::Vector2d last_follow_cmd_ = Eigen::Vector2d::Zero();
  // Servo tracking (LegResult::tracking_*): at each command tick of the leg, the time, the
  // reported position and the planner's bytes in the register (the bytes of tick k drive
  // the cycle from tick k+1 to k+2); per finished cycle, the commanded and the moved
  // displacement's error and the commanded length, over the last kTrackingCycles cycles.
  struct Tick {
    SimTime t;
    Eigen::Vector2d reported, bytes;
  };
  struct Cycle {
    SimTime start;
    double error_deg, commanded_deg, moved_deg;
  };
  std::deque<Tick> ticks_;
  std::deque<Cycle> cycles_;
  std::uint64_t tracking_leg_ = 0;  // the leg generation the history belongs to
  double planner_velocity_scale_deg_s_;
  PeriodicTask command_task_, servo_task_;
  SimTime inner_period_;
  double drift_ppm_;  // the scenario's
  double command_period_s_;
};

}  // namespace skinsim::scheduler::cosim
