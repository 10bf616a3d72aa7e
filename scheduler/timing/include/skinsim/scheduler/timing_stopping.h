// The servo's mechanical lag and stopping distance (issue 16 part 1): how far the arm goes
// on after the reaction chain ends (the inner loop first uses the new command), found by
// simulating the project's own PUMA servo model (PD loop, torque limits, the arm's dynamics,
// the run's integrator): the planner's fastest command until the motion is steady, then a
// zero command; the joint travel from the instant the zero reference first drives the loop.
#pragma once

#include <string>

#include "skinsim/models/arm_kinematics.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::scheduler::timing {

struct ServoStop {
  double lag_rad = 0;      // |reference - position| at steady fastest speed (largest case)
  double travel_rad = 0;   // largest |q(t) - q(t_stop)|, t >= t_stop, over the cases
  double stop_time_s = 0;  // when that case's travel reached 99 % of its largest value
  double stop_m = 0;       // travel_rad x the largest sigma(J) of the skin (m/rad)
  std::string where;       // the case of the largest travel
  std::string derivation;
};

// One case: the planner's bytes for joint-space `direction` at max speed from pose q0.
struct StopCase {
  double lag_rad = 0, travel_rad = 0, stop_time_s = 0;
  double t_stop_s = 0;  // the zero reference's first inner tick
};
StopCase simulate_stop(const scenario::Scenario& sc, const models::JointAngles& q0, double dir1,
                       double dir2);

// Over poses theta2 in {-90, 0, 90} deg and directions (1,0), (0,1), (1,1), (1,-1) (each
// both ways); sigma_max_m_rad scales the joint travel to the skin.
ServoStop servo_stopping(const scenario::Scenario& sc, double sigma_max_m_rad);

}  // namespace skinsim::scheduler::timing
