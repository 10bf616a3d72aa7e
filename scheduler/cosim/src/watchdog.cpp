// The contact watchdog on the true geometry, with its exact skip of checks that could find
// neither contact nor a new minimum.
#include "watchdog.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "skinsim/core/units.h"
#include "skinsim/scheduler/periodic_clock.h"

namespace skinsim::scheduler::cosim {

namespace {
constexpr double kDeadZoneHistory_s = 0.5;  // how far back a contact's point is looked for
}  // namespace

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
      kin_(sc.arm.geometry),
      // The beam's cone out to the paper's detection range of about 5 in (2 x the following
      // distance): a point beyond it or outside every cone could not have been seen.
      beam_{units::deg_to_rad(sc.hardware.layout.beam_half_angle_deg),
            units::in_to_m(2.0 * sc.hardware.optics.nominal_distance_in)},
      history_size_(static_cast<std::size_t>(
          std::clamp(kDeadZoneHistory_s / sc.sim.watchdog_period.seconds(), 1.0, 2000.0))),
      history_spacing_s_(sc.sim.watchdog_period.seconds()),
      target_tolerance_rad_(units::deg_to_rad(sc.controller.planner.target_tolerance_deg)),
      task_(PeriodicClock(SimTime::ns(0), sc.sim.watchdog_period), kPrioHost, owner,
            "host.watchdog", [this](Kernel&, std::int64_t) { check(); }) {
  for (const auto& o : sc.world.obstacles) obstacle_names_.push_back(o.name);
}

void Watchdog::world_changed(const models::WorldParams& world) {
  obstacle_names_.clear();
  for (const auto& o : world.obstacles) obstacle_names_.push_back(o.name);
  clear_ref_valid_ = false;
}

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
  history_.push_back(q);
  if (history_.size() > history_size_) history_.pop_front();
  report_.path_length_rad += step;
  if (buses_.leg_active) {
    LegResult& leg = report_.legs.back();
    leg.path_length_rad += step;
    if (!leg.target_entered) {
      leg.path_to_target_rad += step;
      const double d1 = q.theta1_rad - units::deg_to_rad(leg.target_theta1_deg);
      const double d2 = q.theta2_rad - units::deg_to_rad(leg.target_theta2_deg);
      leg.target_entered = std::hypot(d1, d2) <= target_tolerance_rad_;
    }
  }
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
  const models::Clearance cl = plant_.truth.clearance(q);
  const double c = cl.clearance_m;
  clear_ref_valid_ = std::isfinite(c);
  clear_ref_q_ = q;
  clear_ref_m_ = c;
  last_clearance_ = {kernel_.now(), c};
  report_.min_clearance_m = std::min(report_.min_clearance_m, c);
  if (c <= 0) {
    ++report_.contact_count;
    host_.stop(scenario::LegOutcome::kCollision, contact_text(cl));
  }
}

std::string Watchdog::contact_text(const models::Clearance& c) {
  const bool fore = c.link == models::ArmLink::kForearm;
  for (const models::WorldPart& part : plant_.truth.parts())
    if (part.obstacle_index == c.obstacle_index && part.part_index == c.part_index) {
      const std::vector<models::JointAngles> poses(history_.begin(), history_.end());
      const ContactCause cause =
          contact_cause(kin_, plant_.optics.layout(), beam_, part, fore, poses, history_spacing_s_);
      const std::string name =
          c.obstacle_index >= 0 && c.obstacle_index < static_cast<int>(obstacle_names_.size())
              ? obstacle_names_[static_cast<std::size_t>(c.obstacle_index)]
              : std::string("?");
      return contact_reason(cause, name, fore,
                            static_cast<double>(poses.size() - 1) * history_spacing_s_);
    }
  return "the arm touched an obstacle";
}

}  // namespace skinsim::scheduler::cosim
