// The optics' model/data split: a coupling depends only on the optics, the world (with its
// scene) and the two points, never on what the workspace held before (another world,
// another bundle size), and a scene matches exactly the worlds of its obstacles and arm.
#include <gtest/gtest.h>

#include <vector>

#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"

namespace hw = skinsim::hardware_models;
namespace md = skinsim::models;

namespace {

md::ObstacleParams box(double x, double y, double size) {
  md::ObstacleParams o;
  o.shape = md::ObstacleShape::kBox;
  o.x_m = x;
  o.y_m = y;
  o.size_x_m = o.size_y_m = size;
  return o;
}

// Two boxes near the arm (the batched ray path) and, with `cylinder`, a cylinder too.
md::WorldParams world_params(double shift_m, bool cylinder) {
  md::WorldParams w;
  w.obstacles = {box(0.55 + shift_m, 0.25, 0.15), box(0.2, 0.6 + shift_m, 0.1)};
  if (cylinder) {
    md::ObstacleParams c;
    c.shape = md::ObstacleShape::kCylinder;
    c.x_m = 0.45;
    c.y_m = -0.3;
    c.radius_m = 0.08;
    w.obstacles.push_back(c);
  }
  return w;
}

// Every pair's own coupling at q (reflected light, rays hit and counted).
std::vector<hw::Coupling> all_pairs(const hw::Optics& optics, md::World& world,
                                    const hw::OpticsScene& scene, hw::OpticsWorkspace& ws,
                                    const md::JointAngles& q) {
  const hw::SkinLayout layout(hw::SkinLayoutParams{}, md::ArmGeometryParams{});
  world.set_arm_pose(q);
  std::vector<hw::Coupling> out;
  for (const hw::PairPose& p : layout.poses(world.kinematics(), q))
    out.push_back(optics.coupling(world, scene, ws, p.led, p.detector, md::kRayAll, false));
  return out;
}

void expect_identical(const std::vector<hw::Coupling>& a, const std::vector<hw::Coupling>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].reflected_per_m2, b[i].reflected_per_m2) << "pair " << i;
    EXPECT_EQ(a[i].rays_hit, b[i].rays_hit) << "pair " << i;
    EXPECT_EQ(a[i].rays_counted, b[i].rays_counted) << "pair " << i;
  }
}

}  // namespace

TEST(OpticsWorkspace, ResultDoesNotDependOnWhatTheWorkspaceHeld) {
  const hw::Optics small(hw::OpticsParams{}, hw::SkinLayoutParams{});
  hw::OpticsParams many;
  many.rays_per_beam = 4096;
  const hw::Optics large(many, hw::SkinLayoutParams{}, 3);
  md::World w1(world_params(0.0, false), md::ArmGeometryParams{});
  md::World w2(world_params(0.1, true), md::ArmGeometryParams{});
  const hw::OpticsScene s1(w1), s2(w2);
  const md::JointAngles q1 = md::from_degrees(20.0, 60.0), q2 = md::from_degrees(-35.0, 110.0);

  hw::OpticsWorkspace fresh;
  const auto reference = all_pairs(small, w1, s1, fresh, q1);
  double total = 0.0;
  for (const hw::Coupling& c : reference) total += c.reflected_per_m2;
  ASSERT_GT(total, 0.0);  // the worlds are seen, so the workspace is exercised

  hw::OpticsWorkspace used;
  all_pairs(large, w2, s2, used, q2);  // grows its buffers, fills them with other rays
  expect_identical(all_pairs(small, w1, s1, used, q1), reference);
  // The one-call form (its own scene and workspace) gives the same numbers.
  const hw::SkinLayout layout(hw::SkinLayoutParams{}, md::ArmGeometryParams{});
  w1.set_arm_pose(q1);
  const auto poses = layout.poses(w1.kinematics(), q1);
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_EQ(
        small.coupling(w1, poses[i].led, poses[i].detector, md::kRayAll, false).reflected_per_m2,
        reference[i].reflected_per_m2)
        << "pair " << i;
}

TEST(OpticsScene, MatchesExactlyTheWorldsOfItsObstaclesAndArm) {
  const md::World w1(world_params(0.0, false), md::ArmGeometryParams{});
  const hw::OpticsScene scene(w1);
  EXPECT_TRUE(scene.matches(w1));
  md::World rebuilt(world_params(0.0, false), md::ArmGeometryParams{});
  rebuilt.set_arm_pose(md::from_degrees(40.0, 90.0));  // the pose does not enter
  EXPECT_TRUE(scene.matches(rebuilt));
  EXPECT_FALSE(scene.matches(md::World(world_params(1e-9, false), md::ArmGeometryParams{})));
  EXPECT_FALSE(scene.matches(md::World(world_params(0.0, true), md::ArmGeometryParams{})));
  md::WorldParams deeper = world_params(0.0, false);
  deeper.obstacles[0].depth_m *= 2.0;
  EXPECT_FALSE(scene.matches(md::World(deeper, md::ArmGeometryParams{})));
  md::ArmGeometryParams wide;
  wide.fore_width_m *= 1.5;
  EXPECT_FALSE(scene.matches(md::World(world_params(0.0, false), wide)));
}
