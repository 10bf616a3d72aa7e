// Collision and clearance on ODE against independent planar distances (rectangle-rectangle,
// rectangle-disk, rectangle-polygon) in many random poses and obstacle placements.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/models/world.h"
#include "world_analytic.h"

namespace skinsim::models {
namespace {

using analytic::Poly;
using analytic::Vec;

// Reported clearance must be within this of the analytic distance (the issue asks 1 mm;
// the method promises half the 0.5 mm bisection interval).
constexpr double kTol_m = 0.5e-3;

// One random obstacle (box or cylinder) somewhere within the arm's reach, and its outline.
struct RandomObstacle {
  ObstacleParams params;
  Poly outline;  // box
  Vec centre;
  double radius = 0.0;  // cylinder when > 0
};

RandomObstacle random_obstacle(Rng& rng, bool cylinder) {
  RandomObstacle o;
  const double r = rng.uniform(0.2, 1.2), a = rng.uniform(-M_PI, M_PI);
  o.centre = r * Vec(std::cos(a), std::sin(a));
  o.params.x_m = o.centre.x();
  o.params.y_m = o.centre.y();
  o.params.depth_m = rng.uniform(0.05, 1.0);
  if (cylinder) {
    o.params.shape = models::ObstacleShape::kCylinder;
    o.radius = o.params.radius_m = rng.uniform(0.02, 0.3);
  } else {
    o.params.shape = models::ObstacleShape::kBox;
    o.params.size_x_m = rng.uniform(0.02, 0.5);
    o.params.size_y_m = rng.uniform(0.02, 0.5);
    o.params.angle_deg = rng.uniform(-180.0, 180.0);
    o.outline = analytic::box_outline(o.centre, o.params.size_x_m, o.params.size_y_m,
                                      o.params.angle_deg * M_PI / 180.0);
  }
  return o;
}

// Analytic distance between a link rectangle and an obstacle.
double analytic_distance(const Poly& link, const RandomObstacle& o) {
  return o.radius > 0.0 ? analytic::polygon_disk(link, o.centre, o.radius)
                        : analytic::polygon_polygon(link, o.outline);
}

// Runs worlds x poses random cases of one obstacle kind and checks everything.
void check_random_single(bool cylinder, std::uint64_t seed) {
  Rng rng(seed, "world_clearance_test");
  const ArmGeometryParams arm;
  int free_cases = 0, hit_cases = 0;
  for (int w = 0; w < 40; ++w) {
    const RandomObstacle o = random_obstacle(rng, cylinder);
    WorldParams wp;
    wp.obstacles.push_back(o.params);
    const World world(wp, arm);
    for (int k = 0; k < 25; ++k) {
      const double t1 = rng.uniform(-M_PI, M_PI), t2 = rng.uniform(-2.4, 2.4);
      const auto links = analytic::link_rectangles(arm, t1, t2);
      const double d0 = analytic_distance(links[0], o), d1 = analytic_distance(links[1], o);
      const double d = std::min(d0, d1);
      const JointAngles q{t1, t2};
      const Clearance c = world.clearance(q);
      if (d > 1e-6) {
        ++free_cases;
        EXPECT_FALSE(world.in_collision(q)) << "w=" << w << " k=" << k;
        EXPECT_NEAR(c.clearance_m, d, kTol_m) << "w=" << w << " k=" << k;
        EXPECT_GT(c.clearance_m, 0.0);
        EXPECT_EQ(c.obstacle_index, 0);
        if (std::abs(d0 - d1) > 2 * kTol_m) {
          EXPECT_EQ(c.link, d0 < d1 ? ArmLink::kUpperArm : ArmLink::kForearm);
        }
      } else {
        ++hit_cases;
        EXPECT_TRUE(world.in_collision(q)) << "w=" << w << " k=" << k;
        EXPECT_LE(c.clearance_m, 0.0);
      }
    }
  }
  EXPECT_GT(free_cases, 300);
  EXPECT_GT(hit_cases, 20);
}

TEST(WorldClearance, BoxesMatchAnalyticRectangleDistance) { check_random_single(false, 1); }

TEST(WorldClearance, CylindersMatchAnalyticDiskDistance) { check_random_single(true, 2); }

TEST(WorldClearance, NearestOfSeveralObstaclesIsFound) {
  Rng rng(3, "world_clearance_test");
  const ArmGeometryParams arm;
  int identified = 0;
  for (int w = 0; w < 30; ++w) {
    std::vector<RandomObstacle> obs;
    WorldParams wp;
    for (int i = 0; i < 4; ++i) {
      obs.push_back(random_obstacle(rng, i % 2 == 1));
      wp.obstacles.push_back(obs.back().params);
    }
    const World world(wp, arm);
    for (int k = 0; k < 15; ++k) {
      const double t1 = rng.uniform(-M_PI, M_PI), t2 = rng.uniform(-2.4, 2.4);
      const auto links = analytic::link_rectangles(arm, t1, t2);
      std::vector<double> per(obs.size());
      for (std::size_t i = 0; i < obs.size(); ++i)
        per[i] = std::min(analytic_distance(links[0], obs[i]), analytic_distance(links[1], obs[i]));
      const auto best = std::min_element(per.begin(), per.end());
      const Clearance c = world.clearance({t1, t2});
      if (*best <= 1e-6) {
        EXPECT_LE(c.clearance_m, 0.0);
        continue;
      }
      EXPECT_NEAR(c.clearance_m, *best, kTol_m);
      double second = 1e9;
      for (std::size_t i = 0; i < per.size(); ++i)
        if (int(i) != best - per.begin()) second = std::min(second, per[i]);
      if (second - *best > 2 * kTol_m) {
        EXPECT_EQ(c.obstacle_index, best - per.begin());
        ++identified;
      }
    }
  }
  EXPECT_GT(identified, 200);
}

TEST(WorldClearance, CShapedPolygonMatchesAnalyticPolygonDistance) {
  const ArmGeometryParams arm;
  const Poly outline = analytic::c_shape({0.0, 0.0}, 0.35, 0.5, 0.08);
  ObstacleParams o;
  o.shape = models::ObstacleShape::kPolygon;
  o.x_m = 0.55;
  o.y_m = 0.1;
  o.angle_deg = 20.0;
  for (const auto& p : outline) o.points_m.insert(o.points_m.end(), {p.x(), p.y()});
  WorldParams wp;
  wp.obstacles.push_back(o);
  const World world(wp, arm);
  // The same outline placed by hand: rotate about the offset, then translate.
  const double a = 20.0 * M_PI / 180.0;
  Poly placed;
  for (const auto& p : outline)
    placed.push_back(Vec(0.55, 0.1) + Vec(std::cos(a) * p.x() - std::sin(a) * p.y(),
                                          std::sin(a) * p.x() + std::cos(a) * p.y()));
  Rng rng(4, "world_clearance_test");
  int free_cases = 0, hit_cases = 0;
  for (int k = 0; k < 600; ++k) {
    const double t1 = rng.uniform(-M_PI, M_PI), t2 = rng.uniform(-2.4, 2.4);
    const auto links = analytic::link_rectangles(arm, t1, t2);
    const double d = std::min(analytic::polygon_polygon(links[0], placed),
                              analytic::polygon_polygon(links[1], placed));
    const JointAngles q{t1, t2};
    if (d > 1e-6) {
      ++free_cases;
      EXPECT_FALSE(world.in_collision(q));
      EXPECT_NEAR(world.clearance_m(q), d, kTol_m) << "k=" << k;
    } else {
      ++hit_cases;
      EXPECT_TRUE(world.in_collision(q));
      EXPECT_LE(world.clearance_m(q), 0.0);
    }
  }
  EXPECT_GT(free_cases, 300);
  EXPECT_GT(hit_cases, 20);
}

TEST(WorldClearance, ArmInsideTheCShapesMouthIsFree) {
  // The forearm tip reaches into the C's opening without touching it: a pose only the
  // non-convex union gets right (the convex hull would collide).
  const ArmGeometryParams arm;
  const Poly outline = analytic::c_shape({0.0, 0.0}, 0.4, 0.5, 0.08);
  ObstacleParams o;
  o.shape = models::ObstacleShape::kPolygon;
  o.x_m = 0.7;  // the opening faces +x, so mirror it to face the arm
  o.y_m = -0.25;
  o.angle_deg = 0.0;
  for (const auto& p : outline) o.points_m.insert(o.points_m.end(), {0.4 - p.x(), p.y()});
  WorldParams wp;
  wp.obstacles.push_back(o);
  const World world(wp, arm);
  const JointAngles straight{0.0, 0.0};  // wrist at x = 0.864, mouth spans x in [0.7, 1.02]
  EXPECT_FALSE(world.in_collision(straight));
  // Mouth half-height 0.17 m, forearm half-width 0.06 m: clearance 0.11 m to the bars.
  EXPECT_NEAR(world.clearance_m(straight), 0.17 - 0.06, kTol_m);
}

TEST(WorldClearance, EmptyWorldHasInfiniteClearance) {
  const World world(WorldParams{}, ArmGeometryParams{});
  EXPECT_FALSE(world.in_collision({0.3, 0.2}));
  EXPECT_TRUE(std::isinf(world.clearance_m({0.3, 0.2})));
}

TEST(WorldClearance, SameQueryTwiceAndOnACopyGivesIdenticalResults) {
  WorldParams wp;
  Rng rng(5, "world_clearance_test");
  for (int i = 0; i < 3; ++i) wp.obstacles.push_back(random_obstacle(rng, i == 1).params);
  const World world(wp, ArmGeometryParams{});
  const World copy(world);
  for (int k = 0; k < 50; ++k) {
    const JointAngles q{rng.uniform(-3, 3), rng.uniform(-2, 2)};
    const Clearance a = world.clearance(q);
    world.clearance({0.1, 0.1});  // scratch geoms moved elsewhere in between
    const Clearance b = world.clearance(q), c = copy.clearance(q);
    EXPECT_EQ(a.clearance_m, b.clearance_m);
    EXPECT_EQ(a.clearance_m, c.clearance_m);
    EXPECT_EQ(a.obstacle_index, c.obstacle_index);
    EXPECT_EQ(a.link, c.link);
  }
}

TEST(WorldClearance, BadObstaclesAreInputErrors) {
  const ArmGeometryParams arm;
  auto build = [&](ObstacleParams o) {
    WorldParams wp;
    wp.obstacles.push_back(o);
    World w(wp, arm);
  };
  ObstacleParams o;
  o.size_x_m = 0.0;
  EXPECT_THROW(build(o), InputError);
  o = {};
  o.shape = models::ObstacleShape::kCylinder;
  o.radius_m = -1.0;
  EXPECT_THROW(build(o), InputError);
  o = {};
  o.shape = models::ObstacleShape::kPolygon;
  o.points_m = {0, 0, 1, 1, 1, 0, 0, 1};  // bow tie
  EXPECT_THROW(build(o), InputError);
  o = {};
  o.depth_m = 0.0;
  EXPECT_THROW(build(o), InputError);
}

}  // namespace
}  // namespace skinsim::models
