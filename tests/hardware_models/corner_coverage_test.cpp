// The corner bench against what it must reduce to: a flat wall is held at the following
// distance (the calibration target's reading, on any pair), a corner on a pair's axis is
// held farther than the same corner between two pairs, sharper corners come closer, and a
// denser row protects sharper corners.
#include <gtest/gtest.h>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/corner_coverage.h"

namespace hw = skinsim::hardware_models;
using skinsim::units::in_to_m;

namespace {
const hw::HardwareParams& params() {
  static const hw::HardwareParams p{};
  return p;
}
const hw::Optics& optics() {
  static const hw::Optics o(params().optics, params().layout);
  return o;
}
hw::CornerBench bench(double spacing_m) {
  hw::CornerBench b;
  b.spacing_m = spacing_m;
  b.required_clearance_m = 0.25 * in_to_m(params().optics.nominal_distance_in);
  b.lateral_samples = 4;
  b.tilt_samples = 5;
  return b;
}
constexpr double kForearmSpacing_m = 0.0363;
}  // namespace

// A 179 deg corner is a wall across every beam: each pair reads it as the calibration
// square (larger than the spot at 2.5 in), so it is held at the following distance,
// wherever the apex sits and (within the bisection's resolution) whatever the tilt.
TEST(CornerBench, FlatWallIsHeldAtTheFollowingDistance) {
  const double f = in_to_m(params().optics.nominal_distance_in);
  const hw::CornerBench b = bench(kForearmSpacing_m);
  for (double u : {0.0, 0.25 * b.spacing_m, 0.5 * b.spacing_m})
    EXPECT_NEAR(hw::corner_held_height_m(optics(), params(), b, 179.5, u, 0), f, 1.0e-3) << u;
}

// On a pair's axis the corner's sides are lit nearer the apex than between two beams.
TEST(CornerBench, CornerOnAPairsAxisIsHeldFartherThanBetweenPairs) {
  const hw::CornerBench b = bench(kForearmSpacing_m);
  for (double apex : {60.0, 90.0, 120.0}) {
    const double on_axis = hw::corner_held_height_m(optics(), params(), b, apex, 0, 0);
    const double between =
        hw::corner_held_height_m(optics(), params(), b, apex, 0.5 * b.spacing_m, 0);
    EXPECT_GT(on_axis, between + 2e-3) << apex;
  }
}

// Sharper corners come closer (the worst case over offsets and tilts), down to the skin.
TEST(CornerBench, SharperCornersComeCloser) {
  const hw::CornerBench b = bench(kForearmSpacing_m);
  double prev = 1e9;
  for (double apex : {150.0, 120.0, 90.0, 70.0, 50.0}) {
    const double h = hw::corner_worst_case(optics(), params(), b, apex).held_height_m;
    EXPECT_LT(h, prev) << apex;
    prev = h;
  }
  // A box's corner is protected by the forearm's faces, a 30 deg sliver is not.
  EXPECT_TRUE(hw::corner_worst_case(optics(), params(), b, 90).protected_corner);
  EXPECT_FALSE(hw::corner_worst_case(optics(), params(), b, 30).protected_corner);
}

// The limit is a property of the spacing: the upper arm's 27 mm row protects sharper
// corners than the forearm's 36 mm, a row at half the spacing sharper still, and the
// limit found is a boundary (protected at it, not 2 deg below).
TEST(CornerBench, DenserRowsProtectSharperCorners) {
  const double fore =
      hw::sharpest_protected_corner_deg(optics(), params(), bench(kForearmSpacing_m));
  const double upper = hw::sharpest_protected_corner_deg(optics(), params(), bench(0.027));
  const double dense = hw::sharpest_protected_corner_deg(optics(), params(), bench(0.018));
  EXPECT_LT(upper, fore);
  EXPECT_LT(dense, upper);
  EXPECT_GT(fore, 30.0);
  EXPECT_LT(fore, 90.0);
  const hw::CornerBench b = bench(kForearmSpacing_m);
  EXPECT_TRUE(hw::corner_worst_case(optics(), params(), b, fore).protected_corner);
  EXPECT_FALSE(hw::corner_worst_case(optics(), params(), b, fore - 2).protected_corner);
}

// The quick protection check (early stops, scans only down to the floor) gives the full
// worst case's answer, across corner angles and required clearances on both sides of the
// limits, including clearances inside the response's fold (below 19 mm).
TEST(CornerBench, QuickCheckAgreesWithTheFullWorstCase) {
  hw::CornerBench b = bench(kForearmSpacing_m);
  b.lateral_samples = 3;
  b.tilt_samples = 3;
  int protected_count = 0, total = 0;
  for (double clearance_mm : {5.0, 12.0, 15.875, 21.0, 30.0}) {
    b.required_clearance_m = clearance_mm * 1e-3;
    for (double apex : {35.0, 55.0, 62.0, 75.0, 110.0, 170.0}) {
      const bool full = hw::corner_worst_case(optics(), params(), b, apex).protected_corner;
      EXPECT_EQ(hw::corner_is_protected(optics(), params(), b, apex), full)
          << apex << " deg at " << clearance_mm << " mm";
      protected_count += full;
      ++total;
    }
  }
  EXPECT_GT(protected_count, 0);  // both answers occur, so the comparison means something
  EXPECT_LT(protected_count, total);
}

// The worst case skips the wedges the quick test holds at least as high as the least so
// far; brute force over every offset and tilt gives the same height and place.
TEST(CornerBench, WorstCaseIsTheBruteForceMinimum) {
  hw::CornerBench b = bench(kForearmSpacing_m);
  b.lateral_samples = 3;
  b.tilt_samples = 4;
  for (double apex : {45.0, 70.0, 120.0}) {
    double least = INFINITY, at_u = 0, at_t = 0;
    for (int i = 0; i < b.lateral_samples; ++i)
      for (int j = 0; j < b.tilt_samples; ++j) {
        const double u = 0.5 * b.spacing_m * i / (b.lateral_samples - 1);
        const double t = -b.max_tilt_deg + 2 * b.max_tilt_deg * j / (b.tilt_samples - 1);
        const double h = hw::corner_held_height_m(optics(), params(), b, apex, u, t);
        if (h < least) {
          least = h;
          at_u = u;
          at_t = t;
        }
      }
    const hw::CornerResult r = hw::corner_worst_case(optics(), params(), b, apex);
    EXPECT_EQ(r.held_height_m, least) << apex;
    EXPECT_EQ(r.lateral_m, at_u) << apex;
    EXPECT_EQ(r.tilt_deg, at_t) << apex;
  }
}

TEST(CornerBench, RejectsImpossibleCorners) {
  const hw::CornerBench b = bench(kForearmSpacing_m);
  EXPECT_THROW(hw::corner_held_height_m(optics(), params(), b, 0, 0, 0), skinsim::InputError);
  EXPECT_THROW(hw::corner_held_height_m(optics(), params(), b, 180, 0, 0), skinsim::InputError);
}
