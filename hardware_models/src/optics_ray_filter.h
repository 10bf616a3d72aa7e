// Which rays of a bundle may meet a padded box (the optics' culling boxes), four rays at a
// time: the slab test of each ray against each box in the box's frame. Internal to
// hardware_models (optics.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace skinsim::hardware_models::detail {

// A culling box with the bundle's origin already in its frame: points x with
// |axes row k . (x - centre)| <= half[k]; origin_local = axes (origin - centre).
struct FilterBox {
  double axes[9];  // row-major
  double half[3];
  double origin_local[3];
};

// mask[i] = 1 when the segment origin + t (dx[i], dy[i], dz[i]), t in [0, length_m], may
// meet one of the boxes (slab test; 0 = certainly meets none). n must be a multiple of 4.
void rays_meeting_boxes(const FilterBox* boxes, std::size_t n_boxes, const double* dx,
                        const double* dy, const double* dz, std::size_t n, double length_m,
                        std::uint8_t* mask);

// The bundle turned into the beam's frame, four rays at a time: dx[i] = (bx[i] e1[0] +
// by[i] e2[0]) + bz[i] a[0], likewise dy (index 1) and dz (index 2): the scalar loop's
// operations in its order. n must be a multiple of 4.
void rotate_bundle(const double* bx, const double* by, const double* bz, std::size_t n,
                   const double e1[3], const double e2[3], const double a[3], double* dx,
                   double* dy, double* dz);

// Max over the 8 corners c of the box [lo, hi] of (n0 c0 + n1 c1) + n2 c2, computed as
// (m0 + m1) + m2 with mk = max(nk lo[k], nk hi[k]): rounded addition is monotone in each
// term and the corners take every combination, so this is the corner loop's maximum.
inline double box_support(const double lo[3], const double hi[3], const double n[3]) {
  const double m0 = std::max(n[0] * lo[0], n[0] * hi[0]);
  const double m1 = std::max(n[1] * lo[1], n[1] * hi[1]);
  const double m2 = std::max(n[2] * lo[2], n[2] * hi[2]);
  return m0 + m1 + m2;
}

}  // namespace skinsim::hardware_models::detail
