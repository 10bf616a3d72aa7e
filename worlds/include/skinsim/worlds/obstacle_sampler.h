// Random obstacles for the world generator (docs/worlds.md: shapes, sizes, placements).
// Every draw comes from the caller's stream, in a fixed order, so a world is a function of
// its stream alone. Coordinates are rounded to 0.1 mm and angles to 0.01 deg, so a world
// written to a scenario file and read back is the same world bit for bit.
#pragma once

#include <string>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/models/arm_params.h"
#include "skinsim/models/world_params.h"

namespace skinsim::worlds {

struct SampledObstacle {
  models::ObstacleParams params;
  std::string shape;      // see GeneratedWorld::shapes
  std::string placement;  // see GeneratedWorld::placements
  double extent_m = 0;    // radius of a circle about (x_m, y_m) holding the obstacle
};

// Draws `count` obstacles for `arm` (names "o0", "o1", ...; depth 0.5 m; `albedo`: the
// optics' calibration albedo, at which the following distance is the nominal one).
std::vector<SampledObstacle> sample_obstacles(Rng& rng, int count,
                                              const models::ArmGeometryParams& arm, double albedo);

// x rounded to the nearest multiple of 1 / per_unit, as the double nearest to that decimal
// (per_unit = 10000 for metres, 100 for degrees), so its shortest text is that decimal.
double round_decimal(double x, double per_unit);

}  // namespace skinsim::worlds
