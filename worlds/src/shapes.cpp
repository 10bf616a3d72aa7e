// Obstacle outlines (see shapes.h). Sizes: boxes 3-35 cm a side, polygons 4-20 cm in
// radius or 12-40 cm across, cylinders 1.5-15 cm in radius; every number rounded to the
// file's grain (0.1 mm, 0.01 deg) as it is drawn.
#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "skinsim/core/units.h"
#include "skinsim/worlds/obstacle_sampler.h"

namespace skinsim::worlds::detail {
namespace {

constexpr double kPerMetre = 10000.0, kPerDegree = 100.0;

double metres(double x) { return round_decimal(x, kPerMetre); }

// Flattened, rounded points and the circumscribed radius of the outline.
void set_points(Shape& s, const std::vector<std::pair<double, double>>& pts) {
  s.params.shape = models::ObstacleShape::kPolygon;
  s.params.points_m.clear();
  s.extent_m = 0;
  for (const auto& [x, y] : pts) {
    s.params.points_m.push_back(metres(x));
    s.params.points_m.push_back(metres(y));
    s.extent_m = std::max(s.extent_m, std::hypot(x, y));
  }
}

// n points on an ellipse at increasing angles (each in its own sector): convex.
void convex_polygon(Rng& rng, Shape& s) {
  const int n = 3 + static_cast<int>(rng.below(5));
  const double r = log_uniform(rng, 0.04, 0.2), aspect = rng.uniform(0.4, 1.0);
  const double sector = 2 * units::kPi / n;
  std::vector<std::pair<double, double>> pts;
  for (int k = 0; k < n; ++k) {
    const double a = (k + rng.uniform(0.15, 0.85)) * sector;
    pts.emplace_back(r * std::cos(a), aspect * r * std::sin(a));
  }
  set_points(s, pts);
  s.kind = "convex-polygon";
}

// A star: alternating inner and outer radii at increasing angles (simple, reflex inner
// vertices).
void star_polygon(Rng& rng, Shape& s) {
  const int n = 2 * (3 + static_cast<int>(rng.below(4)));  // 6..12 vertices
  const double r = log_uniform(rng, 0.05, 0.2);
  const double sector = 2 * units::kPi / n;
  std::vector<std::pair<double, double>> pts;
  for (int k = 0; k < n; ++k) {
    const double a = (k + rng.uniform(0.25, 0.75)) * sector;
    const double rk = r * (k % 2 ? rng.uniform(0.3, 0.65) : rng.uniform(0.85, 1.0));
    pts.emplace_back(rk * std::cos(a), rk * std::sin(a));
  }
  set_points(s, pts);
  s.kind = "star-polygon";
}

// A U (cup) or an L of bar thickness t, centred on its bounding box.
void bar_polygon(Rng& rng, Shape& s, bool cup) {
  const double w = rng.uniform(0.12, 0.4), h = rng.uniform(0.12, 0.4);
  const double t = rng.uniform(0.03, std::min(w, h) / 3);
  std::vector<std::pair<double, double>> pts;
  if (cup)
    pts = {{0, 0}, {w, 0}, {w, h}, {w - t, h}, {w - t, t}, {t, t}, {t, h}, {0, h}};
  else
    pts = {{0, 0}, {w, 0}, {w, t}, {t, t}, {t, h}, {0, h}};
  for (auto& [x, y] : pts) x -= w / 2, y -= h / 2;
  set_points(s, pts);
  s.kind = cup ? "u-polygon" : "l-polygon";
}

}  // namespace

double log_uniform(Rng& rng, double lo, double hi) {
  return lo * std::exp(rng.uniform() * std::log(hi / lo));
}

// Kind first, then its sizes, then the rotation: a fixed number of draws per kind.
Shape draw_shape(Rng& rng) {
  Shape s;
  s.params.depth_m = 0.5;
  const int kind = static_cast<int>(rng.below(5));
  switch (kind) {
    case 0:
    case 1: {
      s.params.shape = models::ObstacleShape::kBox;
      s.params.size_x_m = metres(log_uniform(rng, 0.03, 0.35));
      s.params.size_y_m = metres(log_uniform(rng, 0.03, 0.35));
      s.extent_m = 0.5 * std::hypot(s.params.size_x_m, s.params.size_y_m);
      s.kind = kind == 0 ? "box" : "rotated-box";
      break;
    }
    case 2:
      convex_polygon(rng, s);
      break;
    case 3: {
      const int which = static_cast<int>(rng.below(3));
      if (which == 0)
        star_polygon(rng, s);
      else
        bar_polygon(rng, s, which == 1);
      break;
    }
    default: {
      s.params.shape = models::ObstacleShape::kCylinder;
      s.params.radius_m = metres(log_uniform(rng, 0.015, 0.15));
      s.extent_m = s.params.radius_m;
      s.kind = "cylinder";
      break;
    }
  }
  // Boxes of kind "box" stay axis-aligned; everything else turns (cylinders need not).
  if (s.kind != "box" && s.kind != "cylinder")
    s.params.angle_deg = round_decimal(rng.uniform(0.0, 360.0), kPerDegree);
  return s;
}

}  // namespace skinsim::worlds::detail
