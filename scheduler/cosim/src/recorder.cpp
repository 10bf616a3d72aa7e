// One row of signals.csv per recorder tick.
#include "recorder.h"

#include "skinsim/scheduler/periodic_clock.h"

namespace skinsim::scheduler::cosim {

Recorder::Recorder(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc, Plant& plant,
                   const Buses& buses, const PlannerProcess& planner, const Watchdog& watchdog)
    : kernel_(kernel),
      plant_(plant),
      buses_(buses),
      planner_(planner),
      watchdog_(watchdog),
      task_(PeriodicClock(SimTime::ns(0), sc.sim.trace_signal_period), kPrioRecorder, owner,
            "recorder.sample", [this](Kernel&, std::int64_t) { sample(); }) {}

void Recorder::sample() {
  if (!traces_) return;
  const models::JointAngles q = plant_.true_angles();
  const models::PumaServoState& state = plant_.arm.state();
  const Eigen::Vector2d w = state.velocity_rad_s();
  auto& s = traces_->signals();
  s.add_time(kernel_.now()).add_int(buses_.leg_active ? static_cast<std::int64_t>(buses_.leg) : -1);
  s.add_real(q.theta1_rad).add_real(q.theta2_rad).add_real(w.x()).add_real(w.y());
  s.add_real(buses_.reported.x()).add_real(buses_.reported.y());
  s.add_int(buses_.command_register[0]).add_int(buses_.command_register[1]);
  s.add_real(state.torque_nm.x()).add_real(state.torque_nm.y());
  // The watchdog (earlier priority) has usually just measured this instant's pose.
  const std::optional<double> checked = watchdog_.clearance_at(kernel_.now());
  s.add_real(checked ? *checked : plant_.truth.clearance_m(q));
  s.add_text(buses_.leg_active ? controller::dpp_mode_name(planner_.dpp_state().mode) : "idle");
  s.end_row();
}

}  // namespace skinsim::scheduler::cosim
