// Planar two-link kinematics of the PUMA 562 arm (see arm_kinematics.h for conventions).
#include "skinsim/models/arm_kinematics.h"

#include <cmath>
#include <cstdint>

#include "skinsim/core/invariant.h"
#include "skinsim/core/units.h"

namespace skinsim::models {

namespace {
// Unit vector at angle a.
Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }
// Unit vector at angle a + 90 deg (d unit(a) / da).
Eigen::Vector2d unit_perp(double a) { return {-std::sin(a), std::cos(a)}; }
}  // namespace

JointAngles from_puma_q(double q2_rad, double q3_rad, const ArmGeometryParams& p) {
  return {q2_rad, q3_rad + units::kPi / 2.0 - units::deg_to_rad(p.wrist_offset_deg)};
}

std::array<double, 2> to_puma_q(const JointAngles& q, const ArmGeometryParams& p) {
  return {q.theta1_rad, q.theta2_rad - units::kPi / 2.0 + units::deg_to_rad(p.wrist_offset_deg)};
}

JointAngles from_degrees(double theta1_deg, double theta2_deg) {
  return {units::deg_to_rad(theta1_deg), units::deg_to_rad(theta2_deg)};
}

ArmKinematics::ArmKinematics(const ArmGeometryParams& p)
    : p_(p),
      t1_min_(units::deg_to_rad(p.theta1_min_deg)),
      t1_max_(units::deg_to_rad(p.theta1_max_deg)),
      t2_min_(units::deg_to_rad(p.theta2_min_deg)),
      t2_max_(units::deg_to_rad(p.theta2_max_deg)),
      wrist_offset_(units::deg_to_rad(p.wrist_offset_deg)) {
  // What the schema guarantees (keys_models.cpp).
  SKINSIM_INVARIANT(
      p.l1_m > 0 && p.l2_m > 0 && p.elbow_tail_m >= 0 && p.upper_width_m > 0 && p.fore_width_m > 0,
      "arm.geometry lengths and widths > 0");
  SKINSIM_INVARIANT(t1_min_ < t1_max_ && t2_min_ < t2_max_,
                    "arm.geometry joint limits with min < max");
}

Eigen::Vector2d ArmKinematics::elbow(const JointAngles& q) const {
  return p_.l1_m * unit(q.theta1_rad);
}

Eigen::Vector2d ArmKinematics::wrist(const JointAngles& q) const {
  return point_on_forearm(q, p_.l2_m);
}

Eigen::Vector2d ArmKinematics::elbow_tail(const JointAngles& q) const {
  return point_on_forearm(q, -p_.elbow_tail_m);
}

Eigen::Matrix2d ArmKinematics::wrist_jacobian(const JointAngles& q) const {
  return forearm_point_jacobian(q, p_.l2_m);
}

Eigen::Vector2d ArmKinematics::point_on_forearm(const JointAngles& q, double s_m) const {
  return elbow(q) + s_m * unit(q.theta1_rad + q.theta2_rad);
}

Eigen::Matrix2d ArmKinematics::forearm_point_jacobian(const JointAngles& q, double s_m) const {
  const Eigen::Vector2d d12 = s_m * unit_perp(q.theta1_rad + q.theta2_rad);
  Eigen::Matrix2d j;
  j.col(0) = p_.l1_m * unit_perp(q.theta1_rad) + d12;
  j.col(1) = d12;
  return j;
}

Eigen::Vector2d ArmKinematics::point_on_upper_arm(const JointAngles& q, double s_m) const {
  return s_m * unit(q.theta1_rad);
}

LinkBox ArmKinematics::upper_arm(const JointAngles& q) const {
  return {Eigen::Vector2d::Zero(), unit(q.theta1_rad), p_.l1_m, p_.upper_width_m};
}

LinkBox ArmKinematics::forearm(const JointAngles& q) const {
  return {elbow_tail(q), unit(q.theta1_rad + q.theta2_rad), p_.l2_m + p_.elbow_tail_m,
          p_.fore_width_m};
}

bool ArmKinematics::within_limits(const JointAngles& q) const {
  return q.theta1_rad >= t1_min_ && q.theta1_rad <= t1_max_ && q.theta2_rad >= t2_min_ &&
         q.theta2_rad <= t2_max_;
}

}  // namespace skinsim::models
