// The fixed-step RK4 servo (PumaServo::with_fixed_step, used by the co-simulation) against
// the CVODE servo at rel 1e-8 (the reference): over each 1 ms servo interval, from the
// reference's state with its torque, the angles agree within 1e-7 rad at 4 substeps and
// the error falls with the step; a closed-loop run of full-speed velocity commands stays
// within 2e-6 rad of the reference at 2 substeps (1e-6 at 4); a read inside a step (RK4's
// dense output) is within 2e-7 rad at 2 substeps; reading the state between grid points
// does not change the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "skinsim/core/error.h"
#include "skinsim/models/servo_simulate.h"

using namespace skinsim::models;
using skinsim::SimTime;

namespace {

// Bytes that accelerate both joints to full speed, reverse them, and stop (like a leg with
// a contour-following turn).
CommandBytes profile(std::int64_t k, const JointAngles&) {
  if (k < 10) return {127, 127};
  if (k < 20) return {-127, 60};
  if (k < 30) return {40, -127};
  return {0, 0};
}

// Largest one-interval error (rad): from each of ref's inner-tick states, with that tick's
// torque, one servo period on `servo`, compared with ref's next tick.
double interval_error(const PumaServo& servo, const ServoRun& ref) {
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < ref.samples.size(); ++i) {
    const ServoSample& a = ref.samples[i];
    PumaServoState s = servo.make_state(a.q, a.t_s, a.omega_rad_s);
    s.ode->set_torque(a.torque_nm);
    servo.advance_to(s, ref.samples[i + 1].t_s);
    const JointAngles q = s.angles();
    worst = std::max({worst, std::abs(q.theta1_rad - ref.samples[i + 1].q.theta1_rad),
                      std::abs(q.theta2_rad - ref.samples[i + 1].q.theta2_rad)});
  }
  return worst;
}

// Largest error (rad) of a read at `frac` of each servo interval: from each of ref's
// inner-tick states with that tick's torque, `servo` and the CVODE servo are both advanced
// to the same instant inside the interval and their angles compared.
double read_error(const PumaServo& servo, const ServoRun& ref, double frac) {
  const PumaServo exact(ArmParams{});
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < ref.samples.size(); ++i) {
    const ServoSample& a = ref.samples[i];
    const double t = a.t_s + frac * (ref.samples[i + 1].t_s - a.t_s);
    PumaServoState s = servo.make_state(a.q, a.t_s, a.omega_rad_s);
    PumaServoState e = exact.make_state(a.q, a.t_s, a.omega_rad_s);
    s.ode->set_torque(a.torque_nm);
    e.ode->set_torque(a.torque_nm);
    servo.advance_to(s, t);
    exact.advance_to(e, t);
    worst = std::max({worst, std::abs(s.angles().theta1_rad - e.angles().theta1_rad),
                      std::abs(s.angles().theta2_rad - e.angles().theta2_rad)});
  }
  return worst;
}

}  // namespace

TEST(ServoFixedStep, EachIntervalWithinATenthOfAMicroradian) {
  const ArmParams p;
  const ServoRun ref = simulate(PumaServo(p), {0.0, 0.0}, SimTime::ms(1500), profile);
  ASSERT_GT(ref.samples.size(), 1000u);
  const double e1 = interval_error(PumaServo::with_fixed_step(p, 1), ref);
  const double e2 = interval_error(PumaServo::with_fixed_step(p, 2), ref);
  const double e4 = interval_error(PumaServo::with_fixed_step(p, 4), ref);
  std::printf("one-interval error, rad: 1 step %.3g, 2 steps %.3g, 4 steps %.3g\n", e1, e2, e4);
  EXPECT_LT(e4, 1e-7);
  // Converges (about h^2 here: the worst intervals are where the smoothed Coulomb friction
  // switches within 0.005 rad/s, too sharp for RK4's asymptotic h^4 at these steps).
  EXPECT_GT(e1 / e2, 3.0);
  EXPECT_GT(e2 / e4, 3.0);
}

TEST(ServoFixedStep, ClosedLoopWithinAMicroradian) {
  const ArmParams p;
  const ServoRun ref = simulate(PumaServo(p), {0.0, 0.0}, SimTime::ms(1500), profile);
  const double count_rad = p.servo.encoder_resolution_deg * 3.141592653589793 / 180.0;
  // 2 substeps is the co-simulation's default (scenario key sim.arm_rk4_substeps).
  for (const auto& [substeps, limit_rad] : {std::pair{2, 2e-6}, std::pair{4, 1e-6}}) {
    const ServoRun fix =
        simulate(PumaServo::with_fixed_step(p, substeps), {0.0, 0.0}, SimTime::ms(1500), profile);
    ASSERT_EQ(ref.samples.size(), fix.samples.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < ref.samples.size(); ++i)
      worst = std::max({worst, std::abs(ref.samples[i].q.theta1_rad - fix.samples[i].q.theta1_rad),
                        std::abs(ref.samples[i].q.theta2_rad - fix.samples[i].q.theta2_rad)});
    std::printf("closed loop, %d substeps, worst difference: %.3g rad = %.2f encoder counts\n",
                substeps, worst, worst / count_rad);
    EXPECT_LT(worst, limit_rad) << substeps << " substeps: " << worst / count_rad << " counts";
  }
}

TEST(ServoFixedStep, ReadsBetweenGridPointsDoNotChangeTheTrajectory) {
  const ArmParams p;
  const PumaServo servo = PumaServo::with_fixed_step(p, 4);
  PumaServoState a = servo.make_state({0.1, -0.2}, 0.0), b = servo.make_state({0.1, -0.2}, 0.0);
  for (int k = 0; k < 200; ++k) {
    const double t = 1e-3 * k;
    // b is read at odd instants in between; a only at the ticks.
    servo.advance_to(b, t + 0.37e-3);
    servo.advance_to(b, t + 0.81e-3);
    servo.on_inner_tick(a, t + 1e-3);
    servo.on_inner_tick(b, t + 1e-3);
    if (k == 50) {
      servo.on_command_tick(a, t + 1e-3, {100, -100});
      servo.on_command_tick(b, t + 1e-3, {100, -100});
    }
  }
  EXPECT_EQ(std::memcmp(a.view_y.data(), b.view_y.data(), sizeof(double) * 4), 0);
  EXPECT_NE(a.angles().theta1_rad, 0.1);  // it moved
  EXPECT_THROW(servo.advance_to(a, 0.0), skinsim::NumericalError);
  EXPECT_THROW(PumaServo::with_fixed_step(p, 0), skinsim::InputError);
}

// The whole step kept ahead for reads inside it must follow the torque and the grid state:
// a changed torque (or state) between two reads inside the same step is used, bit for bit
// as by a state that never read before.
TEST(ServoFixedStep, KeptStepFollowsTorqueAndState) {
  const ArmParams p;
  const PumaServo servo = PumaServo::with_fixed_step(p, 4);
  for (int change = 0; change < 2; ++change) {
    PumaServoState a = servo.make_state({0.3, 0.5}, 0.0, {0.2, -0.1});
    PumaServoState b = servo.make_state({0.3, 0.5}, 0.0, {0.2, -0.1});
    a.ode->set_torque({5.0, -3.0});
    b.ode->set_torque({5.0, -3.0});
    servo.advance_to(a, 0.1e-3);  // inside the step from the grid point t = 0: kept step
    if (change == 0) {
      a.ode->set_torque({-20.0, 11.0});
      b.ode->set_torque({-20.0, 11.0});
    } else {
      a.grid_y[2] = b.grid_y[2] = -0.4;  // a new velocity at the same grid point
    }
    servo.advance_to(a, 0.2e-3);  // inside the same step again
    servo.advance_to(b, 0.2e-3);
    EXPECT_EQ(std::memcmp(a.view_y.data(), b.view_y.data(), sizeof(double) * 4), 0) << change;
    servo.advance_to(a, 0.9e-3);  // whole steps, then inside one
    servo.advance_to(b, 0.9e-3);
    EXPECT_EQ(std::memcmp(a.view_y.data(), b.view_y.data(), sizeof(double) * 4), 0) << change;
  }
}

// Reads between grid points come from RK4's dense output of the step they fall in (order
// 3): within 0.2 microradian of CVODE at 2 substeps, anywhere inside a step, and falling
// with the step.
TEST(ServoFixedStep, ReadsInsideAStepFollowTheReference) {
  const ArmParams p;
  const ServoRun ref = simulate(PumaServo(p), {0.0, 0.0}, SimTime::ms(1500), profile);
  for (const double frac : {0.13, 0.37, 0.5, 0.81}) {
    const double e1 = read_error(PumaServo::with_fixed_step(p, 1), ref, frac);
    const double e2 = read_error(PumaServo::with_fixed_step(p, 2), ref, frac);
    const double e4 = read_error(PumaServo::with_fixed_step(p, 4), ref, frac);
    std::printf(
        "read at %.2f of the interval, error rad: 1 step %.3g, 2 steps %.3g, 4 steps %.3g\n", frac,
        e1, e2, e4);
    EXPECT_LT(e2, 2e-7) << frac;
    EXPECT_GT(e1 / e4, frac < 0.25 ? 1.5 : 3.0) << frac;  // near the grid point all are small
  }
}
