// World check: obstacle corners sharper than the skin protects (hardware_models/
// corner_coverage.h). Between two beams the uncovered wedge widens towards the skin; a
// corner pointed into it is first read at the following-distance level closer than the
// run verdict's required clearance (expect.min_clearance_fraction of the following
// distance, or expect.min_clearance_m if larger), or not before it touches. A fact about
// the world and the layout together, so it is not among the parameter checks that
// `skinsim timing` reports; `skinsim check` runs it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "skinsim/checks/consistency.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/corner_coverage.h"
#include "skinsim/hardware_models/skin_layout.h"

namespace skinsim::checks {

std::vector<double> convex_corner_angles_deg(const models::ObstacleParams& ob) {
  if (ob.shape == models::ObstacleShape::kBox) return {90, 90, 90, 90};
  if (ob.shape != models::ObstacleShape::kPolygon) return {};
  const auto& p = ob.points_m;
  const std::size_t n = p.size() / 2;
  double area2 = 0;  // twice the signed area: the outline's orientation
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    area2 += p[2 * i] * p[2 * j + 1] - p[2 * j] * p[2 * i + 1];
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = (i + n - 1) % n, c = (i + 1) % n;
    const double ux = p[2 * a] - p[2 * i], uy = p[2 * a + 1] - p[2 * i + 1];
    const double vx = p[2 * c] - p[2 * i], vy = p[2 * c + 1] - p[2 * i + 1];
    const double turn = (-ux) * vy - (-uy) * vx;  // (b - a) x (c - b)
    if (turn * area2 <= 0) continue;              // reflex or straight: not a corner out
    const double nu = std::hypot(ux, uy), nv = std::hypot(vx, vy);
    if (nu <= 0 || nv <= 0) continue;
    out.push_back(
        units::rad_to_deg(std::acos(std::clamp((ux * vx + uy * vy) / (nu * nv), -1.0, 1.0))));
  }
  return out;
}

double required_clearance_m(const scenario::Scenario& s) {
  const double f_m = units::in_to_m(s.hardware.optics.nominal_distance_in);
  return std::max(s.expect.min_clearance_fraction * f_m, s.expect.min_clearance_m);
}

std::vector<Finding> check_corners(const scenario::Scenario& s) {
  namespace hw = hardware_models;
  const double required_m = required_clearance_m(s);
  const hw::SkinLayout layout(s.hardware.layout, s.arm.geometry);
  const hw::Optics optics(s.hardware.optics, s.hardware.layout, s.sim.seed);
  std::vector<Finding> out;
  std::map<int, double> limit_deg;  // per link, computed when first needed
  for (std::size_t i = 0; i < s.world.obstacles.size(); ++i) {
    const auto& ob = s.world.obstacles[i];
    const std::vector<double> corners = convex_corner_angles_deg(ob);
    if (corners.empty()) continue;
    const double sharpest = *std::min_element(corners.begin(), corners.end());
    for (int link : {1, 2}) {
      hw::CornerBench b;
      b.spacing_m = layout.face_spacing_m(link);
      b.required_clearance_m = required_m;
      if (hw::corner_is_protected(optics, s.hardware, b, sharpest)) continue;
      const hw::CornerResult r = hw::corner_worst_case(optics, s.hardware, b, sharpest);
      if (!limit_deg.count(link))
        limit_deg[link] = hw::sharpest_protected_corner_deg(optics, s.hardware, b);
      const char* face = link == 1 ? "upper arm" : "forearm";
      Finding fd;
      fd.id = "world.sharp-corner";
      fd.component = "world.obstacles[" + std::to_string(i) + "] ('" + ob.name +
                     "') vs hardware.layout (" + (link == 1 ? "upper_arm" : "forearm") + ")";
      fd.values = {{"corner", sharpest, "deg"},
                   {"held_height", 1000.0 * r.held_height_m, "mm"},
                   {"required_clearance", 1000.0 * required_m, "mm"},
                   {"sharpest_protected", limit_deg[link], "deg"},
                   {"spacing", 1000.0 * b.spacing_m, "mm"}};
      char m[480];
      const int n =
          std::snprintf(m, sizeof m,
                        "obstacle '%s' has a %.1f deg corner; pointed at a face of the %s "
                        "(%.1f mm from a pair's site along the row, tilted %.0f deg): ",
                        ob.name.c_str(), sharpest, face, 1000.0 * r.lateral_m, r.tilt_deg);
      if (r.held_height_m > 0)
        std::snprintf(m + n, sizeof m - n,
                      "it is first read at the following distance %.1f mm from the skin, less "
                      "than the required %.1f mm; the %s's rows protect corners of %.1f deg and "
                      "more, so the arm may come closer or touch",
                      1000.0 * r.held_height_m, 1000.0 * required_m, face, limit_deg[link]);
      else
        std::snprintf(m + n, sizeof m - n,
                      "no pair reads it at the following distance before it touches; the %s's "
                      "rows protect corners of %.1f deg and more (required clearance %.1f mm), so "
                      "the arm may touch it",
                      face, limit_deg[link], 1000.0 * required_m);
      fd.message = m;
      out.push_back(std::move(fd));
    }
  }
  return out;
}

}  // namespace skinsim::checks
