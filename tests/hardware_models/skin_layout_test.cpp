// Skin layout: counts, spacing, normals, rigid motion with the links, and coverage.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/hardware_models/skin_layout_coverage.h"

namespace hw = skinsim::hardware_models;
namespace md = skinsim::models;
using skinsim::units::deg_to_rad;

namespace {
const md::ArmGeometryParams kArm{};
const hw::SkinLayout& layout() {
  static const hw::SkinLayout l(hw::SkinLayoutParams{}, kArm);
  return l;
}
}  // namespace

TEST(SkinLayout, EightyUniquePairsInFiveModules) {
  const auto& l = layout();
  ASSERT_EQ(l.size(), 80);
  std::set<std::pair<int, int>> seen;
  for (int i = 0; i < 80; ++i) {
    const auto& s = l.sites()[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.index, i);
    EXPECT_EQ(s.module, i / 16);
    EXPECT_EQ(s.pair, i % 16);
    seen.insert({s.module, s.pair});
    EXPECT_NEAR(s.normal_link.norm(), 1.0, 1e-12);
    EXPECT_NEAR(s.tangent_link.norm(), 1.0, 1e-12);
    EXPECT_EQ(s.link, s.module < 2 ? 1 : 2);
  }
  EXPECT_EQ(seen.size(), 80u);
}

TEST(SkinLayout, FacePairsEvenlySpacedOnTheFaceFacingItsNormal) {
  const auto& l = layout();
  for (int m = 0; m < 4; ++m) {
    const double len = m < 2 ? kArm.l1_m : kArm.l2_m + kArm.elbow_tail_m;
    const double start = m < 2 ? 0.0 : -kArm.elbow_tail_m;
    const double hw_m = 0.5 * (m < 2 ? kArm.upper_width_m : kArm.fore_width_m);
    const double sign = m % 2 == 0 ? 1.0 : -1.0;
    for (int p = 0; p < 16; ++p) {
      const auto& s = l.site(m, p);
      EXPECT_NEAR(s.s_m, start + (p + 0.5) * len / 16.0, 1e-12);
      EXPECT_NEAR(s.lateral_m, sign * hw_m, 1e-12);
      // Normal perpendicular to the face (the face runs along x).
      EXPECT_NEAR(s.normal_link.x(), 0.0, 1e-12);
      EXPECT_NEAR(s.normal_link.y(), sign, 1e-12);
      if (p > 0) {
        EXPECT_NEAR(s.s_m - l.site(m, p - 1).s_m, len / 16.0, 1e-12);
      }
    }
  }
}

TEST(SkinLayout, TipFansSpan180DegreesOnTheEndFaces) {
  const auto& l = layout();
  for (int p = 0; p < 16; ++p) {
    const auto& s = l.site(4, p);
    const bool wrist = p < 8;
    const double a = -90.0 + ((p % 8) + 0.5) * 22.5 + (wrist ? 0.0 : 180.0);
    EXPECT_NEAR(s.normal_link.x(), std::cos(deg_to_rad(a)), 1e-12);
    EXPECT_NEAR(s.normal_link.y(), std::sin(deg_to_rad(a)), 1e-12);
    EXPECT_NEAR(s.s_m, wrist ? kArm.l2_m : -kArm.elbow_tail_m, 1e-12);
    EXPECT_LE(std::fabs(s.lateral_m) + 0.003, 0.5 * kArm.fore_width_m + 1e-12);
    // Outward: the normal points away from the link's inside.
    EXPECT_GT(s.normal_link.x() * (wrist ? 1.0 : -1.0), 0.0);
  }
}

TEST(SkinLayout, PosesMoveRigidlyWithTheLinks) {
  const auto& l = layout();
  const md::ArmKinematics kin(kArm);
  const md::JointAngles q0{0.0, 0.0}, q1{deg_to_rad(37.0), deg_to_rad(-81.0)},
      q2{deg_to_rad(-64.0), deg_to_rad(122.0)};
  const auto p0 = l.poses(kin, q0), p1 = l.poses(kin, q1), p2 = l.poses(kin, q2);
  for (int i = 0; i < 80; ++i) {
    const auto& a = p1[static_cast<std::size_t>(i)];
    EXPECT_NEAR((a.led.position - a.detector.position).norm(), 0.006, 1e-12);
    EXPECT_NEAR(a.led.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(a.led.position.z(), 0.0, 0.0);
    for (int j = i + 1; j < 80; ++j) {
      if (l.sites()[static_cast<std::size_t>(i)].link !=
          l.sites()[static_cast<std::size_t>(j)].link)
        continue;
      const double d0 = (p0[i].site.position - p0[j].site.position).norm();
      EXPECT_NEAR((p1[i].site.position - p1[j].site.position).norm(), d0, 1e-12);
      EXPECT_NEAR((p2[i].site.position - p2[j].site.position).norm(), d0, 1e-12);
      EXPECT_NEAR(p1[i].site.normal.dot(p1[j].site.normal),
                  p0[i].site.normal.dot(p0[j].site.normal), 1e-12);
    }
  }
  // Face normals perpendicular to the world link axis; sites on the link's face line.
  const Eigen::Vector2d e = kin.elbow(q1), w = kin.wrist(q1);
  const Eigen::Vector2d ax = (w - e).normalized();
  for (int i = 32; i < 64; ++i) {
    const auto& s = p1[static_cast<std::size_t>(i)].site;
    EXPECT_NEAR(s.normal.head<2>().dot(ax), 0.0, 1e-12);
    const Eigen::Vector2d rel = s.position.head<2>() - e;
    EXPECT_NEAR(std::fabs(rel.x() * ax.y() - rel.y() * ax.x()), 0.06, 1e-12);
  }
  // Upper-arm pairs do not move with theta2.
  const auto p3 = l.poses(kin, {q1.theta1_rad, deg_to_rad(50.0)});
  for (int i = 0; i < 32; ++i)
    EXPECT_NEAR((p3[i].led.position - p1[i].led.position).norm(), 0.0, 1e-12);
}

// Parameters the schema refuses break the layout's invariants (an internal error).
TEST(SkinLayout, BadParameters) {
  hw::SkinLayoutParams p;
  p.pairs_per_module = 17;
  EXPECT_THROW(hw::SkinLayout(p, kArm), skinsim::InternalError);
  p = {};
  p.beam_half_angle_deg = 0.0;
  EXPECT_THROW(hw::SkinLayout(p, kArm), skinsim::InternalError);
  p = {};
  p.tip_fan_pairs = 7;
  EXPECT_THROW(hw::SkinLayout(p, kArm), skinsim::InternalError);
  EXPECT_THROW((void)layout().site(5, 0), skinsim::InputError);
}

TEST(SkinCoverage, ReferenceLayoutHasNoFlaggedDeadZoneAtNominalDistance) {
  const double d = skinsim::units::in_to_m(2.5);
  const hw::CoverageReport r = hw::compute_coverage(layout(), d, 1e-4);
  ASSERT_EQ(r.faces.size(), 6u);
  EXPECT_TRUE(r.ok);
  // Upper arm: spacing 0.43/16 = 27 mm < footprint 2 d tan 15 = 34 mm: fully covered.
  EXPECT_EQ(r.faces[0].dead_zones.size(), 0u);
  EXPECT_DOUBLE_EQ(r.faces[0].covered_fraction, 1.0);
  // Forearm: spacing 36.3 mm > 34 mm; 15 gaps between footprints of width spacing - 2 d tan15
  // (closed form), plus the two ends (half that, minus nothing: ends meet the corner arcs).
  const double spacing = (kArm.l2_m + kArm.elbow_tail_m) / 16.0;
  const double gap = spacing - 2.0 * d * std::tan(deg_to_rad(15.0));
  int inner = 0;
  for (const auto& z : r.faces[2].dead_zones) {
    if (z.start_m > 1e-3 && z.end_m < r.faces[2].curve_length_m - 1e-3) {
      ++inner;
      EXPECT_NEAR(z.width_m, gap, 2.5e-4);
    }
    EXPECT_FALSE(z.flagged);
  }
  EXPECT_EQ(inner, 15);
}

TEST(SkinCoverage, NarrowTipFanLeavesFlaggedDeadZones) {
  hw::SkinLayoutParams p;
  p.tip_fan_span_deg = 40.0;
  const hw::SkinLayout narrow(p, kArm);
  const hw::CoverageReport r = hw::compute_coverage(narrow, skinsim::units::in_to_m(2.5));
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.faces[4].ok);
  EXPECT_FALSE(r.faces[5].ok);
  EXPECT_TRUE(r.faces[0].ok);
  EXPECT_GT(r.faces[4].max_gap_m, narrow.face_spacing_m(2));
}
