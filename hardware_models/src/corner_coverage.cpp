// The corner bench (see corner_coverage.h).
#include "skinsim/hardware_models/corner_coverage.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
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

namespace {

// The bench's heights: a scan down from 3 f in steps of f / 16, then a bisection.
struct HeightGrid {
  double top_m, step_m;
  explicit HeightGrid(const HardwareParams& hw)
      : top_m(3 * units::in_to_m(hw.optics.nominal_distance_in)), step_m(top_m / 48) {}
};

void check_bench(const CornerBench& b, double apex_deg) {
  if (!(apex_deg > 0 && apex_deg < 180) || !(b.spacing_m > 0))
    throw InputError("corner bench needs a corner angle in (0, 180) deg and a spacing > 0");
  throw_if_interrupted();  // a poll point: a link's limit takes thousands of ray casts
}

// The largest height in (lo, hi) that reads, by bisection; reads at lo, not at hi.
template <class Reads>
double bisect_held(Reads&& reads, double lo, double hi) {
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (reads(mid) ? lo : hi) = mid;
  }
  return lo;
}

// Whether the held height of one wedge is at least floor_m, the same answer as
// corner_held_height_m(...) >= floor_m for fewer readings: a grid height at or above the
// floor that reads means yes (the scan from the top stops there or higher); otherwise only
// the grid height just below the floor can hold the wedge above it, through the bisection.
bool held_at_least(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                   double level, double apex_deg, double lateral_m, double tilt_deg,
                   double floor_m) {
  check_bench(b, apex_deg);
  auto reads = [&](double h) {
    return row_coupling(optics, hw, b, apex_deg, lateral_m, tilt_deg, h) >= level;
  };
  const HeightGrid g(hw);
  // Grid heights are top - k step, k = 0, 1, ..., above 0.25 mm, as the scan's.
  int k_floor = -1;  // the largest k whose height is at least floor_m
  for (int k = 0; g.top_m - k * g.step_m > 0.25e-3 && g.top_m - k * g.step_m >= floor_m; ++k)
    k_floor = k;
  for (int k = k_floor; k >= 0; --k)  // upwards: a held wedge usually reads near the floor
    if (reads(g.top_m - k * g.step_m)) return true;
  const int k_below = k_floor + 1;
  const double h = g.top_m - k_below * g.step_m;
  if (!(h > 0.25e-3) || !reads(h)) return false;
  return bisect_held(reads, h, h + g.step_m) >= floor_m;
}

// The bench's wedge (i, j): lateral offset i of lateral_samples across half a spacing, tilt j
// of tilt_samples across +-max_tilt.
struct Wedge {
  double lateral_m, tilt_deg;
};
Wedge wedge(const CornerBench& b, int i, int j) {
  return {b.lateral_samples > 1 ? 0.5 * b.spacing_m * i / (b.lateral_samples - 1) : 0,
          b.tilt_samples > 1 ? -b.max_tilt_deg + 2 * b.max_tilt_deg * j / (b.tilt_samples - 1) : 0};
}

// The held height (corner_held_height_m) against the following-distance reading `level`.
double held_height_m(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                     double level, double apex_deg, double lateral_m, double tilt_deg) {
  check_bench(b, apex_deg);
  auto reads = [&](double h) {
    return row_coupling(optics, hw, b, apex_deg, lateral_m, tilt_deg, h) >= level;
  };
  const HeightGrid g(hw);
  double hi = g.top_m;
  if (reads(hi)) return hi;
  for (int k = 1; g.top_m - k * g.step_m > 0.25e-3; ++k) {
    const double h = g.top_m - k * g.step_m;
    if (reads(h)) return bisect_held(reads, h, hi);
    hi = h;
  }
  return 0.0;
}

// Whether a corner of full angle apex_deg is protected at every offset and tilt of the bench
// (corner_worst_case(...).protected_corner). Stops at the first offset and tilt that fails,
// trying first the one that failed last (*last_failed, an index into the samples).
bool corner_protected(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                      double level, double apex_deg, int* last_failed) {
  const int n = b.lateral_samples * b.tilt_samples;
  for (int m = 0; m < n; ++m) {
    const int idx = (m + *last_failed) % n;
    const Wedge w = wedge(b, idx / b.tilt_samples, idx % b.tilt_samples);
    if (!held_at_least(optics, hw, b, level, apex_deg, w.lateral_m, w.tilt_deg,
                       b.required_clearance_m)) {
      *last_failed = idx;
      return false;
    }
  }
  return true;
}

}  // namespace

double corner_held_height_m(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                            double apex_deg, double lateral_m, double tilt_deg) {
  check_bench(b, apex_deg);
  return held_height_m(optics, hw, b, following_coupling(optics, hw), apex_deg, lateral_m,
                       tilt_deg);
}

CornerResult corner_worst_case(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                               double apex_deg) {
  CornerResult r;
  r.held_height_m = INFINITY;
  const double level = following_coupling(optics, hw);
  // Stops once a wedge is held at 0: nothing is held lower.
  for (int i = 0; i < b.lateral_samples && r.held_height_m != 0; ++i)
    for (int j = 0; j < b.tilt_samples && r.held_height_m != 0; ++j) {
      const Wedge w = wedge(b, i, j);
      // Only a wedge held lower than the least so far changes the result: the quick test
      // first, the full scan for the few that are.
      if (std::isfinite(r.held_height_m) &&
          held_at_least(optics, hw, b, level, apex_deg, w.lateral_m, w.tilt_deg, r.held_height_m))
        continue;
      const double h = held_height_m(optics, hw, b, level, apex_deg, w.lateral_m, w.tilt_deg);
      if (h < r.held_height_m) {
        r.held_height_m = h;
        r.lateral_m = w.lateral_m;
        r.tilt_deg = w.tilt_deg;
      }
    }
  r.protected_corner = r.held_height_m >= b.required_clearance_m;
  return r;
}

bool corner_is_protected(const Optics& optics, const HardwareParams& hw, const CornerBench& b,
                         double apex_deg) {
  int last_failed = 0;
  return corner_protected(optics, hw, b, following_coupling(optics, hw), apex_deg, &last_failed);
}

double sharpest_protected_corner_deg(const Optics& optics, const HardwareParams& hw,
                                     const CornerBench& b, double min_deg) {
  const double level = following_coupling(optics, hw);
  int last_failed = 0;
  if (!corner_protected(optics, hw, b, level, 179, &last_failed)) return 180;
  if (corner_protected(optics, hw, b, level, min_deg, &last_failed)) return min_deg;
  double lo = min_deg, hi = 179;  // not protected at lo, protected at hi
  while (hi - lo > 0.5) {
    const double mid = 0.5 * (lo + hi);
    (corner_protected(optics, hw, b, level, mid, &last_failed) ? hi : lo) = mid;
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
