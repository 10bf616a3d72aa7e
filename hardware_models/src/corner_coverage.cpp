// The corner bench (see corner_coverage.h).
#include "skinsim/hardware_models/corner_coverage.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/models/world.h"

namespace skinsim::hardware_models {
namespace {

// The bench sits far above the shoulder, out of the arm's reach (as the Fig. 5 bench).
constexpr double kBenchHeight_m = 3.0;
// Pairs of the row: the two around the apex and one more on each side.
constexpr int kRowPairs = 4;
// Length of the wedge's sides: beyond every beam that can reach it.
constexpr double kSide_m = 0.4;

// Coupling of the calibration target at the following distance: the planner's reference.
double following_coupling(const Optics& optics, const HardwareParams& hw) {
  const OpticsParams& o = hw.optics;
  BenchTarget t;
  t.distance_m = units::in_to_m(o.nominal_distance_in);
  t.size_m = units::in_to_m(o.calibration_size_in);
  t.albedo = o.calibration_albedo;
  return bench_coupling(optics, hw.layout, t).total();
}

// The strongest coupling of the row with the wedge's apex at height h.
double row_coupling(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                    double apex_deg, double lateral_m, double tilt_deg, double h_m) {
  const double half = 0.5 * units::deg_to_rad(apex_deg);
  const double tilt = units::deg_to_rad(tilt_deg);
  const double ax = std::cos(tilt), ay = std::sin(tilt);  // wedge axis, away from the row
  const double apex_y = kBenchHeight_m + lateral_m;
  models::ObstacleParams ob;
  ob.name = "corner";
  ob.shape = models::ObstacleShape::kPolygon;
  ob.x_m = h_m;
  ob.y_m = apex_y;
  ob.albedo = hw.optics.calibration_albedo;
  ob.depth_m = 0.5;
  const double c1 = std::cos(half), s1 = std::sin(half);
  // Apex, then the side at -half, then the side at +half from the axis (counter-clockwise).
  ob.points_m = {0.0,
                 0.0,
                 kSide_m * (ax * c1 + ay * s1),
                 kSide_m * (ay * c1 - ax * s1),
                 kSide_m * (ax * c1 - ay * s1),
                 kSide_m * (ay * c1 + ax * s1)};
  models::WorldParams wp;
  wp.obstacles.push_back(ob);
  const models::World world(wp, models::ArmGeometryParams{});
  const OpticsScene scene(world);
  OpticsWorkspace ws;
  const double g = 0.5 * hw.layout.led_detector_gap_m;
  double best = 0;
  for (int k = -kRowPairs / 2 + 1; k <= kRowPairs / 2; ++k) {  // sites at -s, 0, s, 2 s
    const double y = kBenchHeight_m + k * b.spacing_m;
    const OrientedPoint led{{0.0, y - g, 0.0}, Eigen::Vector3d::UnitX()};
    const OrientedPoint det{{0.0, y + g, 0.0}, Eigen::Vector3d::UnitX()};
    best = std::max(
        best, optics.coupling(world, scene, ws, led, det, models::kRayObstacles, false).total());
  }
  return best;
}

}  // namespace

double corner_held_height_m(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                            double apex_deg, double lateral_m, double tilt_deg) {
  if (!(apex_deg > 0 && apex_deg < 180) || !(b.spacing_m > 0))
    throw InputError("corner bench needs a corner angle in (0, 180) deg and a spacing > 0");
  const double level = following_coupling(optics, hw);
  const double f = units::in_to_m(hw.optics.nominal_distance_in);
  auto reads = [&](double h) {
    return row_coupling(optics, hw, b, apex_deg, lateral_m, tilt_deg, h) >= level;
  };
  // Scan down from 3 f in steps of f / 16 for the first height that reads, then bisect.
  const double step = f / 16;
  double hi = 3 * f;
  if (reads(hi)) return hi;
  for (double h = hi - step; h > 0.25e-3; h -= step) {
    if (reads(h)) {
      double lo = h;  // reads at lo, not at hi
      for (int i = 0; i < 12; ++i) {
        const double mid = 0.5 * (lo + hi);
        (reads(mid) ? lo : hi) = mid;
      }
      return lo;
    }
    hi = h;
  }
  return 0.0;
}

CornerResult corner_worst_case(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                               double apex_deg) {
  CornerResult r;
  r.held_height_m = INFINITY;
  for (int i = 0; i < b.lateral_samples; ++i) {
    const double u = b.lateral_samples > 1 ? 0.5 * b.spacing_m * i / (b.lateral_samples - 1) : 0;
    for (int j = 0; j < b.tilt_samples; ++j) {
      const double t =
          b.tilt_samples > 1 ? -b.max_tilt_deg + 2 * b.max_tilt_deg * j / (b.tilt_samples - 1) : 0;
      const double h = corner_held_height_m(optics, hw, b, apex_deg, u, t);
      if (h < r.held_height_m) {
        r.held_height_m = h;
        r.lateral_m = u;
        r.tilt_deg = t;
      }
    }
  }
  r.protected_corner = r.held_height_m >= b.required_clearance_m;
  return r;
}

double sharpest_protected_corner_deg(const Optics& optics, const HardwareParams& hw,
                                     const CornerBench& b, double min_deg) {
  if (!corner_worst_case(optics, hw, b, 179).protected_corner) return 180;
  if (corner_worst_case(optics, hw, b, min_deg).protected_corner) return min_deg;
  double lo = min_deg, hi = 179;  // not protected at lo, protected at hi
  while (hi - lo > 0.5) {
    const double mid = 0.5 * (lo + hi);
    (corner_worst_case(optics, hw, b, mid).protected_corner ? hi : lo) = mid;
  }
  return hi;
}

std::vector<LinkCornerLimit> link_corner_limits(const Optics& optics, const HardwareParams& hw,
                                                const SkinLayout& layout,
                                                double required_clearance_m) {
  std::vector<LinkCornerLimit> out;
  for (int link : {1, 2}) {
    CornerBench b;
    b.spacing_m = layout.face_spacing_m(link);
    b.required_clearance_m = required_clearance_m;
    out.push_back({link, link == 1 ? "upper_arm" : "forearm", b.spacing_m,
                   sharpest_protected_corner_deg(optics, hw, b)});
  }
  return out;
}

}  // namespace skinsim::hardware_models
