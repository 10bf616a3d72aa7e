// The batched casts (World::cast_rays, World::rays_blocked) against one cast_ray per ray:
// the same answer, bit for bit, on worlds of boxes (the four-lane path: obstacles tilted and
// touching, the links at random poses, rays grazing edges and corners, starting inside
// boxes, with zero direction components, odd bundle sizes, hits written over old ones) and
// on a world with a cylinder and a polygon (the per-ray path).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/models/world.h"

namespace skinsim::models {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

// Two optional hits equal in every field, bit for bit.
::testing::AssertionResult same_hit(const std::optional<RayHit>& a,
                                    const std::optional<RayHit>& b) {
  if (a.has_value() != b.has_value()) return ::testing::AssertionFailure() << "hit / no hit";
  if (!a) return ::testing::AssertionSuccess();
  if (!same_bits(a->distance_m, b->distance_m) || !same_bits(a->point_m, b->point_m) ||
      !same_bits(a->normal, b->normal) || a->obstacle_index != b->obstacle_index ||
      a->link != b->link || !same_bits(a->albedo, b->albedo) || a->specular != b->specular)
    return ::testing::AssertionFailure() << "distance " << a->distance_m << " vs " << b->distance_m;
  return ::testing::AssertionSuccess();
}

WorldParams box_world() {
  WorldParams w;
  ObstacleParams box;
  box.shape = models::ObstacleShape::kBox;
  box.x_m = 0.5;
  box.y_m = 0.58;
  box.size_x_m = box.size_y_m = 0.14;
  w.obstacles.push_back(box);
  ObstacleParams tilted = box;
  tilted.x_m = 0.2;
  tilted.y_m = 0.75;
  tilted.angle_deg = 30;
  tilted.depth_m = 0.1;
  tilted.specular = true;
  w.obstacles.push_back(tilted);
  ObstacleParams touching = box;  // shares a face with the first
  touching.x_m = 0.64;
  touching.albedo = 0.3;
  w.obstacles.push_back(touching);
  return w;
}

WorldParams mixed_world() {
  WorldParams w = box_world();
  ObstacleParams cyl;
  cyl.shape = models::ObstacleShape::kCylinder;
  cyl.x_m = 0.6;
  cyl.y_m = -0.3;
  cyl.radius_m = 0.05;
  w.obstacles.push_back(cyl);
  ObstacleParams poly;
  poly.shape = models::ObstacleShape::kPolygon;
  poly.points_m = {0.9, 0.2, 1.1, 0.2, 1.1, 0.5, 1.0, 0.3, 0.9, 0.5};
  w.obstacles.push_back(poly);
  return w;
}

// Random bundles from random origins (some on corners and inside boxes) against `world`,
// every target set; returns how many rays hit (so the test cannot pass on misses alone).
int compare_bundles(World& world, std::uint64_t seed) {
  Rng rng(seed, "ray-bundle-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  const std::uint8_t target_sets[] = {kRayObstacles, kRayAll, kRayUpperArm | kRayForearm,
                                      kRayObstacles | kRayForearm};
  const std::vector<Eigen::Vector3d> aims = {{0.5, 0.58, 0.0},   {0.57, 0.65, 0.0},
                                             {0.43, 0.51, 0.25}, {0.2, 0.75, 0.05},
                                             {0.64, 0.58, 0.0},  {0.3, 0.2, 0.0}};
  int hits = 0;
  // Reused across trials (as the optics reuse theirs): hits are written over old ones, of
  // obstacles and links alike.
  std::vector<std::optional<RayHit>> batch;
  for (int trial = 0; trial < 400; ++trial) {
    world.set_arm_pose({u(-1.5, 2.0), u(-2.3, 2.3)});
    Eigen::Vector3d origin(u(-0.2, 1.0), u(-0.2, 1.0), u(-0.1, 0.1));
    if (trial % 9 == 0) origin = {0.5, 0.58, 0.0};    // inside the box
    if (trial % 17 == 0) origin = {0.57, 0.65, 0.0};  // on its corner line
    if (trial % 5 == 0) origin.z() = 0.0;
    const std::size_t n = 1 + static_cast<std::size_t>(u(0.0, 70.0));
    std::vector<Eigen::Vector3d> dirs(n);
    for (auto& d : dirs) {
      const Eigen::Vector3d aim = aims[static_cast<std::size_t>(u(0.0, 5.999))];
      d = aim - origin + Eigen::Vector3d(u(-0.08, 0.08), u(-0.08, 0.08), u(-0.05, 0.05));
      if (rng.uniform() < 0.15) d.z() = 0.0;
      if (rng.uniform() < 0.05) d.x() = 0.0;
      if (rng.uniform() < 0.1) d *= u(0.2, 5.0);  // not unit
      if (d.norm() == 0.0) d = Eigen::Vector3d::UnitX();
    }
    const double length = trial % 3 == 0 ? u(0.05, 0.6) : 2.0;
    const std::uint8_t targets = target_sets[trial % 4];
    batch.resize(n);
    world.cast_rays(origin, dirs, length, batch, targets);
    std::vector<Eigen::Vector3d> origins(n, origin);
    std::vector<double> lengths(n);
    for (std::size_t i = 0; i < n; ++i) lengths[i] = u(0.01, 1.0);
    std::vector<std::uint8_t> blocked(n);
    world.rays_blocked(origins, dirs, lengths, blocked, targets);
    for (std::size_t i = 0; i < n; ++i) {
      const auto one = world.cast_ray(origin, dirs[i], length, targets);
      EXPECT_TRUE(same_hit(batch[i], one)) << "trial " << trial << " ray " << i;
      hits += one.has_value();
      EXPECT_EQ(blocked[i], world.cast_ray(origin, dirs[i], lengths[i], targets).has_value())
          << "trial " << trial << " ray " << i;
    }
  }
  return hits;
}

TEST(WorldRayBundle, BoxWorldMatchesCastRayBitForBit) {
  World world(box_world(), ArmGeometryParams{});
  EXPECT_GT(compare_bundles(world, 1), 2000);
}

TEST(WorldRayBundle, MixedWorldMatchesCastRay) {
  World world(mixed_world(), ArmGeometryParams{});
  EXPECT_GT(compare_bundles(world, 2), 2000);
}

// Directions whose largest components tie (the normalisation picks the first of them),
// with zero and negative-zero components, at tiny and huge scales, from inside and outside.
TEST(WorldRayBundle, TiedComponentsAndScalesMatchCastRay) {
  World world(box_world(), ArmGeometryParams{});
  world.set_arm_pose({0.9, 0.4});
  std::vector<Eigen::Vector3d> dirs;
  const double comps[] = {1.0, -1.0, 0.0, -0.0, 0.5};
  for (double x : comps)
    for (double y : comps)
      for (double z : comps)
        for (double scale : {1e-150, 1e-3, 1.0, 7.0, 1e150})
          if (x != 0.0 || y != 0.0 || z != 0.0) dirs.emplace_back(scale * x, scale * y, scale * z);
  int hits = 0;
  for (const Eigen::Vector3d& origin :
       {Eigen::Vector3d(0.5, 0.58, 0.0), Eigen::Vector3d(0.4, 0.48, 0.0),
        Eigen::Vector3d(0.3, 0.3, 0.02), Eigen::Vector3d(0.6, 0.7, -0.01)}) {
    std::vector<std::optional<RayHit>> batch(dirs.size());
    world.cast_rays(origin, dirs, 2.0, batch, kRayAll);
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const auto one = world.cast_ray(origin, dirs[i], 2.0, kRayAll);
      EXPECT_TRUE(same_hit(batch[i], one)) << "ray " << i;
      hits += one.has_value();
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(WorldRayBundle, ChecksItsArguments) {
  World world(box_world(), ArmGeometryParams{});
  const std::vector<Eigen::Vector3d> dirs = {{1, 0, 0}, {0, 0, 0}};
  std::vector<std::optional<RayHit>> hits(2);
  EXPECT_THROW(world.cast_rays({0, 0, 0}, dirs, 1.0, hits, kRayAll), InputError);
  std::vector<std::optional<RayHit>> short_hits(1);
  EXPECT_THROW(world.cast_rays({0, 0, 0}, dirs, 1.0, short_hits, kRayAll), InputError);
}

}  // namespace
}  // namespace skinsim::models
