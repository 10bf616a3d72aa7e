// The PUMA controller's ticks:
//
//   command tick (every 36 ms on its own clock): latch the command bytes, report the position
//   servo inner tick (every 1 ms): PD torque from the measured state
#include "puma_process.h"

#include <cmath>

#include "skinsim/core/units.h"
#include "skinsim/scheduler/periodic_clock.h"

namespace skinsim::scheduler::cosim {

PumaProcess::PumaProcess(Kernel& kernel, OwnerId puma_owner, OwnerId servo_owner,
                         const scenario::Scenario& sc, const CosimOptions& options, Plant& plant,
                         Buses& buses, const PlannerProcess& planner, CosimResult& report)
    : kernel_(kernel),
      puma_owner_(puma_owner),
      plant_(plant),
      buses_(buses),
      planner_(planner),
      report_(report),
      record_path_(options.record_path),
      optics_reuse_below_m_(sc.sim.optics_reuse_below_m),
      planner_velocity_scale_deg_s_(sc.controller.planner.velocity_scale_deg_s),
      command_task_(PeriodicClock::from_drift_ppm(sc.computers.puma.phase, sc.computers.puma.period,
                                                  sc.computers.puma.drift_ppm),
                    kPrioComputers, puma_owner, "puma.command_tick",
                    [this](Kernel&, std::int64_t) { command_tick(); }),
      servo_task_(
          PeriodicClock::from_drift_ppm(sc.computers.puma.phase,
                                        SimTime::from_seconds(1.0 / sc.arm.servo.inner_rate_hz),
                                        sc.computers.puma.drift_ppm),
          kPrioServoInner, servo_owner, "servo.inner_tick",
          [this](Kernel&, std::int64_t) { inner_tick(); }),
      inner_period_(SimTime::from_seconds(1.0 / sc.arm.servo.inner_rate_hz)),
      drift_ppm_(sc.computers.puma.drift_ppm),
      command_period_s_(sc.computers.puma.period.seconds()) {}

void PumaProcess::retime(double extra_ppm) {
  const double ppm = drift_ppm_ + extra_ppm;
  servo_task_.retime(kernel_, PeriodicClock::from_drift_ppm(SimTime::ns(0), inner_period_, ppm));
  command_task_.retime(
      kernel_, PeriodicClock::from_drift_ppm(SimTime::ns(0), command_task_.clock().period(), ppm));
}

void PumaProcess::start() {
  servo_task_.start(kernel_);
  command_task_.start(kernel_);
}

void PumaProcess::command_tick() {
  const models::PumaServo& servo = plant_.arm.servo();
  note_follow_smoothness();
  if (record_path_ && buses_.leg_active) record_path_point();
  report_.puma_clock.note(kernel_.now(), command_period_s_ * (1.0 - drift_ppm_ * 1e-6));
  if (faults_) faults_->note_activation(scenario::FaultComputer::kPuma, kernel_.now());
  models::CommandBytes bytes = buses_.command_register;
  // A dropped command never reaches the servo: the cycle it would drive gets none.
  if (faults_ && faults_->servo_command_dropped(kernel_.now())) bytes = {0, 0};
  if (bytes != buses_.command_register)
    report_.command_mismatch.note(
        kernel_.now(), "the command register held (" + std::to_string(buses_.command_register[0]) +
                           ", " + std::to_string(buses_.command_register[1]) +
                           ") and the PUMA latched (" + std::to_string(bytes[0]) + ", " +
                           std::to_string(bytes[1]) + ")");
  servo.on_command_tick(plant_.arm.state(), kernel_.now(), bytes);
  buses_.reported = plant_.reported();
  note_tracking();  // the position just reported, the planner's bytes in the register
  if (faults_ && faults_->servo_command_duplicated(kernel_.now()))
    kernel_.schedule(kernel_.now(), kPrioComputers, puma_owner_, "puma.command_duplicate",
                     [this, bytes] { duplicate_command(bytes); });
}

// The same command latched a second time at its tick: it drives the cycle starting now (in
// place of the one latched a tick earlier) and the next one.
void PumaProcess::duplicate_command(const models::CommandBytes& bytes) {
  report_.double_latch.note(kernel_.now(), "the command tick latched its command twice");
  plant_.arm.servo().on_command_tick(plant_.arm.state(), kernel_.now(), bytes);
  buses_.reported = plant_.reported();
}

void PumaProcess::end_leg() {
  if (record_path_) record_path_point();
  last_follow_cmd_ = Eigen::Vector2d::Zero();
}

// Appends the true pose and the DPP mode to the path record (CosimOptions::record_path).
void PumaProcess::record_path_point() {
  const models::JointAngles q = plant_.true_angles();
  report_.path.push_back({kernel_.now(), q.theta1_rad, q.theta2_rad,
                          controller::dpp_mode_name(planner_.dpp_state().mode)});
}

// Accumulates the turn of the commanded direction between consecutive following cycles.
void PumaProcess::note_follow_smoothness() {
  const Eigen::Vector2d cmd(buses_.command_register[0], buses_.command_register[1]);
  const bool following = buses_.leg_active &&
                         planner_.dpp_state().mode == controller::DppMode::kFollow &&
                         cmd.norm() > 0;
  if (following && last_follow_cmd_.norm() > 0) {
    const double turn = std::atan2(last_follow_cmd_.x() * cmd.y() - last_follow_cmd_.y() * cmd.x(),
                                   last_follow_cmd_.dot(cmd));
    LegResult& leg = report_.legs.back();
    const double turn_deg = units::rad_to_deg(std::abs(turn));
    leg.follow_turn_deg_mean += turn_deg;  // sum until the leg ends
    ++leg.follow_cycles;
    if (turn_deg > leg.follow_turn_deg_max) {
      leg.follow_turn_deg_max = turn_deg;
      leg.follow_turn_max_at = kernel_.now();
    }
  }
  last_follow_cmd_ = following ? cmd : Eigen::Vector2d::Zero();
}

// Servo tracking: the arm's motion over each command cycle against what the planner's bytes
// commanded for it (at the planner's velocity scale, over the cycle's duration), as the
// error's sum over kTrackingCycles cycles against the commanded length's; the leg keeps
// its largest such window (windows commanding under kTrackingMinDeg are not judged: a
// nearly resting arm's encoder steps are no tracking error).
void PumaProcess::note_tracking() {
  if (!buses_.leg_active || report_.legs.empty()) return;
  if (tracking_leg_ != buses_.leg_generation) {  // a new leg: its history starts now
    tracking_leg_ = buses_.leg_generation;
    ticks_.clear();
    cycles_.clear();
  }
  const Eigen::Vector2d bytes(buses_.command_register[0], buses_.command_register[1]);
  ticks_.push_back({kernel_.now(), buses_.reported, bytes});
  if (ticks_.size() < 3) return;
  const Tick &cmd = ticks_[ticks_.size() - 3], &from = ticks_[ticks_.size() - 2],
             &to = ticks_.back();
  const Eigen::Vector2d commanded =
      units::deg_to_rad(planner_velocity_scale_deg_s_ * (to.t - from.t).seconds()) * cmd.bytes;
  const Eigen::Vector2d moved = to.reported - from.reported;
  cycles_.push_back({from.t, units::rad_to_deg((moved - commanded).norm()),
                     units::rad_to_deg(commanded.norm()), units::rad_to_deg(moved.norm())});
  ticks_.pop_front();
  if (cycles_.size() > kTrackingCycles) cycles_.pop_front();
  if (cycles_.size() < kTrackingCycles) return;
  double error = 0, commanded_deg = 0, moved_deg = 0;
  for (const Cycle& c : cycles_) {
    error += c.error_deg;
    commanded_deg += c.commanded_deg;
    moved_deg += c.moved_deg;
  }
  if (commanded_deg < kTrackingMinDeg) return;
  LegResult& leg = report_.legs.back();
  const double relative = error / commanded_deg;
  if (relative > leg.tracking_error) {
    leg.tracking_error = relative;
    leg.tracking_from = cycles_.front().start;
    leg.tracking_commanded_deg = commanded_deg;
    leg.tracking_moved_deg = moved_deg;
  }
}

// The joint loop's tick; the arm has moved, so the light each module's addressed pair
// receives is re-evaluated here too (every 1 ms the input steps by what 1 ms of motion
// changes, which the receivers track; a sample never sees a step made at its own instant).
void PumaProcess::inner_tick() {
  plant_.arm.servo().on_inner_tick(plant_.arm.state(), kernel_.now());
  if (buses_.mux_address < 0) return;
  const models::JointAngles q = plant_.true_angles();
  for (int m = 0; m < plant_.skin.modules(); ++m)
    plant_.light(m, buses_.mux_address, q, optics_reuse_below_m_, kernel_.now());
}

}  // namespace skinsim::scheduler::cosim
