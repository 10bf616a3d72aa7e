// The clearance's planar box-box decision (detail::box_box_known) against dCollide: where it
// answers (0 no contact, 1 contact) dCollide gives that answer too, so using it instead of
// dBoxBox cannot change the clearance. Random link boxes around rotated, aligned and
// quarter-turned box parts, and boxes placed at dCollide's own touching boundary (found by
// bisection on dCollide) and moved off it by 1e-12 .. 1e-6 m; likewise the corner capsules
// (detail::corner_box_known).
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <numbers>

#include "../../models/src/world_internal.h"
#include "skinsim/core/rng.h"
#include "skinsim/models/world.h"

namespace skinsim::models {
namespace {

// Box obstacles at several angles, among them the axis-aligned and quarter-turn cases.
WorldParams boxes() {
  WorldParams wp;
  const double angles_deg[] = {0.0, 27.0, 90.0, -63.5, 45.0};
  for (int i = 0; i < 5; ++i) {
    ObstacleParams box;
    box.shape = models::ObstacleShape::kBox;
    box.x_m = -0.8 + 0.4 * i;
    box.y_m = 0.3 * (i % 2 ? 1.0 : -1.0);
    box.size_x_m = 0.1 + 0.07 * i;
    box.size_y_m = 0.3 - 0.04 * i;
    box.angle_deg = angles_deg[i];
    wp.obstacles.push_back(box);
  }
  return wp;
}

// dCollide's answer for the link box l grown to half sizes (hl, hw) against the part.
bool ode_touches(dGeomID link, const detail::PlacedLink& l, double hl, double hw,
                 const detail::PartGeom& part) {
  dGeomBoxSetLengths(link, 2.0 * hl, 2.0 * hw, kLinkThickness_m);
  detail::set_planar_pose(link, l.centre, l.axis);
  dContactGeom c;
  return dCollide(link, part.geom.get(), 1, &c, sizeof(dContactGeom)) > 0;
}

TEST(WorldBoxBoxKnown, AgreesWithDCollideWhereItAnswers) {
  ensure_ode_thread();
  const World::Impl world(boxes(), ArmGeometryParams{});
  ASSERT_EQ(world.parts.size(), 5u);
  Rng rng(23, "box-box-known-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  detail::GeomPtr link(dCreateBox(nullptr, 1.0, 1.0, kLinkThickness_m));
  int answered[2] = {0, 0}, unknown = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const detail::PartGeom& part = world.parts[static_cast<std::size_t>(trial) % 5];
    ASSERT_TRUE(part.is_box);
    // Angle: random, or along / across the part's axis (parallel faces).
    const double part_angle = std::atan2(part.box_axis.y(), part.box_axis.x());
    const int kind = trial % 4;
    const double a = kind == 0   ? part_angle
                     : kind == 1 ? part_angle + 0.5 * std::numbers::pi
                                 : u(-3.2, 3.2);
    const Eigen::Vector2d axis(std::cos(a), std::sin(a));
    const double length = u(0.05, 0.9), width = u(0.02, 0.2);
    const double hl = 0.5 * length + (trial % 2 ? u(0.0, 0.1) : 0.0);
    const double hw = 0.5 * width + (trial % 2 ? 0.0 : u(0.0, 0.1));
    const double dir_a = u(-3.2, 3.2);
    const Eigen::Vector2d dir(std::cos(dir_a), std::sin(dir_a));
    // The link's centre at distance s from the part's centre along dir.
    auto placed = [&](double s) {
      const Eigen::Vector2d centre = part.box_centre + s * dir;
      return detail::place_link(LinkBox{centre - 0.5 * length * axis, axis, length, width});
    };
    auto check = [&](double s) {
      const detail::PlacedLink l = placed(s);
      const int known = detail::box_box_known(l, hl, hw, part);
      if (known < 0) {
        ++unknown;
        return;
      }
      ++answered[known];
      ASSERT_EQ(known == 1, ode_touches(link.get(), l, hl, hw, part))
          << "trial " << trial << " s " << s;
    };
    if (trial % 3 == 0) {  // anywhere around the part
      check(u(0.0, 1.5));
      continue;
    }
    // dCollide's boundary along dir: touching at s = 0 (centres together), not at s = 3.
    double lo = 0.0, hi = 3.0;
    for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (ode_touches(link.get(), placed(mid), hl, hw, part) ? lo : hi) = mid;
    }
    for (const double off : {0.0, 1e-12, 1e-10, 5e-10, 1e-9, 1.5e-9, 3e-9, 1e-8, 1e-7, 1e-6}) {
      check(lo - off);
      check(hi + off);
    }
  }
  EXPECT_GT(answered[0], 20000);  // many clear misses and contacts are answered
  EXPECT_GT(answered[1], 20000);
  EXPECT_GT(unknown, 10000);  // the near-boundary ones are left to dCollide
}

TEST(WorldBoxBoxKnown, CornerAgreesWithDCollideWhereItAnswers) {
  ensure_ode_thread();
  const World::Impl world(boxes(), ArmGeometryParams{});
  Rng rng(29, "corner-box-known-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  detail::GeomPtr cap(dCreateCapsule(nullptr, 0.01, world.corner_length_m));
  int answered[2] = {0, 0}, unknown = 0;
  auto ode_touches = [&](const Eigen::Vector2d& p, double r, const detail::PartGeom& part) {
    dGeomCapsuleSetParams(cap.get(), r, world.corner_length_m);
    dGeomSetPosition(cap.get(), p.x(), p.y(), 0.0);
    dContactGeom c;
    return dCollide(cap.get(), part.geom.get(), 1, &c, sizeof(dContactGeom)) > 0;
  };
  for (int trial = 0; trial < 20000; ++trial) {
    const detail::PartGeom& part = world.parts[static_cast<std::size_t>(trial) % 5];
    const double a = u(-3.2, 3.2), r = u(1e-6, 0.3);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    auto check = [&](double s) {
      const Eigen::Vector2d p = part.box_centre + s * dir;
      const int known = detail::corner_box_known(p, r, part);
      if (known < 0) {
        ++unknown;
        return;
      }
      ++answered[known];
      ASSERT_EQ(known == 1, ode_touches(p, r, part)) << "trial " << trial << " s " << s;
    };
    if (trial % 3 == 0) {
      check(u(0.0, 1.0));
      continue;
    }
    // dCollide's boundary along dir (touching at the centre, not 2 m away), and off it.
    double lo = 0.0, hi = 2.0;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (ode_touches(part.box_centre + mid * dir, r, part) ? lo : hi) = mid;
    }
    for (const double off : {0.0, 1e-12, 1e-10, 5e-10, 1e-9, 1.5e-9, 3e-9, 1e-8, 1e-7, 1e-6}) {
      check(lo - off);
      check(hi + off);
    }
  }
  EXPECT_GT(answered[0], 20000);
  EXPECT_GT(answered[1], 20000);
  EXPECT_GT(unknown, 5000);
}

}  // namespace
}  // namespace skinsim::models
