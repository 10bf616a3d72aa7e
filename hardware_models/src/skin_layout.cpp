// The reference layout of the 80 pairs and their world poses (see skin_layout.h).
#include "skinsim/hardware_models/skin_layout.h"

#include <cmath>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/core/units.h"

namespace skinsim::hardware_models {

const char* face_name(Face f) {
  switch (f) {
    case Face::kUpper:
      return "upper";
    case Face::kLower:
      return "lower";
    case Face::kWrist:
      return "wrist";
    case Face::kTail:
      return "tail";
  }
  return "?";
}

SkinLayout::SkinLayout(const SkinLayoutParams& p, const models::ArmGeometryParams& arm)
    : p_(p), arm_(arm), half_angle_rad_(units::deg_to_rad(p.beam_half_angle_deg)) {
  // What the schema guarantees (keys_hardware.cpp, keys_models.cpp) and the layout needs.
  SKINSIM_INVARIANT(p.modules == 5, "layout.modules == 5 (the reference layout)");
  SKINSIM_INVARIANT(p.pairs_per_module >= 1 && p.pairs_per_module <= 16,
                    "layout.pairs_per_module in 1..16 (4-bit address)");
  SKINSIM_INVARIANT(p.tip_fan_pairs >= 1 && 2 * p.tip_fan_pairs == p.pairs_per_module,
                    "layout: 2 * tip_fan_pairs == pairs_per_module");
  SKINSIM_INVARIANT(p.beam_half_angle_deg >= kMinConeHalfAngleDeg && p.beam_half_angle_deg < 90.0,
                    "layout.beam_half_angle_deg in [0.1, 90)");
  SKINSIM_INVARIANT(p.tip_fan_span_deg >= 0.0 && p.tip_fan_span_deg <= 360.0,
                    "layout.tip_fan_span_deg in [0, 360]");
  SKINSIM_INVARIANT(
      p.standoff_m >= 0.0 && p.led_detector_gap_m >= 0.0 && p.led_detector_gap_m < arm.fore_width_m,
      "layout: standoff_m >= 0, 0 <= led_detector_gap_m < the forearm width");
  SKINSIM_INVARIANT(arm.l1_m > 0 && arm.l2_m > 0 && arm.elbow_tail_m >= 0 &&
                        arm.upper_width_m > 0 && arm.fore_width_m > 0,
                    "arm lengths and widths > 0");

  const int n = p.pairs_per_module;
  // Modules 0-3: the four faces.
  for (int m = 0; m < 4; ++m) {
    const int link = m < 2 ? 1 : 2;
    const bool upper = (m % 2) == 0;
    const double s0 = link_s0_m(link), len = link_s1_m(link) - s0;
    for (int i = 0; i < n; ++i) {
      PairSite s;
      s.index = m * n + i;
      s.module = m;
      s.pair = i;
      s.link = link;
      s.face = upper ? Face::kUpper : Face::kLower;
      s.s_m = s0 + (i + 0.5) * len / n;
      s.lateral_m = (upper ? 1.0 : -1.0) * link_half_width_m(link);
      s.normal_link = Eigen::Vector2d(0.0, upper ? 1.0 : -1.0);
      s.tangent_link = Eigen::Vector2d(upper ? 1.0 : -1.0, 0.0);
      sites_.push_back(s);
    }
  }
  // Module 4: the two tip fans of the forearm.
  const double span = units::deg_to_rad(p.tip_fan_span_deg);
  const double half_w = 0.5 * arm.fore_width_m;
  for (int i = 0; i < n; ++i) {
    const bool wrist = i < p.tip_fan_pairs;
    const int k = wrist ? i : i - p.tip_fan_pairs;
    const double a = -0.5 * span + (k + 0.5) * span / p.tip_fan_pairs + (wrist ? 0.0 : units::kPi);
    PairSite s;
    s.index = 4 * n + i;
    s.module = 4;
    s.pair = i;
    s.link = 2;
    s.face = wrist ? Face::kWrist : Face::kTail;
    s.normal_link = Eigen::Vector2d(std::cos(a), std::sin(a));
    s.s_m = wrist ? arm.l2_m + p.standoff_m : -arm.elbow_tail_m - p.standoff_m;
    s.lateral_m = (half_w - 0.5 * p.led_detector_gap_m) * s.normal_link.y();
    s.tangent_link = Eigen::Vector2d(0.0, wrist ? -1.0 : 1.0);
    sites_.push_back(s);
  }
}

const PairSite& SkinLayout::site(int module, int pair) const {
  if (module < 0 || module >= p_.modules || pair < 0 || pair >= p_.pairs_per_module)
    throw InputError("no sensor pair (module " + std::to_string(module) + ", pair " +
                     std::to_string(pair) + ")");
  return sites_[static_cast<std::size_t>(module * p_.pairs_per_module + pair)];
}

double SkinLayout::link_s0_m(int link) const { return link == 1 ? 0.0 : -arm_.elbow_tail_m; }
double SkinLayout::link_s1_m(int link) const { return link == 1 ? arm_.l1_m : arm_.l2_m; }
double SkinLayout::link_half_width_m(int link) const {
  return 0.5 * (link == 1 ? arm_.upper_width_m : arm_.fore_width_m) + p_.standoff_m;
}
double SkinLayout::face_spacing_m(int link) const {
  return (link_s1_m(link) - link_s0_m(link)) / p_.pairs_per_module;
}

PairPose SkinLayout::pose(const models::ArmKinematics& kin, const models::JointAngles& q,
                          int index) const {
  if (index < 0 || index >= size())
    throw InputError("no sensor pair index " + std::to_string(index));
  LinkFrames f{};  // only the pair's own link: frames() without the unused half
  if (sites_[static_cast<std::size_t>(index)].link == 1) {
    f.upper_axis = Eigen::Vector2d(std::cos(q.theta1_rad), std::sin(q.theta1_rad));
  } else {
    const double t12 = q.theta1_rad + q.theta2_rad;
    f.fore_axis = Eigen::Vector2d(std::cos(t12), std::sin(t12));
    f.elbow = kin.elbow(q);
  }
  return pose(f, index);
}

// The axes of kin.upper_arm(q) and kin.forearm(q) and kin.elbow(q), by the same arithmetic.
SkinLayout::LinkFrames SkinLayout::frames(const models::ArmKinematics& kin,
                                          const models::JointAngles& q) {
  const double t12 = q.theta1_rad + q.theta2_rad;
  const Eigen::Vector2d upper(std::cos(q.theta1_rad), std::sin(q.theta1_rad));
  // kin.elbow(q) is l1 (cos theta1, sin theta1): the same products.
  return {upper, Eigen::Vector2d(std::cos(t12), std::sin(t12)), kin.params().l1_m * upper};
}

PairPose SkinLayout::pose(const LinkFrames& f, int index) const {
  if (index < 0 || index >= size())
    throw InputError("no sensor pair index " + std::to_string(index));
  const PairSite& s = sites_[static_cast<std::size_t>(index)];
  const Eigen::Vector2d x = s.link == 1 ? f.upper_axis : f.fore_axis, y(-x.y(), x.x());
  const Eigen::Vector2d origin = s.link == 1 ? Eigen::Vector2d::Zero() : f.elbow;
  const Eigen::Vector2d c = origin + s.s_m * x + s.lateral_m * y;
  const Eigen::Vector2d nrm = s.normal_link.x() * x + s.normal_link.y() * y;
  const Eigen::Vector2d tan = s.tangent_link.x() * x + s.tangent_link.y() * y;
  const double h = 0.5 * p_.led_detector_gap_m;
  auto lift = [](const Eigen::Vector2d& v) { return Eigen::Vector3d(v.x(), v.y(), 0.0); };
  PairPose out;
  out.index = index;
  out.site = {lift(c), lift(nrm)};
  out.led = {lift(c - h * tan), lift(nrm)};
  out.detector = {lift(c + h * tan), lift(nrm)};
  return out;
}

std::vector<PairPose> SkinLayout::poses(const models::ArmKinematics& kin,
                                        const models::JointAngles& q) const {
  std::vector<PairPose> out;
  out.reserve(sites_.size());
  const LinkFrames f = frames(kin, q);
  for (int i = 0; i < size(); ++i) out.push_back(pose(f, i));
  return out;
}

}  // namespace skinsim::hardware_models
