// The C-space map against the analytic image of a disk obstacle, thread-count
// independence, joint-limit marks and the boundary helper.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/models/cspace.h"
#include "world_analytic.h"

namespace skinsim::models {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A world with one disk obstacle of radius r at c.
World disk_world(const analytic::Vec& c, double r) {
  ObstacleParams o;
  o.shape = models::ObstacleShape::kCylinder;
  o.x_m = c.x();
  o.y_m = c.y();
  o.radius_m = r;
  WorldParams wp;
  wp.obstacles.push_back(o);
  return World(wp, ArmGeometryParams{});
}

TEST(CspaceMap, DiskObstacleMatchesItsAnalyticImage) {
  const analytic::Vec c(0.55, 0.45);
  const double r = 0.12;
  const World world = disk_world(c, r);
  const CspaceGrid grid{-180, 180, -180, 180, 2.0};
  const CspaceMap map = compute_cspace(world, grid, 2);
  ASSERT_EQ(map.n1, 181);
  ASSERT_EQ(map.n2, 181);
  const ArmGeometryParams arm;
  // Analytic: a cell collides iff the distance from c to either link rectangle is < r.
  std::vector<double> dist(map.clearance_m.size());
  std::vector<char> hit(map.clearance_m.size());
  for (int i2 = 0; i2 < map.n2; ++i2) {
    for (int i1 = 0; i1 < map.n1; ++i1) {
      const auto links =
          analytic::link_rectangles(arm, map.theta1_deg(i1) * kDeg, map.theta2_deg(i2) * kDeg);
      const double d =
          std::min(analytic::point_polygon(c, links[0]), analytic::point_polygon(c, links[1]));
      dist[map.index(i1, i2)] = d - r;
      hit[map.index(i1, i2)] = d < r;
    }
  }
  int collisions = 0, disagreements = 0;
  double worst_free_error_m = 0.0;
  for (int i2 = 0; i2 < map.n2; ++i2) {
    for (int i1 = 0; i1 < map.n1; ++i1) {
      const std::size_t k = map.index(i1, i2);
      collisions += hit[k];
      if (!hit[k] && !map.collides(i1, i2))
        worst_free_error_m = std::max(worst_free_error_m, std::abs(map.clearance_m[k] - dist[k]));
      if (bool(hit[k]) == map.collides(i1, i2)) continue;
      ++disagreements;
      // Allowed only within one grid step of the analytic boundary.
      bool near_boundary = false;
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
          const int j1 = i1 + a, j2 = i2 + b;
          if (j1 >= 0 && j1 < map.n1 && j2 >= 0 && j2 < map.n2 && hit[map.index(j1, j2)] != hit[k])
            near_boundary = true;
        }
      EXPECT_TRUE(near_boundary) << "theta " << map.theta1_deg(i1) << ", " << map.theta2_deg(i2);
    }
  }
  EXPECT_GT(collisions, 500);   // the obstacle has a sizeable image
  EXPECT_LE(disagreements, 5);  // and the sets agree (any disagreement is a boundary touch)
  EXPECT_LT(worst_free_error_m, 0.5e-3);
}

TEST(CspaceMap, JointLimitCellsAreMarked) {
  const World world = disk_world({0.5, 0.5}, 0.1);
  const CspaceMap map = compute_cspace(world, {-180, 180, -180, 180, 5.0}, 2);
  const ArmGeometryParams arm;
  int inside = 0;
  for (int i2 = 0; i2 < map.n2; ++i2) {
    for (int i1 = 0; i1 < map.n1; ++i1) {
      const double t1 = map.theta1_deg(i1), t2 = map.theta2_deg(i2);
      const bool want = t1 >= arm.theta1_min_deg && t1 <= arm.theta1_max_deg &&
                        t2 >= arm.theta2_min_deg && t2 <= arm.theta2_max_deg;
      EXPECT_EQ(map.limits_ok(i1, i2), want) << t1 << ", " << t2;
      inside += want;
    }
  }
  EXPECT_EQ(inside, 45 * 55);  // -110..110 and -135..135 in 5 deg steps
}

TEST(CspaceMap, IdenticalForAnyThreadCount) {
  WorldParams wp;
  ObstacleParams box;
  box.x_m = 0.4;
  box.y_m = 0.6;
  box.size_x_m = 0.2;
  box.size_y_m = 0.3;
  box.angle_deg = 15;
  wp.obstacles.push_back(box);
  ObstacleParams cyl;
  cyl.shape = models::ObstacleShape::kCylinder;
  cyl.x_m = -0.5;
  cyl.y_m = 0.3;
  cyl.radius_m = 0.08;
  wp.obstacles.push_back(cyl);
  ObstacleParams c;
  c.shape = models::ObstacleShape::kPolygon;
  c.x_m = 0.3;
  c.y_m = -0.7;
  for (const auto& p : analytic::c_shape({0, 0}, 0.3, 0.4, 0.07))
    c.points_m.insert(c.points_m.end(), {p.x(), p.y()});
  wp.obstacles.push_back(c);
  const World world(wp, ArmGeometryParams{});
  const CspaceGrid grid{-180, 180, -180, 180, 4.0};
  const CspaceMap one = compute_cspace(world, grid, 1);
  const CspaceMap two = compute_cspace(world, grid, 2);
  const CspaceMap three = compute_cspace(world, grid, 3);
  EXPECT_EQ(one.clearance_m, two.clearance_m);
  EXPECT_EQ(one.clearance_m, three.clearance_m);
  EXPECT_EQ(one.in_limits, three.in_limits);
  // And each cell equals the single query at its angles.
  for (int i2 = 0; i2 < one.n2; i2 += 7)
    for (int i1 = 0; i1 < one.n1; i1 += 5)
      EXPECT_EQ(one.clearance_at(i1, i2),
                world.clearance_m({units::deg_to_rad(one.theta1_deg(i1)),
                                   units::deg_to_rad(one.theta2_deg(i2))}));
}

TEST(CspaceMap, BoundaryCellsLieOnTheAnalyticBoundary) {
  const analytic::Vec c(-0.3, 0.6);
  const double r = 0.15;
  const World world = disk_world(c, r);
  const CspaceMap map = compute_cspace(world, {-180, 180, -180, 180, 3.0}, 2);
  const auto boundary = cspace_boundary(map);
  ASSERT_GT(boundary.size(), 50u);
  const ArmGeometryParams arm;
  auto analytic_hit = [&](int i1, int i2) {
    const auto links =
        analytic::link_rectangles(arm, map.theta1_deg(i1) * kDeg, map.theta2_deg(i2) * kDeg);
    return std::min(analytic::point_polygon(c, links[0]), analytic::point_polygon(c, links[1])) < r;
  };
  for (const auto& cell : boundary) {
    EXPECT_TRUE(map.collides(cell.i1, cell.i2));
    // Within one step of a change of the analytic collision state.
    bool change = false;
    const bool here = analytic_hit(cell.i1, cell.i2);
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b) {
        const int j1 = cell.i1 + a, j2 = cell.i2 + b;
        if (j1 >= 0 && j1 < map.n1 && j2 >= 0 && j2 < map.n2 && analytic_hit(j1, j2) != here)
          change = true;
      }
    EXPECT_TRUE(change) << map.theta1_deg(cell.i1) << ", " << map.theta2_deg(cell.i2);
  }
  // Row order, no duplicates.
  for (std::size_t k = 1; k < boundary.size(); ++k)
    EXPECT_LT(map.index(boundary[k - 1].i1, boundary[k - 1].i2),
              map.index(boundary[k].i1, boundary[k].i2));
}

TEST(CspaceMap, GridSizesAndErrors) {
  EXPECT_EQ(cspace_cells(-180, 180, 0.5), 721);
  EXPECT_EQ(cspace_cells(-110, 110, 0.5), 441);
  EXPECT_EQ(cspace_cells(0, 1, 0.3), 4);
  EXPECT_EQ(cspace_cells(5, 5, 1), 1);
  EXPECT_THROW(cspace_cells(0, 1, 0), InputError);
  EXPECT_THROW(cspace_cells(1, 0, 1), InputError);
  EXPECT_THROW(cspace_cells(0, 1, std::nan("")), InputError);
  const World world = disk_world({0.5, 0.5}, 0.1);
  EXPECT_THROW(compute_cspace(world, {}, 0), InputError);
  const CspaceGrid g = joint_range_grid(ArmGeometryParams{}, 0.5);
  EXPECT_EQ(g.theta1_min_deg, -110);
  EXPECT_EQ(g.theta2_max_deg, 135);
}

}  // namespace
}  // namespace skinsim::models
