// The light of one module's LED in another module's detector during a run (SkinOptics,
// cosim_parts.h): the optics' coupling with its line of sight, evaluated only where the two
// cones can meet.
#include <algorithm>
#include <array>
#include <cmath>

#include "cosim_parts.h"
#include "skinsim/core/units.h"

namespace skinsim::scheduler::cosim {

namespace hw = hardware_models;

namespace {

using Triangle = std::array<Eigen::Vector2d, 3>;

// A triangle holding every point of the cone (apex p, unit axis u in the plane, half angle
// `half`) up to `range_m` from its apex, with margins: 1 deg wider, the apex 1 mm behind,
// 1 mm farther. nullopt-like `ok` false when the cone is too wide for a triangle.
bool cone_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& u, double half, double range_m,
                   Triangle& out) {
  const double a = half + units::deg_to_rad(1.0);
  if (!(a < units::deg_to_rad(80.0))) return false;
  const Eigen::Vector2d apex = p - 1e-3 * u;
  const double reach = (range_m + 2e-3) / std::cos(a);
  const double c = std::cos(a), s = std::sin(a);
  const Eigen::Vector2d left(c * u.x() - s * u.y(), s * u.x() + c * u.y());
  const Eigen::Vector2d right(c * u.x() + s * u.y(), -s * u.x() + c * u.y());
  out = {apex, apex + reach * left, apex + reach * right};
  return true;
}

// Separating axis test of two triangles (closed): true when they share a point.
bool triangles_meet(const Triangle& a, const Triangle& b) {
  for (const Triangle* t : {&a, &b})
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d e =
          (*t)[static_cast<std::size_t>((i + 1) % 3)] - (*t)[static_cast<std::size_t>(i)];
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = n.dot(a[0]), amax = amin, bmin = n.dot(b[0]), bmax = bmin;
      for (int k = 1; k < 3; ++k) {
        amin = std::min(amin, n.dot(a[static_cast<std::size_t>(k)]));
        amax = std::max(amax, n.dot(a[static_cast<std::size_t>(k)]));
        bmin = std::min(bmin, n.dot(b[static_cast<std::size_t>(k)]));
        bmax = std::max(bmax, n.dot(b[static_cast<std::size_t>(k)]));
      }
      if (amax < bmin || bmax < amin) return false;
    }
  return true;
}

bool in_plane(const hw::OrientedPoint& p) { return p.position.z() == 0.0 && p.normal.z() == 0.0; }

}  // namespace

// A reflected ray counts only at a hit inside both cones within the optics' 2 m of the LED,
// and the line of sight needs each end inside the other's cone: both need a common point.
// With every axis in the arm's plane the two (convex, mirror-symmetric) cones share a point
// if and only if their sections by that plane do (the midpoint of a point and its mirror
// image), so the test is planar; each section is enclosed by a triangle with margins.
bool SkinOptics::cones_may_meet(const hw::OrientedPoint& led,
                                const hw::OrientedPoint& detector) const {
  if (!in_plane(led) || !in_plane(detector)) return true;  // not the planar arm: evaluate
  const Eigen::Vector2d pl = led.position.head<2>(), pd = detector.position.head<2>();
  const double range_m = 2.0;  // optics.cpp: farther surfaces send nothing
  Triangle tl, td;
  if (!cone_triangle(pl, led.normal.head<2>().normalized(), optics_.beam_half_angle_rad(), range_m,
                     tl) ||
      !cone_triangle(pd, detector.normal.head<2>().normalized(), optics_.detector_half_angle_rad(),
                     range_m + (pl - pd).norm(), td))
    return true;
  return triangles_meet(tl, td);
}

const std::vector<double>& SkinOptics::foreign_photocurrents_a(int victim, int pair,
                                                               const models::JointAngles& q,
                                                               double reuse_below_m) {
  const int per = layout_.pairs_per_module();
  const auto v = static_cast<std::size_t>(victim);
  const hw::PairPose det = pose_at(q, victim * per + pair);
  std::vector<double>& out = foreign_a_.at(v);
  for (int a = 0; a < layout_.modules(); ++a) {
    const auto ai = static_cast<std::size_t>(a);
    if (a == victim) continue;
    const hw::PairPose led = pose_at(q, a * per + pair);
    LastForeign& last = last_foreign_[v][ai];
    if (reuse_below_m > 0.0 && last.pair == pair) {
      const double moved = std::max((led.led.position - last.led.position).norm(),
                                    (det.detector.position - last.detector.position).norm()) +
                           lever_m_ * std::max((led.led.normal - last.led.normal).norm(),
                                               (det.detector.normal - last.detector.normal).norm());
      if (moved < reuse_below_m) continue;  // out[a] is still its value
    }
    double i_a = 0.0;
    if (cones_may_meet(led.led, det.detector)) {
      if (!(world_.arm_pose().theta1_rad == q.theta1_rad &&
            world_.arm_pose().theta2_rad == q.theta2_rad))
        world_.set_arm_pose(q);
      ++foreign_evaluations_;
      i_a = responsivity_a_ *
            optics_.coupling(world_, *scene_, workspace_, led.led, det.detector).total();
    }
    last = {pair, led.led, det.detector, i_a};
    out[ai] = i_a;
  }
  return out;
}

}  // namespace skinsim::scheduler::cosim
