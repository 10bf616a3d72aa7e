// The safety figure of SYSTEM.md section 10, from what is configured (issue 16 part 1): the
// fastest approach speed of any skin point (the planner's largest command in counts, at the
// servo's actual velocity per count, through the arm geometry), the servo's stopping
// distance, and the distance budget (detection and following distances through the
// calibrated response, the clearance the run must keep). The physical limit, stated once:
//   reaction x approach speed + stopping distance <= budget.
#pragma once

#include <string>

#include "skinsim/core/sim_time.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/timing_sensing.h"
#include "skinsim/scheduler/timing_stopping.h"

namespace skinsim::scheduler::timing {

struct ApproachSpeed {
  double joint_speed_rad_s = 0;  // bound on |(dtheta1, dtheta2)| the servo moves at
  double sigma_max_m_rad = 0;    // largest sigma(J) over the skin and theta2
  double speed_m_s = 0;          // max over skin points and poses of |J(q) qdot|
  std::string where;             // the skin point and pose of the maximum
  std::string derivation;
};

// max over the skin (the 80 pair sites and the corners of both link boxes) and theta2 in its
// limits (0.25 deg grid; the speed does not depend on theta1) of sigma_max(J) * joint speed.
// Joint speed: the planner commands a direction of norm max_speed in its own counts
// (max_speed / its assumed velocity_scale), rounding adds at most 0.5 count per joint,
// saturation caps at 127; the servo turns a count into arm.servo.velocity_scale_deg_s.
ApproachSpeed fastest_approach_speed(const scenario::Scenario& sc);

struct SafetyBudget {
  SensingDistances sensing;
  double clearance_m = 0;  // the clearance the run must keep (expect: the larger limit)
  // At the albedo end where the budget is least:
  double albedo = 0;
  double detection_m = 0, nominal_m = 0;  // detection and following distances
  double approach_m = 0;                  // detection - following: reach following first
  double following_m = 0;                 // following - clearance: no closer while following
  double margin_m = 0;                    // min(approach, following): the budget
  ServoStop stop;                         // distance the servo goes on after the chain
  std::string derivation;
};
SafetyBudget safety_budget(const scenario::Scenario& sc);
// With the approach speed's sigma(J) already known (saves the scan).
SafetyBudget safety_budget(const scenario::Scenario& sc, const ApproachSpeed& speed);

// The largest reaction time the budget allows: (margin - stopping distance) / fastest
// approach speed (floor, ns; 0 when nothing is left).
SimTime reaction_budget(const scenario::Scenario& sc);
SimTime reaction_budget(const ApproachSpeed& speed, const SafetyBudget& budget);

}  // namespace skinsim::scheduler::timing
