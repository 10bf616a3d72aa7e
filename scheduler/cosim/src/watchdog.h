// The host's contact watchdog: checks the true clearance periodically and accumulates the
// C-space path of the true joint angles; the run stops at the first contact.
#pragma once

#include <deque>
#include <optional>
#include <utility>

#include "buses.h"
#include "contact_cause.h"
#include "host_process.h"
#include "plant.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/periodic_task.h"

namespace skinsim::scheduler::cosim {

class Watchdog {
 public:
  Watchdog(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc, Plant& plant,
           const Buses& buses, HostProcess& host, CosimResult& report);

  // Measures the start pose, then starts the periodic checks.
  void start();
  // The plant's world changed: the obstacles' names anew, and the next check computes the
  // clearance (the exact skip's reference was of the old world).
  void world_changed(const models::WorldParams& world);
  // The clearance the watchdog computed at t, if its check at t computed one.
  std::optional<double> clearance_at(SimTime t) const {
    return last_clearance_.first == t ? std::optional<double>(last_clearance_.second)
                                      : std::nullopt;
  }

 private:
  void check();
  // The reason text of a contact found at pose q (contact_cause.h).
  std::string contact_text(const models::Clearance& c);

  Kernel& kernel_;
  Plant& plant_;
  const Buses& buses_;
  HostProcess& host_;
  CosimResult& report_;
  models::JointAngles last_q_;
  std::pair<SimTime, double> last_clearance_{SimTime::ns(-1), 0.0};  // the last computed check
  // The last computed clearance, for the exact skip (watchdog.cpp).
  bool clear_ref_valid_ = false;
  models::JointAngles clear_ref_q_;
  double clear_ref_m_ = 0.0;
  // Bounds on how far a point of the arm is from its joint: upper arm from the shoulder,
  // forearm from the elbow; and the shoulder-elbow distance.
  double upper_reach_m_, fore_reach_m_, elbow_radius_m_;
  // The poses of the last checks, for the dead-zone test of a contact (contact_cause.h).
  models::ArmKinematics kin_;
  BeamReach beam_;
  std::deque<models::JointAngles> history_;
  std::size_t history_size_;
  double history_spacing_s_;
  double target_tolerance_rad_;  // the planner's: a leg's path to T ends inside it
  std::vector<std::string> obstacle_names_;
  PeriodicTask task_;
};

}  // namespace skinsim::scheduler::cosim
