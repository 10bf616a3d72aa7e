// What a probe on the bench sees of a run between its steps (cosim_session.h): read from
// the parts, the receivers and the clearance from copies, so that the run is not changed.
#include <limits>

#include "run.h"
#include "skinsim/controller/dpp.h"

namespace skinsim::scheduler::cosim {

CosimProbe Run::probe() const {
  CosimProbe p;
  p.time = kernel_.now();
  p.leg = buses_.leg_active ? static_cast<int>(buses_.leg) : -1;
  // The fixed-step arm reads without changing its trajectory; CVODE's would (its steps).
  const models::PumaServoState& arm =
      plant_.arm.fixed_step() ? plant_.arm.state() : plant_.arm.last_state();
  p.arm_time = SimTime::from_seconds(arm.time_s());
  const models::JointAngles q = arm.angles();
  const Eigen::Vector2d w = arm.velocity_rad_s();
  p.theta1_rad = q.theta1_rad;
  p.theta2_rad = q.theta2_rad;
  p.omega1_rad_s = w.x();
  p.omega2_rad_s = w.y();
  p.torque1_nm = arm.torque_nm.x();
  p.torque2_nm = arm.torque_nm.y();
  p.reported1_rad = buses_.reported.x();
  p.reported2_rad = buses_.reported.y();
  p.cmd1_count = buses_.command_register[0];
  p.cmd2_count = buses_.command_register[1];
  p.mode = buses_.leg_active ? controller::dpp_mode_name(planner_.dpp_state().mode) : "idle";
  if (!probe_world_) probe_world_ = std::make_unique<models::World>(sc_.world, sc_.arm.geometry);
  p.clearance_m = probe_world_->clearance_m(q);
  p.select_byte = senscon_.select_byte();
  p.mux_address = buses_.mux_address;
  for (int m = 0; m < plant_.skin.modules(); ++m) {
    const auto rx = plant_.skin.copy_at_time(m);
    p.modules.push_back({rx->analog_out_v(), rx->settled_analog_out_v(), rx->digital_out()});
  }
  p.pairs = senscon_.pair_samples();
  p.planner_steps = report_.planner_steps;
  p.planner_overruns = report_.planner_overruns;
  p.polls = report_.polls;
  p.samples = report_.samples.samples;
  p.planner_busy = planner_.busy();
  p.last_poll_time = senscon_.last_poll_time();
  p.max_poll_time = report_.max_poll_time;
  p.last_planner_response = planner_.last_response();
  p.max_planner_response = planner_.max_response();
  p.max_error_counts = report_.samples.max_error_counts;
  return p;
}

}  // namespace skinsim::scheduler::cosim
