// The world check of obstacle corners (check_corners.cpp): the corner angles of an outline
// against closed forms, a sharp triangle flagged for both links with the bench's limit, a
// box and a cylinder not, and the required clearance taken from the run verdict.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "skinsim/checks/consistency.h"
#include "skinsim/scenario/load.h"

namespace skinsim::checks {
namespace {

namespace fs = std::filesystem;

models::ObstacleParams polygon(std::vector<double> pts) {
  models::ObstacleParams o;
  o.name = "p";
  o.shape = models::ObstacleShape::kPolygon;
  o.points_m = std::move(pts);
  return o;
}

TEST(CornerAngles, TriangleAnglesSumTo180EitherWayRound) {
  // Right triangle with legs 3 and 4: 90, atan(4/3), atan(3/4).
  const std::vector<double> ccw{0, 0, 0.3, 0, 0, 0.4}, cw{0, 0, 0, 0.4, 0.3, 0};
  for (const auto& pts : {ccw, cw}) {
    std::vector<double> a = convex_corner_angles_deg(polygon(pts));
    ASSERT_EQ(a.size(), 3u);
    std::sort(a.begin(), a.end());
    EXPECT_NEAR(a[0], std::atan2(3.0, 4.0) * 180 / M_PI, 1e-9);
    EXPECT_NEAR(a[1], std::atan2(4.0, 3.0) * 180 / M_PI, 1e-9);
    EXPECT_NEAR(a[2], 90.0, 1e-9);
  }
}

TEST(CornerAngles, ReflexVerticesAreNotCornersOut) {
  // A U (8 vertices, two reflex at the notch's bottom): six corners of 90 deg out.
  const auto a = convex_corner_angles_deg(
      polygon({0, 0, 0.3, 0, 0.3, 0.3, 0.2, 0.3, 0.2, 0.1, 0.1, 0.1, 0.1, 0.3, 0, 0.3}));
  EXPECT_EQ(a.size(), 6u);
  for (double x : a) EXPECT_NEAR(x, 90.0, 1e-9);
  models::ObstacleParams box, cyl;
  box.shape = models::ObstacleShape::kBox;
  cyl.shape = models::ObstacleShape::kCylinder;
  EXPECT_EQ(convex_corner_angles_deg(box), std::vector<double>(4, 90.0));
  EXPECT_TRUE(convex_corner_angles_deg(cyl).empty());
}

scenario::Scenario with_obstacle(const models::ObstacleParams& o, double fraction = 0.25) {
  const scenario::LoadResult r = scenario::load_defaults({});
  if (!r.ok()) throw std::runtime_error(scenario::format(r.diagnostics));
  scenario::Scenario s = r.scenario;
  s.world.obstacles = {o};
  s.expect.min_clearance_fraction = fraction;
  return s;
}

TEST(CornerCheck, SharpTriangleIsFlaggedForBothLinksAndABoxIsNot) {
  // An isosceles triangle with a 30 deg apex.
  const double h = 0.1, w = h * std::tan(15 * M_PI / 180);
  const auto fs = check_corners(with_obstacle(polygon({0, 0, h, -w, h, w})));
  ASSERT_EQ(fs.size(), 2u);
  for (const auto& f : fs) {
    EXPECT_EQ(f.id, "world.sharp-corner");
    const auto get = [&](const char* n) -> double {
      for (const auto& v : f.values)
        if (v.name == n) return v.value;
      return NAN;
    };
    EXPECT_NEAR(get("corner"), 30.0, 1e-9);
    EXPECT_LT(get("held_height"), get("required_clearance"));
    EXPECT_GT(get("sharpest_protected"), 30.0);
    EXPECT_LT(get("sharpest_protected"), 90.0);
  }
  models::ObstacleParams box;
  box.name = "b";
  box.shape = models::ObstacleShape::kBox;
  EXPECT_TRUE(check_corners(with_obstacle(box)).empty());
}

// The requirement follows the verdict: a 75 deg corner (a house shape, its other corners
// 90 and 142.5 deg) is held above the skin but below a clearance of 0.6 f (38 mm), so it
// is flagged only under that requirement.
TEST(CornerCheck, RequiredClearanceIsTheVerdictsFraction) {
  const double h = 0.1, w = h * std::tan(37.5 * M_PI / 180);
  const auto o = polygon({0, 0, h, -w, 2 * h, -w, 2 * h, w, h, w});
  const auto corners = convex_corner_angles_deg(o);
  ASSERT_NEAR(*std::min_element(corners.begin(), corners.end()), 75.0, 1e-9);
  EXPECT_TRUE(check_corners(with_obstacle(o, 0.25)).empty());
  EXPECT_FALSE(check_corners(with_obstacle(o, 0.6)).empty());
}

}  // namespace
}  // namespace skinsim::checks
