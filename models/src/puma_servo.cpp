// The PUMA controller: 1 kHz PD joint loop, 36 ms velocity-command cycles (see puma_servo.h).
#include "skinsim/models/puma_servo.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/core/units.h"

namespace skinsim::models {

namespace {
// What the schema guarantees of a servo parameter (keys_models.cpp).
void require_positive(double v, const char* name) {
  SKINSIM_INVARIANT(v > 0 && std::isfinite(v), std::string("arm.servo.") + name + " > 0");
}
}  // namespace

JointAngles PumaServoState::angles() const {
  if (!cvode) return {view_y[0], view_y[1]};
  const auto y = cvode->state();
  return {y[0], y[1]};
}

Eigen::Vector2d PumaServoState::velocity_rad_s() const {
  if (!cvode) return {view_y[2], view_y[3]};
  const auto y = cvode->state();
  return {y[2], y[3]};
}

numerics::CvodeOptions PumaServo::default_cvode_options() {
  numerics::CvodeOptions o;
  o.method = numerics::CvodeOptions::Method::kAdams;  // 2x faster than BDF here (docs/arm.md)
  o.rel_tol = 1e-8;
  o.abs_tol = 1e-10;
  o.name = "arm";
  return o;
}

PumaServo::PumaServo(const ArmParams& p, numerics::CvodeOptions cvode)
    : p_(p.servo),
      kin_(p.geometry),
      dyn_(std::make_shared<const ArmDynamics>(p.dynamics, p.geometry)),
      cvode_options_(std::move(cvode)) {
  require_positive(p_.inner_rate_hz, "inner_rate_hz");
  require_positive(p_.velocity_scale_deg_s, "velocity_scale_deg_s");
  require_positive(p_.encoder_resolution_deg, "encoder_resolution_deg");
  for (double g : {p_.kp1_nm_rad, p_.kd1_nms_rad, p_.kp2_nm_rad, p_.kd2_nms_rad})
    SKINSIM_INVARIANT(g >= 0 && std::isfinite(g), "arm.servo gains >= 0");
  inner_period_ = SimTime::from_seconds(1.0 / p_.inner_rate_hz);
  SKINSIM_INVARIANT(inner_period_ > SimTime(), "arm.servo inner period of at least 1 ns");
  vel_per_count_rad_s_ = units::deg_to_rad(p_.velocity_scale_deg_s);
  enc_res_rad_ = units::deg_to_rad(p_.encoder_resolution_deg);
  kp_ = {p_.kp1_nm_rad, p_.kp2_nm_rad};
  kd_ = {p_.kd1_nms_rad, p_.kd2_nms_rad};
  ref_min_ = {kin_.theta1_min_rad(), kin_.theta2_min_rad()};
  ref_max_ = {kin_.theta1_max_rad(), kin_.theta2_max_rad()};
}

PumaServo PumaServo::with_fixed_step(const ArmParams& p, int substeps) {
  if (substeps < 1 || substeps > 1000)
    throw InputError("servo: fixed-step substeps must be in [1, 1000], got " +
                     std::to_string(substeps));
  PumaServo servo(p);
  servo.fixed_substeps_ = substeps;
  servo.fixed_step_s_ = servo.inner_period_.seconds() / substeps;
  return servo;
}

PumaServoState PumaServo::make_state(const JointAngles& q0, double t0_s,
                                     const Eigen::Vector2d& omega0_rad_s) const {
  PumaServoState s;
  s.dynamics = dyn_;
  s.ode = std::make_unique<ArmOde>(*s.dynamics);
  const double y0[4] = {q0.theta1_rad, q0.theta2_rad, omega0_rad_s(0), omega0_rad_s(1)};
  if (fixed_substeps_ > 0) {
    std::copy(std::begin(y0), std::end(y0), s.grid_y.begin());
    s.view_y = s.grid_y;
    s.anchor_s = s.view_s = t0_s;
  } else {
    s.cvode = std::make_unique<numerics::Cvode>(*s.ode, t0_s, y0, cvode_options_);
  }
  s.ref_start_rad =
      Eigen::Vector2d(q0.theta1_rad, q0.theta2_rad).cwiseMax(ref_min_).cwiseMin(ref_max_);
  s.cycle_start_s = t0_s;
  s.reported_counts = quantise(q0);
  return s;
}

void PumaServo::advance_to(PumaServoState& s, double t_s) const {
  if (s.cvode)
    s.cvode->advance_to(t_s);
  else
    advance_fixed(s, t_s);
}

namespace {
// One classic RK4 step of length h with the ODE's held torque (autonomous: no t), keeping
// its stages in `st` (st.y = y, st.y_next = the result).
void rk4_step(const ArmOde& ode, double h, const std::array<double, 4>& y,
              PumaServoState::AheadStep& st) {
  std::array<double, 4> tmp;
  st.y = y;
  ode.derivative(st.y, st.k1);
  for (int i = 0; i < 4; ++i) tmp[i] = y[i] + 0.5 * h * st.k1[i];
  ode.derivative(tmp, st.k2);
  for (int i = 0; i < 4; ++i) tmp[i] = y[i] + 0.5 * h * st.k2[i];
  ode.derivative(tmp, st.k3);
  for (int i = 0; i < 4; ++i) tmp[i] = y[i] + h * st.k3[i];
  ode.derivative(tmp, st.k4);
  for (int i = 0; i < 4; ++i)
    st.y_next[i] = y[i] + h / 6.0 * (st.k1[i] + 2.0 * (st.k2[i] + st.k3[i]) + st.k4[i]);
  st.torque_nm = ode.torque();
  st.h_s = h;
  st.valid = true;
}

// True when `st` is the step of length h from y at the ODE's held torque (bit for bit).
bool is_step_from(const PumaServoState::AheadStep& st, const ArmOde& ode, double h,
                  const std::array<double, 4>& y) {
  return st.valid && std::memcmp(&st.h_s, &h, sizeof h) == 0 &&
         std::memcmp(st.y.data(), y.data(), sizeof(double) * 4) == 0 &&
         std::memcmp(st.torque_nm.data(), ode.torque().data(), sizeof(double) * 2) == 0;
}

// RK4's continuous extension (order 3) at theta = (t - t_n) / h in (0, 1) of step `st`:
// y + h (b1 k1 + b2 (k2 + k3) + b4 k4), b1 = th - 3 th^2/2 + 2 th^3/3,
// b2 = th^2 - 2 th^3/3, b4 = -th^2/2 + 2 th^3/3 (equal to the step's weights at th = 1).
void dense_output(const PumaServoState::AheadStep& st, double theta, std::array<double, 4>& out) {
  const double t2 = theta * theta, t3 = t2 * theta;
  const double b1 = theta - 1.5 * t2 + (2.0 / 3.0) * t3;
  const double b2 = t2 - (2.0 / 3.0) * t3;
  const double b4 = -0.5 * t2 + (2.0 / 3.0) * t3;
  for (int i = 0; i < 4; ++i)
    out[i] = st.y[i] + st.h_s * (b1 * st.k1[i] + b2 * (st.k2[i] + st.k3[i]) + b4 * st.k4[i]);
}
}  // namespace

// Whole steps on the grid up to t_s, then the dense output of the next whole step at t_s
// (that step is kept and taken when the grid gets there), so a read between two grid
// points costs no right-hand side of its own and does not change the trajectory.
void PumaServo::advance_fixed(PumaServoState& s, double t_s) const {
  if (t_s == s.view_s) return;
  if (t_s < s.view_s)
    throw NumericalError("arm", s.view_s, "advance_to a time in the past: " + std::to_string(t_s));
  const double h = fixed_step_s_, slack = 1e-9 * h;
  double t_grid = s.anchor_s + static_cast<double>(s.grid_steps) * h;
  while (s.anchor_s + static_cast<double>(s.grid_steps + 1) * h <= t_s + slack) {
    if (!is_step_from(s.ahead, *s.ode, h, s.grid_y)) rk4_step(*s.ode, h, s.grid_y, s.ahead);
    s.grid_y = s.ahead.y_next;
    s.ahead.valid = false;
    ++s.grid_steps;
    t_grid = s.anchor_s + static_cast<double>(s.grid_steps) * h;
  }
  const double rest = t_s - t_grid;
  if (rest > slack) {
    if (!is_step_from(s.ahead, *s.ode, h, s.grid_y)) rk4_step(*s.ode, h, s.grid_y, s.ahead);
    dense_output(s.ahead, rest / h, s.view_y);
  } else {
    s.view_y = s.grid_y;
  }
  s.view_s = t_s;
}

JointAngles PumaServo::reference(const PumaServoState& s, double t_s) const {
  const Eigen::Vector2d r = (s.ref_start_rad + s.ref_velocity_rad_s * (t_s - s.cycle_start_s))
                                .cwiseMax(ref_min_)
                                .cwiseMin(ref_max_);
  return {r(0), r(1)};
}

Eigen::Vector2d PumaServo::reference_velocity(const PumaServoState& s, double t_s) const {
  const Eigen::Vector2d r = s.ref_start_rad + s.ref_velocity_rad_s * (t_s - s.cycle_start_s);
  Eigen::Vector2d v = s.ref_velocity_rad_s;
  for (int i = 0; i < 2; ++i)
    if (r(i) <= ref_min_(i) || r(i) >= ref_max_(i)) v(i) = 0.0;  // held at the limit
  return v;
}

void PumaServo::on_inner_tick(PumaServoState& s, double t_s) const {
  advance_to(s, t_s);
  const JointAngles q_enc = from_counts(encoder_counts(s));
  const Eigen::Vector2d theta(q_enc.theta1_rad, q_enc.theta2_rad);
  const JointAngles r = reference(s, t_s);
  const Eigen::Vector2d err = Eigen::Vector2d(r.theta1_rad, r.theta2_rad) - theta;
  const Eigen::Vector2d derr = reference_velocity(s, t_s) - s.velocity_rad_s();
  Eigen::Vector2d tau = kp_.cwiseProduct(err) + kd_.cwiseProduct(derr);
  if (p_.gravity_compensation) tau += dyn_->gravity(q_enc);
  s.torque_nm = dyn_->saturate(tau);
  s.ode->set_torque(s.torque_nm);
  if (s.cvode) {
    s.cvode->reset(t_s, s.cvode->state());  // the right-hand side jumps here
  } else {                                  // the grid restarts at the tick
    s.grid_y = s.view_y;
    s.anchor_s = t_s;
    s.grid_steps = 0;
  }
  ++s.inner_ticks;
}

void PumaServo::on_command_tick(PumaServoState& s, double t_s, const CommandBytes& bytes) const {
  advance_to(s, t_s);
  s.reported_counts = encoder_counts(s);
  const JointAngles r = reference(s, t_s);
  s.ref_start_rad = {r.theta1_rad, r.theta2_rad};
  s.cycle_start_s = t_s;
  s.active_bytes = s.pending_bytes;
  s.ref_velocity_rad_s = {s.active_bytes[0] * vel_per_count_rad_s_,
                          s.active_bytes[1] * vel_per_count_rad_s_};
  s.pending_bytes = bytes;
  ++s.command_ticks;
}

JointAngles PumaServo::reported_position(const PumaServoState& s) const {
  return from_counts(s.reported_counts);
}

EncoderCounts PumaServo::encoder_counts(const PumaServoState& s) const {
  return quantise(s.angles());
}

EncoderCounts PumaServo::quantise(const JointAngles& q) const {
  return {std::llround(q.theta1_rad / enc_res_rad_), std::llround(q.theta2_rad / enc_res_rad_)};
}

JointAngles PumaServo::from_counts(const EncoderCounts& c) const {
  return {static_cast<double>(c[0]) * enc_res_rad_, static_cast<double>(c[1]) * enc_res_rad_};
}

}  // namespace skinsim::models
