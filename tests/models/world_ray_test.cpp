// Ray casts on ODE against analytic ray-box, ray-cylinder and ray-polygon intersections.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <thread>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/models/world.h"
#include "world_analytic.h"

namespace skinsim::models {
namespace {

using V3 = Eigen::Vector3d;
using analytic::Vec;

struct Expected {
  double t;
  V3 normal;
};

// Entry of the ray o + t d (unit d) into the box prism centre c (z = 0), rotated by a about
// z, half sizes h; slab method in the box frame.
std::optional<Expected> ray_box(const V3& o, const V3& d, const V3& c, double a, const V3& h) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(a, V3::UnitZ()).toRotationMatrix();
  const V3 lo = r.transpose() * (o - c), ld = r.transpose() * d;
  double t0 = -1e300, t1 = 1e300;
  int axis = -1;
  double sign = 0;
  for (int k = 0; k < 3; ++k) {
    if (ld[k] == 0.0) {
      if (std::abs(lo[k]) > h[k]) return std::nullopt;
      continue;
    }
    double ta = (-h[k] - lo[k]) / ld[k], tb = (h[k] - lo[k]) / ld[k];
    double s = -1.0;  // entering through the -h face
    if (ta > tb) {
      std::swap(ta, tb);
      s = 1.0;
    }
    if (ta > t0) {
      t0 = ta;
      axis = k;
      sign = s;
    }
    t1 = std::min(t1, tb);
  }
  if (t0 > t1 || t0 < 0.0) return std::nullopt;  // miss, or origin inside / behind
  V3 n = V3::Zero();
  n[axis] = sign;
  return Expected{t0, r * n};
}

// Entry of the ray into the cylinder prism of radius r, half height h at (cx, cy, 0).
std::optional<Expected> ray_cylinder(const V3& o, const V3& d, const Vec& c, double r, double h) {
  std::optional<Expected> best;
  auto take = [&](double t, const V3& n) {
    if (t >= 0.0 && (!best || t < best->t)) best = Expected{t, n};
  };
  const Vec p(o.x() - c.x(), o.y() - c.y()), q(d.x(), d.y());
  const double A = q.squaredNorm(), B = 2 * p.dot(q), C = p.squaredNorm() - r * r;
  if (A > 0 && B * B - 4 * A * C >= 0) {
    const double t = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
    const V3 x = o + t * d;
    if (std::abs(x.z()) <= h) take(t, V3(x.x() - c.x(), x.y() - c.y(), 0).normalized());
  }
  for (double zc : {-h, h}) {
    if (d.z() == 0.0) continue;
    const double t = (zc - o.z()) / d.z();
    const V3 x = o + t * d;
    if (Vec(x.x() - c.x(), x.y() - c.y()).norm() <= r && (o.z() - zc) * (zc > 0 ? 1 : -1) > 0)
      take(t, V3(0, 0, zc > 0 ? 1 : -1));
  }
  return best;
}

// A random unit direction from o towards a point near `target`.
V3 aim(Rng& rng, const V3& o, const V3& target, double spread) {
  const V3 p = target + V3(rng.uniform(-spread, spread), rng.uniform(-spread, spread),
                           rng.uniform(-spread, spread));
  return (p - o).normalized();
}

TEST(WorldRay, BoxesMatchAnalyticSlabIntersection) {
  Rng rng(11, "world_ray_test");
  int hits = 0, misses = 0;
  for (int w = 0; w < 40; ++w) {
    ObstacleParams o;
    o.x_m = rng.uniform(-1, 1);
    o.y_m = rng.uniform(-1, 1);
    o.size_x_m = rng.uniform(0.05, 0.5);
    o.size_y_m = rng.uniform(0.05, 0.5);
    o.depth_m = rng.uniform(0.05, 0.6);
    o.angle_deg = rng.uniform(-180, 180);
    o.albedo = 0.3;
    WorldParams wp;
    wp.obstacles.push_back(o);
    const World world(wp, ArmGeometryParams{});
    const V3 c(o.x_m, o.y_m, 0.0), h(o.size_x_m / 2, o.size_y_m / 2, o.depth_m / 2);
    for (int k = 0; k < 25; ++k) {
      const V3 origin(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-0.5, 0.5));
      const Eigen::Matrix3d rz =
          Eigen::AngleAxisd(o.angle_deg * M_PI / 180, V3::UnitZ()).toRotationMatrix();
      if (((rz.transpose() * (origin - c)).cwiseAbs() - h).maxCoeff() < 0) continue;  // inside
      const V3 d = aim(rng, origin, c, 0.4);
      const auto want = ray_box(origin, d, c, o.angle_deg * M_PI / 180, h);
      if (want && want->t == 0.0) continue;
      const auto got = world.cast_ray(origin, d, 10.0);
      ASSERT_EQ(bool(want), bool(got)) << "w=" << w << " k=" << k;
      if (!want) {
        ++misses;
        continue;
      }
      ++hits;
      EXPECT_NEAR(got->distance_m, want->t, 1e-9);
      EXPECT_LT((got->normal - want->normal).norm(), 1e-9);
      EXPECT_LT((got->point_m - (origin + want->t * d)).norm(), 1e-9);
      EXPECT_EQ(got->obstacle_index, 0);
      EXPECT_EQ(got->albedo, 0.3);
      EXPECT_FALSE(got->link.has_value());
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 100);
}

TEST(WorldRay, CylindersMatchAnalyticQuadratic) {
  Rng rng(12, "world_ray_test");
  int hits = 0, misses = 0;
  for (int w = 0; w < 40; ++w) {
    ObstacleParams o;
    o.shape = models::ObstacleShape::kCylinder;
    o.x_m = rng.uniform(-1, 1);
    o.y_m = rng.uniform(-1, 1);
    o.radius_m = rng.uniform(0.03, 0.3);
    o.depth_m = rng.uniform(0.05, 0.6);
    o.specular = true;
    WorldParams wp;
    wp.obstacles.push_back(o);
    const World world(wp, ArmGeometryParams{});
    for (int k = 0; k < 25; ++k) {
      const V3 origin(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-0.6, 0.6));
      if (Vec(origin.x() - o.x_m, origin.y() - o.y_m).norm() < o.radius_m &&
          std::abs(origin.z()) < o.depth_m / 2)
        continue;  // inside
      const V3 d = aim(rng, origin, V3(o.x_m, o.y_m, 0), 0.35);
      const auto want = ray_cylinder(origin, d, {o.x_m, o.y_m}, o.radius_m, o.depth_m / 2);
      const auto got = world.cast_ray(origin, d, 10.0);
      ASSERT_EQ(bool(want), bool(got)) << "w=" << w << " k=" << k;
      if (!want) {
        ++misses;
        continue;
      }
      ++hits;
      EXPECT_NEAR(got->distance_m, want->t, 1e-7);
      EXPECT_LT((got->normal - want->normal).norm(), 1e-6);
      EXPECT_TRUE(got->specular);
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 100);
}

TEST(WorldRay, CShapeInPlaneRaysMatchAnalyticEdgeIntersection) {
  const auto outline = analytic::c_shape({0.4, -0.25}, 0.4, 0.5, 0.08);
  ObstacleParams o;
  o.shape = models::ObstacleShape::kPolygon;
  o.x_m = o.y_m = 0.0;
  for (const auto& p : outline) o.points_m.insert(o.points_m.end(), {p.x(), p.y()});
  WorldParams wp;
  wp.obstacles.push_back(o);
  const World world(wp, ArmGeometryParams{});
  Rng rng(13, "world_ray_test");
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    const double a = rng.uniform(-M_PI, M_PI);
    const Vec o2 = 1.5 * Vec(std::cos(a), std::sin(a)) + Vec(0.6, 0.0);
    const Vec target(rng.uniform(0.3, 0.9), rng.uniform(-0.35, 0.35));
    const Vec d2 = (target - o2).normalized();
    // Analytic: nearest crossing of the outline's edges (CCW outline: outward = right side).
    double best_t = 1e300;
    Vec best_n = Vec::Zero();
    for (std::size_t i = 0; i < outline.size(); ++i) {
      const Vec p = outline[i], e = outline[(i + 1) % outline.size()] - p;
      const double den = analytic::cross(d2, e);
      if (den == 0.0) continue;
      const double t = analytic::cross(p - o2, e) / den, s = analytic::cross(p - o2, d2) / den;
      if (t >= 0 && s >= 0 && s <= 1 && t < best_t) {
        best_t = t;
        best_n = Vec(e.y(), -e.x()).normalized();
      }
    }
    const auto got = world.cast_ray(V3(o2.x(), o2.y(), 0), V3(d2.x(), d2.y(), 0), 5.0);
    ASSERT_EQ(best_t < 1e299, bool(got)) << k;
    if (!got) continue;
    ++hits;
    EXPECT_NEAR(got->distance_m, best_t, 1e-9) << k;
    EXPECT_LT((got->normal.head<2>() - best_n).norm(), 1e-9) << k;
    EXPECT_NEAR(got->normal.z(), 0.0, 1e-12);
  }
  EXPECT_GT(hits, 250);
}

TEST(WorldRay, NearestObstacleWinsAndLengthLimits) {
  WorldParams wp;
  for (double x : {1.0, 0.5, 1.5}) {
    ObstacleParams o;
    o.x_m = x;
    o.size_x_m = o.size_y_m = 0.1;
    wp.obstacles.push_back(o);
  }
  const World world(wp, ArmGeometryParams{});
  const auto hit = world.cast_ray(V3(0, 0, 0), V3(1, 0, 0), 10.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->obstacle_index, 1);
  EXPECT_NEAR(hit->distance_m, 0.45, 1e-12);
  EXPECT_FALSE(world.cast_ray(V3(0, 0, 0), V3(1, 0, 0), 0.44));
  EXPECT_TRUE(world.cast_ray(V3(0, 0, 0), V3(1, 0, 0), 0.46));
  // From behind: the last box is the first one seen.
  EXPECT_EQ(world.cast_ray(V3(3, 0, 0), V3(-2, 0, 0), 10.0)->obstacle_index, 2);
}

TEST(WorldRay, RayFromInsideReportsTheExitWithOutwardNormal) {
  WorldParams wp;
  ObstacleParams o;
  o.size_x_m = 1.0;
  o.size_y_m = 1.0;
  wp.obstacles.push_back(o);
  const World world(wp, ArmGeometryParams{});
  const auto hit = world.cast_ray(V3(0.1, 0, 0), V3(1, 0, 0), 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance_m, 0.4, 1e-12);
  EXPECT_LT((hit->normal - V3(1, 0, 0)).norm(), 1e-12);
}

TEST(WorldRay, ArmLinksAreHitAtTheirSetPose) {
  WorldParams wp;
  wp.arm_albedo = 0.25;
  ObstacleParams o;
  o.x_m = 0.3;
  o.y_m = 1.0;
  wp.obstacles.push_back(o);
  World world(wp, ArmGeometryParams{});
  const ArmGeometryParams g;
  world.set_arm_pose({M_PI / 2, 0.0});  // arm straight up the y axis
  // A ray along -x at height 0.2 m meets the upper arm's face x = +0.075.
  const auto up = world.cast_ray(V3(1, 0.2, 0), V3(-1, 0, 0), 5.0, kRayAll);
  ASSERT_TRUE(up);
  ASSERT_TRUE(up->link.has_value());
  EXPECT_EQ(*up->link, ArmLink::kUpperArm);
  EXPECT_EQ(up->obstacle_index, -1);
  EXPECT_NEAR(up->distance_m, 1.0 - g.upper_width_m / 2, 1e-12);
  EXPECT_LT((up->normal - V3(1, 0, 0)).norm(), 1e-12);
  EXPECT_EQ(up->albedo, 0.25);
  // At height 0.7 m it meets the forearm (half width 0.06 m).
  const auto fore = world.cast_ray(V3(1, 0.7, 0), V3(-1, 0, 0), 5.0, kRayAll);
  ASSERT_TRUE(fore && fore->link);
  EXPECT_EQ(*fore->link, ArmLink::kForearm);
  EXPECT_NEAR(fore->distance_m, 1.0 - g.fore_width_m / 2, 1e-12);
  // Only the forearm as a target: the upper-arm ray goes through.
  EXPECT_FALSE(world.cast_ray(V3(1, 0.2, 0), V3(-1, 0, 0), 5.0, kRayForearm));
  // Obstacles only: the arm is invisible, the obstacle at y = 1 is seen.
  EXPECT_FALSE(world.cast_ray(V3(1, 0.7, 0), V3(-1, 0, 0), 5.0));
  const auto obs = world.cast_ray(V3(1, 1.0, 0), V3(-1, 0, 0), 5.0, kRayAll);
  ASSERT_TRUE(obs);
  EXPECT_EQ(obs->obstacle_index, 0);
  EXPECT_NEAR(obs->distance_m, 0.65, 1e-12);
  // Moving the arm moves the geoms rays see; collision queries do not disturb it.
  world.set_arm_pose({0.0, 0.0});
  EXPECT_FALSE(world.cast_ray(V3(1, 0.2, 0), V3(-1, 0, 0), 5.0, kRayArm));
  world.set_arm_pose({M_PI / 2, 0.0});
  (void)world.clearance({0.0, 0.0});
  EXPECT_TRUE(world.cast_ray(V3(1, 0.2, 0), V3(-1, 0, 0), 5.0, kRayArm));
}

TEST(WorldRay, BundleEqualsSingleRays) {
  WorldParams wp;
  Rng rng(14, "world_ray_test");
  for (int i = 0; i < 5; ++i) {
    ObstacleParams o;
    o.shape = i % 2 ? ObstacleShape::kCylinder : ObstacleShape::kBox;
    o.x_m = rng.uniform(-1, 1);
    o.y_m = rng.uniform(-1, 1);
    wp.obstacles.push_back(o);
  }
  World world(wp, ArmGeometryParams{});
  world.set_arm_pose({0.4, 0.6});
  std::vector<V3> dirs;
  for (int k = 0; k < 500; ++k)
    dirs.push_back(V3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.3, 0.3)));
  const V3 origin(0.05, -0.3, 0.01);
  std::vector<std::optional<RayHit>> hits(dirs.size());
  world.cast_rays(origin, dirs, 3.0, hits, kRayAll);
  int n_hits = 0;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const auto one = world.cast_ray(origin, dirs[k], 3.0, kRayAll);
    ASSERT_EQ(bool(one), bool(hits[k]));
    if (!one) continue;
    ++n_hits;
    EXPECT_EQ(one->distance_m, hits[k]->distance_m);
    EXPECT_EQ(one->obstacle_index, hits[k]->obstacle_index);
    EXPECT_EQ(one->normal, hits[k]->normal);
  }
  EXPECT_GT(n_hits, 50);
  std::vector<std::optional<RayHit>> wrong(3);
  EXPECT_THROW(world.cast_rays(origin, dirs, 3.0, wrong), InputError);
  EXPECT_THROW(world.cast_ray(origin, V3::Zero(), 3.0), InputError);
  EXPECT_THROW(world.cast_ray(origin, V3(1, 0, 0), -1.0), InputError);
}

TEST(WorldRay, PolygonCapsAndExitsHaveOutwardNormals) {
  const auto outline = analytic::c_shape({0.4, -0.25}, 0.4, 0.5, 0.08);
  ObstacleParams o;
  o.shape = models::ObstacleShape::kPolygon;
  o.depth_m = 0.3;
  o.albedo = 0.05;
  for (const auto& p : outline) o.points_m.insert(o.points_m.end(), {p.x(), p.y()});
  WorldParams wp;
  wp.obstacles.push_back(o);
  const World world(wp, ArmGeometryParams{});
  // Straight down onto the top cap of the back bar (x in [0.4, 0.48]).
  const auto top = world.cast_ray(V3(0.44, 0.0, 1.0), V3(0, 0, -1), 5.0);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->distance_m, 1.0 - 0.15, 1e-12);
  EXPECT_LT((top->normal - V3(0, 0, 1)).norm(), 1e-12);
  EXPECT_EQ(top->albedo, 0.05);
  // Down through the C's mouth (x = 0.6, y = 0): nothing there.
  EXPECT_FALSE(world.cast_ray(V3(0.6, 0.0, 1.0), V3(0, 0, -1), 5.0));
  // From inside the back bar along +x: leaves it at x = 0.48 through the face facing +x.
  const auto out = world.cast_ray(V3(0.42, 0.0, 0.0), V3(1, 0, 0), 5.0);
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->distance_m, 0.06, 1e-12);
  EXPECT_LT((out->normal - V3(1, 0, 0)).norm(), 1e-12);
  // Oblique ray over the top: passes above the obstacle (z > 0.15 everywhere on it).
  EXPECT_FALSE(world.cast_ray(V3(0.0, 0.0, 0.2), V3(1, 0.1, 0.01), 5.0));
}

TEST(WorldRay, CopiesOnOtherThreadsGiveTheSameHits) {
  WorldParams wp;
  Rng rng(15, "world_ray_test");
  for (int i = 0; i < 4; ++i) {
    ObstacleParams o;
    o.shape =
        i == 3 ? ObstacleShape::kPolygon : (i % 2 ? ObstacleShape::kCylinder : ObstacleShape::kBox);
    o.x_m = rng.uniform(-1, 1);
    o.y_m = rng.uniform(-1, 1);
    if (i == 3) o.points_m = {0, 0, 0.3, 0, 0.3, 0.05, 0.05, 0.05, 0.05, 0.3, 0, 0.3};
    wp.obstacles.push_back(o);
  }
  const World world(wp, ArmGeometryParams{});
  std::vector<V3> dirs;
  for (int k = 0; k < 2000; ++k)
    dirs.push_back(V3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.2, 0.2)));
  const V3 origin(0.0, 0.0, 0.0);
  std::vector<std::optional<RayHit>> want(dirs.size());
  world.cast_rays(origin, dirs, 3.0, want);
  std::vector<std::vector<std::optional<RayHit>>> got(
      2, std::vector<std::optional<RayHit>>(dirs.size()));
  std::vector<std::thread> pool;
  for (int t = 0; t < 2; ++t)
    pool.emplace_back([&, t] {
      const World mine(world);  // one copy per thread
      mine.cast_rays(origin, dirs, 3.0, got[t]);
    });
  for (auto& th : pool) th.join();
  for (int t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      ASSERT_EQ(bool(want[k]), bool(got[t][k]));
      if (want[k]) {
        EXPECT_EQ(want[k]->distance_m, got[t][k]->distance_m);
      }
    }
}

}  // namespace
}  // namespace skinsim::models
