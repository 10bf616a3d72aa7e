// The Planner's periodic step:
//
//   planner activation k (every 1.6 ms on the Planner's clock):
//     if the previous step is still running: an overrun, this activation is lost
//     read the PUMA's last reported position; copy it to the position register (Senscon)
//     read the newest complete shared-memory records; run DPP + the step planner
//     after its execution time (cost "planner_step"): write the two command bytes
#include "planner_process.h"

#include <algorithm>

#include "skinsim/scheduler/periodic_clock.h"

namespace skinsim::scheduler::cosim {

PlannerProcess::PlannerProcess(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc,
                               const CosimOptions& options, const hardware_models::CostModel& costs,
                               Buses& buses, CosimResult& report)
    : kernel_(kernel),
      owner_(owner),
      record_path_(options.record_path),
      buses_(buses),
      report_(report),
      cost_(costs, sc.sim.cost_mode, Rng(sc.sim.seed, "planner-costs")),
      task_(PeriodicClock::from_drift_ppm(sc.computers.planner.phase, sc.computers.planner.period,
                                          sc.computers.planner.drift_ppm),
            kPrioComputers, owner, "planner.step",
            [this](Kernel&, std::int64_t k) { activation(k); }),
      period_(sc.computers.planner.period),
      drift_ppm_(sc.computers.planner.drift_ppm) {}

void PlannerProcess::retime(double extra_ppm) {
  task_.retime(kernel_,
               PeriodicClock::from_drift_ppm(SimTime::ns(0), period_, drift_ppm_ + extra_ppm));
}

void PlannerProcess::start_leg(const controller::PlannerParams& p, const Eigen::Vector2d& goal) {
  dpp_ = std::make_unique<controller::Dpp>(p);
  dpp_state_ = dpp_->start(buses_.reported, goal);
}

void PlannerProcess::activation(std::int64_t /*k*/) {
  const SimTime now = kernel_.now();
  // A skipped activation never runs: no step, no bytes, no overrun.
  report_.planner_clock.note(now, period_.seconds() * (1.0 - drift_ppm_ * 1e-6));
  if (faults_) faults_->note_activation(scenario::FaultComputer::kPlanner, now);
  if (faults_ && faults_->planner_step_skipped(now)) return;
  if (busy_) {
    ++report_.planner_overruns;
    kernel_.schedule(now, kPrioComputers, owner_, "planner.overrun", [] {});
    return;
  }
  ++report_.planner_steps;
  busy_ = true;
  step_start_ = now;
  buses_.position_register = buses_.reported;
  controller::VelocityBytes bytes{};
  controller::DppMode mode = dpp_state_.mode;
  if (buses_.leg_active) {
    const Eigen::Vector2d& theta = buses_.reported;
    const int losses = dpp_state_.contact_losses;
    const controller::PlannerStep step =
        controller::planner_step(*dpp_, dpp_state_, theta, buses_.shm, now);
    if (dpp_state_.contact_losses > losses) note_contact_loss(now);
    bytes = step.bytes;
    mode = step.dpp.mode;
    if (traces_) traces_->planner_step(now, buses_.leg, step, theta, dpp_state_.hit);
    if (traces_)
      traces_->bus_state(now, buses_.leg_active, dpp_state_.mode, buses_.command_register);
    if (record_path_ && (step.dpp.hit || step.dpp.leave))
      report_.path_events.push_back({now, theta.x(), theta.y(), step.dpp.hit});
  }
  SimTime done = now + cost_("planner_step");
  if (faults_) done = done + faults_->planner_step_delay(now);  // a late step stays busy
  const std::uint64_t leg = buses_.leg_generation;
  kernel_.schedule(done, kPrioComputers, owner_, "planner.write_bytes",
                   [this, bytes, mode, leg] { write_bytes(bytes, mode, leg); });
}

// A loss of contact while following, on the leg's record (the verdict counts them).
void PlannerProcess::note_contact_loss(SimTime now) {
  LegResult& leg = report_.legs.back();
  leg.lost_contacts = dpp_state_.contact_losses;
  if (leg.lost_contact_at.size() < kLostContactTimesKept) leg.lost_contact_at.push_back(now);
}

// The step's result reaches the robot interface; a finished leg is reported to the host.
// A step started under an earlier leg (the host switched targets while it ran) reports
// nothing about the new leg.
void PlannerProcess::write_bytes(controller::VelocityBytes bytes, controller::DppMode mode,
                                 std::uint64_t leg) {
  busy_ = false;
  last_response_ = kernel_.now() - step_start_;
  max_response_ = std::max(max_response_, last_response_);
  buses_.command_register = {bytes.joint1, bytes.joint2};
  if (traces_)
    traces_->bus_state(kernel_.now(), buses_.leg_active, dpp_state_.mode, buses_.command_register);
  if (!buses_.leg_active || leg != buses_.leg_generation) return;
  if (mode == controller::DppMode::kReached)
    on_leg_over(scenario::LegOutcome::kReached, dpp_state_.reason);
  else if (mode == controller::DppMode::kUnreachable)
    on_leg_over(scenario::LegOutcome::kUnreachable, dpp_state_.reason);
}

}  // namespace skinsim::scheduler::cosim
