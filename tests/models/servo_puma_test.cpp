// The PUMA servo: command semantics (zero-order hold, one cycle of delay), velocity step
// response, encoder quantisation, torque saturation, gravity sag, both rotor sets.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/models/servo_simulate.h"

namespace skinsim::models {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kT = 0.036;  // command period, s

ArmParams params(const std::string& rotor_set = "corke1994") {
  ArmParams p;
  p.dynamics.rotor_set = *value_of(kRotorSetNames, rotor_set);
  return p;
}

TEST(PumaServo, CommandTakenAtTickKDrivesCycleKPlusOne) {
  const PumaServo servo(params());
  PumaServoState s = servo.make_state(from_degrees(10, 20));
  servo.on_command_tick(s, 0.0, {8, -4});
  EXPECT_EQ(s.ref_velocity_rad_s, Eigen::Vector2d(0, 0));  // not yet
  servo.on_command_tick(s, kT, {0, 0});
  EXPECT_NEAR(s.ref_velocity_rad_s(0), 8 * 0.25 * kDeg, 1e-15);
  EXPECT_NEAR(s.ref_velocity_rad_s(1), -4 * 0.25 * kDeg, 1e-15);
  servo.on_command_tick(s, 2 * kT, {0, 0});
  EXPECT_EQ(s.ref_velocity_rad_s, Eigen::Vector2d(0, 0));
  // The reference moved by exactly one cycle's worth of the held velocity.
  const JointAngles r = servo.reference(s, 2 * kT);
  EXPECT_NEAR(r.theta1_rad, 10 * kDeg + 8 * 0.25 * kDeg * kT, 1e-15);
  EXPECT_NEAR(r.theta2_rad, 20 * kDeg - 4 * 0.25 * kDeg * kT, 1e-15);
  EXPECT_THROW(servo.advance_to(s, 0.01), NumericalError);  // time never goes back
}

TEST(PumaServo, ConstantVelocityCommandRampWithOneCycleDelay) {
  for (const char* set : {"corke1994", "armstrong1986"}) {
    const PumaServo servo(params(set));
    const JointAngles q0 = from_degrees(20, 40);
    const int c1 = 40, c2 = -60;  // 10 deg/s and -15 deg/s
    const ServoRun run =
        simulate(servo, q0, SimTime::ms(2016), [&](std::int64_t, const JointAngles&) {
          return CommandBytes{c1, c2};
        });
    const double v1 = c1 * 0.25 * kDeg, v2 = c2 * 0.25 * kDeg;
    ASSERT_EQ(run.samples.size(), 2016u);
    for (const ServoSample& x : run.samples) {
      // Independent reference: q0 + v * max(0, t - T).
      const double ramp = std::max(0.0, x.t_s - kT);
      EXPECT_NEAR(x.reference.theta1_rad, q0.theta1_rad + v1 * ramp, 1e-12);
      EXPECT_NEAR(x.reference.theta2_rad, q0.theta2_rad + v2 * ramp, 1e-12);
      // During the first cycle the arm holds still (delay), up to the servo's transient.
      if (x.t_s <= kT) {
        EXPECT_LT(std::abs(x.q.theta1_rad - q0.theta1_rad), 2e-4) << set << " t=" << x.t_s;
        EXPECT_LT(std::abs(x.q.theta2_rad - q0.theta2_rad), 2e-4) << set << " t=" << x.t_s;
      }
    }
    // Clearly moving one cycle after the delay.
    EXPECT_GT(run.samples[2 * 36].q.theta1_rad - q0.theta1_rad, 0.2 * v1 * kT) << set;
    EXPECT_LT(run.samples[2 * 36].q.theta2_rad - q0.theta2_rad, 0.2 * v2 * kT) << set;
    // Steady state: mean velocity over the last 0.5 s within 0.5 % of the command; the
    // position lag is bounded (friction / Kp).
    const ServoSample& a = run.samples[1500];
    const ServoSample& b = run.samples[2000];
    const double dt = b.t_s - a.t_s;
    EXPECT_NEAR((b.q.theta1_rad - a.q.theta1_rad) / dt, v1, 0.005 * std::abs(v1)) << set;
    EXPECT_NEAR((b.q.theta2_rad - a.q.theta2_rad) / dt, v2, 0.005 * std::abs(v2)) << set;
    EXPECT_NEAR(b.omega_rad_s(0), v1, 0.005 * std::abs(v1)) << set;
    EXPECT_NEAR(b.omega_rad_s(1), v2, 0.005 * std::abs(v2)) << set;
    // The steady lag is what the PD's Kp must supply against friction (gravity is
    // compensated): Kp e = B v + Coulomb (spec values; joint 2 moves negative).
    const double lag1 = (9.50 * v1 + 13.6) / 4000.0, lag2 = (3.98 * v2 - 5.64) / 1500.0;
    EXPECT_NEAR(b.reference.theta1_rad - b.q.theta1_rad, lag1, 0.02 * std::abs(lag1)) << set;
    EXPECT_NEAR(b.reference.theta2_rad - b.q.theta2_rad, lag2, 0.02 * std::abs(lag2)) << set;
  }
}

TEST(PumaServo, ReportedPositionIsTheQuantisedPositionAtTheCommandTick) {
  const PumaServo servo(params());
  const ServoRun run = simulate(servo, from_degrees(-30, 60), SimTime::ms(720),
                                [](std::int64_t k, const JointAngles&) {
                                  return CommandBytes{static_cast<std::int8_t>(k % 7 - 3), 5};
                                });
  ASSERT_EQ(run.reports.size(), 20u);
  for (const ServoReport& r : run.reports) {
    // The inner-tick sample at the same instant holds the true position there.
    const auto idx = static_cast<std::size_t>(std::llround(r.t_s * 1000));
    const ServoSample& x = run.samples[idx];
    ASSERT_NEAR(x.t_s, r.t_s, 1e-12);
    EXPECT_EQ(r.counts[0], std::llround(x.q.theta1_rad / kDeg / 0.001));
    EXPECT_EQ(r.counts[1], std::llround(x.q.theta2_rad / kDeg / 0.001));
    // The reported angle is a whole number of thousandths of a degree, within half a count.
    const JointAngles rep = servo.from_counts(r.counts);
    const double deg = rep.theta1_rad / kDeg;
    EXPECT_NEAR(deg * 1000, std::round(deg * 1000), 1e-6);
    EXPECT_LE(std::abs(rep.theta1_rad - x.q.theta1_rad), 0.0005 * kDeg + 1e-15);
  }
}

TEST(PumaServo, TorqueSaturationRespected) {
  ArmParams p = params();
  p.servo.kp1_nm_rad = p.servo.kp2_nm_rad = 1e6;  // demands far beyond the motors
  const PumaServo servo(p);
  const ServoRun run =
      simulate(servo, from_degrees(0, 0), SimTime::ms(500), [](std::int64_t, const JointAngles&) {
        return CommandBytes{127, -128};
      });
  const Eigen::Vector2d lim = servo.dynamics().torque_limit();
  int saturated = 0;
  for (const ServoSample& x : run.samples) {
    EXPECT_LE(std::abs(x.torque_nm(0)), lim(0));
    EXPECT_LE(std::abs(x.torque_nm(1)), lim(1));
    saturated += std::abs(x.torque_nm(0)) == lim(0) || std::abs(x.torque_nm(1)) == lim(1);
  }
  EXPECT_GT(saturated, 10);
}

TEST(PumaServo, WithoutGravityCompensationTheArmSagsByGOverKp) {
  ArmParams p = params();
  p.servo.gravity_compensation = false;
  const PumaServo servo(p);
  const JointAngles q0 = from_degrees(30, 45);
  const ServoRun run = simulate(servo, q0, SimTime::s(6), [](std::int64_t, const JointAngles&) {
    return CommandBytes{0, 0};
  });
  // At rest friction vanishes, so Kp (q0 - theta) = g(theta) (statics, 1 % for the
  // remaining creep and the encoder quantisation).
  const Eigen::Vector2d g = servo.dynamics().gravity(run.final_q);
  const double sag1 = q0.theta1_rad - run.final_q.theta1_rad;
  const double sag2 = q0.theta2_rad - run.final_q.theta2_rad;
  EXPECT_GT(sag1, 0.0);
  EXPECT_NEAR(sag1, g(0) / p.servo.kp1_nm_rad, 0.01 * std::abs(g(0) / p.servo.kp1_nm_rad));
  EXPECT_NEAR(sag2, g(1) / p.servo.kp2_nm_rad, 0.01 * std::abs(g(1) / p.servo.kp2_nm_rad));
  // With compensation the hold error is only the friction band, far below the sag.
  const PumaServo comp(params());
  const ServoRun run2 = simulate(comp, q0, SimTime::s(1), [](std::int64_t, const JointAngles&) {
    return CommandBytes{0, 0};
  });
  EXPECT_LT(std::abs(q0.theta1_rad - run2.final_q.theta1_rad), 0.1 * sag1);
}

TEST(PumaServo, ReferenceStopsAtJointLimits) {
  const PumaServo servo(params());
  const ServoRun run = simulate(servo, from_degrees(105, 0), SimTime::ms(1000),
                                [](std::int64_t, const JointAngles&) {
                                  return CommandBytes{127, 0};
                                });
  for (const ServoSample& x : run.samples) EXPECT_LE(x.reference.theta1_rad, 110 * kDeg + 1e-15);
  EXPECT_NEAR(run.samples.back().reference.theta1_rad, 110 * kDeg, 1e-15);
}

TEST(PumaServo, Deterministic) {
  const PumaServo servo(params());
  const auto cmd = [](std::int64_t k, const JointAngles&) {
    return CommandBytes{static_cast<std::int8_t>((k * 37) % 255 - 127), -20};
  };
  const ServoRun a = simulate(servo, from_degrees(0, 30), SimTime::ms(360), cmd);
  const ServoRun b = simulate(servo, from_degrees(0, 30), SimTime::ms(360), cmd);
  EXPECT_EQ(a.final_q.theta1_rad, b.final_q.theta1_rad);
  EXPECT_EQ(a.final_q.theta2_rad, b.final_q.theta2_rad);
}

TEST(PumaServo, RejectsBadParameters) {
  ArmParams p = params();
  p.servo.inner_rate_hz = 0;  // the schema refuses it: an invariant of the servo
  EXPECT_THROW(PumaServo{p}, InternalError);
}

}  // namespace
}  // namespace skinsim::models
