// The local tangent formulas (tangent.h) against the tangent of the TRUE C-space obstacle
// boundary: a disk obstacle is placed so that it touches the arm (line segments O-B and
// E-P, the geometry the formulas assume) at a sensed point; the boundary of the set of
// poses where the disk touches the arm is found by bisection on the analytic clearance,
// and its tangent by a finite-difference chord. Nothing here uses the formulas' algebra.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "arm_truth.h"
#include "skinsim/controller/tangent.h"
#include "skinsim/core/rng.h"

namespace skinsim::controller {
namespace {

using namespace test;  // NOLINT: the ground-truth arm

// Root of clearance along the line x0 + lambda g (g unit, clearance increasing along g).
Vector2d boundary_point(const Vector2d& x0, const Vector2d& g, double span, const Vector2d& c,
                        double r) {
  double lo = -span, hi = span;
  EXPECT_LT(clearance(x0 + lo * g, c, r), 0);
  EXPECT_GT(clearance(x0 + hi * g, c, r), 0);
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (clearance(x0 + mid * g, c, r) < 0 ? lo : hi) = mid;
  }
  return x0 + 0.5 * (lo + hi) * g;
}

struct Truth {
  Vector2d tangent;   // unit chord direction
  Vector2d gradient;  // unit gradient of clearance (points out of the obstacle)
  double slope = 0;   // |gradient of clearance|, m per rad: the contact's lever
};

// Ground-truth boundary tangent at th0 (which must be on the boundary).
Truth true_tangent(const Vector2d& th0, const Vector2d& c, double r) {
  const double h = 1e-7;
  Vector2d g(
      (clearance(th0 + Vector2d(h, 0), c, r) - clearance(th0 - Vector2d(h, 0), c, r)) / (2 * h),
      (clearance(th0 + Vector2d(0, h), c, r) - clearance(th0 - Vector2d(0, h), c, r)) / (2 * h));
  const double slope = g.norm();
  g.normalize();
  const Vector2d t(-g.y(), g.x());
  const double delta = 2e-5;  // chord half-width; the error of the chord is O(delta^2)
  const Vector2d bp = boundary_point(th0 + delta * t, g, 4 * delta, c, r);
  const Vector2d bm = boundary_point(th0 - delta * t, g, 4 * delta, c, r);
  return Truth{(bp - bm).normalized(), g, slope};
}

// Angle between two lines (mod pi).
double line_angle(const Vector2d& a, const Vector2d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

struct Case {
  SiteLink link;
  const char* name;
};

TEST(Tangent, AgreesWithTrueCSpaceBoundary) {
  const PlannerParams arm;  // l1, l2, tail as above
  ASSERT_DOUBLE_EQ(arm.l1_m, kL1);
  ASSERT_DOUBLE_EQ(arm.l2_m, kL2);
  ASSERT_DOUBLE_EQ(arm.elbow_tail_m, kTail);
  const Case cases[] = {{SiteLink::kUpperArm, "link 1"},
                        {SiteLink::kForearm, "link 2"},
                        {SiteLink::kForearmTail, "elbow tail"},
                        {SiteLink::kWristTip, "wrist"},
                        {SiteLink::kElbowTip, "elbow tip"}};
  const double tol_rad = 2e-3;
  Rng rng(5, "tangent_test");
  for (const Case& cs : cases) {
    int tested = 0;
    double worst = 0, worst_side = 0, worst_lever = 0;
    for (int k = 0; k < 4000 && tested < 1000; ++k) {
      const Vector2d th(rng.uniform(-110, 110) * kPi / 180, rng.uniform(-135, 135) * kPi / 180);
      const bool tip = cs.link == SiteLink::kWristTip || cs.link == SiteLink::kElbowTip;
      const double psi =
          tip ? rng.uniform(-85, 85) * kPi / 180 : (rng.uniform() < 0.5 ? kPi / 2 : -kPi / 2);
      const double len = cs.link == SiteLink::kUpperArm ? kL1
                         : (cs.link == SiteLink::kForearm || cs.link == SiteLink::kWristTip)
                             ? kL2
                             : kTail;
      const double s = tip ? len : rng.uniform(0.05, 0.95) * len;
      const double r = rng.uniform(0.01, 0.08);
      Vector2d point = Vector2d::Zero(), n = Vector2d::Zero();
      contact_geometry(cs.link, th, s, psi, point, n);
      const Vector2d c = point + r * n;
      // The disk must touch only where intended: the other link clear by 1 cm.
      const Arm a = arm_at(th);
      const double d1 = seg_dist(c, Vector2d::Zero(), a.b), d2 = seg_dist(c, a.e, a.p);
      const double other = cs.link == SiteLink::kUpperArm ? d2 : d1;
      if (other < r + 0.01) continue;
      ASSERT_NEAR(clearance(th, c, r), 0.0, 1e-12);
      const SensorSite site{cs.link, s, psi};
      const Tangent t = contact_tangent(site, th, arm);
      ASSERT_TRUE(t.ok) << cs.name << ": " << t.reason;
      ASSERT_NEAR(t.direction.norm(), 1.0, 1e-12);
      const Truth truth = true_tangent(th, c, r);
      const double err = line_angle(t.direction, truth.tangent);
      // The obstacle normal must point where the clearance falls.
      const double side = std::acos(std::clamp(-t.obstacle_normal.dot(truth.gradient), -1.0, 1.0));
      worst = std::max(worst, err);
      worst_side = std::max(worst_side, side);
      EXPECT_LT(err, tol_rad) << cs.name << " th=" << th.transpose() << " s=" << s;
      EXPECT_LT(side, tol_rad) << cs.name;
      // The lever (the veto's look-ahead scale) is the clearance's rate of change per rad.
      const double lever_err = std::abs(t.lever_m - truth.slope);
      worst_lever = std::max(worst_lever, lever_err);
      EXPECT_LT(lever_err, 1e-5 + 1e-4 * truth.slope) << cs.name << " th=" << th.transpose();
      ++tested;
    }
    EXPECT_GE(tested, 500) << cs.name;
    std::printf(
        "[ tangent ] %-10s %4d contacts, worst tangent error %.2e rad, worst normal %.2e rad, "
        "worst lever %.2e m/rad\n",
        cs.name, tested, worst, worst_side, worst_lever);
  }
}

// The direction vectors reproduce the spec's ratio forms where those are finite.
TEST(Tangent, MatchesSpecRatios) {
  Rng rng(6, "tangent_ratio");
  for (int k = 0; k < 1000; ++k) {
    const Vector2d th(rng.uniform(-2, 2), rng.uniform(-2.3, 2.3));
    const double ld = rng.uniform(0.01, kL2);
    const Tangent t2 = tangent_type2(th, kL1, ld, kL2, kPi / 2, false);
    ASSERT_TRUE(t2.ok);
    if (std::abs(t2.direction.x()) > 1e-3) {
      EXPECT_NEAR(t2.direction.y() / t2.direction.x(), -(kL1 / ld) * std::cos(th.y()) - 1, 1e-6);
    }
    const double lt = rng.uniform(0.01, kTail);
    const Tangent tt = tangent_type2(th, kL1, lt, kTail, kPi / 2, true);
    ASSERT_TRUE(tt.ok);
    if (std::abs(tt.direction.x()) > 1e-3) {
      EXPECT_NEAR(tt.direction.y() / tt.direction.x(), (kL1 / lt) * std::cos(th.y()) - 1, 1e-6);
    }
    // eq. (11) with beta1 = beta2 - (th1 + th2) + pi, beta2 = phi - pi/2.
    const double psi = rng.uniform(-1.5, 1.5);
    const Tangent t3 = tangent_type3(th, kL1, kL2, psi, false);
    ASSERT_TRUE(t3.ok);
    const double beta1 = psi + kPi / 2;
    const double slope = type3_slope_eq11(th, kL1, kL2, beta1);
    if (std::abs(t3.direction.x()) > 1e-3 && std::isfinite(slope) && std::abs(slope) < 1e4) {
      EXPECT_NEAR(t3.direction.y() / t3.direction.x(), slope,
                  1e-6 * std::max(1.0, std::abs(slope)));
    }
  }
}

// Singular poses give a vertical tangent (dtheta1 = 0), as a vector, not a NaN.
TEST(Tangent, SingularPosesAreVertical) {
  // Type III with cos(th1 + th2 - beta2) = 0: sensing straight along link 2 (psi = 0).
  for (double th2 : {-2.0, -0.5, 0.3, 1.7}) {
    const Tangent t = tangent_type3(Vector2d(0.4, th2), kL1, kL2, 0.0, false);
    ASSERT_TRUE(t.ok) << t.reason;
    EXPECT_NEAR(std::abs(t.direction.x()), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(t.direction.y()), 1.0, 1e-12);
  }
  // Type II at l_d = 0 (the elbow point) is vertical too.
  const Tangent t0 = tangent_type2(Vector2d(0.1, 0.2), kL1, 0.0, kL2, kPi / 2, false);
  ASSERT_TRUE(t0.ok);
  EXPECT_NEAR(t0.direction.x(), 0.0, 1e-15);
  // Type I is vertical; the obstacle side follows the face.
  const Tangent up = tangent_type1(0.2, kL1, kPi / 2), down = tangent_type1(0.2, kL1, -kPi / 2);
  ASSERT_TRUE(up.ok && down.ok);
  EXPECT_EQ(up.obstacle_normal, Vector2d(1, 0));
  EXPECT_EQ(down.obstacle_normal, Vector2d(-1, 0));
}

}  // namespace
}  // namespace skinsim::controller
