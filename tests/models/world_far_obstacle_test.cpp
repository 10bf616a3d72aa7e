// The clearance for any finite input ends: an obstacle far beyond the world's bounds (which
// the scenario keys refuse, but World takes any WorldParams) gets a finite positive
// distance instead of a bisection that never narrows below the doubles' spacing; a pose
// with a non-finite angle is an error, not a null dereference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "skinsim/models/arm_params.h"
#include "skinsim/models/world.h"

namespace skinsim::models {
namespace {

World world_with_box_at(double x_m) {
  WorldParams wp;
  ObstacleParams box;
  box.name = "far";
  box.shape = models::ObstacleShape::kBox;
  box.x_m = x_m;
  wp.obstacles.push_back(box);
  return World(wp, ArmGeometryParams{});
}

TEST(WorldFarObstacle, ClearanceEndsFarBeyondTheWorld) {
  for (const double x : {1e6, 1e15, 1e100, 1e300}) {
    const World w = world_with_box_at(x);
    const Clearance c = w.clearance({0.1, -0.2});
    EXPECT_TRUE(std::isfinite(c.clearance_m)) << x;
    // Within a part in 1e9 of the box's near face (the shoulder is at the origin).
    EXPECT_GT(c.clearance_m, 0.5 * x) << x;
    EXPECT_FALSE(w.in_collision({0.1, -0.2}));
  }
}

TEST(WorldFarObstacle, NonFiniteAnglesAreAnError) {
  const World w = world_with_box_at(-1.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(w.clearance({nan, 0.0}), std::runtime_error);
  EXPECT_THROW(w.clearance({0.0, inf}), std::runtime_error);
  EXPECT_THROW(w.in_collision({nan, nan}), std::runtime_error);
  EXPECT_GT(w.clearance({0.0, 0.0}).clearance_m, 0.0);  // still usable after
}

}  // namespace
}  // namespace skinsim::models
