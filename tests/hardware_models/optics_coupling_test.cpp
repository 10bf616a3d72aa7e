// Optics against independent references: an analytic Lambertian integral (2-D quadrature
// written here, not the ray bundle), albedo and 1/d^2 scaling, target size, tilt, mirrors,
// direct line-of-sight coupling and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"

namespace hw = skinsim::hardware_models;
namespace md = skinsim::models;
using skinsim::units::deg_to_rad;
using skinsim::units::in_to_m;

namespace {

constexpr double kPi = std::numbers::pi;

// Coupling of the bench pair (LED at y=-h, detector at y=+h, both facing +x) with an
// infinite matte plane through (d, 0) tilted by tau about z, by midpoint quadrature over
// the emitter cone in (theta, phi).
double analytic_plane(double d, double tau_rad, double rho, const hw::OpticsParams& o,
                      double half_deg, double gap) {
  const double tm = deg_to_rad(half_deg), sg = deg_to_rad(o.beam_profile_sigma_deg);
  const double cdet = std::cos(deg_to_rad(o.detector_half_angle_deg));
  const int nt = 400, np = 400;
  double z = 0.0, sum = 0.0;
  const Eigen::Vector3d L(0, -gap / 2, 0), D(0, gap / 2, 0);
  const Eigen::Vector3d n(-std::cos(tau_rad), -std::sin(tau_rad), 0.0);  // faces the pair
  const Eigen::Vector3d q(d, 0, 0);
  for (int i = 0; i < nt; ++i) {
    const double t = (i + 0.5) * tm / nt;
    const double prof = std::exp(-t * t / (2 * sg * sg)) * std::sin(t) * (tm / nt) * (2 * kPi / np);
    for (int j = 0; j < np; ++j) {
      const double ph = (j + 0.5) * 2 * kPi / np;
      z += prof;
      const Eigen::Vector3d u(std::cos(t), std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph));
      const double s = n.dot(q - L) / n.dot(u);
      if (s <= 0) continue;
      const Eigen::Vector3d p = L + s * u, v = D - p;
      const double r = v.norm();
      const double cg = n.dot(v) / r, cb = -v.x() / r;
      if (cg <= 0 || cb < cdet) continue;
      sum += prof * rho * cg * cb / (kPi * r * r);
    }
  }
  return sum / z;
}

hw::OpticsParams many_rays() {
  hw::OpticsParams o;
  o.rays_per_beam = 4096;
  return o;
}

double bench(const hw::Optics& o, double d, double size, double rho, double tilt = 0,
             bool spec = false) {
  return hw::bench_coupling(o, hw::SkinLayoutParams{}, {d, size, rho, tilt, spec}).total();
}

}  // namespace

TEST(Optics, BundleIsAUnitSampleOfTheCone) {
  hw::OpticsParams p;
  p.rays_per_beam = 64;
  const hw::Optics o(p, hw::SkinLayoutParams{});
  ASSERT_EQ(o.bundle_dirs().size(), 64u);
  double w = 0;
  for (std::size_t i = 0; i < 64; ++i) {
    EXPECT_NEAR(o.bundle_dirs()[i].norm(), 1.0, 1e-12);
    EXPECT_GE(o.bundle_dirs()[i].z(), std::cos(deg_to_rad(15.0)) - 1e-12);
    w += o.bundle_weights()[i];
  }
  EXPECT_NEAR(w, 1.0, 1e-12);
  // The normalised intensity integrates to one over the cone (independent quadrature).
  double integral = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * deg_to_rad(15.0) / n;
    integral += o.intensity_per_sr(t) * 2 * kPi * std::sin(t) * deg_to_rad(15.0) / n;
  }
  EXPECT_NEAR(integral, 1.0, 1e-6);
  EXPECT_EQ(o.intensity_per_sr(deg_to_rad(15.1)), 0.0);
}

TEST(Optics, LargePerpendicularPlaneMatchesAnalyticIntegral) {
  const hw::Optics o(many_rays(), hw::SkinLayoutParams{});
  for (double d : {0.03, 0.0635, 0.127, 0.3}) {
    const double ref = analytic_plane(d, 0.0, 0.8, many_rays(), 15.0, 0.006);
    EXPECT_NEAR(bench(o, d, 1.0, 0.8) / ref, 1.0, 0.01) << d;
  }
  // The default 64-ray bundle is within a few percent.
  const hw::Optics o64(hw::OpticsParams{}, hw::SkinLayoutParams{});
  const double ref = analytic_plane(0.127, 0.0, 0.8, hw::OpticsParams{}, 15.0, 0.006);
  EXPECT_NEAR(bench(o64, 0.127, 1.0, 0.8) / ref, 1.0, 0.05);
}

TEST(Optics, TiltedPlaneFollowsTheCosineOfIncidence) {
  const hw::Optics o(many_rays(), hw::SkinLayoutParams{});
  for (double tilt : {15.0, 30.0, 50.0}) {
    const double ref = analytic_plane(0.1, deg_to_rad(tilt), 0.8, many_rays(), 15.0, 0.006);
    EXPECT_NEAR(bench(o, 0.1, 1.0, 0.8, tilt) / ref, 1.0, 0.015) << tilt;
  }
  // Far away the response goes as cos(tilt) (the gap no longer matters).
  const double r0 = bench(o, 0.5, 2.0, 0.8, 0.0), r40 = bench(o, 0.5, 2.0, 0.8, 40.0);
  const double a0 = analytic_plane(0.5, 0.0, 0.8, many_rays(), 15.0, 0.006);
  const double a40 = analytic_plane(0.5, deg_to_rad(40.0), 0.8, many_rays(), 15.0, 0.006);
  EXPECT_NEAR((r40 / r0) / (a40 / a0), 1.0, 0.01);
  const double p0 = analytic_plane(0.5, 0.0, 0.8, many_rays(), 15.0, 0.0);
  const double p40 = analytic_plane(0.5, deg_to_rad(40.0), 0.8, many_rays(), 15.0, 0.0);
  EXPECT_NEAR(p40 / p0, std::cos(deg_to_rad(40.0)), 0.03);
}

TEST(Optics, ProportionalToAlbedoAndInverseSquareFarAway) {
  const hw::Optics o(many_rays(), hw::SkinLayoutParams{});
  const double white = bench(o, 0.2, 1.0, 0.8), black = bench(o, 0.2, 1.0, 0.05);
  EXPECT_NEAR(black / white, 0.05 / 0.8, 1e-12);
  const double c1 = bench(o, 0.5, 2.0, 0.8), c2 = bench(o, 1.0, 2.0, 0.8);
  EXPECT_NEAR(c1 * 0.25 / (c2 * 1.0), 1.0, 0.01);
}

TEST(Optics, SizeIndependentAboveTheSpotLessBelow) {
  const hw::Optics o(hw::OpticsParams{}, hw::SkinLayoutParams{});
  const double d = in_to_m(5.0);  // spot radius d tan 15 = 1.34 in
  const double big = bench(o, d, in_to_m(4.0), 0.8);
  EXPECT_NEAR(bench(o, d, in_to_m(12.0), 0.8) / big, 1.0, 1e-9);
  EXPECT_NEAR(bench(o, d, 1.0, 0.8) / big, 1.0, 1e-9);
  const double two = bench(o, d, in_to_m(2.0), 0.8), one = bench(o, d, in_to_m(1.0), 0.8);
  EXPECT_LT(two, big);
  EXPECT_GT(two, 0.7 * big);  // "approximately the same" (paper 2.2)
  EXPECT_LT(one, 0.8 * two);
  EXPECT_GT(one, 0.0);
}

TEST(Optics, MirrorAnswersOnlyNearNormalIncidence) {
  const hw::Optics o(hw::OpticsParams{}, hw::SkinLayoutParams{});
  const double d = 0.08;
  const double matte = bench(o, d, 0.5, 0.9, 0.0, false);
  EXPECT_NEAR(bench(o, d, 0.5, 0.9, 0.0, true), matte, 1e-12);
  EXPECT_GT(bench(o, d, 0.5, 0.9, 1.5, true), 0.0);
  EXPECT_EQ(bench(o, d, 0.5, 0.9, 3.0, true), 0.0);
  EXPECT_EQ(bench(o, d, 0.5, 0.9, 30.0, true), 0.0);
  EXPECT_GT(bench(o, d, 0.5, 0.9, 30.0, false), 0.0);
}

TEST(Optics, DeterministicForASeed) {
  const hw::Optics a(hw::OpticsParams{}, hw::SkinLayoutParams{}, 7),
      b(hw::OpticsParams{}, hw::SkinLayoutParams{}, 7),
      c(hw::OpticsParams{}, hw::SkinLayoutParams{}, 8);
  const double d = in_to_m(5.0), s = in_to_m(2.0);
  EXPECT_EQ(bench(a, d, s, 0.8), bench(b, d, s, 0.8));
  EXPECT_NE(bench(a, d, s, 0.8), bench(c, d, s, 0.8));
  for (std::size_t i = 0; i < a.bundle_dirs().size(); ++i)
    EXPECT_EQ(a.bundle_dirs()[i], b.bundle_dirs()[i]);
}

TEST(Optics, DirectLineOfSightCoupling) {
  const hw::Optics o(hw::OpticsParams{}, hw::SkinLayoutParams{});
  md::WorldParams wp;
  const md::World empty(wp, md::ArmGeometryParams{});
  const double r = 0.1;
  const hw::OrientedPoint led{{0.0, 3.0, 0.0}, Eigen::Vector3d::UnitX()};
  const hw::OrientedPoint det{{r, 3.0, 0.0}, -Eigen::Vector3d::UnitX()};
  // Independent: I(0) = 1 / (2 pi int exp(-t^2/2s^2) sin t dt).
  double z = 0;
  const int n = 20000;
  const double tm = deg_to_rad(15.0), sg = deg_to_rad(7.5);
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * tm / n;
    z += std::exp(-t * t / (2 * sg * sg)) * std::sin(t) * 2 * kPi * tm / n;
  }
  EXPECT_NEAR(o.direct_coupling(empty, led, det) * r * r * z, 1.0, 1e-6);
  // 10 deg off the LED axis and tilted detector: I(10 deg) cos(beta) / r^2.
  const double a = deg_to_rad(10.0);
  const hw::OrientedPoint det2{{r * std::cos(a), 3.0 + r * std::sin(a), 0.0},
                               Eigen::Vector3d(-1.0, 0.0, 0.0)};
  EXPECT_NEAR(o.direct_coupling(empty, led, det2),
              std::exp(-a * a / (2 * sg * sg)) / z * std::cos(a) / (r * r), 1e-6 / (r * r));
  // Outside the LED cone, or the detector looking away: nothing.
  const hw::OrientedPoint det3{{r * std::cos(0.4), 3.0 + r * std::sin(0.4), 0.0},
                               -Eigen::Vector3d::UnitX()};
  EXPECT_EQ(o.direct_coupling(empty, led, det3), 0.0);
  EXPECT_EQ(o.direct_coupling(empty, led, {det.position, Eigen::Vector3d::UnitX()}), 0.0);
  // An obstacle in between blocks it.
  md::ObstacleParams wall;
  wall.x_m = 0.05;
  wall.y_m = 3.0;
  wall.size_x_m = 0.01;
  wall.size_y_m = 0.05;
  wp.obstacles.push_back(wall);
  const md::World blocked(wp, md::ArmGeometryParams{});
  EXPECT_EQ(o.direct_coupling(blocked, led, det), 0.0);
}

TEST(Optics, AShadowedHitSendsNothing) {
  const hw::Optics o(hw::OpticsParams{}, hw::SkinLayoutParams{});
  md::WorldParams wp;
  md::ObstacleParams target;
  target.x_m = 0.2;
  target.y_m = 3.0;
  target.size_x_m = 0.01;
  target.size_y_m = 0.5;
  wp.obstacles.push_back(target);
  const md::World open(wp, md::ArmGeometryParams{});
  const hw::OrientedPoint led{{0.0, 3.0 - 0.02, 0.0}, Eigen::Vector3d::UnitX()};
  const hw::OrientedPoint det{{0.0, 3.0 + 0.02, 0.0}, Eigen::Vector3d::UnitX()};
  const double lit = o.coupling(open, led, det, md::kRayObstacles, false).total();
  EXPECT_GT(lit, 0.0);
  // A thin baffle in front of the detector only (not in the LED's cone).
  md::ObstacleParams baffle;
  baffle.x_m = 0.02;
  baffle.y_m = 3.0 + 0.02;
  baffle.size_x_m = 0.002;
  baffle.size_y_m = 0.02;
  wp.obstacles.push_back(baffle);
  const md::World shadowed(wp, md::ArmGeometryParams{});
  const hw::Coupling c = o.coupling(shadowed, led, det, md::kRayObstacles, false);
  EXPECT_LT(c.total(), 0.05 * lit);
}
