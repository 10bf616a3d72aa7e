// The optics' four-lane kernels (optics_ray_filter.h) against scalar references written
// out here: the bundle rotation gives the scalar loop's bits for random bundles and frames
// (including zero and negative components, so signed zeros would show); the box support
// equals the maximum over the eight corners of the corner loop's dot product.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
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
