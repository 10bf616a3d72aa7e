// Local tangents of section 3.2 (see tangent.h for the formulas and conventions).
#include "skinsim/controller/tangent.h"

#include <cmath>
#include <numbers>

namespace skinsim::controller {
namespace {

constexpr double kPi = std::numbers::pi;
// Constraint rows shorter than this (relative to the arm size) are singular.
constexpr double kSingularRow = 1e-9;

// A failed request: zero vectors and a reason.
Tangent fail(const char* reason) {
  Tangent t;
  t.reason = reason;
  return t;
}

// The tangent from a constraint row r (r . dtheta = 0, r pointing into the obstacle).
Tangent from_row(const Eigen::Vector2d& r, double scale_m) {
  if (!r.allFinite()) return fail("non-finite constraint row");
  const double n = r.norm();
  if (!(n > kSingularRow * scale_m))
    return fail("singular pose: the contact point cannot move off the obstacle to first order");
  Tangent t;
  t.ok = true;
  t.obstacle_normal = r / n;
  t.lever_m = n;
  t.direction = Eigen::Vector2d(-t.obstacle_normal.y(), t.obstacle_normal.x());
  return t;
}

bool finite(const Eigen::Vector2d& v) { return v.allFinite(); }

}  // namespace

// Names used in traces and reports.
const char* contact_type_name(ContactType t) {
  switch (t) {
    case ContactType::kNone:
      return "none";
    case ContactType::kTypeI:
      return "I";
    case ContactType::kTypeII:
      return "II";
    case ContactType::kTypeIII:
      return "III";
  }
  return "?";
}

// Link 1 -> I, link 2 faces -> II, tips -> III.
ContactType contact_type_of(SiteLink link) {
  switch (link) {
    case SiteLink::kUpperArm:
      return ContactType::kTypeI;
    case SiteLink::kForearm:
    case SiteLink::kForearmTail:
      return ContactType::kTypeII;
    case SiteLink::kWristTip:
    case SiteLink::kElbowTip:
      return ContactType::kTypeIII;
  }
  return ContactType::kNone;
}

// The tail and the elbow tip use theta2 + pi (Fig. 14).
bool is_extended_elbow(SiteLink link) {
  return link == SiteLink::kForearmTail || link == SiteLink::kElbowTip;
}

// Type I: dtheta1 = 0; the obstacle side is the side of link 1 the pair faces.
Tangent tangent_type1(double s_m, double l1_m, double normal_angle_rad) {
  if (!std::isfinite(s_m) || !std::isfinite(l1_m) || !std::isfinite(normal_angle_rad))
    return fail("non-finite input");
  if (!(l1_m > 0)) return fail("link 1 length must be positive");
  if (s_m < 0 || s_m > l1_m) return fail("contact distance outside link 1");
  return from_row(Eigen::Vector2d(s_m * std::sin(normal_angle_rad), 0.0), l1_m);
}

// Type II, eq. (7): r = sigma (l1 cos th2' + l_d, l_d), th2' = th2 (+ pi on the tail).
Tangent tangent_type2(const Eigen::Vector2d& theta_rad, double l1_m, double ld_m, double link_m,
                      double normal_angle_rad, bool extended) {
  if (!finite(theta_rad) || !std::isfinite(l1_m) || !std::isfinite(ld_m) ||
      !std::isfinite(link_m) || !std::isfinite(normal_angle_rad))
    return fail("non-finite input");
  if (!(l1_m > 0) || !(link_m > 0)) return fail("link lengths must be positive");
  if (ld_m < 0 || ld_m > link_m) return fail("l_d outside the link");
  const double sigma_sin = std::sin(normal_angle_rad);
  if (std::abs(sigma_sin) < 1e-6) return fail("pair normal along the link: no face side");
  const double sigma = sigma_sin > 0 ? 1.0 : -1.0;
  const double th2 = theta_rad.y() + (extended ? kPi : 0.0);
  return from_row(sigma * Eigen::Vector2d(l1_m * std::cos(th2) + ld_m, ld_m), l1_m);
}

// Type III, eq. (11) in the cos form, surface line perpendicular to the sensed direction.
Tangent tangent_type3(const Eigen::Vector2d& theta_rad, double l1_m, double tip_m,
                      double normal_angle_rad, bool extended) {
  if (!finite(theta_rad) || !std::isfinite(l1_m) || !std::isfinite(tip_m) ||
      !std::isfinite(normal_angle_rad))
    return fail("non-finite input");
  if (!(l1_m > 0) || !(tip_m > 0)) return fail("link lengths must be positive");
  const double th1 = theta_rad.x();
  const double th2 = theta_rad.y() + (extended ? kPi : 0.0);
  const double phi = th1 + th2 + normal_angle_rad;  // sensed direction in the workspace
  const double beta2 = phi - kPi / 2;               // surface line, n = z x t
  const double c12 = tip_m * std::cos(th1 + th2 - beta2);
  const double c1 = l1_m * std::cos(th1 - beta2);
  return from_row(Eigen::Vector2d(c1 + c12, c12), l1_m);
}

// eq. (11) as printed (after the spec's correction): -(l1/l2 + D)/D.
double type3_slope_eq11(const Eigen::Vector2d& theta_rad, double l1_m, double l2_m,
                        double beta1_rad) {
  const double th2 = theta_rad.y();
  const double d = std::cos(th2) + std::sin(th2) * std::tan(th2 + beta1_rad);
  return -(l1_m / l2_m + d) / d;
}

// Dispatch on the pair's link.
Tangent contact_tangent(const SensorSite& site, const Eigen::Vector2d& theta_rad,
                        const PlannerParams& arm) {
  switch (site.link) {
    case SiteLink::kUpperArm:
      return tangent_type1(site.distance_m, arm.l1_m, site.normal_angle_rad);
    case SiteLink::kForearm:
      return tangent_type2(theta_rad, arm.l1_m, site.distance_m, arm.l2_m, site.normal_angle_rad,
                           false);
    case SiteLink::kForearmTail:
      return tangent_type2(theta_rad, arm.l1_m, site.distance_m, arm.elbow_tail_m,
                           site.normal_angle_rad, true);
    case SiteLink::kWristTip:
      return tangent_type3(theta_rad, arm.l1_m, arm.l2_m, site.normal_angle_rad, false);
    case SiteLink::kElbowTip:
      return tangent_type3(theta_rad, arm.l1_m, arm.elbow_tail_m, site.normal_angle_rad, true);
  }
  return fail("unknown link");
}

}  // namespace skinsim::controller
