// The kinematics' per-thread memo of the last angles' unit vectors changes no bit: link boxes
// and points computed in an interleaved order with repeats (the memo hits and evicts),
// signed zeros among the angles, equal bit for bit to the same formulas on direct libm calls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "skinsim/core/rng.h"
#include "skinsim/models/arm_kinematics.h"

namespace skinsim::models {
namespace {

// True when a and b have identical bits.
bool same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0;
}

TEST(ArmKinematicsMemo, InterleavedCallsEqualDirectLibm) {
  const ArmGeometryParams p;
  const ArmKinematics k(p);
  Rng rng(3, "kinematics-memo-test");
  std::vector<JointAngles> poses;
  for (int i = 0; i < 64; ++i)
    poses.push_back({rng.uniform() * 6.0 - 3.0, rng.uniform() * 6.0 - 3.0});
  poses.push_back({0.0, -0.0});
  poses.push_back({-0.0, 0.0});
  poses.push_back({-0.0, -0.0});
  for (int trial = 0; trial < 20000; ++trial) {
    const JointAngles& q = poses[rng.below(poses.size())];
    const double t1 = q.theta1_rad, t12 = q.theta1_rad + q.theta2_rad;
    const Eigen::Vector2d u1(std::cos(t1), std::sin(t1)), u12(std::cos(t12), std::sin(t12));
    const Eigen::Vector2d elbow = p.l1_m * u1;
    switch (trial % 4) {
      case 0: {
        const LinkBox b = k.upper_arm(q);
        ASSERT_TRUE(same(b.axis, u1)) << trial;
        break;
      }
      case 1: {
        const LinkBox b = k.forearm(q);
        ASSERT_TRUE(same(b.axis, u12)) << trial;
        ASSERT_TRUE(same(b.start, Eigen::Vector2d(elbow + (-p.elbow_tail_m) * u12))) << trial;
        break;
      }
      case 2:
        ASSERT_TRUE(same(k.elbow(q), elbow)) << trial;
        break;
      default:
        ASSERT_TRUE(same(k.wrist(q), Eigen::Vector2d(elbow + p.l2_m * u12))) << trial;
        break;
    }
  }
}

}  // namespace
}  // namespace skinsim::models
