// The host: legs in sequence, their timeouts, the abort, and the run's overall result.
#include "host_process.h"

#include "skinsim/core/units.h"

namespace skinsim::scheduler::cosim {

using scenario::LegOutcome;

HostProcess::HostProcess(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc, Buses& buses,
                         PlannerProcess& planner, PumaProcess& puma, CosimResult& report)
    : kernel_(kernel),
      owner_(owner),
      sc_(sc),
      buses_(buses),
      planner_(planner),
      puma_(puma),
      report_(report) {}

void HostProcess::start() {
  if (sc_.host.targets.empty()) {
    kernel_.schedule(SimTime::ns(0), kPrioHost, owner_, "host.done",
                     [this] { finish(LegOutcome::kNone, "no targets"); });
  } else {
    kernel_.schedule(SimTime::ns(0), kPrioHost, owner_, "host.start", [this] { start_leg(0); });
  }
  if (sc_.host.abort_at > SimTime::ns(0))
    kernel_.schedule(sc_.host.abort_at, kPrioHost, owner_, "host.abort",
                     [this] { stop(LegOutcome::kAborted, "aborted by the host"); });
}

// The planner's parameters for `target` (its own gain, when it has one).
controller::PlannerParams HostProcess::planner_params(const scenario::TargetParams& target) const {
  controller::PlannerParams p = sc_.controller.planner;
  if (target.kp_deg_per_v > 0) p.kp_deg_per_v = target.kp_deg_per_v;
  return p;
}

void HostProcess::start_leg(std::size_t leg) {
  const SimTime now = kernel_.now();
  buses_.leg = leg;
  ++buses_.leg_generation;
  const scenario::TargetParams& target = sc_.host.targets.at(leg);
  const controller::PlannerParams p = planner_params(target);
  planner_.start_leg(p, Eigen::Vector2d(units::deg_to_rad(target.theta1_deg),
                                        units::deg_to_rad(target.theta2_deg)));
  buses_.leg_active = true;
  if (traces_) traces_->bus_state(now, true, planner_.dpp_state().mode, buses_.command_register);
  LegResult r;
  r.target_theta1_deg = target.theta1_deg;
  r.target_theta2_deg = target.theta2_deg;
  r.kp_deg_per_v = p.kp_deg_per_v;
  r.start = now;
  report_.legs.push_back(r);
  leg_timeout_ = kernel_.schedule(now + sc_.host.leg_timeout, kPrioHost, owner_, "host.leg_timeout",
                                  [this] { end_leg(LegOutcome::kTimeout, "leg timeout"); });
}

void HostProcess::end_leg(LegOutcome result, const std::string& reason) {
  if (!buses_.leg_active || finished_) return;
  const SimTime now = kernel_.now();
  buses_.leg_active = false;
  ++buses_.leg_generation;
  kernel_.cancel(leg_timeout_);
  LegResult& r = report_.legs.back();
  r.result = result;
  r.reason = reason;
  r.end = now;
  r.hits = planner_.dpp_state().hits;
  r.leaves = planner_.dpp_state().leaves;
  if (r.follow_cycles > 0) r.follow_turn_deg_mean /= r.follow_cycles;
  puma_.end_leg();
  buses_.command_register = {0, 0};  // the host stops the arm
  if (traces_) traces_->bus_state(now, false, planner_.dpp_state().mode, buses_.command_register);
  if (scenario::ends_run(result)) {
    finish(result, reason);
    return;
  }
  const std::size_t next = buses_.leg + 1;
  const SimTime when = now + sc_.sim.leg_settle;
  if (next < sc_.host.targets.size()) {
    kernel_.schedule(when, kPrioHost, owner_, "host.next_leg", [this, next] { start_leg(next); });
  } else {
    legs_done_ = true;
    kernel_.schedule(when, kPrioHost, owner_, "host.done",
                     [this] { finish(LegOutcome::kNone, "all legs done"); });
  }
}

void HostProcess::retarget() {
  if (!buses_.leg_active || finished_) return;
  const scenario::TargetParams& target = sc_.host.targets.at(buses_.leg);
  const controller::PlannerParams p = planner_params(target);
  planner_.start_leg(p, Eigen::Vector2d(units::deg_to_rad(target.theta1_deg),
                                        units::deg_to_rad(target.theta2_deg)));
  LegResult& r = report_.legs.back();
  r.target_theta1_deg = target.theta1_deg;
  r.target_theta2_deg = target.theta2_deg;
  r.kp_deg_per_v = p.kp_deg_per_v;
}

void HostProcess::stop(LegOutcome result, const std::string& reason) {
  if (buses_.leg_active)
    end_leg(result, reason);
  else
    finish(result, reason);
}

void HostProcess::run_ended(const RunStatus& status) {
  if (status.reason == RunStatus::kError) {
    report_.result = LegOutcome::kAborted;
    if (!report_.legs.empty() && report_.legs.back().result == LegOutcome::kNone) {
      report_.legs.back().result = LegOutcome::kAborted;
      report_.legs.back().reason = status.component + ": " + status.message;
      report_.legs.back().end = kernel_.now();
    }
  } else if (!finished_) {  // max_time reached with a leg still running
    stop(LegOutcome::kTimeout, "sim.max_time reached");
  }
}

void HostProcess::finish(LegOutcome forced, const std::string& why) {
  if (finished_) return;
  finished_ = true;
  LegOutcome overall = forced;
  if (overall == LegOutcome::kNone) {
    overall = LegOutcome::kReached;
    for (const LegResult& l : report_.legs)
      if (l.result == LegOutcome::kUnreachable) overall = LegOutcome::kUnreachable;
  }
  report_.result = overall;
  kernel_.request_stop(why);
}

}  // namespace skinsim::scheduler::cosim
