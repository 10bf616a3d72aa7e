// Fastest approach speed of a skin point and the distance budget (timing_safety.h).
#include "skinsim/scheduler/timing_safety.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "skinsim/core/units.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/arm_kinematics.h"

namespace skinsim::scheduler::timing {
namespace {

// Largest singular value of a 2x2 matrix (closed form).
double sigma_max(const Eigen::Matrix2d& j) {
  const double a = j.squaredNorm() / 2.0;
  const double d = std::abs(j.determinant());
  return std::sqrt(a + std::sqrt(std::max(0.0, a * a - d * d)));
}

// z x p for a planar vector.
Eigen::Vector2d perp(const Eigen::Vector2d& p) { return {-p.y(), p.x()}; }

struct Point {
  Eigen::Vector2d p;
  int link;
  std::string name;
};

// The skin points at q: pair sites and link-box corners.
std::vector<Point> skin_points(const hardware_models::SkinLayout& layout,
                               const models::ArmKinematics& kin, const models::JointAngles& q) {
  std::vector<Point> pts;
  for (const auto& pose : layout.poses(kin, q)) {
    const auto& s = layout.sites()[static_cast<std::size_t>(pose.index)];
    pts.push_back({pose.site.position.head<2>(), s.link,
                   "pair m" + std::to_string(s.module) + "/p" + std::to_string(s.pair)});
  }
  const models::LinkBox boxes[2] = {kin.upper_arm(q), kin.forearm(q)};
  for (int l = 0; l < 2; ++l) {
    const auto& b = boxes[l];
    const Eigen::Vector2d n = perp(b.axis) * (b.width_m / 2);
    for (double along : {0.0, b.length_m})
      for (double side : {-1.0, 1.0})
        pts.push_back({b.start + b.axis * along + side * n, l + 1,
                       std::string(l ? "forearm" : "upper arm") + " corner"});
  }
  return pts;
}

}  // namespace

ApproachSpeed fastest_approach_speed(const scenario::Scenario& sc) {
  const auto& pl = sc.controller.planner;
  const double planned = pl.velocity_scale_deg_s, actual = sc.arm.servo.velocity_scale_deg_s;
  const double commanded_counts = pl.max_speed_deg_s / planned + 0.5 * std::numbers::sqrt2;
  const double saturated_counts = 127.0 * std::numbers::sqrt2;
  const double joint_deg_s = std::min(commanded_counts, saturated_counts) * actual;
  ApproachSpeed out;
  out.joint_speed_rad_s = units::deg_to_rad(joint_deg_s);
  const hardware_models::SkinLayout layout(sc.hardware.layout, sc.arm.geometry);
  const models::ArmKinematics kin(sc.arm.geometry);
  double best = -1, best_t2 = 0;
  std::string best_name;
  const double t2_lo = kin.theta2_min_rad(), t2_hi = kin.theta2_max_rad();
  const int steps = static_cast<int>(std::ceil((t2_hi - t2_lo) / units::deg_to_rad(0.25)));
  for (int i = 0; i <= steps; ++i) {
    const models::JointAngles q{0.0, t2_lo + (t2_hi - t2_lo) * i / std::max(1, steps)};
    const Eigen::Vector2d elbow = kin.elbow(q);
    for (const Point& pt : skin_points(layout, kin, q)) {
      Eigen::Matrix2d j;
      j.col(0) = perp(pt.p);
      j.col(1) = pt.link == 1 ? Eigen::Vector2d::Zero() : perp(pt.p - elbow);
      const double s = sigma_max(j);
      if (s > best) {
        best = s;
        best_t2 = q.theta2_rad;
        best_name = pt.name;
      }
    }
  }
  out.sigma_max_m_rad = best;
  out.speed_m_s = best * out.joint_speed_rad_s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "joint speed bound = min(max_speed %.3g deg/s / planned %.4g deg/s per count + 0.5 "
                "count x sqrt2, 127 x sqrt2) counts x the servo's %.4g deg/s per count = %.4g "
                "deg/s = %.4g rad/s%s; max sigma(J) = %.4f m/rad at %s, theta2 = %.2f deg; "
                "approach speed = %.4f m/s",
                pl.max_speed_deg_s, planned, actual, joint_deg_s, out.joint_speed_rad_s,
                planned == actual ? "" : " (the servo's velocity per count is not the planner's)",
                best, best_name.c_str(), units::rad_to_deg(best_t2), out.speed_m_s);
  out.derivation = buf;
  std::snprintf(buf, sizeof buf, "%s at theta2 = %.2f deg", best_name.c_str(),
                units::rad_to_deg(best_t2));
  out.where = buf;
  return out;
}

SafetyBudget safety_budget(const scenario::Scenario& sc, const ApproachSpeed& speed) {
  const SensingDistances sensing = sensing_distances(sc);
  // The clearance the run is judged against, at the following distance the analysis finds.
  const double frac = sc.expect.min_clearance_fraction;
  auto at = [&](const SensingEnd& e) {
    SafetyBudget x;
    x.albedo = e.albedo;
    x.detection_m = e.detection_m;
    x.nominal_m = e.following_m;
    x.clearance_m = std::max(sc.expect.min_clearance_m, frac * e.following_m);
    x.approach_m = e.detection_m - e.following_m;
    x.following_m = e.following_m - x.clearance_m;
    x.margin_m = std::min(x.approach_m, x.following_m);
    // Never detected or never at the reference voltage: no budget at all.
    if (!(e.detection_m > 0) || !(e.following_m > 0)) x.margin_m = std::min(x.margin_m, 0.0);
    return x;
  };
  const SafetyBudget dark = at(sensing.dark), bright = at(sensing.bright);
  SafetyBudget b = dark.margin_m <= bright.margin_m ? dark : bright;  // the least budget
  b.sensing = sensing;
  b.stop = servo_stopping(sc, speed.sigma_max_m_rad);
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "budget at albedo %.3g: min(detection %.2f - following %.2f = %.2f mm (the arm "
                "reaches the following distance before the planner answers a first detection), "
                "following %.2f - clearance %.2f = %.2f mm (a surface met while following may "
                "close the following distance at the approach speed; clearance = max(expect "
                "min_clearance_m, min_clearance_fraction %.3g x following))) = %.2f mm",
                b.albedo, b.detection_m * 1e3, b.nominal_m * 1e3, b.approach_m * 1e3,
                b.nominal_m * 1e3, b.clearance_m * 1e3, b.following_m * 1e3, frac,
                b.margin_m * 1e3);
  b.derivation = b.sensing.derivation + "\n" + buf + "\n" + b.stop.derivation;
  return b;
}

SafetyBudget safety_budget(const scenario::Scenario& sc) {
  return safety_budget(sc, fastest_approach_speed(sc));
}

SimTime reaction_budget(const ApproachSpeed& speed, const SafetyBudget& budget) {
  const double v = speed.speed_m_s;
  const double m = budget.margin_m - budget.stop.stop_m;
  if (!(v > 0) || !(m > 0)) return SimTime::ns(0);
  return SimTime::ns(static_cast<std::int64_t>(std::floor(m / v * 1e9)));
}

SimTime reaction_budget(const scenario::Scenario& sc) {
  const ApproachSpeed v = fastest_approach_speed(sc);
  return reaction_budget(v, safety_budget(sc, v));
}

}  // namespace skinsim::scheduler::timing
