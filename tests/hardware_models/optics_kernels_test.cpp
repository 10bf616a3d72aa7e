// The optics' four-lane kernels (optics_ray_filter.h) against scalar references written
// out here: the bundle rotation gives the scalar loop's bits for random bundles and frames
// (including zero and negative components, so signed zeros would show); the box support
// equals the maximum over the eight corners of the corner loop's dot product.
// The ray filter never drops a ray that meets a box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "../../hardware_models/src/optics_ray_filter.h"
#include "skinsim/core/rng.h"

namespace hw = skinsim::hardware_models;

namespace {

// Bitwise equality of two doubles (tells -0 from +0).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(OpticsKernels, RotateBundleMatchesTheScalarLoopBitForBit) {
  skinsim::Rng rng(11, "optics-kernels");
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 4 * static_cast<std::size_t>(1 + trial % 20);
    std::vector<double> bx(n), by(n), bz(n);
    for (std::size_t i = 0; i < n; ++i) {
      bx[i] = rng.uniform() * 2.0 - 1.0;
      by[i] = i % 7 == 0 ? 0.0 : rng.uniform() * 2.0 - 1.0;
      bz[i] = i % 5 == 0 ? -0.0 : rng.uniform();
    }
    double e1[3], e2[3], a[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = rng.uniform() * 2.0 - 1.0;
      e2[k] = trial % 3 == 0 && k == 2 ? 0.0 : rng.uniform() * 2.0 - 1.0;
      a[k] = trial % 4 == 0 && k == 2 ? -0.0 : rng.uniform() * 2.0 - 1.0;
    }
    std::vector<double> dx(n), dy(n), dz(n);
    hw::detail::rotate_bundle(bx.data(), by.data(), bz.data(), n, e1, e2, a, dx.data(), dy.data(),
                              dz.data());
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_TRUE(same_bits(dx[i], bx[i] * e1[0] + by[i] * e2[0] + bz[i] * a[0])) << i;
      EXPECT_TRUE(same_bits(dy[i], bx[i] * e1[1] + by[i] * e2[1] + bz[i] * a[1])) << i;
      EXPECT_TRUE(same_bits(dz[i], bx[i] * e1[2] + by[i] * e2[2] + bz[i] * a[2])) << i;
    }
  }
}

TEST(OpticsKernels, BoxSupportIsTheCornerMaximum) {
  skinsim::Rng rng(12, "optics-kernels");
  int differing_terms = 0;  // cases where the per-axis maxima come from mixed corners
  for (int trial = 0; trial < 20000; ++trial) {
    double lo[3], hi[3], n[3];
    for (int k = 0; k < 3; ++k) {
      // Sizes from 1e-6 to 1 and offsets up to 10: the sums round.
      const double c = rng.uniform(-10.0, 10.0), h = std::pow(10.0, rng.uniform(-6.0, 0.0));
      lo[k] = trial % 11 == 0 ? 0.0 : c - h;
      hi[k] = c + h;
      n[k] = rng.uniform(-1.0, 1.0);
      if (trial % 7 == k) n[k] = 0.0;
      if (trial % 13 == k) n[k] = -0.0;
    }
    double corners = -std::numeric_limits<double>::infinity();
    for (int m = 0; m < 8; ++m) {
      const double c0 = m & 1 ? hi[0] : lo[0], c1 = m & 2 ? hi[1] : lo[1],
                   c2 = m & 4 ? hi[2] : lo[2];
      corners = std::max(corners, n[0] * c0 + n[1] * c1 + n[2] * c2);
    }
    // Equal as values (a zero's sign may differ; every use of the support compares it).
    EXPECT_EQ(hw::detail::box_support(lo, hi, n), corners) << trial;
    differing_terms += (n[0] > 0.0) != (n[1] > 0.0);
  }
  EXPECT_GT(differing_terms, 1000);
}

// The ray filter passes every ray whose segment meets a box (checked by an independent
// slab test in long double on a box slightly shrunk, so rounding cannot decide) and
// rejects rays far from every box; bundle sizes span several chunks and partial ones.
TEST(OpticsKernels, RayFilterPassesEveryRayMeetingABox) {
  skinsim::Rng rng(13, "optics-kernels");
  int met = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 4 * static_cast<std::size_t>(1 + trial % 45);
    const std::size_t n_boxes = 1 + static_cast<std::size_t>(trial % 3);
    std::vector<hw::detail::FilterBox> boxes(n_boxes);
    const double o[3] = {rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1)};
    for (auto& b : boxes) {
      const double ang = rng.uniform(0.0, 6.28), c = std::cos(ang), s = std::sin(ang);
      const double axes[9] = {c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0};
      const double centre[3] = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0),
                                rng.uniform(-0.2, 0.2)};
      for (int k = 0; k < 9; ++k) b.axes[k] = axes[k];
      for (int k = 0; k < 3; ++k) {
        b.half[k] = rng.uniform(0.01, 0.3);
        b.origin_local[k] = 0.0;
        for (int l = 0; l < 3; ++l) b.origin_local[k] += axes[3 * k + l] * (o[l] - centre[l]);
      }
    }
    std::vector<double> dx(n), dy(n), dz(n);
    for (std::size_t i = 0; i < n; ++i) {
      dx[i] = rng.uniform(-1.0, 1.0);
      dy[i] = rng.uniform(-1.0, 1.0);
      dz[i] = i % 6 == 0 ? 0.0 : rng.uniform(-0.3, 0.3);
      if (i % 10 == 0) dx[i] = 0.0;
    }
    const double length = rng.uniform(0.3, 2.0);
    std::vector<std::uint8_t> mask(n, 7);
    hw::detail::rays_meeting_boxes(boxes.data(), boxes.size(), dx.data(), dy.data(), dz.data(), n,
                                   length, mask.data());
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(mask[i] == 0 || mask[i] == 1);
      bool meets = false;
      for (const auto& b : boxes) {
        long double t0 = 0.0L, t1 = length;
        for (int k = 0; k < 3 && t0 <= t1; ++k) {
          const long double d = static_cast<long double>(b.axes[3 * k]) * dx[i] +
                                static_cast<long double>(b.axes[3 * k + 1]) * dy[i] +
                                static_cast<long double>(b.axes[3 * k + 2]) * dz[i];
          const long double h = 0.999L * b.half[k], org = b.origin_local[k];
          if (d == 0.0L) {
            if (org < -h || org > h) {
              t0 = 1.0L;
              t1 = 0.0L;
            }
            continue;
          }
          long double ta = (-h - org) / d, tb = (h - org) / d;
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        meets = meets || t0 <= t1;
      }
      if (meets) {
        EXPECT_EQ(mask[i], 1) << "trial " << trial << " ray " << i;
      }
      met += meets;
      rejected += mask[i] == 0;
    }
  }
  EXPECT_GT(met, 1000);
  EXPECT_GT(rejected, 1000);
}
