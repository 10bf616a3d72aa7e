// A (ray, box) intersection that gives ODE 0.16's dCollideRayBox answer bit for bit (see
// world_internal.h): the same operations in the same order, on box data copied once.
#include "world_internal.h"

namespace skinsim::models::detail {

RayBox ray_box_of(dGeomID box) {
  RayBox b;
  const dReal* pos = dGeomGetPosition(box);
  const dReal* r = dGeomGetRotation(box);
  dVector3 side;
  dGeomBoxGetLengths(box, side);
  for (int k = 0; k < 12; ++k) b.r[k] = r[k];
  for (int k = 0; k < 3; ++k) {
    b.pos[k] = pos[k];
    b.half[k] = dReal(0.5) * side[k];
  }
  return b;
}

bool ray_box_contact(const RayBox& b, const dReal* start, const dReal* dir, dReal length,
                     dReal& depth, dReal normal[3]) {
  const dReal* r = b.r;
  const dReal* h = b.half;
  // Start and direction in the box's frame: R^T (start - pos), R^T dir (dMultiply1_331).
  const dReal tmp[3] = {start[0] - b.pos[0], start[1] - b.pos[1], start[2] - b.pos[2]};
  dReal s[3], v[3], sign[3];
  for (int i = 0; i < 3; ++i) {
    s[i] = r[i] * tmp[0] + r[4 + i] * tmp[1] + r[8 + i] * tmp[2];
    v[i] = r[i] * dir[0] + r[4 + i] * dir[1] + r[8 + i] * dir[2];
    // Mirror the line so that v >= 0 componentwise.
    if (v[i] < 0) {
      s[i] = -s[i];
      v[i] = -v[i];
      sign[i] = 1;
    } else {
      sign[i] = -1;
    }
  }
  if ((s[0] < -h[0] && v[0] <= 0) || s[0] > h[0] || (s[1] < -h[1] && v[1] <= 0) || s[1] > h[1] ||
      (s[2] < -h[2] && v[2] <= 0) || s[2] > h[2] || (v[0] == 0 && v[1] == 0 && v[2] == 0))
    return false;
  // The range t in [lo, hi] where s + v t is inside the box.
  dReal lo = -dInfinity, hi = dInfinity;
  int nlo = 0, nhi = 0;
  for (int i = 0; i < 3; ++i) {
    if (v[i] != 0) {
      const dReal k_lo = (-h[i] - s[i]) / v[i];
      if (k_lo > lo) {
        lo = k_lo;
        nlo = i;
      }
      const dReal k_hi = (h[i] - s[i]) / v[i];
      if (k_hi < hi) {
        hi = k_hi;
        nhi = i;
      }
    }
  }
  if (lo > hi) return false;
  const bool entering = lo >= 0;
  const dReal alpha = entering ? lo : hi;
  const int n = entering ? nlo : nhi;
  if (alpha < 0 || alpha > length) return false;
  for (int k = 0; k < 3; ++k) normal[k] = r[k * 4 + n] * sign[n];
  depth = alpha;
  return true;
}

}  // namespace skinsim::models::detail
