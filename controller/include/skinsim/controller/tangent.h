// Local tangent to the C-space obstacle boundary at a sensed contact (SYSTEM.md section 7,
// paper section 3.2), returned as a unit direction vector in (theta1, theta2), never as a
// ratio, so that the poses where the ratio dtheta2/dtheta1 is infinite are ordinary.
//
// Every contact gives one row r of the first-order contact constraint r . dtheta = 0
// (the arm point touching the obstacle moves only along the obstacle's surface):
//   Type I   (link 1, distance s from J1, obstacle on side sigma = sign(sin psi)):
//            r = sigma (s, 0)                                   -> dtheta1 = 0
//   Type II  (link 2, distance l_d from J2):  r = sigma (l1 cos th2 + l_d, l_d)
//            -> dtheta2/dtheta1 = -(l1/l_d) cos th2 - 1                        (eq. 7)
//   Type III (tip at distance l from J2, sensed direction phi, surface line of direction
//            beta2 = phi - pi/2, perpendicular to it):
//            r = (l1 cos(th1 - beta2) + l cos(th1 + th2 - beta2), l cos(th1 + th2 - beta2))
//            -> dtheta2/dtheta1 = -1 - (l1/l) cos(th1 - beta2) / cos(th1 + th2 - beta2)
//            = -(l1/l + D)/D, D = cos th2 + sin th2 tan(th2 + beta1)           (eq. 11)
//   Extended elbow (tail, elbow tip): the same with th2 -> th2 + pi and l2 -> the distance
//            from J2 to the elbow tip (Type II there: dtheta2/dtheta1 = (l1/l_d) cos th2 - 1).
// r is J^T n, the C-space gradient of the distance to the obstacle along the obstacle
// direction n with the sign flipped: moving along r brings the arm point towards the
// obstacle. The result carries
//   obstacle_normal = r / |r|   (unit; points into the C-space obstacle),
//   direction       = obstacle_normal rotated +90 deg (ccw in the (theta1, theta2) plane,
//                     theta1 horizontal, theta2 up): the tangent to follow for the local
//                     direction "left" (obstacle on the right); "right" follows -direction.
// An impossible request (non-finite input, l_d outside the link, |r| = 0: a pose where the
// contact point cannot move off the obstacle to first order) gives ok = false with a reason
// and zero vectors, never a NaN.
#pragma once

#include <Eigen/Dense>

#include "skinsim/controller/controller_params.h"
#include "skinsim/controller/sensor_site.h"

namespace skinsim::controller {

enum class ContactType { kNone, kTypeI, kTypeII, kTypeIII };
const char* contact_type_name(ContactType t);
// The contact type of a pair on `link`, and whether it is on the extended elbow.
ContactType contact_type_of(SiteLink link);
bool is_extended_elbow(SiteLink link);

struct Tangent {
  bool ok = false;
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();        // unit, "left" orientation
  Eigen::Vector2d obstacle_normal = Eigen::Vector2d::Zero();  // unit, into the obstacle
  double lever_m = 0;       // |constraint row|: the pair's distance change per rad along the normal
  const char* reason = "";  // why not ok
};

// Type I: a pair on link 1 at distance s_m from J1 whose normal is psi from the link.
Tangent tangent_type1(double s_m, double l1_m, double normal_angle_rad);
// Type II: a pair on link 2 at distance ld_m from J2 (behind J2 when extended), normal psi
// relative to the outward direction of that part. link_m bounds ld_m (l2 or the tail).
Tangent tangent_type2(const Eigen::Vector2d& theta_rad, double l1_m, double ld_m, double link_m,
                      double normal_angle_rad, bool extended);
// Type III: the tip at distance tip_m from J2 (the wrist, or the elbow tip when extended),
// sensing in direction psi from the outward direction.
Tangent tangent_type3(const Eigen::Vector2d& theta_rad, double l1_m, double tip_m,
                      double normal_angle_rad, bool extended);
// The paper's eq. (11) as a ratio dtheta2/dtheta1 with beta1 the angle between link 2 and
// the surface line; for comparison only (infinite where D = 0).
double type3_slope_eq11(const Eigen::Vector2d& theta_rad, double l1_m, double l2_m,
                        double beta1_rad);

// The tangent for the pair at `site` at pose `theta_rad`, with the arm dimensions of `arm`.
Tangent contact_tangent(const SensorSite& site, const Eigen::Vector2d& theta_rad,
                        const PlannerParams& arm);

}  // namespace skinsim::controller
