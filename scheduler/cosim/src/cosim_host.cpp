// The host workstation: sends the targets in sequence, times legs out, aborts on request,
// and watches the true geometry for contact (the run stops at the first contact).
#include <algorithm>
#include <cmath>

#include "cosim_run.h"
#include "skinsim/core/units.h"

namespace skinsim::scheduler::cosim {

void Run::host_start_leg(std::size_t leg) {
  const SimTime now = kernel_.now();
  leg_ = leg;
  ++leg_generation_;
  const scenario::TargetParams& target = sc_.host.targets.at(leg);
  controller::PlannerParams p = sc_.controller.planner;
  if (target.kp_deg_per_v > 0) p.kp_deg_per_v = target.kp_deg_per_v;
  dpp_ = std::make_unique<controller::Dpp>(p);
  const Eigen::Vector2d goal(units::deg_to_rad(target.theta1_deg),
                             units::deg_to_rad(target.theta2_deg));
  dpp_state_ = dpp_->start(reported_, goal);
  leg_active_ = true;
  LegResult r;
  r.target_theta1_deg = target.theta1_deg;
  r.target_theta2_deg = target.theta2_deg;
  r.kp_deg_per_v = p.kp_deg_per_v;
  r.start = now;
  result_.legs.push_back(r);
  leg_timeout_ =
      kernel_.schedule(now + sc_.host.leg_timeout, kPrioHost, host_owner_, "host.leg_timeout",
                       [this] { host_end_leg("timeout", "leg timeout"); });
}

void Run::host_end_leg(const std::string& result, const std::string& reason) {
  if (!leg_active_ || finished_) return;
  const SimTime now = kernel_.now();
  leg_active_ = false;
  ++leg_generation_;
  kernel_.cancel(leg_timeout_);
  LegResult& r = result_.legs.back();
  r.result = result;
  r.reason = reason;
  r.end = now;
  r.hits = dpp_state_.hits;
  r.leaves = dpp_state_.leaves;
  if (r.follow_cycles > 0) r.follow_turn_deg_mean /= r.follow_cycles;
  if (options_.record_path) record_path_point();
  last_follow_cmd_ = Eigen::Vector2d::Zero();
  command_register_ = {0, 0};  // the host stops the arm
  if (result == "collision" || result == "timeout" || result == "aborted") {
    host_finish(result, reason);
    return;
  }
  const std::size_t next = leg_ + 1;
  const SimTime when = now + sc_.sim.leg_settle;
  if (next < sc_.host.targets.size()) {
    kernel_.schedule(when, kPrioHost, host_owner_, "host.next_leg",
                     [this, next] { host_start_leg(next); });
  } else {
    kernel_.schedule(when, kPrioHost, host_owner_, "host.done",
                     [this] { host_finish("", "all legs done"); });
  }
}

// Checks the true clearance; accumulates the C-space path of the true joint angles.
void Run::host_watchdog() {
  const models::JointAngles q = true_angles();
  const double step =
      std::hypot(q.theta1_rad - last_q_.theta1_rad, q.theta2_rad - last_q_.theta2_rad);
  last_q_ = q;
  result_.path_length_rad += step;
  if (leg_active_) result_.legs.back().path_length_rad += step;
  // Exact skip: since the last computed clearance no point of the upper arm has moved more
  // than upper_reach |d theta1| (a turn about the shoulder) and none of the forearm more than
  // l1 |d theta1| (the elbow) + fore_reach |d theta1 + d theta2| (its turn about the elbow);
  // the clearance is accurate to 0.5 mm (world.h), so when the reference clearance less that
  // motion stays 1 mm above both zero and the minimum so far, this check could neither find
  // contact nor a new minimum; the recorder then computes its own value. (The minimum over
  // the checks made is then the minimum over all checks, whichever are skipped.)
  constexpr double kClearanceSlack_m = 1e-3;
  const double d1 = q.theta1_rad - clear_ref_q_.theta1_rad;
  const double d2 = q.theta2_rad - clear_ref_q_.theta2_rad;
  const double moved_m =
      std::max(upper_reach_m_ * std::abs(d1),
               elbow_radius_m_ * std::abs(d1) + fore_reach_m_ * std::abs(d1 + d2));
  const double bound_m = clear_ref_m_ - moved_m - kClearanceSlack_m;
  if (clear_ref_valid_ && bound_m > 0 && bound_m > result_.min_clearance_m) {
    last_clearance_ = {SimTime::ns(-1), 0.0};
    return;
  }
  const double c = truth_->clearance_m(q);
  clear_ref_valid_ = std::isfinite(c);
  clear_ref_q_ = q;
  clear_ref_m_ = c;
  last_clearance_ = {kernel_.now(), c};
  result_.min_clearance_m = std::min(result_.min_clearance_m, c);
  if (c <= 0) {
    ++result_.contact_count;
    if (leg_active_)
      host_end_leg("collision", "the arm touched an obstacle");
    else
      host_finish("collision", "the arm touched an obstacle");
  }
}

// Ends the run. `forced` (non-empty) overrides the result computed from the legs.
void Run::host_finish(const std::string& forced, const std::string& why) {
  if (finished_) return;
  finished_ = true;
  std::string overall = forced;
  if (overall.empty()) {
    overall = "reached";
    for (const LegResult& l : result_.legs)
      if (l.result == "unreachable") overall = "unreachable";
  }
  result_.result = overall;
  kernel_.request_stop(why);
}

}  // namespace skinsim::scheduler::cosim
