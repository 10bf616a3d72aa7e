// The solid test of the oracle (see oracle.h): the arm's links shrunk by the erosion on
// every side against the world's convex parts, in exact planar arithmetic (no ODE).
#include <algorithm>
#include <cmath>

#include "skinsim/worlds/oracle.h"

namespace skinsim::worlds {
namespace {

using Eigen::Vector2d;

struct Rect {  // centre, unit axis u, half-lengths along u and its normal
  Vector2d c, u;
  double hu, hn;
};

// The link box shrunk by e on each side; false when nothing is left of it.
bool shrunk(const models::LinkBox& b, double e, Rect& r) {
  r.hu = 0.5 * b.length_m - e;
  r.hn = 0.5 * b.width_m - e;
  if (r.hu < 0 || r.hn < 0) return false;
  r.u = b.axis;
  r.c = b.start + 0.5 * b.length_m * b.axis;
  return true;
}

// Projection interval of the rectangle on unit axis a.
void project(const Rect& r, const Vector2d& a, double& lo, double& hi) {
  const Vector2d n(-r.u.y(), r.u.x());
  const double mid = r.c.dot(a);
  const double rad = r.hu * std::abs(r.u.dot(a)) + r.hn * std::abs(n.dot(a));
  lo = mid - rad;
  hi = mid + rad;
}

// Separating-axis test of a rectangle and a convex outline (closed sets: touching meets).
bool meets_convex(const Rect& r, const models::Polygon2d& poly) {
  auto separated_on = [&](const Vector2d& axis) {
    const double len = axis.norm();
    if (len == 0) return false;
    const Vector2d a = axis / len;
    double rlo = 0, rhi = 0;
    project(r, a, rlo, rhi);
    double plo = HUGE_VAL, phi = -HUGE_VAL;
    for (const Vector2d& p : poly) {
      plo = std::min(plo, p.dot(a));
      phi = std::max(phi, p.dot(a));
    }
    return phi < rlo || plo > rhi;
  };
  if (separated_on(r.u) || separated_on(Vector2d(-r.u.y(), r.u.x()))) return false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
    if (separated_on(Vector2d(-e.y(), e.x()))) return false;
  }
  return true;
}

// A disc meets a rectangle when its centre is within its radius of it.
bool meets_disc(const Rect& r, const Vector2d& centre, double radius) {
  const Vector2d d = centre - r.c, n(-r.u.y(), r.u.x());
  const double du = std::max(0.0, std::abs(d.dot(r.u)) - r.hu);
  const double dn = std::max(0.0, std::abs(d.dot(n)) - r.hn);
  return std::hypot(du, dn) <= radius;
}

}  // namespace

bool shrunk_arm_meets(const models::World& world, const models::JointAngles& q, double e) {
  const models::ArmKinematics& kin = world.kinematics();
  for (const models::LinkBox& box : {kin.upper_arm(q), kin.forearm(q)}) {
    Rect r;
    if (!shrunk(box, e, r)) continue;
    for (const models::WorldPart& part : world.parts())
      if (part.is_circle ? meets_disc(r, part.centre_m, part.radius_m)
                         : meets_convex(r, part.outline))
        return true;
  }
  return false;
}

// Tests the colliding cells of the map at their grid poses.
std::vector<std::uint8_t> solid_cells(const models::World& world, const models::CspaceMap& map) {
  const double e = oracle_erosion_m(world.kinematics().params(), map.grid.step_deg);
  std::vector<std::uint8_t> out(map.clearance_m.size(), 0);
  for (int i2 = 0; i2 < map.n2; ++i2)
    for (int i1 = 0; i1 < map.n1; ++i1) {
      const std::size_t k = map.index(i1, i2);
      if (map.clearance_m[k] > 0) continue;
      out[k] =
          shrunk_arm_meets(world, models::from_degrees(map.theta1_deg(i1), map.theta2_deg(i2)), e);
    }
  return out;
}

}  // namespace skinsim::worlds
