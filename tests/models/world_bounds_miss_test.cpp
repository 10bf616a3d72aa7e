// The clearance's bounding-box filter (detail::box_bounds_miss) against dCollide: a box it
// calls a miss never touches the part in ODE (so skipping dCollide cannot change the
// clearance), over random link boxes near rotated boxes and capsules, many touching.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>

#include "../../models/src/world_internal.h"
#include "skinsim/core/rng.h"
#include "skinsim/models/world.h"

namespace skinsim::models {
namespace {

TEST(WorldBoundsMiss, AMissNeverTouchesInOde) {
  ensure_ode_thread();
  Rng rng(11, "bounds-miss-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  detail::GeomPtr link(dCreateBox(nullptr, 1.0, 1.0, kLinkThickness_m));
  detail::GeomPtr box(dCreateBox(nullptr, 1.0, 1.0, 1.0));
  detail::GeomPtr capsule(dCreateCapsule(nullptr, 0.1, 1.0));
  int misses = 0, contacts = 0, near_misses = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    // The part: a box at any angle or an upright capsule (as World builds cylinders).
    detail::PartGeom part;
    const Eigen::Vector2d pc(u(-0.5, 0.5), u(-0.5, 0.5));
    const bool is_box = trial % 3 != 0;
    dGeomID g = is_box ? box.get() : capsule.get();
    if (is_box) {
      const double sx = u(0.02, 0.5), sy = u(0.02, 0.5), a = u(-3.2, 3.2);
      const Eigen::Vector2d ax(std::cos(a), std::sin(a)), ay(-ax.y(), ax.x());
      dGeomBoxSetLengths(g, sx, sy, u(0.05, 1.0));
      detail::set_planar_pose(g, pc, ax);
      part.lo2 = part.hi2 = pc;
      for (int sxs : {-1, 1})
        for (int sys : {-1, 1}) {
          const Eigen::Vector2d c = pc + 0.5 * sxs * sx * ax + 0.5 * sys * sy * ay;
          part.lo2 = part.lo2.cwiseMin(c);
          part.hi2 = part.hi2.cwiseMax(c);
        }
    } else {
      const double r = u(0.02, 0.3);
      dGeomCapsuleSetParams(g, r, 1.0);
      dGeomSetPosition(g, pc.x(), pc.y(), 0.0);
      part.lo2 = pc.array() - r;
      part.hi2 = pc.array() + r;
    }
    // The link box somewhere around it, at any angle; sizes as the inflated probes.
    const double a = u(-3.2, 3.2);
    LinkBox lb{pc + Eigen::Vector2d(u(-1.2, 1.2), u(-1.2, 1.2)),
               Eigen::Vector2d(std::cos(a), std::sin(a)), u(0.05, 0.9), u(0.02, 0.2)};
    const detail::PlacedLink l = detail::place_link(lb);
    const double hl = l.half_length + (trial % 2 ? u(0.0, 0.1) : 0.0);
    const double hw = l.half_width + (trial % 2 ? 0.0 : u(0.0, 0.1));
    dGeomBoxSetLengths(link.get(), 2.0 * hl, 2.0 * hw, kLinkThickness_m);
    detail::set_planar_pose(link.get(), l.centre, l.axis);
    dContactGeom c;
    const bool touches = dCollide(link.get(), g, 1, &c, sizeof(dContactGeom)) > 0;
    const bool miss = detail::box_bounds_miss(l, hl, hw, part);
    contacts += touches;
    misses += miss;
    ASSERT_FALSE(miss && touches) << "trial " << trial;
    // Not touching, yet not filtered: the filter is conservative (margin, bounding box).
    if (!miss && !touches) ++near_misses;
  }
  EXPECT_GT(contacts, 2000);  // many touching cases, which must never be filtered
  EXPECT_GT(misses, 10000);   // and the filter does filter
  EXPECT_GT(near_misses, 100);
}

}  // namespace
}  // namespace skinsim::models
