// The ceilings of a pair's own coupling (optics_bound.h) against the optics itself: no bench
// target exceeds the obstacle bound, neither the arm alone over the elbow's range nor a pose
// with a box kept the floor away exceeds a module's ceiling, and the bound scales with the
// geometry as it must.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_bound.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/world.h"

namespace hw = skinsim::hardware_models;
namespace md = skinsim::models;
using skinsim::units::deg_to_rad;

namespace {

// The bench pair of optics_calibration.h: LED and detector gap apart across +x, facing +x.
hw::CouplingBound bench_pair(const hw::Optics& optics, double gap) {
  const hw::OrientedPoint led{{0.0, -gap / 2, 0.0}, Eigen::Vector3d::UnitX()};
  const hw::OrientedPoint det{{0.0, gap / 2, 0.0}, Eigen::Vector3d::UnitX()};
  return hw::own_coupling_bound(optics, led, det);
}
// Obstacles of albedo 1 kept floor_m away, no arm.
double bench_bound(const hw::Optics& optics, double gap, double floor_m) {
  return bench_pair(optics, gap).ceiling_per_m2(0.0, 1.0, floor_m);
}

// The arm's light into its own pairs with no obstacle, per module: the brightest pair over
// theta2 across the joint range every step_deg (theta1 = 0: the links' relative pose, and the
// bundle's turn about an in-plane axis, depend on theta2 alone).
struct SelfView {
  std::vector<double> per_m2, theta2_deg;
  std::vector<int> pair;
};
SelfView self_view(const hw::Optics& optics, const hw::SkinLayout& layout,
                   const md::ArmGeometryParams& arm, double arm_albedo, double step_deg) {
  md::WorldParams wp;
  wp.arm_albedo = arm_albedo;
  md::World world(wp, arm);
  SelfView v;
  const auto nm = static_cast<std::size_t>(layout.modules());
  v.per_m2.assign(nm, 0.0);
  v.theta2_deg.assign(nm, 0.0);
  v.pair.assign(nm, -1);
  for (double t2 = arm.theta2_min_deg; t2 <= arm.theta2_max_deg; t2 += step_deg) {
    const auto cs = hw::pair_couplings(optics, layout, world, md::JointAngles{0.0, deg_to_rad(t2)});
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const auto m = static_cast<std::size_t>(layout.sites()[i].module);
      if (cs[i].total() > v.per_m2[m]) {
        v.per_m2[m] = cs[i].total();
        v.theta2_deg[m] = t2;
        v.pair[m] = layout.sites()[i].pair;
      }
    }
  }
  return v;
}

TEST(OwnCouplingBound, NoBenchTargetExceedsIt) {
  const hw::OpticsParams op;
  const hw::SkinLayoutParams lp;
  const hw::Optics optics(op, lp);
  const hw::CouplingBound pair = bench_pair(optics, lp.led_detector_gap_m);
  const double bound = pair.ceiling_per_m2(0.0, 1.0, 0.0);
  ASSERT_TRUE(std::isfinite(bound));
  // Any counted hit lies in both cones, which meet from gap / (tan 15 + tan 20) on.
  const double apex = lp.led_detector_gap_m / (std::tan(deg_to_rad(lp.beam_half_angle_deg)) +
                                               std::tan(deg_to_rad(op.detector_half_angle_deg)));
  EXPECT_GE(pair.nearest_r_m, apex);
  double worst = 0;
  // White (albedo 1) squares from 2 mm to 0.3 m, small to wall-sized, tilted both ways.
  for (double d = 0.002; d < 0.3; d *= 1.05)
    for (double size : {0.02, 0.05, 0.2, 1.0})
      for (double tilt : {-60.0, -30.0, 0.0, 30.0, 60.0}) {
        const double c =
            hw::bench_coupling(optics, lp, hw::BenchTarget{d, size, 1.0, tilt, false}).total();
        EXPECT_LE(c, bound) << "distance " << d << " size " << size << " tilt " << tilt;
        worst = std::max(worst, c);
        // A target beyond the floor stays within the floor's bound.
        if (d > 0.02) {
          EXPECT_LE(c, bench_bound(optics, lp.led_detector_gap_m, d));
        }
      }
  std::printf("bound %.1f /m^2 (nearest countable hit %.2f mm), brightest bench target %.1f /m^2\n",
              bound, pair.nearest_r_m * 1e3, worst);
  EXPECT_GT(worst, 0.2 * bound);  // not vacuous
}

TEST(OwnCouplingBound, NoPoseWithABoxBeyondTheFloorExceedsTheModuleCeiling) {
  const hw::OpticsParams op;
  const hw::SkinLayoutParams lp;
  const md::ArmGeometryParams arm;
  const hw::Optics optics(op, lp);
  const hw::SkinLayout layout(lp, arm);
  const double floor_m = 0.015, arm_albedo = 0.5;
  const auto ceiling = hw::module_light_ceilings(optics, layout, arm, arm_albedo, 1.0, floor_m);
  // The arm alone, on a fine grid of the elbow (its peaks are narrow: 0.25 deg misses a
  // quarter of module 4's).
  const SelfView self = self_view(optics, layout, arm, arm_albedo, 0.01);
  for (std::size_t m = 0; m < ceiling.size(); ++m) {
    std::printf(
        "module %zu: ceiling %.4g /m^2 (pair %d; nearest countable hit %.3f mm), arm "
        "alone at most %.4g /m^2 (pair %d at theta2 %.2f deg)\n",
        m, ceiling[m].per_m2, ceiling[m].pair, ceiling[m].nearest_r_m * 1e3, self.per_m2[m],
        self.pair[m], self.theta2_deg[m]);
    EXPECT_LE(self.per_m2[m], ceiling[m].per_m2);
  }
  // The tail pairs look along the upper arm where the links overlap: brighter than any box.
  EXPECT_GT(self.per_m2[4], 2 * ceiling[0].per_m2 * 0.8);
  skinsim::Rng rng(16, "optics-bound");
  std::vector<double> worst(ceiling.size(), 0.0);
  int boxes = 0;
  for (int trial = 0; trial < 4000 && boxes < 60; ++trial) {
    // The arm anywhere in its range, a white box of any size and turn near it, kept at least
    // the floor from the links (the clearance a run is judged against).
    const md::JointAngles q{deg_to_rad(rng.uniform(-180.0, 180.0)),
                            deg_to_rad(rng.uniform(arm.theta2_min_deg, arm.theta2_max_deg))};
    md::WorldParams wp;
    wp.arm_albedo = arm_albedo;
    md::ObstacleParams ob;
    ob.name = "box";
    ob.x_m = rng.uniform(-0.9, 0.9);
    ob.y_m = rng.uniform(-0.9, 0.9);
    ob.angle_deg = rng.uniform(0.0, 90.0);
    ob.size_x_m = rng.uniform(0.02, 0.4);
    ob.size_y_m = rng.uniform(0.02, 0.4);
    ob.albedo = 1.0;
    wp.obstacles.push_back(ob);
    md::World world(wp, arm);
    const double clearance = world.clearance_m(q);
    if (!(clearance >= floor_m) || clearance > 0.1) continue;  // only near, not touching
    ++boxes;
    const auto cs = hw::pair_couplings(optics, layout, world, q);
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const auto m = static_cast<std::size_t>(layout.sites()[k].module);
      EXPECT_LE(cs[k].total(), ceiling[m].per_m2)
          << "pose " << q.theta1_rad << ", " << q.theta2_rad << " pair " << k;
      worst[m] = std::max(worst[m], cs[k].total());
    }
  }
  EXPECT_EQ(boxes, 60);
  for (std::size_t m = 0; m < ceiling.size(); ++m)
    std::printf("module %zu: brightest pair over the poses and boxes %.4g /m^2\n", m, worst[m]);
}

TEST(OwnCouplingBound, ScalesWithTheGeometry) {
  const hw::OpticsParams op;
  const hw::SkinLayoutParams lp;
  const hw::Optics optics(op, lp);
  const double g = lp.led_detector_gap_m;
  const hw::CouplingBound wide = bench_pair(optics, g), near = bench_pair(optics, g / 2);
  // Every distance halves with the gap (the cones' geometry scales): four times the light,
  // up to the rays' 10 um start ahead of the LED.
  EXPECT_NEAR(near.ceiling_per_m2(0.5, 0.8, 0) / wide.ceiling_per_m2(0.5, 0.8, 0), 4.0, 0.01);
  EXPECT_NEAR(near.nearest_r_m / wide.nearest_r_m, 0.5, 0.002);
  // Light scales with the albedo; a floor beyond every ray's nearest hit gives
  // albedo / (pi floor^2) exactly (the weights sum to 1) unless the arm is brighter there.
  EXPECT_NEAR(wide.ceiling_per_m2(1.0, 1.0, 0) / wide.ceiling_per_m2(0.5, 0.5, 0), 2.0, 1e-12);
  EXPECT_NEAR(wide.ceiling_per_m2(0.0, 0.8, 0.5), 0.8 / (std::numbers::pi * 0.25), 1e-9);
}

}  // namespace
