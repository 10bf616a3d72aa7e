// Cone culling of the ray bundle (Optics::set_cone_culling) is exact: with it, every
// coupling of every pair of the skin, over many arm poses and obstacle layouts (boxes, a
// cylinder, a polygon, obstacles touching the beams and far away), is bit-identical to the
// brute-force bundle that casts every ray against everything. The test also checks that
// the culling does skip work (some evaluations cast no ray), so it cannot pass vacuously.
#include <gtest/gtest.h>

#include <cstring>

#include "skinsim/core/rng.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"

namespace hw = skinsim::hardware_models;
namespace md = skinsim::models;

namespace {

md::WorldParams cluttered_world() {
  md::WorldParams w;
  md::ObstacleParams box;
  box.shape = md::ObstacleShape::kBox;
  box.x_m = 0.5;
  box.y_m = 0.58;
  box.size_x_m = box.size_y_m = 0.14;
  w.obstacles.push_back(box);
  md::ObstacleParams tilted = box;
  tilted.x_m = -0.3;
  tilted.y_m = 0.7;
  tilted.angle_deg = 30;
  tilted.depth_m = 0.1;  // thin: rays leaving the plane pass over it
  w.obstacles.push_back(tilted);
  md::ObstacleParams cyl;
  cyl.shape = md::ObstacleShape::kCylinder;
  cyl.x_m = 0.6;
  cyl.y_m = -0.3;
  cyl.radius_m = 0.05;
  w.obstacles.push_back(cyl);
  md::ObstacleParams poly;
  poly.shape = md::ObstacleShape::kPolygon;
  poly.points_m = {0.9, 0.2, 1.1, 0.2, 1.1, 0.5, 1.0, 0.3, 0.9, 0.5};  // non-convex
  w.obstacles.push_back(poly);
  md::ObstacleParams far = box;
  far.x_m = 1.9;
  far.y_m = -1.2;
  w.obstacles.push_back(far);
  return w;
}

// Bitwise equality of two couplings (all fields).
bool same(const hw::Coupling& a, const hw::Coupling& b) {
  return std::memcmp(&a.reflected_per_m2, &b.reflected_per_m2, sizeof(double)) == 0 &&
         std::memcmp(&a.direct_per_m2, &b.direct_per_m2, sizeof(double)) == 0 &&
         a.rays_hit == b.rays_hit && a.rays_counted == b.rays_counted;
}

}  // namespace

// The default skin with two optics of the same seed: one culling, one casting every ray.
class OpticsCulling : public ::testing::Test {
 protected:
  OpticsCulling() { full.set_cone_culling(false); }
  const md::ArmGeometryParams arm{};
  const hw::SkinLayoutParams lp{};
  const hw::SkinLayout layout{lp, arm};
  hw::OpticsParams op;
  hw::Optics culled{op, lp, 7}, full{op, lp, 7};
};

TEST_F(OpticsCulling, BitIdenticalToTheFullBundleOverPosesAndWorlds) {
  ASSERT_TRUE(culled.cone_culling());
  skinsim::Rng rng(42, "culling-test");
  int evaluations = 0, lit = 0, dark = 0;
  for (const md::WorldParams& wp : {cluttered_world(), md::WorldParams{}}) {
    md::World world(wp, arm);
    for (int k = 0; k < 40; ++k) {
      const md::JointAngles q{skinsim::units::deg_to_rad(-100 + 200 * rng.uniform()),
                              skinsim::units::deg_to_rad(-130 + 260 * rng.uniform())};
      const auto a = hw::pair_couplings(culled, layout, world, q);
      const auto b = hw::pair_couplings(full, layout, world, q);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        ++evaluations;
        EXPECT_TRUE(same(a[i], b[i])) << "pose " << k << " pair " << i << ": "
                                      << a[i].reflected_per_m2 << " vs " << b[i].reflected_per_m2;
        (b[i].rays_hit > 0 ? lit : dark)++;
      }
      // Foreign (direct + reflected) couplings too.
      std::vector<int> lit_pair(static_cast<std::size_t>(layout.modules()), 3);
      const auto fa = hw::foreign_couplings(culled, layout, world, q, 5, lit_pair);
      const auto fb = hw::foreign_couplings(full, layout, world, q, 5, lit_pair);
      for (std::size_t m = 0; m < fa.size(); ++m) EXPECT_TRUE(same(fa[m], fb[m]));
    }
  }
  EXPECT_EQ(evaluations, 2 * 40 * layout.size());
  EXPECT_GT(lit, 100);   // the comparison covers many bundles that do meet surfaces
  EXPECT_GT(dark, 100);  // and many that meet nothing (where the culling saves the casts)
}

// The culling prisms are each world's own (its OpticsScene): alternating between worlds
// that differ only in one obstacle's position or depth must give each world's own
// brute-force couplings, bit for bit.
TEST_F(OpticsCulling, KeptPrismsFollowTheWorldBeingAsked) {
  md::WorldParams near = cluttered_world(), moved = near, shallow = near;
  moved.obstacles[0].y_m = 0.45;        // the box moved into other beams
  shallow.obstacles[0].depth_m = 0.02;  // the same outline, thin: rays pass over it
  std::vector<md::World> worlds;
  for (const auto& wp : {near, moved, shallow}) worlds.emplace_back(wp, arm);
  const md::JointAngles q{skinsim::units::deg_to_rad(40), skinsim::units::deg_to_rad(30)};
  int differing = 0;
  for (int round = 0; round < 2; ++round)
    for (md::World& world : worlds) {
      const auto a = hw::pair_couplings(culled, layout, world, q);
      const auto b = hw::pair_couplings(full, layout, world, q);
      const auto ref0 = hw::pair_couplings(full, layout, worlds[0], q);
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_TRUE(same(a[i], b[i])) << "round " << round << " pair " << i;
        differing += !same(b[i], ref0[i]);
      }
    }
  EXPECT_GT(differing, 4);  // the worlds do give different couplings
}

// Pairs at the elbow sit inside the other (overlapping) planar link; there the culling
// knows without casting that no ray counts. Over a sweep of elbow angles, every pair whose
// LED and detector both lie inside the other link's box (found here from the kinematics)
// must still give the brute-force bundle's coupling bit for bit, including the pairs whose
// fan normal lets rays meet their own link (where the full bundle does count light).
TEST_F(OpticsCulling, PairsInsideTheOtherLinkMatchTheFullBundle) {
  md::World world(cluttered_world(), arm);
  const md::ArmKinematics kin(arm);
  auto inside = [](const md::LinkBox& b, const Eigen::Vector3d& p) {
    const Eigen::Vector2d r = p.head<2>() - b.start;
    const double along = r.dot(b.axis), across = r.x() * -b.axis.y() + r.y() * b.axis.x();
    return along > 0 && along < b.length_m && std::abs(across) < 0.5 * b.width_m;
  };
  int buried = 0, buried_dark = 0, buried_lit = 0;
  for (int k = 0; k < 60; ++k) {
    const md::JointAngles q{skinsim::units::deg_to_rad(20.0 + k),
                            skinsim::units::deg_to_rad(-150.0 + 5.0 * k)};
    const auto a = hw::pair_couplings(culled, layout, world, q);
    const auto b = hw::pair_couplings(full, layout, world, q);
    const auto poses = layout.poses(kin, q);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const int own = layout.sites()[i].link;  // 1 = upper arm, 2 = forearm
      const md::LinkBox other = own == 1 ? kin.forearm(q) : kin.upper_arm(q);
      if (!inside(other, poses[i].led.position) || !inside(other, poses[i].detector.position))
        continue;
      ++buried;
      (b[i].rays_counted > 0 ? buried_lit : buried_dark)++;
      EXPECT_TRUE(same(a[i], b[i])) << "pose " << k << " pair " << i << ": "
                                    << a[i].reflected_per_m2 << " vs " << b[i].reflected_per_m2;
    }
  }
  EXPECT_GT(buried_dark, 50);  // many buried pairs, where the shortcut applies
  EXPECT_GT(buried_lit, 0);    // and some whose rays still reach their own link
  EXPECT_EQ(buried, buried_dark + buried_lit);
}
