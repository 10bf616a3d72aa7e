// The clearance's bounding-box filter (detail::box_bounds_miss) against dCollide: a box it
// calls a miss never touches the part in ODE (so skipping dCollide cannot change the
// clearance), over random link boxes near the parts World builds (rotated boxes, capsules
// for cylinders, convex prisms of a C-shaped polygon), many of them touching.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>

#include "../../models/src/world_internal.h"
#include "skinsim/core/rng.h"
#include "skinsim/models/world.h"
#include "world_analytic.h"

namespace skinsim::models {
namespace {

WorldParams obstacles() {
  WorldParams wp;
  ObstacleParams box;
  box.shape = models::ObstacleShape::kBox;
  box.x_m = 0.6;
  box.y_m = 0.2;
  box.size_x_m = 0.3;
  box.size_y_m = 0.12;
  box.angle_deg = 27.0;
  wp.obstacles.push_back(box);
  ObstacleParams cyl;
  cyl.shape = models::ObstacleShape::kCylinder;
  cyl.x_m = -0.4;
  cyl.y_m = 0.5;
  cyl.radius_m = 0.15;
  wp.obstacles.push_back(cyl);
  ObstacleParams poly;
  poly.shape = models::ObstacleShape::kPolygon;
  poly.x_m = 0.1;
  poly.y_m = -0.6;
  poly.angle_deg = -35.0;
  for (const auto& p : analytic::c_shape({0.0, 0.0}, 0.35, 0.5, 0.08))
    poly.points_m.insert(poly.points_m.end(), {p.x(), p.y()});
  wp.obstacles.push_back(poly);
  return wp;
}

TEST(WorldBoundsMiss, AMissNeverTouchesInOde) {
  ensure_ode_thread();
  const World::Impl world(obstacles(), ArmGeometryParams{});
  ASSERT_GE(world.parts.size(), 4u);  // the C splits into convex parts
  Rng rng(11, "bounds-miss-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  detail::GeomPtr link(dCreateBox(nullptr, 1.0, 1.0, kLinkThickness_m));
  int misses = 0, contacts = 0, kept = 0;
  for (int trial = 0; trial < 60000; ++trial) {
    const detail::PartGeom& part =
        world.parts[static_cast<std::size_t>(trial) % world.parts.size()];
    const Eigen::Vector2d pc = 0.5 * (part.lo2 + part.hi2);
    // A link box around the part at any angle, grown as the inflated probes are.
    const double a = u(-3.2, 3.2);
    const LinkBox lb{pc + Eigen::Vector2d(u(-0.9, 0.9), u(-0.9, 0.9)),
                     Eigen::Vector2d(std::cos(a), std::sin(a)), u(0.05, 0.9), u(0.02, 0.2)};
    const detail::PlacedLink l = detail::place_link(lb);
    const double hl = l.half_length + (trial % 2 ? u(0.0, 0.1) : 0.0);
    const double hw = l.half_width + (trial % 2 ? 0.0 : u(0.0, 0.1));
    dGeomBoxSetLengths(link.get(), 2.0 * hl, 2.0 * hw, kLinkThickness_m);
    detail::set_planar_pose(link.get(), l.centre, l.axis);
    dContactGeom c;
    const bool touches = dCollide(link.get(), part.geom.get(), 1, &c, sizeof(dContactGeom)) > 0;
    const bool miss = detail::box_bounds_miss(l, hl, hw, part);
    contacts += touches;
    misses += miss;
    kept += !miss && !touches;  // not touching, not filtered: the filter is conservative
    ASSERT_FALSE(miss && touches) << "trial " << trial;
  }
  EXPECT_GT(contacts, 5000);  // many touching cases, which must never be filtered
  EXPECT_GT(misses, 10000);   // and the filter does filter
  EXPECT_GT(kept, 1000);
}

}  // namespace
}  // namespace skinsim::models
