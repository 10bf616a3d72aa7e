// Obstacles of the world (SYSTEM.md sections 2 and 4). Coordinates: x horizontal, y up,
// the arm in the plane z = 0, shoulder at the origin. Obstacles are prisms through the
// arm's plane (extent along z given by depth_m) so the planar problem stays planar.
#pragma once

#include <string>
#include <vector>

#include "skinsim/core/names.h"

namespace skinsim::models {

// An obstacle's outline in the arm's plane.
enum class ObstacleShape { kBox, kCylinder, kPolygon };
inline constexpr NameTable<ObstacleShape, 3> kObstacleShapeNames{
    {{"box", ObstacleShape::kBox},
     {"cylinder", ObstacleShape::kCylinder},
     {"polygon", ObstacleShape::kPolygon}}};

// The world is the square |x|, |y| <= kWorldHalfSize_m around the shoulder: obstacle
// centres, polygon points and sizes are bounded by it (scenario keys), so the geometry's
// bisections and bounding boxes stay at magnitudes where doubles resolve a millimetre.
inline constexpr double kWorldHalfSize_m = 100.0;

struct ObstacleParams {
  std::string name;
  ObstacleShape shape = ObstacleShape::kBox;
  double x_m = 0.0, y_m = 0.0;  // centre (box, cylinder) or offset of the polygon's points
  double angle_deg = 0.0;       // rotation about z
  double size_x_m = 0.1, size_y_m = 0.1;  // box
  double radius_m = 0.05;                 // cylinder (axis along z)
  // Polygon: flattened x,y pairs (m). Non-convex outlines are split into convex parts.
  std::vector<double> points_m;
  double depth_m = 0.5;   // extent along z, centred on the arm's plane
  double albedo = 0.8;    // Lambertian reflectance (white paper 0.8, black 0.05)
  bool specular = false;  // mirror-like: returns light only at normal incidence
};

struct WorldParams {
  std::vector<ObstacleParams> obstacles;
  // The arm links' surface as rays see it (light from one module reaching another).
  double arm_albedo = 0.5;
  bool arm_specular = false;
};

}  // namespace skinsim::models
