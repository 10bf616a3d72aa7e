// ray_box_contact (World's direct ray-box intersection) against ODE's own dCollideRayBox
// through dCollide: the same contact, bit for bit, on random boxes and rays.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <cstring>

#include "../../models/src/world_internal.h"
#include "skinsim/core/rng.h"
#include "skinsim/models/world.h"

namespace skinsim::models {
namespace {

// Bitwise equality of two doubles.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(WorldRayBox, MatchesOdeBitForBit) {
  ensure_ode_thread();
  Rng rng(7, "ray-box-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  detail::GeomPtr box(dCreateBox(nullptr, 1.0, 1.0, 1.0));
  detail::GeomPtr ray(dCreateRay(nullptr, 1.0));
  int hits = 0, inside_starts = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    dGeomBoxSetLengths(box.get(), u(0.01, 0.5), u(0.01, 0.5), u(0.01, 0.5));
    dGeomSetPosition(box.get(), u(-0.5, 0.5), u(-0.5, 0.5), u(-0.2, 0.2));
    dMatrix3 r;
    if (trial % 4 == 0)  // about z only, as World's boxes
      dRFromAxisAndAngle(r, 0.0, 0.0, 1.0, u(-3.2, 3.2));
    else
      dRFromAxisAndAngle(r, u(-1, 1), u(-1, 1), u(-1, 1), u(-3.2, 3.2));
    if (trial % 13 == 0) dRSetIdentity(r);  // faces parallel to zero direction components
    dGeomSetRotation(box.get(), r);
    const dReal* c = dGeomGetPosition(box.get());
    // Rays aimed near the box (some from inside it), un-normalised directions, some with
    // zero components.
    const dReal start[3] = {c[0] + u(-0.6, 0.6), c[1] + u(-0.6, 0.6), c[2] + u(-0.3, 0.3)};
    dReal d[3] = {c[0] + u(-0.2, 0.2) - start[0], c[1] + u(-0.2, 0.2) - start[1],
                  c[2] + u(-0.1, 0.1) - start[2]};
    d[0] *= u(0.1, 3.0);
    if (trial % 7 == 0) d[2] = 0.0;
    if (trial % 11 == 0) d[1] = 0.0;
    if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
    const double length = u(0.05, 2.0);
    dGeomRaySet(ray.get(), start[0], start[1], start[2], d[0], d[1], d[2]);
    dGeomRaySetLength(ray.get(), length);
    dContactGeom ode{};
    const int n_ode = dCollide(ray.get(), box.get(), 1, &ode, sizeof(dContactGeom));
    dVector3 unit = {d[0], d[1], d[2], 0.0};
    dSafeNormalize3(unit);
    dReal depth = 0.0, normal[3] = {0.0, 0.0, 0.0};
    const bool mine =
        detail::ray_box_contact(detail::ray_box_of(box.get()), start, unit, length, depth, normal);
    ASSERT_EQ(n_ode == 1, mine) << "trial " << trial;
    if (!mine) continue;
    ++hits;
    if (dGeomBoxPointDepth(box.get(), start[0], start[1], start[2]) > 0) ++inside_starts;
    ASSERT_TRUE(same_bits(ode.depth, depth)) << "trial " << trial;
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(same_bits(ode.normal[k], normal[k])) << "trial " << trial << " k " << k;
  }
  EXPECT_GT(hits, 2000);  // the comparison saw many contacts, from outside and inside
  EXPECT_GT(inside_starts, 50);
}

// The inline safe_normalize3 against ODE's dSafeNormalize3 (the library function): the same
// bits and the same answer on random vectors of many scales, with zero and tied components.
TEST(WorldRayBox, InlineNormaliseMatchesOdeBitForBit) {
  Rng rng(11, "normalise-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  int normalised = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    dReal v[3];
    const double scale = std::pow(10.0, u(-30.0, 30.0));
    for (double& x : v) x = scale * u(-1.0, 1.0);
    if (trial % 5 == 0) v[trial % 3] = 0.0;
    if (trial % 17 == 0) v[(trial + 1) % 3] = v[trial % 3];   // tied magnitudes
    if (trial % 19 == 0) v[(trial + 2) % 3] = -v[trial % 3];  // tied, opposite signs
    if (trial % 997 == 0) v[0] = v[1] = v[2] = 0.0;
    if (trial % 3 == 0) {  // near-unit vectors, as the ray casts see them
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (n > 0.0)
        for (double& x : v) x /= n;
    }
    dVector3 ode = {v[0], v[1], v[2], 0.0};
    dReal mine[3] = {v[0], v[1], v[2]};
    const int r_ode = dSafeNormalize3(ode);
    const bool r_mine = detail::safe_normalize3(mine);
    ASSERT_EQ(r_ode != 0, r_mine) << "trial " << trial;
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(same_bits(ode[k], mine[k])) << "trial " << trial << " k " << k;
    normalised += r_mine;
  }
  EXPECT_GT(normalised, 199000);
}

}  // namespace
}  // namespace skinsim::models
