// The optics' ray filter on four rays at a time (see optics_ray_filter.h). GCC vector
// extensions; an AVX2 clone where the CPU has it. A filter only: a ray it passes is cast,
// and the cast decides; every ray that can meet a box passes (the boxes are padded).
#include "optics_ray_filter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SKINSIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SKINSIM_CLONES
#endif

namespace skinsim::hardware_models::detail {
namespace {

using v4d = double __attribute__((vector_size(32)));
using v4m = decltype(v4d{} < v4d{});
constexpr std::size_t kLanes = 4;

// Loads four values, by reference (vector arguments would change the ABI by ISA).
void load(v4d& v, const double* p) { std::memcpy(&v, p, sizeof v); }
// Stores four values.
void store(double* p, const v4d& v) { std::memcpy(p, &v, sizeof v); }

}  // namespace

SKINSIM_CLONES void rays_meeting_boxes(const FilterBox* boxes, std::size_t n_boxes,
                                       const double* dx, const double* dy, const double* dz,
                                       std::size_t n, double length_m, std::uint8_t* mask) {
  const double inf = std::numeric_limits<double>::infinity();
  // Chunks of groups, each box's constants set up once per chunk.
  constexpr std::size_t kChunk = 16;
  for (std::size_t c = 0; c < n; c += kChunk * kLanes) {
    const std::size_t groups = std::min(kChunk, (n - c) / kLanes);
    v4m any[kChunk];
    for (std::size_t q = 0; q < groups; ++q) any[q] = v4m{};
    for (std::size_t b = 0; b < n_boxes; ++b) {
      const FilterBox& box = boxes[b];
      for (std::size_t q = 0; q < groups; ++q) {
        const std::size_t g = c + q * kLanes;
        v4d x, y, z;
        load(x, dx + g);
        load(y, dy + g);
        load(z, dz + g);
        v4d t0 = v4d{}, t1 = v4d{} + length_m;
        v4m out = v4m{};
        for (int k = 0; k < 3; ++k) {
          const double* r = box.axes + 3 * k;
          const v4d d = r[0] * x + r[1] * y + r[2] * z;
          const double o = box.origin_local[k], h = box.half[k];
          const v4m flat = d == 0.0;
          if (std::abs(o) > h) out |= flat;  // parallel to the slab and outside it
          const v4d inv = 1.0 / d;
          const v4d ta = (-h - o) * inv, tb = (h - o) * inv;
          const v4d lo = flat ? v4d{} - inf : (ta < tb ? ta : tb);
          const v4d hi = flat ? v4d{} + inf : (ta < tb ? tb : ta);
          t0 = lo > t0 ? lo : t0;
          t1 = hi < t1 ? hi : t1;
        }
        any[q] |= ~out & (t0 <= t1);
      }
    }
    for (std::size_t q = 0; q < groups; ++q)
      for (std::size_t i = 0; i < kLanes; ++i) mask[c + q * kLanes + i] = any[q][i] != 0 ? 1 : 0;
  }
}

SKINSIM_CLONES void rotate_bundle(const double* bx, const double* by, const double* bz,
                                  std::size_t n, const double e1[3], const double e2[3],
                                  const double a[3], double* dx, double* dy, double* dz) {
  for (std::size_t g = 0; g < n; g += kLanes) {
    v4d x, y, z;
    load(x, bx + g);
    load(y, by + g);
    load(z, bz + g);
    store(dx + g, x * e1[0] + y * e2[0] + z * a[0]);
    store(dy + g, x * e1[1] + y * e2[1] + z * a[1]);
    store(dz + g, x * e1[2] + y * e2[2] + z * a[2]);
  }
}

}  // namespace skinsim::hardware_models::detail
