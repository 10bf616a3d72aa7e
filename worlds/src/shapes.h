// Obstacle outlines drawn about the origin (private to worlds/src): the shape part of the
// obstacle sampler. Placement (x_m, y_m) is the caller's.
#pragma once

#include <string>

#include "skinsim/core/rng.h"
#include "skinsim/models/world_params.h"

namespace skinsim::worlds::detail {

struct Shape {
  models::ObstacleParams params;  // x_m = y_m = 0; angle, sizes or points set
  std::string kind;               // GeneratedWorld::shapes names
  double extent_m = 0;            // circumscribed radius about the origin
};

// One shape of a kind drawn uniformly among box, rotated box, convex polygon, non-convex
// polygon (star, U or L outline) and cylinder.
Shape draw_shape(Rng& rng);

// Uniform in [lo, hi) on a log scale (sizes spanning an order of magnitude).
double log_uniform(Rng& rng, double lo, double hi);

}  // namespace skinsim::worlds::detail
