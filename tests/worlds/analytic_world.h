// The arm-obstacle distance of a world in closed form (no ODE, no World): the obstacles of
// a WorldParams as planar outlines and discs, measured with tests/models/world_analytic.h.
// 0 when the arm touches an obstacle (no penetration depth).
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "../models/world_analytic.h"
#include "skinsim/core/units.h"
#include "skinsim/models/world_params.h"

namespace skinsim::worlds::testing {

namespace an = skinsim::models::analytic;

struct AnalyticWorld {
  std::vector<an::Poly> polys;
  std::vector<std::pair<an::Vec, double>> discs;
  models::ArmGeometryParams arm;

  AnalyticWorld(const models::WorldParams& w, const models::ArmGeometryParams& a) : arm(a) {
    for (const auto& o : w.obstacles) {
      const double ang = units::deg_to_rad(o.angle_deg);
      const an::Vec c(o.x_m, o.y_m);
      if (o.shape == models::ObstacleShape::kBox) {
        polys.push_back(an::box_outline(c, o.size_x_m, o.size_y_m, ang));
      } else if (o.shape == models::ObstacleShape::kCylinder) {
        discs.emplace_back(c, o.radius_m);
      } else {
        an::Poly p;
        for (std::size_t k = 0; k + 1 < o.points_m.size(); k += 2) {
          const double x = o.points_m[k], y = o.points_m[k + 1];
          p.emplace_back(c.x() + std::cos(ang) * x - std::sin(ang) * y,
                         c.y() + std::sin(ang) * x + std::cos(ang) * y);
        }
        polys.push_back(p);
      }
    }
  }

  // Smallest distance between the two link rectangles and the obstacles at (t1, t2) rad.
  double clearance(double t1, double t2) const {
    double best = std::numeric_limits<double>::infinity();
    for (const an::Poly& link : an::link_rectangles(arm, t1, t2)) {
      for (const an::Poly& p : polys) best = std::min(best, an::polygon_polygon(link, p));
      for (const auto& [c, r] : discs) best = std::min(best, an::polygon_disk(link, c, r));
    }
    return best;
  }
};

}  // namespace skinsim::worlds::testing
