// Why the arm touched an obstacle, from the true geometry alone (the host's view, never the
// controller's): whether the obstacle's point nearest the touching link lay in some pair's
// beam at any watchdog check of the recent past. A point no beam reached was in a dead zone
// of the skin (a layout finding: the planner could not have known); docs/controller.md,
// root cause 9.
#pragma once

#include <span>
#include <string>

#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/world.h"

namespace skinsim::scheduler::cosim {

// What a pair's beam reaches in the arm's plane: within `half_angle_rad` of the LED's
// normal and within `range_m` of the LED.
struct BeamReach {
  double half_angle_rad = 0.0;
  double range_m = 0.0;
};

struct ContactCause {
  bool dead_zone = false;      // the point was in no beam at any pose of the history
  int seeing_pair = -1;        // otherwise the pair whose beam held it last
  double seen_before_s = 0.0;  // and how long before the contact (history spacing)
};

// The obstacle part's point nearest to `link` (planar: a convex outline or a circle).
Eigen::Vector2d nearest_point_to_link(const models::WorldPart& part, const models::LinkBox& link);

// `history`: the arm's poses at the watchdog's checks, oldest first, the contact pose last,
// `spacing_s` apart; `part` the touching obstacle part, `fore` whether the forearm touched.
ContactCause contact_cause(const models::ArmKinematics& kin,
                           const hardware_models::SkinLayout& layout, const BeamReach& beam,
                           const models::WorldPart& part, bool fore,
                           std::span<const models::JointAngles> history, double spacing_s);

// The host's reason text for a contact with obstacle `name`.
std::string contact_reason(const ContactCause& c, const std::string& name, bool fore,
                           double history_s);

}  // namespace skinsim::scheduler::cosim
