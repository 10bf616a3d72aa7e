// The Planner's periodic step and the PUMA controller's ticks.
//
//   planner activation k (every 1.6 ms on the Planner's clock):
//     if the previous step is still running: an overrun, this activation is lost
//     read the PUMA's last reported position; copy it to the position register (Senscon)
//     read the newest complete shared-memory records; run DPP + the step planner
//     after its execution time (cost "planner_step"): write the two command bytes
//   PUMA command tick (every 36 ms): latch the command bytes, report the position
//   servo inner tick (every 1 ms): PD torque from the measured state
#include <cmath>

#include "cosim_run.h"

namespace skinsim::scheduler::cosim {

void Run::planner_activation(std::int64_t /*k*/) {
  const SimTime now = kernel_.now();
  if (planner_busy_) {
    ++result_.planner_overruns;
    kernel_.schedule(now, kPrioComputers, planner_owner_, "planner.overrun", [] {});
    return;
  }
  ++result_.planner_steps;
  planner_busy_ = true;
  position_register_ = reported_;
  controller::VelocityBytes bytes{};
  controller::DppMode mode = dpp_state_.mode;
  if (leg_active_) {
    const controller::PlannerStep step =
        controller::planner_step(*dpp_, dpp_state_, reported_, shm_, now);
    bytes = step.bytes;
    mode = step.dpp.mode;
    record_planner(step, reported_);
    if (options_.record_path && (step.dpp.hit || step.dpp.leave))
      result_.path_events.push_back({now, reported_.x(), reported_.y(), step.dpp.hit});
  }
  const SimTime done = now + (*planner_cost_)("planner_step");
  const std::uint64_t leg = leg_generation_;
  kernel_.schedule(done, kPrioComputers, planner_owner_, "planner.write_bytes",
                   [this, bytes, mode, leg] { planner_write_bytes(bytes, mode, leg); });
}

// The step's result reaches the robot interface; a finished leg is reported to the host.
// A step started under an earlier leg (the host switched targets while it ran) reports
// nothing about the new leg.
void Run::planner_write_bytes(controller::VelocityBytes bytes, controller::DppMode mode,
                              std::uint64_t leg) {
  planner_busy_ = false;
  command_register_ = {bytes.joint1, bytes.joint2};
  if (!leg_active_ || leg != leg_generation_) return;
  if (mode == controller::DppMode::kReached)
    host_end_leg("reached", dpp_state_.reason);
  else if (mode == controller::DppMode::kUnreachable)
    host_end_leg("unreachable", dpp_state_.reason);
}

void Run::puma_command_tick() {
  const models::PumaServo& servo = plant_->servo();
  note_follow_smoothness();
  if (options_.record_path && leg_active_) record_path_point();
  servo.on_command_tick(plant_->state(), kernel_.now(), command_register_);
  const models::JointAngles r = servo.reported_position(plant_->state());
  reported_ = {r.theta1_rad, r.theta2_rad};
}

// Appends the true pose and the DPP mode to the path record (CosimOptions::record_path).
void Run::record_path_point() {
  const models::JointAngles q = true_angles();
  result_.path.push_back(
      {kernel_.now(), q.theta1_rad, q.theta2_rad, controller::dpp_mode_name(dpp_state_.mode)});
}

// Accumulates the turn of the commanded direction between consecutive following cycles.
void Run::note_follow_smoothness() {
  const Eigen::Vector2d cmd(command_register_[0], command_register_[1]);
  const bool following =
      leg_active_ && dpp_state_.mode == controller::DppMode::kFollow && cmd.norm() > 0;
  if (following && last_follow_cmd_.norm() > 0) {
    const double turn = std::atan2(last_follow_cmd_.x() * cmd.y() - last_follow_cmd_.y() * cmd.x(),
                                   last_follow_cmd_.dot(cmd));
    LegResult& leg = result_.legs.back();
    leg.follow_turn_deg_mean +=
        std::abs(turn) * 180.0 / 3.141592653589793;  // sum until the leg ends
    ++leg.follow_cycles;
  }
  last_follow_cmd_ = following ? cmd : Eigen::Vector2d::Zero();
}

// The joint loop's tick; the arm has moved, so the light each module's addressed pair
// receives is re-evaluated here too (every 1 ms the input steps by what 1 ms of motion
// changes, which the receivers track; a sample never sees a step made at its own instant).
void Run::servo_inner_tick() {
  plant_->servo().on_inner_tick(plant_->state(), kernel_.now());
  if (current_address_ < 0) return;
  const models::JointAngles q = true_angles();
  for (int m = 0; m < skin_->modules(); ++m)
    skin_->set_photocurrent(
        m, optics_->photocurrent_if_moved(m, current_address_, q, options_.optics_reuse_below_m));
}

}  // namespace skinsim::scheduler::cosim
