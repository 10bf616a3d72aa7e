// Bug2's bound and the oracle on synthetic clearance maps whose obstacles are known shapes
// in (theta1, theta2): discs and squares with analytic perimeters and connectivity.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "skinsim/core/units.h"
#include "skinsim/worlds/bug2_bound.h"
#include "skinsim/worlds/grid_components.h"
#include "skinsim/worlds/oracle.h"

namespace skinsim::worlds {
namespace {

using units::deg_to_rad;
constexpr double kF = 0.0635;      // following distance used by the maps
constexpr double kPerDeg = 0.001;  // clearance slope: 1 mm per degree from the shape

// A map over [-110, 110] x [-135, 135] deg with the clearance (m) `c` of (theta1, theta2) deg.
models::CspaceMap map_of(double step, const std::function<double(double, double)>& c) {
  models::CspaceMap m;
  m.grid = {-110, 110, -135, 135, step};
  m.n1 = models::cspace_cells(-110, 110, step);
  m.n2 = models::cspace_cells(-135, 135, step);
  for (int i2 = 0; i2 < m.n2; ++i2)
    for (int i1 = 0; i1 < m.n1; ++i1) {
      m.clearance_m.push_back(c(m.theta1_deg(i1), m.theta2_deg(i2)));
      m.in_limits.push_back(1);
    }
  return m;
}

// A map whose clearance is f + slope * the signed distance (deg) from the shape `sd`
// (negative inside): the obstacle at clearance < f is exactly the shape.
models::CspaceMap synthetic(double step, const std::function<double(double, double)>& sd) {
  return map_of(step, [&](double a, double b) { return kF + kPerDeg * sd(a, b); });
}

models::JointAngles deg(double a, double b) { return models::from_degrees(a, b); }

TEST(MarchingSquare, StraightAndDiagonalCuts) {
  EXPECT_DOUBLE_EQ(marching_square_length(-1, 1, 1, -1), 1.0);  // vertical line x = 0.5
  EXPECT_DOUBLE_EQ(marching_square_length(-1, -1, 1, 1), 1.0);  // horizontal
  EXPECT_NEAR(marching_square_length(-1, 1, 3, 1), std::hypot(0.5, 0.5), 1e-12);  // corner
  EXPECT_DOUBLE_EQ(marching_square_length(1, 1, 1, 1), 0.0);
  EXPECT_DOUBLE_EQ(marching_square_length(-1, -1, -1, -1), 0.0);
  // Saddle with 00 and 11 negative: the two positive corners are cut off.
  EXPECT_NEAR(marching_square_length(-1, 1, -1, 1), 2 * std::hypot(0.5, 0.5), 1e-12);
}

TEST(Bug2Bound, EmptyMapIsTheStraightLine) {
  const auto m = synthetic(1.0, [](double, double) { return 1e3; });
  const Bug2Bound b = bug2_bound(m, deg(-50, -20), deg(40, 60), kF);
  EXPECT_NEAR(b.distance_rad, std::hypot(deg_to_rad(90), deg_to_rad(80)), 1e-12);
  EXPECT_DOUBLE_EQ(b.bound_rad, b.distance_rad);
  EXPECT_FALSE(b.mline_blocked);
  ASSERT_EQ(b.obstacles.size(), 1u);  // the joint-limit region alone
  // Its perimeter is the limit rectangle's: 2 (220 + 270) deg.
  EXPECT_NEAR(b.obstacles[0].perimeter_rad, deg_to_rad(980), 1e-9);
  EXPECT_TRUE(b.obstacles[0].joint_limits);
}

TEST(Bug2Bound, DiscAcrossTheMLineAddsItsPerimeter) {
  const double r = 30;  // deg
  for (double step : {1.0, 0.5}) {
    const auto m = synthetic(step, [&](double a, double b) { return std::hypot(a - 10, b) - r; });
    const Bug2Bound b = bug2_bound(m, deg(-60, 0.3), deg(80, 0.3), kF);
    ASSERT_EQ(b.obstacles.size(), 2u);
    EXPECT_EQ(b.obstacles[0].crossings, 2);
    EXPECT_EQ(b.obstacles[1].crossings, 0);
    EXPECT_TRUE(b.mline_blocked);
    const double p = deg_to_rad(2 * units::kPi * r);
    EXPECT_NEAR(b.obstacles[0].perimeter_rad, p, 0.005 * p) << "step " << step;
    EXPECT_NEAR(b.bound_rad, b.distance_rad + b.obstacles[0].perimeter_rad, 1e-12);
  }
}

TEST(Bug2Bound, TwoSquaresCrossedTwiceEach) {
  // Squares of side 20 deg (L-infinity distance) at theta1 = -40 and 30 on the line theta2 = 5;
  // a non-convex M-line crossing: the segment passes through both.
  auto sd = [](double a, double b) {
    const double s1 = std::max(std::abs(a + 40), std::abs(b - 5)) - 10;
    const double s2 = std::max(std::abs(a - 30), std::abs(b - 5)) - 10;
    return std::min(s1, s2);
  };
  const auto m = synthetic(0.5, sd);
  const Bug2Bound b = bug2_bound(m, deg(-90, 5.2), deg(90, 5.2), kF);
  ASSERT_EQ(b.obstacles.size(), 3u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(b.obstacles[k].crossings, 2);
    // 80 deg of outline; marching squares cut each corner by at most half a cell.
    EXPECT_NEAR(b.obstacles[k].perimeter_rad, deg_to_rad(80), deg_to_rad(4 * 0.5));
  }
  EXPECT_NEAR(b.bound_rad,
              b.distance_rad + b.obstacles[0].perimeter_rad + b.obstacles[1].perimeter_rad, 1e-12);
}

TEST(Bug2Bound, ObstacleTouchingALimitJoinsTheLimitRegion) {
  // A band theta1 in [0, 20] over all theta2 touches both theta2 limits: it merges with the
  // outside; its perimeter is the limit rectangle's free outline (two rectangles).
  const auto m = synthetic(1.0, [](double a, double) { return std::abs(a - 10) - 10; });
  const Bug2Bound b = bug2_bound(m, deg(-50, 0), deg(60, 0), kF);
  ASSERT_EQ(b.obstacles.size(), 1u);
  EXPECT_TRUE(b.obstacles[0].joint_limits);
  EXPECT_EQ(b.obstacles[0].crossings, 2);
  // Free part: [-110, 0] and [20, 110] by 270: 2 (110 + 270) + 2 (90 + 270) deg.
  EXPECT_NEAR(b.obstacles[0].perimeter_rad, deg_to_rad(1480), deg_to_rad(2));
}

TEST(Bug2Bound, LimitsFollowedAtTheirMarginInside) {
  // The limits followed 2 deg inside: the empty map's limit outline shrinks by 2 deg a side.
  const auto empty = synthetic(1.0, [](double, double) { return 1e3; });
  const Bug2Bound e = bug2_bound(empty, deg(-50, -20), deg(40, 60), kF, 2.0);
  ASSERT_EQ(e.obstacles.size(), 1u);
  EXPECT_NEAR(e.obstacles[0].perimeter_rad, deg_to_rad(2 * (216 + 266)), 1e-9);
  EXPECT_DOUBLE_EQ(e.bound_rad, e.distance_rad);
  // A disc whose contour at f passes 1.5 deg from the theta1 = 110 limit: a separate
  // obstacle at margin 0, part of the limit obstacle at margin 2 (the passage is closed).
  auto disc = [](double a, double b) { return std::hypot(a - 78.5, b) - 30; };
  const auto m = synthetic(0.5, disc);
  const Bug2Bound open = bug2_bound(m, deg(78.3, -60), deg(78.3, 60), kF);
  const Bug2Bound closed = bug2_bound(m, deg(78.3, -60), deg(78.3, 60), kF, 2.0);
  ASSERT_EQ(open.obstacles.size(), 2u);
  EXPECT_FALSE(open.obstacles[0].joint_limits);
  EXPECT_EQ(open.obstacles[0].crossings, 2);
  ASSERT_EQ(closed.obstacles.size(), 1u);
  EXPECT_TRUE(closed.obstacles[0].joint_limits);
  EXPECT_EQ(closed.obstacles[0].crossings, 2);
  EXPECT_GT(closed.bound_rad, open.bound_rad);
}

// Synthetic maps have no world: their solid cells are those at clearance <= -margin.
std::vector<std::uint8_t> solid(const models::CspaceMap& m, const OracleInput& in) {
  std::vector<std::uint8_t> out;
  for (double c : m.clearance_m) out.push_back(c <= -in.margin_m);
  return out;
}

// Two discs 20 deg apart, the M-line through the gap: open at f (the gap's clearance is
// f + 10 mm), closed once the following distance passes f + 10 mm, where the discs merge
// into one obstacle that the M-line crosses twice.
TEST(Bug2Bound, OverARangeOfDistancesTakesTheClosedPassage) {
  const auto disc = [](double a, double b, double c1) { return std::hypot(a - c1, b) - 20.0; };
  const auto m = synthetic(1.0, [&](double a, double b) {
    return std::min(disc(a, b, -30.0), disc(a, b, 30.0));
  });
  const auto s = deg(0, -80), t = deg(0, 80);
  const double d = deg_to_rad(160);
  const double open = bug2_bound_rad(m, s, t, kF);
  EXPECT_NEAR(open, d, 1e-12);
  EXPECT_DOUBLE_EQ(bug2_bound_over_rad(m, s, t, kF, kF, 1e-3), open);
  EXPECT_DOUBLE_EQ(bug2_bound_over_rad(m, s, t, kF, kF - 0.01, 1e-3), open);
  // 12 mm wider: the grown discs (radius 32 deg, centres 60 deg apart) overlap.
  const Bug2Bound merged = bug2_bound(m, s, t, kF + 0.012);
  ASSERT_TRUE(merged.mline_blocked);
  const double over = bug2_bound_over_rad(m, s, t, kF, kF + 0.012, 3e-3);
  EXPECT_GE(over, merged.bound_rad);
  // The union's boundary: two arcs of radius 32 deg, each 2 pi - 2 acos(30/32) long;
  // crossed twice, so the bound adds it once (grid perimeter within 2 %).
  const double arc = deg_to_rad(32.0) * (2 * M_PI - 2 * std::acos(30.0 / 32.0));
  EXPECT_NEAR(merged.bound_rad - d, 2 * arc, 0.02 * 2 * arc);
  // The largest over the steps, never below any one of them.
  for (int k = 0; k <= 4; ++k) EXPECT_GE(over, bug2_bound_rad(m, s, t, kF + k * 3e-3));
}

TEST(Oracle, BandSeparatesDiscDoesNot) {
  // Clearance 1 cm per degree of signed distance from the shape (collision inside it).
  OracleInput in;
  in.following_distance_m = kF;
  in.margin_m = 0.005;  // half a degree of this slope
  in.limit_margin_deg = 2;
  auto steep = [](std::function<double(double, double)> sd) {
    return map_of(1.0, [sd](double a, double b) { return 0.01 * sd(a, b); });
  };
  const auto band = steep([](double a, double) { return std::abs(a - 10) - 10; });
  EXPECT_EQ(label_world(band, solid(band, in), deg(-50, 0), deg(60, 0), in).label,
            Label::kUnreachable);
  EXPECT_EQ(label_world(band, solid(band, in), deg(-50, 0), deg(-20, 100), in).label,
            Label::kReached);
  const auto disc = steep([](double a, double b) { return std::hypot(a - 10, b) - 30; });
  EXPECT_EQ(label_world(disc, solid(disc, in), deg(-60, 0), deg(80, 0), in).label, Label::kReached);
  // A band of clearance between -margin and f + margin: neither label is certain.
  const auto thin =
      map_of(1.0, [](double a, double) { return std::abs(a - 10) < 10 ? kF - 0.002 : 1.0; });
  EXPECT_EQ(label_world(thin, solid(thin, in), deg(-50, 0), deg(60, 0), in).label,
            Label::kAmbiguous);
  // The same band a hair deeper than -margin separates; a hair above f + margin joins.
  const auto deep =
      map_of(1.0, [](double a, double) { return std::abs(a - 10) < 10 ? -0.0051 : 1.0; });
  EXPECT_EQ(label_world(deep, solid(deep, in), deg(-50, 0), deg(60, 0), in).label,
            Label::kUnreachable);
  const auto open =
      map_of(1.0, [](double a, double) { return std::abs(a - 10) < 10 ? kF + 0.0051 : 1.0; });
  EXPECT_EQ(label_world(open, solid(open, in), deg(-50, 0), deg(60, 0), in).label, Label::kReached);
  // A target within the limit margin is not certain to be reached.
  EXPECT_EQ(label_world(disc, solid(disc, in), deg(-60, 0), deg(109, 0), in).label,
            Label::kAmbiguous);
  // S in collision: ambiguous, never unreachable.
  EXPECT_EQ(label_world(disc, solid(disc, in), deg(10, 0), deg(80, 0), in).label,
            Label::kAmbiguous);
}

TEST(GridComponents, CountsAgainstAHandDrawnGrid) {
  // row 0: 0 1 0 0 1
  // row 1: 0 1 0 1 0
  // row 2: 0 0 0 0 1
  const std::vector<std::uint8_t> g = {0, 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 0, 0, 0, 1};
  const GridComponents c8 = grid_components(g, 5, 3, true);
  const GridComponents c4 = grid_components(g, 5, 3, false);
  EXPECT_EQ(c8.count(), 2);  // column 1; the zigzag (4,0)-(3,1)-(4,2)
  EXPECT_EQ(c4.count(), 4);
  EXPECT_EQ(c8.at(4, 0), c8.at(4, 2));
  EXPECT_NE(c4.at(4, 0), c4.at(3, 1));
  EXPECT_EQ(c8.size[static_cast<std::size_t>(c8.at(1, 0))], 2u);
}

}  // namespace
}  // namespace skinsim::worlds
