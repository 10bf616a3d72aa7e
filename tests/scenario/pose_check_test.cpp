// Start and target poses are checked against the joint limits and the world: a pose
// outside the limits or touching an obstacle is a scenario error at its key, with the
// file's line and column. Random cases compare the loader's verdict with the world model
// the run's watchdog uses (models::World::in_collision) and with the limits.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "skinsim/core/rng.h"
#include "skinsim/core/units.h"
#include "skinsim/models/world.h"
#include "test_util.h"

namespace skinsim::scenario {
namespace {
using test::diagnostics_of;

const char* kBox =
    "world:\n  obstacles:\n    - {name: b, shape: box, x_m: 0.5, y_m: 0.58, size_x_m: 0.14, "
    "size_y_m: 0.14}\n";

TEST(PoseCheck, TargetTouchingAnObstacleIsAnErrorAtItsKey) {
  EXPECT_EQ(diagnostics_of(std::string(kBox) +
                           "host:\n  targets:\n    - {theta1_deg: 31, theta2_deg: 18}\n"),
            "t.yaml:6:20: error: host.targets[0].theta1_deg: target 0 (31, 18) deg: the arm "
            "touches obstacle 'b' at this pose (set host.allow_target_in_obstacle: true to ask "
            "for it on purpose)");
}

TEST(PoseCheck, TargetInAnObstacleOnPurposeIsAccepted) {
  EXPECT_EQ(diagnostics_of(std::string(kBox) +
                           "host:\n  allow_target_in_obstacle: true\n  targets:\n    - "
                           "{theta1_deg: 31, theta2_deg: 18}\n"),
            "");
}

TEST(PoseCheck, StartTouchingAnObstacleIsAnError) {
  EXPECT_EQ(diagnostics_of(std::string(kBox) +
                           "host:\n  allow_target_in_obstacle: true\n  start_theta1_deg: 31\n"
                           "  start_theta2_deg: 18\n"),
            "t.yaml:6:21: error: host.start_theta1_deg: start pose (31, 18) deg: the arm "
            "touches obstacle 'b' at this pose");
}

TEST(PoseCheck, PosesOutsideTheJointLimitsAreErrors) {
  EXPECT_EQ(diagnostics_of("host:\n  targets:\n    - {theta1_deg: 10, theta2_deg: 140}\n"),
            "t.yaml:3:20: error: host.targets[0].theta1_deg: target 0 (10, 140) deg: outside "
            "the joint limits (theta1 in [-110, 110], theta2 in [-135, 135] deg)");
  EXPECT_EQ(diagnostics_of("{}", {"host.start_theta1_deg=-111"}),
            "--set host.start_theta1_deg=-111: error: host.start_theta1_deg: start pose (-111, 0) "
            "deg: outside the "
            "joint limits (theta1 in [-110, 110], theta2 in [-135, 135] deg)");
  // On a torus the joints are unlimited.
  EXPECT_EQ(diagnostics_of("controller: {planner: {torus: true}}\n", {"host.start_theta1_deg=150"}),
            "");
}

TEST(PoseCheck, NoCascadeFromAnObstacleInError) {
  EXPECT_EQ(diagnostics_of("world:\n  obstacles:\n    - {name: b, x_m: 0.5}\n"),
            "t.yaml:3:7: error: world.obstacles[0].shape: missing required key");
}

TEST(PoseCheck, FarObstaclesAreLeftOutAndCannotHang) {
  EXPECT_EQ(diagnostics_of("world:\n  obstacles:\n    - {shape: box, x_m: 100, y_m: 0}\n"
                           "    - {shape: cylinder, x_m: -100, y_m: 100}\n"),
            "");
  // Beyond the world's bounds (models::kWorldHalfSize_m) the keys themselves refuse.
  EXPECT_EQ(diagnostics_of("world:\n  obstacles:\n    - {shape: box, x_m: 1e300, y_m: 0}\n"
                           "    - {shape: cylinder, x_m: 1e15, y_m: 1e15}\n"),
            "t.yaml:3:25: error: world.obstacles[0].x_m: expected a number in [-100, 100] (m), "
            "got 1e300\n"
            "t.yaml:4:30: error: world.obstacles[1].x_m: expected a number in [-100, 100] (m), "
            "got 1e15\n"
            "t.yaml:4:41: error: world.obstacles[1].y_m: expected a number in [-100, 100] (m), "
            "got 1e15");
}

// Random boxes and cylinders near the arm and random poses: the loader reports a pose
// exactly when the world model finds it in collision or it is outside the limits.
TEST(PoseCheck, AgreesWithTheWorldModelOnRandomCases) {
  Rng rng(7, "pose_check_test");
  int touching = 0, outside = 0, clean = 0;
  for (int k = 0; k < 300; ++k) {
    models::WorldParams wp;
    models::ObstacleParams o;
    o.name = "o";
    o.shape =
        rng.uniform(0, 1) < 0.5 ? models::ObstacleShape::kBox : models::ObstacleShape::kCylinder;
    o.x_m = rng.uniform(-0.9, 0.9);
    o.y_m = rng.uniform(-0.9, 0.9);
    if (std::hypot(o.x_m, o.y_m) < 0.2) continue;  // the base always touches
    o.size_x_m = rng.uniform(0.03, 0.3);
    o.size_y_m = rng.uniform(0.03, 0.3);
    o.radius_m = rng.uniform(0.02, 0.15);
    o.angle_deg = rng.uniform(0, 90);
    wp.obstacles.push_back(o);
    const double t1 = std::round(rng.uniform(-120, 120)), t2 = std::round(rng.uniform(-145, 145));
    const models::ArmGeometryParams arm;
    const models::World world(wp, arm);
    const bool limits = t1 >= arm.theta1_min_deg && t1 <= arm.theta1_max_deg &&
                        t2 >= arm.theta2_min_deg && t2 <= arm.theta2_max_deg;
    const bool hit =
        world.in_collision(models::JointAngles{units::deg_to_rad(t1), units::deg_to_rad(t2)});
    char yaml[512];
    std::snprintf(yaml, sizeof yaml,
                  "world:\n  obstacles:\n    - {name: o, shape: %s, x_m: %.17g, y_m: %.17g, "
                  "size_x_m: %.17g, size_y_m: %.17g, radius_m: %.17g, angle_deg: %.17g}\n"
                  "host:\n  start_theta1_deg: %.17g\n  start_theta2_deg: %.17g\n",
                  name_of(models::kObstacleShapeNames, o.shape).data(), o.x_m, o.y_m, o.size_x_m,
                  o.size_y_m, o.radius_m, o.angle_deg, t1, t2);
    const std::string d = diagnostics_of(yaml);
    if (!limits) {
      ++outside;
      EXPECT_NE(d.find("outside the joint limits"), std::string::npos) << yaml;
    } else if (hit) {
      ++touching;
      EXPECT_NE(d.find("the arm touches obstacle 'o'"), std::string::npos) << yaml;
    } else {
      ++clean;
      EXPECT_EQ(d, "") << yaml;
    }
  }
  // Every branch was exercised.
  EXPECT_GT(touching, 10);
  EXPECT_GT(outside, 10);
  EXPECT_GT(clean, 10);
}

}  // namespace
}  // namespace skinsim::scenario
