// Ceilings of a pair's own coupling (optics_bound.h).
#include "skinsim/hardware_models/optics_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "skinsim/core/units.h"
#include "skinsim/models/arm_kinematics.h"

namespace skinsim::hardware_models {
namespace {

constexpr double kFar_m = 10.0;   // rays are followed this far (the optics stops at 2 m)
constexpr int kIterations = 100;  // of each ternary search and bisection
constexpr double kInf = std::numeric_limits<double>::infinity();

// How far inside the detector's cone the point o + s d is (>= 0: inside): n.(X - D) -
// c |X - D|, concave in s (linear minus a norm), so the ray meets the cone along one stretch.
double inside(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double s,
              const OrientedPoint& det, double cos_det) {
  const Eigen::Vector3d v = o + s * d - det.position;
  return det.normal.dot(v) - cos_det * v.norm();
}

// Distance from the detector to the stretch of the ray o + s d (s >= 0) inside its cone;
// infinite when the ray never enters it.
double nearest_countable_r(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                           const OrientedPoint& det, double cos_det) {
  double lo = 0.0, hi = kFar_m;  // ternary search for the point most inside
  for (int k = 0; k < kIterations; ++k) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if (inside(o, d, a, det, cos_det) < inside(o, d, b, det, cos_det))
      lo = a;
    else
      hi = b;
  }
  const double s_in = 0.5 * (lo + hi);
  if (inside(o, d, s_in, det, cos_det) < 0.0) return kInf;
  // The entry and the exit: the outer ends of brackets of the roots (never a shorter stretch).
  double a = 0.0, b = s_in;
  for (int k = 0; k < kIterations; ++k) {
    const double m = 0.5 * (a + b);
    (inside(o, d, m, det, cos_det) < 0.0 ? a : b) = m;
  }
  double c = s_in, e = kFar_m;
  if (inside(o, d, kFar_m, det, cos_det) < 0.0)
    for (int k = 0; k < kIterations; ++k) {
      const double m = 0.5 * (c + e);
      (inside(o, d, m, det, cos_det) < 0.0 ? e : c) = m;
    }
  // Distance to a segment: the nearest point of the line, clamped into it.
  const double s = std::clamp(d.dot(det.position - o), a, e);
  return (o + s * d - det.position).norm();
}

}  // namespace

double CouplingBound::ceiling_per_m2(double arm_albedo, double obstacle_albedo,
                                     double floor_m) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < ray_r_m.size(); ++i) {
    const double r = ray_r_m[i], f = std::max(r, floor_m);
    if (r < kInf) sum += weights[i] * std::max(arm_albedo / (r * r), obstacle_albedo / (f * f));
  }
  return sum / units::kPi;
}

CouplingBound own_coupling_bound(const Optics& optics, const OrientedPoint& led,
                                 const OrientedPoint& detector) {
  CouplingBound b;
  b.nearest_r_m = kInf;
  const Eigen::Vector3d a = led.normal.normalized(), e1 = bundle_e1(a), e2 = a.cross(e1);
  const Eigen::Vector3d o = led.position + kRayStartOffset_m * a;  // where the optics starts
  const OrientedPoint det{detector.position, detector.normal.normalized()};
  const double cos_det = std::cos(optics.detector_half_angle_rad());
  const auto& dirs = optics.bundle_dirs();
  b.weights = optics.bundle_weights();
  for (const Eigen::Vector3d& u : dirs) {
    const Eigen::Vector3d d = (u.x() * e1 + u.y() * e2 + u.z() * a).normalized();
    b.ray_r_m.push_back(nearest_countable_r(o, d, det, cos_det));
    b.nearest_r_m = std::min(b.nearest_r_m, b.ray_r_m.back());
  }
  return b;
}

std::vector<ModuleCeiling> module_light_ceilings(const Optics& optics, const SkinLayout& layout,
                                                 const models::ArmGeometryParams& arm,
                                                 double arm_albedo, double obstacle_albedo,
                                                 double floor_m) {
  const models::ArmKinematics kin(arm);
  std::vector<ModuleCeiling> out(static_cast<std::size_t>(layout.modules()));
  for (ModuleCeiling& c : out) c.nearest_r_m = kInf;
  for (int i = 0; i < layout.size(); ++i) {
    const PairPose p = layout.pose(kin, models::JointAngles{}, i);
    const PairSite& site = layout.sites()[static_cast<std::size_t>(i)];
    ModuleCeiling& c = out[static_cast<std::size_t>(site.module)];
    const CouplingBound b = own_coupling_bound(optics, p.led, p.detector);
    const double x = b.ceiling_per_m2(arm_albedo, obstacle_albedo, floor_m);
    if (x > c.per_m2) {
      c.per_m2 = x;
      c.pair = site.pair;
    }
    c.nearest_r_m = std::min(c.nearest_r_m, b.nearest_r_m);
  }
  return out;
}

}  // namespace skinsim::hardware_models
