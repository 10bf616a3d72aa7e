// The safety figure of SYSTEM.md section 10: the fastest approach speed of any skin point
// (from the planner's joint speed limit, the command byte quantisation and saturation, and
// the arm geometry) and the distance budget (detection range minus following distance).
#pragma once

#include <string>

#include "skinsim/core/sim_time.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::scheduler::timing {

struct ApproachSpeed {
  double joint_speed_rad_s = 0;  // bound on |(dtheta1, dtheta2)| commanded
  double speed_m_s = 0;          // max over skin points and poses of |J(q) qdot|
  std::string where;             // the skin point and pose of the maximum
  std::string derivation;
};

// max over the skin (the 80 pair sites and the corners of both link boxes) and theta2 in its
// limits (0.25 deg grid; the speed does not depend on theta1) of sigma_max(J) * joint speed.
// Joint speed: the planner commands a direction of Euclidean norm min(speed, max_speed);
// rounding to counts adds at most 0.5 count per joint, saturation caps at 127 counts.
ApproachSpeed fastest_approach_speed(const scenario::Scenario& sc);

struct SafetyBudget {
  double detection_m = 0, nominal_m = 0, margin_m = 0;  // margin = detection - nominal
};
SafetyBudget safety_budget(const scenario::Scenario& sc);

// The largest reaction time the budget allows: margin / fastest approach speed (floor, ns).
SimTime reaction_budget(const scenario::Scenario& sc);

}  // namespace skinsim::scheduler::timing
