// Arm kinematics against independently written closed forms, finite differences and the
// PUMA 560 Denavit-Hartenberg chain.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/models/arm_kinematics.h"

namespace skinsim::models {
namespace {

using cplx = std::complex<double>;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Point as a complex number (x + i y).
cplx c(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

TEST(ArmKinematics, MatchesComplexClosedFormsOverGrid) {
  const ArmGeometryParams p;
  const ArmKinematics k(p);
  for (double a = -180; a <= 180; a += 7.5) {
    for (double b = -180; b <= 180; b += 7.5) {
      const JointAngles q{a * kDeg, b * kDeg};
      const cplx e1 = std::polar(1.0, a * kDeg), e12 = std::polar(1.0, (a + b) * kDeg);
      const cplx elbow = p.l1_m * e1;
      const cplx wrist = elbow + p.l2_m * e12;
      const cplx tail = elbow - p.elbow_tail_m * e12;
      EXPECT_NEAR(std::abs(c(k.elbow(q)) - elbow), 0.0, 1e-14);
      EXPECT_NEAR(std::abs(c(k.wrist(q)) - wrist), 0.0, 1e-14);
      EXPECT_NEAR(std::abs(c(k.elbow_tail(q)) - tail), 0.0, 1e-14);
      EXPECT_NEAR(std::abs(c(k.point_on_forearm(q, 0.2)) - (elbow + 0.2 * e12)), 0.0, 1e-14);
      EXPECT_NEAR(std::abs(c(k.point_on_upper_arm(q, 0.3)) - 0.3 * e1), 0.0, 1e-14);
      // Link boxes: the upper arm spans O..B, the forearm spans tail..wrist.
      const LinkBox u = k.upper_arm(q), f = k.forearm(q);
      EXPECT_NEAR(std::abs(c(u.start)), 0.0, 1e-15);
      EXPECT_NEAR(std::abs(c(u.start + u.length_m * u.axis) - elbow), 0.0, 1e-14);
      EXPECT_NEAR(std::abs(c(f.start) - tail), 0.0, 1e-14);
      EXPECT_NEAR(std::abs(c(f.start + f.length_m * f.axis) - wrist), 0.0, 1e-14);
      EXPECT_NEAR(u.axis.norm(), 1.0, 1e-15);
      EXPECT_NEAR(f.axis.norm(), 1.0, 1e-15);
      EXPECT_EQ(u.width_m, p.upper_width_m);
      EXPECT_EQ(f.width_m, p.fore_width_m);
      // Law of cosines: |P|^2 = l1^2 + l2^2 + 2 l1 l2 cos theta2.
      const double r2 =
          p.l1_m * p.l1_m + p.l2_m * p.l2_m + 2 * p.l1_m * p.l2_m * std::cos(b * kDeg);
      EXPECT_NEAR(k.wrist(q).squaredNorm(), r2, 1e-13);
    }
  }
}

TEST(ArmKinematics, SpecialPoses) {
  const ArmGeometryParams p;
  const ArmKinematics k(p);
  const double l1 = 0.4318, l2 = 0.4323, tail = 0.149;
  // Straight arm along +x.
  EXPECT_TRUE(k.wrist({0, 0}).isApprox(Eigen::Vector2d(l1 + l2, 0), 1e-15));
  EXPECT_TRUE(k.elbow_tail({0, 0}).isApprox(Eigen::Vector2d(l1 - tail, 0), 1e-15));
  // Straight arm up.
  EXPECT_NEAR((k.wrist({90 * kDeg, 0}) - Eigen::Vector2d(0, l1 + l2)).norm(), 0, 1e-15);
  // Upper arm along +x, forearm up: the tail points down below the elbow.
  EXPECT_NEAR((k.wrist({0, 90 * kDeg}) - Eigen::Vector2d(l1, l2)).norm(), 0, 1e-15);
  EXPECT_NEAR((k.elbow_tail({0, 90 * kDeg}) - Eigen::Vector2d(l1, -tail)).norm(), 0, 1e-15);
  // Folded back: the wrist returns towards the shoulder.
  EXPECT_NEAR((k.wrist({0, 180 * kDeg}) - Eigen::Vector2d(l1 - l2, 0)).norm(), 0, 1e-15);
}

TEST(ArmKinematics, JacobiansMatchCentralDifferences) {
  const ArmKinematics k(ArmGeometryParams{});
  const double h = 1e-6;
  for (double a = -170; a <= 170; a += 17) {
    for (double b = -170; b <= 170; b += 17) {
      const JointAngles q{a * kDeg, b * kDeg};
      for (double s : {k.params().l2_m, -k.params().elbow_tail_m, 0.1}) {
        const Eigen::Matrix2d j =
            s == k.params().l2_m ? k.wrist_jacobian(q) : k.forearm_point_jacobian(q, s);
        const auto f = [&](double d1, double d2) {
          return k.point_on_forearm({q.theta1_rad + d1, q.theta2_rad + d2}, s);
        };
        const Eigen::Vector2d c1 = (f(h, 0) - f(-h, 0)) / (2 * h);
        const Eigen::Vector2d c2 = (f(0, h) - f(0, -h)) / (2 * h);
        EXPECT_NEAR((j.col(0) - c1).norm(), 0, 1e-9);
        EXPECT_NEAR((j.col(1) - c2).norm(), 0, 1e-9);
      }
    }
  }
}

// Wrist centre of the PUMA 560 in its arm plane from the DH chain (Corke's standard DH:
// a2 along the upper arm, then a3 along x3 and d4 along z3 = y of the elbow frame).
Eigen::Vector2d puma_dh_wrist(double q2, double q3, double a2, double a3, double d4) {
  const cplx e2 = std::polar(1.0, q2), e23 = std::polar(1.0, q2 + q3);
  const cplx w = a2 * e2 + a3 * e23 + d4 * cplx(0, 1) * e23;
  return {w.real(), w.imag()};
}

TEST(ArmKinematics, PumaJointAnglesReproduceDhChain) {
  const double a2 = 0.4318, a3 = 0.0203, d4 = 0.4318;
  ArmGeometryParams exact;
  exact.l1_m = a2;
  exact.l2_m = std::hypot(a3, d4);
  exact.wrist_offset_deg = std::atan2(a3, d4) / kDeg;
  const ArmKinematics ke(exact), kd{ArmGeometryParams{}};
  for (double q2 = -100; q2 <= 100; q2 += 10) {
    for (double q3 = -220; q3 <= 40; q3 += 10) {
      const Eigen::Vector2d ref = puma_dh_wrist(q2 * kDeg, q3 * kDeg, a2, a3, d4);
      EXPECT_NEAR((ke.wrist(from_puma_q(q2 * kDeg, q3 * kDeg, exact)) - ref).norm(), 0, 1e-14);
      // The rounded spec values (0.4323 m, 2.69 deg) are within 0.05 mm of the DH chain.
      const ArmGeometryParams dflt;
      EXPECT_NEAR((kd.wrist(from_puma_q(q2 * kDeg, q3 * kDeg, dflt)) - ref).norm(), 0, 5e-5);
      const auto back = to_puma_q(from_puma_q(q2 * kDeg, q3 * kDeg, dflt), dflt);
      EXPECT_NEAR(back[0], q2 * kDeg, 1e-14);
      EXPECT_NEAR(back[1], q3 * kDeg, 1e-14);
    }
  }
  // PUMA "straight" (q3 = -90 deg) puts the wrist line 2.69 deg below the upper arm.
  EXPECT_NEAR(from_puma_q(0, -90 * kDeg, ArmGeometryParams{}).theta2_rad, -2.69 * kDeg, 1e-15);
}

TEST(ArmKinematics, JointLimitsInclusive) {
  const ArmKinematics k(ArmGeometryParams{});
  EXPECT_TRUE(k.within_limits(from_degrees(0, 0)));
  EXPECT_TRUE(k.within_limits(from_degrees(110, -135)));
  EXPECT_TRUE(k.within_limits(from_degrees(-110, 135)));
  EXPECT_FALSE(k.within_limits(from_degrees(110.01, 0)));
  EXPECT_FALSE(k.within_limits(from_degrees(-110.01, 0)));
  EXPECT_FALSE(k.within_limits(from_degrees(0, 135.01)));
  EXPECT_FALSE(k.within_limits(from_degrees(0, -135.01)));
}

// Geometry the schema refuses breaks the model's invariants (an internal error).
TEST(ArmKinematics, RejectsBadGeometry) {
  ArmGeometryParams p;
  p.l1_m = 0;
  EXPECT_THROW(ArmKinematics{p}, InternalError);
  p = {};
  p.theta2_min_deg = 10;
  p.theta2_max_deg = -10;
  EXPECT_THROW(ArmKinematics{p}, InternalError);
}

}  // namespace
}  // namespace skinsim::models
