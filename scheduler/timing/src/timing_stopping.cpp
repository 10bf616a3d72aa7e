// Servo lag and stopping distance by simulating the servo model (timing_stopping.h).
#include "skinsim/scheduler/timing_stopping.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "skinsim/controller/step_planner.h"
#include "skinsim/core/units.h"
#include "skinsim/models/servo_simulate.h"
#include "skinsim/scheduler/timing_model.h"

namespace skinsim::scheduler::timing {

StopCase simulate_stop(const scenario::Scenario& sc, const models::JointAngles& q0, double dir1,
                       double dir2) {
  const models::PumaServo servo = sc.sim.arm_rk4_substeps > 0 ? models::PumaServo::with_fixed_step(
                                                                    sc.arm, sc.sim.arm_rk4_substeps)
                                                              : models::PumaServo(sc.arm);
  const auto& pl = sc.controller.planner;
  const Eigen::Vector2d d = Eigen::Vector2d(dir1, dir2).normalized();
  const controller::VelocityBytes b = controller::velocity_bytes(d, pl.max_speed_deg_s, pl);
  const SimTime period = sc.computers.puma.period;
  // 0.6 s at the fastest command (the PD loop's slow pole is ~0.1 s: steady), then zero.
  const std::int64_t moving =
      std::max<std::int64_t>(2, static_cast<std::int64_t>(std::ceil(0.6 / period.seconds())));
  const models::CommandSource cmd = [&](std::int64_t k, const models::JointAngles&) {
    return k < moving ? models::CommandBytes{b.joint1, b.joint2} : models::CommandBytes{0, 0};
  };
  // Bytes of tick k drive cycle k + 1: the zero reference starts at tick moving + 1.
  const SimTime t_stop = period * (moving + 1);
  const models::ServoRun run =
      models::simulate(servo, q0, t_stop + SimTime::ms(3000), cmd, true, period);
  StopCase c;
  c.t_stop_s = t_stop.seconds();
  Eigen::Vector2d q_stop = Eigen::Vector2d::Zero();
  bool found = false;
  for (const auto& s : run.samples) {
    const Eigen::Vector2d q(s.q.theta1_rad, s.q.theta2_rad);
    if (!found && s.t_s >= c.t_stop_s - 1e-12) {
      found = true;
      q_stop = q;
      const Eigen::Vector2d r(s.reference.theta1_rad, s.reference.theta2_rad);
      c.lag_rad = (r - q).norm();
    }
    if (found) c.travel_rad = std::max(c.travel_rad, (q - q_stop).norm());
  }
  for (const auto& s : run.samples) {
    if (s.t_s < c.t_stop_s) continue;
    const Eigen::Vector2d q(s.q.theta1_rad, s.q.theta2_rad);
    if ((q - q_stop).norm() >= 0.99 * c.travel_rad) {
      c.stop_time_s = s.t_s - c.t_stop_s;
      break;
    }
  }
  return c;
}

ServoStop servo_stopping(const scenario::Scenario& sc, double sigma_max_m_rad) {
  ServoStop out;
  const double dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  for (double t2_deg : {-90.0, 0.0, 90.0})
    for (const auto& dv : dirs)
      for (double sign : {1.0, -1.0}) {
        const double d1 = sign * dv[0], d2 = sign * dv[1];
        // Start 30 deg back from the pose so the reference stays inside the joint limits.
        const models::JointAngles q0{units::deg_to_rad(-30.0 * d1),
                                     units::deg_to_rad(t2_deg - 30.0 * d2)};
        const StopCase c = simulate_stop(sc, q0, d1, d2);
        out.lag_rad = std::max(out.lag_rad, c.lag_rad);
        if (c.travel_rad > out.travel_rad) {
          out.travel_rad = c.travel_rad;
          out.stop_time_s = c.stop_time_s;
          char w[160];
          std::snprintf(w, sizeof w, "direction (%g, %g) from theta = (%.0f, %.0f) deg", d1, d2,
                        units::rad_to_deg(q0.theta1_rad), units::rad_to_deg(q0.theta2_rad));
          out.where = w;
        }
      }
  // The PD loop settles on the frozen reference without overshoot: the arm ends up the lag
  // beyond where it was, however slowly it creeps the last of it.
  out.travel_rad = std::max(out.travel_rad, out.lag_rad);
  out.stop_m = out.travel_rad * sigma_max_m_rad;
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "servo model (PD Kp %.4g/%.4g N m/rad, Kd %.4g/%.4g N m s/rad, motor torque limit "
                "%.3g N m, inner %.4g Hz, command period %s) at the planner's fastest command, "
                "then zero: lag at speed %.4f deg, travel after the zero reference first drives "
                "the loop (at least the lag) %.4f deg (%s; 99 %% of it within %.0f ms) x max "
                "sigma(J) %.4f m/rad = "
                "stopping distance %.2f mm",
                sc.arm.servo.kp1_nm_rad, sc.arm.servo.kp2_nm_rad, sc.arm.servo.kd1_nms_rad,
                sc.arm.servo.kd2_nms_rad, sc.arm.dynamics.motor_torque_limit_nm,
                sc.arm.servo.inner_rate_hz, format_time(sc.computers.puma.period).c_str(),
                units::rad_to_deg(out.lag_rad), units::rad_to_deg(out.travel_rad),
                out.where.c_str(), out.stop_time_s * 1e3, sigma_max_m_rad, out.stop_m * 1e3);
  out.derivation = buf;
  return out;
}

}  // namespace skinsim::scheduler::timing
