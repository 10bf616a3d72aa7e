// The contact watchdog on the true geometry, with its exact skip of checks that could find
// neither contact nor a new minimum.
#include "watchdog.h"

#include <algorithm>
#include <cmath>

#include "skinsim/scheduler/periodic_clock.h"

namespace skinsim::scheduler::cosim {

// The link boxes: upper arm [0, l1] x +-w1/2, forearm [-tail, l2] x +-w2/2.
Watchdog::Watchdog(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc, Plant& plant,
                   const Buses& buses, HostProcess& host, CosimResult& report)
    : kernel_(kernel),
      plant_(plant),
      buses_(buses),
      host_(host),
      report_(report),
      upper_reach_m_(sc.arm.geometry.l1_m + 0.5 * sc.arm.geometry.upper_width_m),
      fore_reach_m_(std::max(sc.arm.geometry.l2_m, sc.arm.geometry.elbow_tail_m) +
                    0.5 * sc.arm.geometry.fore_width_m),
      elbow_radius_m_(sc.arm.geometry.l1_m),
      task_(PeriodicClock(SimTime::ns(0), sc.sim.watchdog_period), kPrioHost, owner,
            "host.watchdog", [this](Kernel&, std::int64_t) { check(); }) {}

void Watchdog::start() {
  last_q_ = plant_.true_angles();
  report_.min_clearance_m = plant_.truth.clearance_m(last_q_);
  task_.start(kernel_);
}

// Checks the true clearance; accumulates the C-space path of the true joint angles.
void Watchdog::check() {
  const models::JointAngles q = plant_.true_angles();
  const double step =
      std::hypot(q.theta1_rad - last_q_.theta1_rad, q.theta2_rad - last_q_.theta2_rad);
  last_q_ = q;
  report_.path_length_rad += step;
  if (buses_.leg_active) report_.legs.back().path_length_rad += step;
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
  if (clear_ref_valid_ && bound_m > 0 && bound_m > report_.min_clearance_m) {
    last_clearance_ = {SimTime::ns(-1), 0.0};
    return;
  }
  const double c = plant_.truth.clearance_m(q);
  clear_ref_valid_ = std::isfinite(c);
  clear_ref_q_ = q;
  clear_ref_m_ = c;
  last_clearance_ = {kernel_.now(), c};
  report_.min_clearance_m = std::min(report_.min_clearance_m, c);
  if (c <= 0) {
    ++report_.contact_count;
    host_.stop("collision", "the arm touched an obstacle");
  }
}

}  // namespace skinsim::scheduler::cosim
