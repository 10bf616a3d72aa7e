// World and C-space speed: the C-space map at 0.5 deg over the joint range on 2 threads,
// clearance and collision queries per second, rays per second (single and bundles).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/models/cspace.h"
#include "skinsim/models/world.h"

namespace {

using skinsim::models::ArmGeometryParams;
using skinsim::models::JointAngles;
using skinsim::models::ObstacleParams;
using skinsim::models::World;
using skinsim::models::WorldParams;

// One rectangle in the arm's way, as in the paper's Fig. 15 experiment.
WorldParams rectangle_world() {
  ObstacleParams box;
  box.shape = skinsim::models::ObstacleShape::kBox;
  box.x_m = 0.55;
  box.y_m = 0.45;
  box.size_x_m = 0.25;
  box.size_y_m = 0.15;
  box.angle_deg = 10.0;
  WorldParams wp;
  wp.obstacles.push_back(box);
  return wp;
}

// A box, a cylinder and a C-shaped polygon (3 convex parts): 5 parts in all.
WorldParams mixed_world() {
  WorldParams wp = rectangle_world();
  ObstacleParams cyl;
  cyl.shape = skinsim::models::ObstacleShape::kCylinder;
  cyl.x_m = -0.45;
  cyl.y_m = 0.5;
  cyl.radius_m = 0.08;
  wp.obstacles.push_back(cyl);
  ObstacleParams c;
  c.shape = skinsim::models::ObstacleShape::kPolygon;
  c.x_m = 0.2;
  c.y_m = -0.8;
  c.points_m = {0, 0, 0.4, 0, 0.4, 0.08, 0.08, 0.08, 0.08, 0.42, 0.4, 0.42, 0.4, 0.5, 0, 0.5};
  wp.obstacles.push_back(c);
  return wp;
}

// C-space map at 0.5 deg over the joint limits on 2 threads; reports cells/s.
void BM_CspaceMapJointRange(benchmark::State& state, WorldParams wp) {
  const World world(wp, ArmGeometryParams{});
  const auto grid = skinsim::models::joint_range_grid(ArmGeometryParams{}, 0.5);
  std::size_t cells = 0;
  for (auto _ : state) {
    const auto map = skinsim::models::compute_cspace(world, grid, 2);
    cells += map.clearance_m.size();
    benchmark::DoNotOptimize(map.clearance_m.data());
  }
  state.counters["cells/s"] = benchmark::Counter(double(cells), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_CspaceMapJointRange, rectangle, rectangle_world())
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_CspaceMapJointRange, mixed, mixed_world())
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);

// Random poses within the joint limits (fixed seed).
std::vector<JointAngles> random_poses(std::size_t n) {
  skinsim::Rng rng(1, "world_bench");
  std::vector<JointAngles> q(n);
  for (auto& p : q) p = {rng.uniform(-1.92, 1.92), rng.uniform(-2.36, 2.36)};
  return q;
}

// Clearance queries per second, one thread.
void BM_Clearance(benchmark::State& state, WorldParams wp) {
  const World world(wp, ArmGeometryParams{});
  const auto poses = random_poses(4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world.clearance_m(poses[i++ % poses.size()]));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_Clearance, rectangle, rectangle_world());
BENCHMARK_CAPTURE(BM_Clearance, mixed, mixed_world());

// Collision queries per second, one thread.
void BM_InCollision(benchmark::State& state, WorldParams wp) {
  const World world(wp, ArmGeometryParams{});
  const auto poses = random_poses(4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world.in_collision(poses[i++ % poses.size()]));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_InCollision, mixed, mixed_world());

// A bundle of n directions in a 15 deg half-angle cone around +x (a sensor's beam).
std::vector<Eigen::Vector3d> cone(std::size_t n) {
  skinsim::Rng rng(2, "world_bench");
  std::vector<Eigen::Vector3d> dirs(n);
  const double cos_max = std::cos(15.0 * std::numbers::pi / 180.0);
  for (auto& d : dirs) {
    const double c = rng.uniform(cos_max, 1.0), s = std::sqrt(1 - c * c);
    const double phi = rng.uniform(0.0, 2 * std::numbers::pi);
    d = {c, s * std::cos(phi), s * std::sin(phi)};
  }
  return dirs;
}

// Rays per second in bundles of 1000 from a point on the arm towards the obstacles,
// arm links included as targets.
void BM_RayBundle(benchmark::State& state, WorldParams wp) {
  World world(wp, ArmGeometryParams{});
  world.set_arm_pose({0.3, 0.2});
  const auto dirs = cone(1000);
  std::vector<std::optional<skinsim::models::RayHit>> hits(dirs.size());
  const Eigen::Vector3d origin(0.35, 0.2, 0.0);
  skinsim::models::RayWorkspace workspace;  // kept across batches, as the optics keep it
  for (auto _ : state) {
    world.cast_rays(origin, dirs, 2.0, hits, skinsim::models::kRayAll, workspace);
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * dirs.size()));
}
BENCHMARK_CAPTURE(BM_RayBundle, rectangle, rectangle_world());
BENCHMARK_CAPTURE(BM_RayBundle, mixed, mixed_world());

// Single ray casts per second (obstacles only).
void BM_RaySingle(benchmark::State& state, WorldParams wp) {
  const World world(wp, ArmGeometryParams{});
  const auto dirs = cone(1024);
  const Eigen::Vector3d origin(0.35, 0.2, 0.0);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world.cast_ray(origin, dirs[i++ % 1024], 2.0));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_RaySingle, mixed, mixed_world());

}  // namespace
