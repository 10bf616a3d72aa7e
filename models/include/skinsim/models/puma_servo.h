// The PUMA controller (SYSTEM.md section 2): an inner PD joint loop at inner_rate_hz
// tracking a reference that is advanced at every command tick (the PUMA's clock,
// computers.puma.period: 36 ms) from the latest pair of
// signed 8-bit velocity command bytes (zero-order hold, one cycle of delay), and the joint
// position reported every command period, quantised to the encoder resolution.
//
// Immutable model (PumaServo) + mutable state (PumaServoState). The co-simulation kernel
// calls, at its event times (seconds as double at this edge; SimTime overloads convert):
//   advance_to(state, t)          integrate the arm with the held torque exactly to t
//   on_command_tick(state, t, b)  every command period: report the position, start a new
//                                 reference cycle with the bytes latched one tick earlier,
//                                 latch b for the next cycle
//   on_inner_tick(state, t)       every inner period: PD torque from the measured state,
//                                 saturated, held until the next inner tick
//   reported_position(state)      the position latched at the last command tick
// Both tick methods first advance the state to t. When a command tick and an inner tick
// fall on the same instant, call on_command_tick first (the new cycle is then visible to
// that inner tick); servo_simulate.h does so.
//
// Semantics in detail (docs/arm.md): the bytes passed at command tick k (time t_k) set the
// reference velocity v = counts * velocity_scale during [t_{k+1}, t_{k+2}). The reference is
// r(t) = clamp(r(t_j) + v_j (t - t_j)) inside cycle j, clamped to the joint limits; its
// velocity is v_j (0 while clamped). The inner loop's torque is
//   tau = sat(Kp (r - theta_enc) + Kd (v - omega) + g(theta_enc))     (g if enabled)
// with theta_enc the encoder-quantised position and omega the joint velocity (tachometer).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <memory>

#include "skinsim/core/sim_time.h"
#include "skinsim/models/arm_dynamics.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/arm_ode.h"
#include "skinsim/models/arm_params.h"
#include "skinsim/numerics/cvode.h"

namespace skinsim::models {

// One signed velocity byte per joint (joint 1 = shoulder, joint 2 = elbow).
using CommandBytes = std::array<std::int8_t, 2>;
// Encoder counts per joint (angle = counts * encoder_resolution_deg).
using EncoderCounts = std::array<std::int64_t, 2>;

struct PumaServoState {
  std::shared_ptr<const ArmDynamics> dynamics;  // keeps the model's dynamics alive
  std::unique_ptr<ArmOde> ode;                  // right-hand side with the held torque
  // Owns the continuous state (theta, omega) with the CVODE integrator; null with the
  // fixed-step one, which keeps it in the fields below.
  std::unique_ptr<numerics::Cvode> cvode;
  // Fixed-step RK4 (PumaServo::fixed_substeps() > 0): the state at the last grid point
  // (grid anchored at the last inner tick, spacing inner period / substeps) and the state
  // at the time last advanced to (RK4's dense output within the next step, not committed).
  std::array<double, 4> grid_y{}, view_y{};
  double anchor_s = 0.0, view_s = 0.0;
  std::int64_t grid_steps = 0;  // grid point = anchor_s + grid_steps * step
  // The whole step from the current grid point, computed ahead for a read inside it (its
  // stages give the dense output there), kept for the y, torque and length it was computed
  // at (bit for bit) so the grid takes it when it gets there.
  struct AheadStep {
    bool valid = false;
    std::array<double, 4> y{}, k1{}, k2{}, k3{}, k4{}, y_next{};
    Eigen::Vector2d torque_nm = Eigen::Vector2d::Zero();
    double h_s = 0.0;
  } ahead;
  Eigen::Vector2d torque_nm = Eigen::Vector2d::Zero();           // held joint torque
  Eigen::Vector2d ref_start_rad = Eigen::Vector2d::Zero();       // r at the current cycle start
  Eigen::Vector2d ref_velocity_rad_s = Eigen::Vector2d::Zero();  // v of the current cycle
  double cycle_start_s = 0.0;
  CommandBytes active_bytes{0, 0};   // drive the current cycle
  CommandBytes pending_bytes{0, 0};  // latched at the last command tick, drive the next
  EncoderCounts reported_counts{0, 0};
  std::int64_t inner_ticks = 0, command_ticks = 0;

  // Simulated time of the continuous state, s.
  double time_s() const { return cvode ? cvode->time() : view_s; }
  // True joint angles and velocities (not what the controller sees).
  JointAngles angles() const;
  Eigen::Vector2d velocity_rad_s() const;
};

class PumaServo {
 public:
  // Default integrator settings: Adams, rel 1e-8, abs 1e-10 (measured in docs/arm.md).
  static numerics::CvodeOptions default_cvode_options();
  // Validates the servo parameters; throws InputError on bad values.
  explicit PumaServo(const ArmParams& p, numerics::CvodeOptions cvode = default_cvode_options());
  // The same servo integrated by classic fixed-step RK4 instead of CVODE: `substeps` steps
  // per inner period (the torque is constant over it). An approximation of the CVODE
  // reference, measured in docs/cosim.md and tests/models/servo_fixed_step_test.cpp.
  static PumaServo with_fixed_step(const ArmParams& p, int substeps);
  // Steps per inner period of the fixed-step integrator; 0 with CVODE.
  int fixed_substeps() const { return fixed_substeps_; }

  // A state at rest-or-moving at q0 at time t0_s; reference = q0, no command, zero torque
  // until the first inner tick (call it at t0). The reported position is q0 quantised.
  PumaServoState make_state(const JointAngles& q0, double t0_s = 0.0,
                            const Eigen::Vector2d& omega0_rad_s = Eigen::Vector2d::Zero()) const;

  // Integrates with the held torque exactly to t_s (>= state time).
  void advance_to(PumaServoState& s, double t_s) const;
  void advance_to(PumaServoState& s, SimTime t) const { advance_to(s, t.seconds()); }
  // Inner-loop tick at t_s: computes, saturates and holds the joint torque.
  void on_inner_tick(PumaServoState& s, double t_s) const;
  void on_inner_tick(PumaServoState& s, SimTime t) const { on_inner_tick(s, t.seconds()); }
  // Command tick at t_s: reports the position, starts a new cycle, latches `bytes`.
  void on_command_tick(PumaServoState& s, double t_s, const CommandBytes& bytes) const;
  void on_command_tick(PumaServoState& s, SimTime t, const CommandBytes& bytes) const {
    on_command_tick(s, t.seconds(), bytes);
  }
  // Command tick at the state's current time.
  void on_command_tick(PumaServoState& s, const CommandBytes& bytes) const {
    on_command_tick(s, s.time_s(), bytes);
  }

  // The position reported at the last command tick (multiples of the encoder resolution).
  JointAngles reported_position(const PumaServoState& s) const;
  EncoderCounts reported_counts(const PumaServoState& s) const { return s.reported_counts; }
  // The encoder reading of the current true position.
  EncoderCounts encoder_counts(const PumaServoState& s) const;
  // Reference position and velocity at t_s (inside or after the current cycle).
  JointAngles reference(const PumaServoState& s, double t_s) const;
  Eigen::Vector2d reference_velocity(const PumaServoState& s, double t_s) const;

  // Joint angle <-> encoder counts (round to nearest).
  EncoderCounts quantise(const JointAngles& q) const;
  JointAngles from_counts(const EncoderCounts& c) const;
  // Velocity of one command count, rad/s.
  double velocity_per_count_rad_s() const { return vel_per_count_rad_s_; }

  SimTime inner_period() const { return inner_period_; }
  const ArmDynamics& dynamics() const { return *dyn_; }
  const ArmKinematics& kinematics() const { return kin_; }
  const ServoParams& params() const { return p_; }

 private:
  ServoParams p_;
  ArmKinematics kin_;
  std::shared_ptr<const ArmDynamics> dyn_;
  // Fixed-step RK4 from the state's grid point to t_s (see PumaServoState).
  void advance_fixed(PumaServoState& s, double t_s) const;

  numerics::CvodeOptions cvode_options_;
  int fixed_substeps_ = 0;
  double fixed_step_s_ = 0.0;
  SimTime inner_period_;
  double vel_per_count_rad_s_, enc_res_rad_;
  Eigen::Vector2d kp_, kd_, ref_min_, ref_max_;
};

}  // namespace skinsim::models
