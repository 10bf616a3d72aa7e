// The product's profile-spiral bundle, and the tests' own rings bundle (reference_bundles.h),
// against independent references: the profile moments computed by Simpson's rule in theta,
// the closed form of a plane at normal incidence, and the dense equal-solid-angle spiral
// (reference_bundles.h) on a partially lit face.
#include <gtest/gtest.h>

#include <cmath>

#include "reference_bundles.h"
#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/models/world.h"

namespace hw = skinsim::hardware_models;
namespace models = skinsim::models;
using skinsim::units::deg_to_rad;

namespace {

// The product's bundle (the profile spiral) of `rays` rays.
hw::Optics profile_spiral(int rays) {
  hw::HardwareParams h;
  h.optics.rays_per_beam = rays;
  return hw::Optics(h.optics, h.layout);
}
// The reference bundles, given to the same optics.
hw::Optics spiral(int rays) {
  const hw::HardwareParams h;
  return hw::Optics(h.optics, h.layout, skinsim::testing::spiral_bundle(rays));
}
hw::Optics rings(int rays, int n) {
  const hw::HardwareParams h;
  return hw::Optics(h.optics, h.layout, skinsim::testing::rings_bundle(rays, n));
}

// E[g(cos theta)] under the beam profile over the cap: Simpson's rule in theta.
template <class G>
double profile_mean(G g) {
  const hw::HardwareParams h;
  const double tmax = deg_to_rad(h.layout.beam_half_angle_deg);
  const double s = deg_to_rad(h.optics.beam_profile_sigma_deg);
  const int n = 20000;
  double num = 0, den = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = tmax * k / n;
    const double f = (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) *
                     std::exp(-t * t / (2 * s * s)) * std::sin(t);
    num += f * g(std::cos(t));
    den += f;
  }
  return num / den;
}

// A world with one big flat face at x = d facing the pair (0.5 m x 0.5 m, 1 mm thick).
models::World face_world(double d, double edge_y = -0.25) {
  models::WorldParams w;
  models::ObstacleParams o;
  o.x_m = d + 0.0005;
  o.y_m = edge_y + 0.25;
  o.size_x_m = 0.001;
  o.size_y_m = 0.5;
  o.depth_m = 0.5;
  o.albedo = 0.8;
  w.obstacles.push_back(o);
  return models::World(w, models::ArmGeometryParams{});
}

TEST(OpticsRings, IntegratesProfileMomentsExactly) {
  for (int n : {2, 3, 4, 6}) {
    const hw::Optics o = rings(8 * n, n);
    ASSERT_EQ(o.bundle_dirs().size(), static_cast<std::size_t>(8 * n));
    for (int k = 0; k < 2 * n; ++k) {  // Gauss: exact up to degree 2n - 1 in cos(theta)
      double sum = 0;
      for (std::size_t i = 0; i < o.bundle_dirs().size(); ++i)
        sum += o.bundle_weights()[i] * std::pow(o.bundle_dirs()[i].z(), k);
      EXPECT_NEAR(sum, profile_mean([k](double u) { return std::pow(u, k); }), 1e-12)
          << n << " rings, degree " << k;
    }
    // Each ring's azimuths are evenly spaced: first moments in x and y vanish.
    double sx = 0, sy = 0;
    for (std::size_t i = 0; i < o.bundle_dirs().size(); ++i) {
      sx += o.bundle_weights()[i] * o.bundle_dirs()[i].x();
      sy += o.bundle_weights()[i] * o.bundle_dirs()[i].y();
      EXPECT_NEAR(o.bundle_dirs()[i].norm(), 1.0, 1e-15);
    }
    EXPECT_NEAR(sx, 0.0, 1e-15);
    EXPECT_NEAR(sy, 0.0, 1e-15);
  }
}

TEST(OpticsRings, PlaneAtNormalIncidenceMatchesClosedForm) {
  // LED and detector at one point facing a plane at d: each ray at theta lands at d/cos,
  // with cos(gamma) = cos(beta) = cos(theta): coupling = rho E[cos^4 theta] / (pi d^2).
  const double d = 0.05, rho = 0.8;
  const models::World w = face_world(d);
  const hw::OrientedPoint p{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  const double exact =
      rho * profile_mean([](double u) { return u * u * u * u; }) / (skinsim::units::kPi * d * d);
  const hw::Coupling gauss = rings(18, 3).coupling(w, p, p, models::kRayAll, false);
  EXPECT_EQ(gauss.rays_counted, 18);
  // Degree 4 < 2 x 3: exact but for the rays' 10 um start off the LED (~1e-5 relative).
  EXPECT_NEAR(gauss.total() / exact, 1.0, 5e-5);
  // The 64-ray spiral is only approximately right there.
  const hw::Coupling equal = spiral(64).coupling(w, p, p, models::kRayAll, false);
  EXPECT_NEAR(equal.total() / exact, 1.0, 2e-2);
}

TEST(OpticsRings, ConvergesToTheDenseSpiralOnAPartlyLitFace) {
  const double gap = hw::SkinLayoutParams{}.led_detector_gap_m;
  const hw::OrientedPoint led{{0.0, -0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  const hw::OrientedPoint det{{0.0, 0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  for (double edge : {-0.01, 0.0, 0.007}) {  // the face's edge crosses the beam at 2.5 in
    const models::World w = face_world(0.0635, edge);
    const double ref = spiral(4096).coupling(w, led, det, models::kRayAll, false).total();
    ASSERT_GT(ref, 0.0);
    const double coarse = rings(32, 4).coupling(w, led, det, models::kRayAll, false).total();
    const double fine = rings(4096, 32).coupling(w, led, det, models::kRayAll, false).total();
    EXPECT_NEAR(fine / ref, 1.0, 1e-2) << "edge " << edge;  // both resolve the edge to ~0.5 %
    EXPECT_NEAR(coarse / ref, 1.0, 0.3) << "edge " << edge;
  }
}

TEST(OpticsProfileSpiral, RayDensityFollowsTheProfile) {
  // Equal weights; the share of rays within theta* is the profile's power within theta*
  // (Simpson in theta) to within one ray.
  const int n = 200;
  const hw::Optics o = profile_spiral(n);
  for (double w : o.bundle_weights()) EXPECT_DOUBLE_EQ(w, 1.0 / n);
  for (double deg : {2.0, 5.0, 7.5, 10.0, 14.0}) {
    const double c = std::cos(deg_to_rad(deg));
    int inside = 0;
    for (const auto& d : o.bundle_dirs()) inside += d.z() >= c;
    const double share = profile_mean([c](double u) { return u >= c ? 1.0 : 0.0; });
    EXPECT_NEAR(static_cast<double>(inside) / n, share, 1.0 / n + 1e-3) << deg << " deg";
  }
}

TEST(OpticsProfileSpiral, PlaneAndPartlyLitFaceMatchReferences) {
  const double d = 0.05, rho = 0.8;
  const hw::OrientedPoint p{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  const double exact =
      rho * profile_mean([](double u) { return u * u * u * u; }) / (skinsim::units::kPi * d * d);
  const models::World plane = face_world(d);
  EXPECT_NEAR(profile_spiral(64).coupling(plane, p, p, models::kRayAll, false).total() / exact, 1.0,
              2e-3);
  const double gap = hw::SkinLayoutParams{}.led_detector_gap_m;
  const hw::OrientedPoint led{{0.0, -0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  const hw::OrientedPoint det{{0.0, 0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  const models::World w = face_world(0.0635, 0.0);
  const double ref = spiral(4096).coupling(w, led, det, models::kRayAll, false).total();
  const double got = profile_spiral(4096).coupling(w, led, det, models::kRayAll, false).total();
  EXPECT_NEAR(got / ref, 1.0, 1e-2);
}

// The default bundle (docs/optics.md: 48 rays of the profile spiral, as accurate as the
// 64-ray spiral on the rectangle study and cheaper): the perpendicular plane within 1 % of
// the analytic value, the half-lit face within 5 % of the 4096-ray reference.
TEST(OpticsProfileSpiral, DefaultBundleIsTheProfileSpiralOf48) {
  const hw::OpticsParams defaults;
  EXPECT_EQ(defaults.rays_per_beam, 48);
  const hw::Optics o(defaults, hw::SkinLayoutParams{});
  const double d = 0.05, rho = 0.8;
  const hw::OrientedPoint p{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  const double exact =
      rho * profile_mean([](double u) { return u * u * u * u; }) / (skinsim::units::kPi * d * d);
  EXPECT_NEAR(o.coupling(face_world(d), p, p, models::kRayAll, false).total() / exact, 1.0, 1e-2);
  const double gap = hw::SkinLayoutParams{}.led_detector_gap_m;
  const hw::OrientedPoint led{{0.0, -0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  const hw::OrientedPoint det{{0.0, 0.5 * gap, 0.0}, {1.0, 0.0, 0.0}};
  const models::World w = face_world(0.0635, 0.0);
  const double ref = spiral(4096).coupling(w, led, det, models::kRayAll, false).total();
  EXPECT_NEAR(o.coupling(w, led, det, models::kRayAll, false).total() / ref, 1.0, 5e-2);
}

// The product's constructor asserts what the culling and the scale rest on: rays inside the
// cone, weights summing to one.
TEST(OpticsBundle, AGivenBundleOutsideTheConeOrNotNormalisedBreaksAnInvariant) {
  const hw::HardwareParams h;
  hw::RayBundle wide = skinsim::testing::spiral_bundle(16);
  wide.dirs[3] = Eigen::Vector3d(std::sin(deg_to_rad(20)), 0, std::cos(deg_to_rad(20)));
  EXPECT_THROW(hw::Optics(h.optics, h.layout, wide), skinsim::InternalError);
  hw::RayBundle heavy = skinsim::testing::spiral_bundle(16);
  heavy.weights[0] += 0.01;
  EXPECT_THROW(hw::Optics(h.optics, h.layout, heavy), skinsim::InternalError);
  EXPECT_THROW(hw::Optics(h.optics, h.layout, hw::RayBundle{}), skinsim::InternalError);
  EXPECT_NO_THROW(hw::Optics(h.optics, h.layout, skinsim::testing::spiral_bundle(16)));
}

}  // namespace
