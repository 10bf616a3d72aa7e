// Step planner: the multi-contact choice of the paper's Fig. 13 checked against the true
// C-space (first-order clearance change of each obstacle along each candidate move), the
// sign of Rot, and the command bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "arm_truth.h"
#include "skinsim/controller/step_planner.h"
#include "skinsim/controller/tangent.h"

namespace skinsim::controller {
namespace {

using namespace test;  // NOLINT: the ground-truth arm

struct Obstacle {
  SensorSite site;
  Vector2d c;
  double r;
};

// Fig. 13: three disks touching link 1 (Type I), link 2 (Type II) and the wrist (Type III)
// at once, all on the side that blocks increasing theta1.
struct Fig13 {
  Vector2d th{20 * kPi / 180, 30 * kPi / 180};
  std::vector<Obstacle> obs;
  Fig13() {
    const SensorSite sites[] = {{SiteLink::kUpperArm, 0.25, kPi / 2},
                                {SiteLink::kForearm, 0.10, kPi / 2},
                                {SiteLink::kWristTip, kL2, 80 * kPi / 180}};
    for (const SensorSite& s : sites) {
      Vector2d p = Vector2d::Zero(), n = Vector2d::Zero();
      contact_geometry(s.link, th, s.distance_m, s.normal_angle_rad, p, n);
      obs.push_back(Obstacle{s, p + 0.03 * n, 0.03});
    }
  }
};

TEST(StepPlanner, Fig13MultiContactChoice) {
  const Fig13 f;
  const PlannerParams p;
  std::vector<Contact> contacts;
  for (std::size_t i = 0; i < f.obs.size(); ++i) {
    const Obstacle& o = f.obs[i];
    // Each disk touches the arm exactly once, where intended.
    ASSERT_NEAR(clearance(f.th, o.c, o.r), 0.0, 1e-12);
    const Tangent t = contact_tangent(o.site, f.th, p);
    ASSERT_TRUE(t.ok);
    contacts.push_back(Contact{t.obstacle_normal, p.reference_v, static_cast<int>(i)});
  }
  // As in the paper, every obstacle blocks motion towards increasing theta1.
  std::vector<Vector2d> grad;
  for (const Obstacle& o : f.obs) {
    grad.push_back(clearance_gradient(f.th, o.c, o.r));
    EXPECT_LT(grad.back().x(), 0);
  }
  // Each disk touches the part its pair is on: the sensed normal is the true one.
  for (std::size_t i = 0; i < grad.size(); ++i)
    EXPECT_NEAR(-grad[i].normalized().dot(contacts[i].normal), 1.0, 1e-9);
  // The true first-order clearance change of each obstacle along a move.
  auto worst_change = [&](const Vector2d& d) {
    double w = 1e300;
    for (const Vector2d& g : grad) w = std::min(w, g.dot(d));
    return w;
  };
  for (LocalDirection dir : {LocalDirection::kLeft, LocalDirection::kRight}) {
    const StepChoice ch = choose_step(contacts, dir, p);
    ASSERT_TRUE(ch.has_contact);
    EXPECT_FALSE(ch.blocked);
    // Paper: "left" moves towards A (along the Type III tangent AF), "right" towards D
    // (along the Type I tangent CD).
    EXPECT_EQ(ch.chosen, dir == LocalDirection::kLeft ? 2 : 0);
    // The chosen move brings no obstacle closer (to first order in the TRUE C-space)...
    EXPECT_GT(worst_change(ch.direction), -1e-6);
    // ... while each of the other candidate moves (B, C or E, F) penetrates some obstacle.
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (static_cast<int>(i) == ch.chosen) continue;
      EXPECT_LT(worst_change(oriented_tangent(contacts[i].normal, dir)), -1e-3) << i;
    }
  }
}

TEST(StepPlanner, RotationSignConvention) {
  PlannerParams p;                               // Kp = 10 deg/V, reference 3 V
  const Contact below{Vector2d(0, -1), 2.5, 0};  // obstacle below the point, too close
  // The paper's example: Vs = 2.5 V gives Rot = +5 deg.
  EXPECT_DOUBLE_EQ(rotation_deg(2.5, p), 5.0);
  for (LocalDirection dir : {LocalDirection::kLeft, LocalDirection::kRight}) {
    const StepChoice ch = choose_step(std::span<const Contact>(&below, 1), dir, p);
    // Moving along the tangent; the obstacle is on the right for left, on the left for right.
    const double side = ch.tangent.x() * below.normal.y() - ch.tangent.y() * below.normal.x();
    EXPECT_LT(dir == LocalDirection::kLeft ? side : -side, 0);
    // Too close: the step turns away from the obstacle by 5 deg; ccw for left, cw for right.
    EXPECT_LT(ch.direction.dot(below.normal), 0);
    const double turn =
        std::atan2(ch.tangent.x() * ch.direction.y() - ch.tangent.y() * ch.direction.x(),
                   ch.tangent.dot(ch.direction)) *
        180 / kPi;
    EXPECT_NEAR(turn, dir == LocalDirection::kLeft ? 5.0 : -5.0, 1e-9);
    // Too far (3.5 V): it turns towards the obstacle.
    const Contact far{below.normal, 3.5, 0};
    EXPECT_GT(choose_step(std::span<const Contact>(&far, 1), dir, p).direction.dot(below.normal),
              0);
  }
  // Clipping.
  p.max_rotation_deg = 30;
  EXPECT_DOUBLE_EQ(rotation_deg(-10.0, p), 30.0);
  EXPECT_DOUBLE_EQ(rotation_deg(10.0, p), -30.0);
}

TEST(StepPlanner, ConcaveCornerAndWedge) {
  const PlannerParams p;
  // Wall below (N = -y) and wall ahead (N = +x): for left the move goes up the wall ahead.
  const Contact corner[] = {{Vector2d(0, -1), 3.0, 0}, {Vector2d(1, 0), 3.0, 1}};
  const StepChoice ch = choose_step(corner, LocalDirection::kLeft, p);
  EXPECT_EQ(ch.chosen, 1);
  EXPECT_NEAR(ch.direction.y(), 1.0, 1e-12);
  // Normals spanning more than 180 deg: nothing is free.
  const Contact wedge[] = {
      {Vector2d(0, -1), 3.0, 0}, {Vector2d(1, 0), 3.0, 1}, {Vector2d(-0.6, 0.8), 3.0, 2}};
  EXPECT_TRUE(choose_step(wedge, LocalDirection::kLeft, p).blocked);
  EXPECT_FALSE(choose_step({}, LocalDirection::kLeft, p).has_contact);
}

TEST(StepPlanner, VelocityBytes) {
  PlannerParams p;  // 0.25 deg/s per count, 20 deg/s limit
  auto b = velocity_bytes(Vector2d(1, 0), 20, p);
  EXPECT_EQ(b.joint1, 80);
  EXPECT_EQ(b.joint2, 0);
  b = velocity_bytes(Vector2d(-0.6, 0.8), 20, p);  // 12 and 16 deg/s
  EXPECT_EQ(b.joint1, -48);
  EXPECT_EQ(b.joint2, 64);
  b = velocity_bytes(Vector2d(0.6, 0.8), 100, p);  // speed limit
  EXPECT_EQ(b.joint1, 48);
  EXPECT_EQ(b.joint2, 64);
  b = velocity_bytes(Vector2d(0.6, -0.8), 0.1, p);  // 0.06, 0.08 deg/s: below one count
  EXPECT_EQ(b.joint1, 0);
  EXPECT_EQ(b.joint2, 0);
  b = velocity_bytes(Vector2d(0.6, -0.8), 1.0, p);  // 0.6/0.25 = 2.4 -> 2, -3.2 -> -3
  EXPECT_EQ(b.joint1, 2);
  EXPECT_EQ(b.joint2, -3);
  p.max_speed_deg_s = 100;  // 100 deg/s = 400 counts: saturates, direction kept
  b = velocity_bytes(Vector2d(0.6, -0.8), 100, p);
  EXPECT_EQ(b.joint2, -127);
  EXPECT_EQ(b.joint1, 95);  // 127 * 0.75 = 95.25
  b = velocity_bytes(Vector2d(0, 0), 20, p);
  EXPECT_EQ(b.joint1, 0);
}

// Two pairs seeing the same C-space wall (twins: same normal) must count as one surface:
// a follower that starts too far (or too close) settles at the following distance of the
// NEARER pair, wherever the pairs are listed. Reference: the wall x = 0 and an ideal
// sensor law Vs(d) = 3 + 2 (d - f) / (R - f) V, so the nearer pair reads 3 V at d = f.
TEST(StepPlanner, TwinContactsSettleAtTheFollowingDistance) {
  const PlannerParams p;                            // Kp = 10 deg/V
  const double f = 2.0, range = 6.0, offset = 0.7;  // deg; the far pair reads d + offset
  auto vs = [&](double d) { return std::clamp(3 + 2 * (d - f) / (range - f), 0.0, 5.0); };
  for (double d0 : {1.0, 2.6, 4.5})
    for (bool far_first : {true, false}) {
      double d = d0, min_d = d0;  // distance of the nearer pair to the wall, deg
      for (int k = 0; k < 1000; ++k) {
        const Contact near_pair{Vector2d(1, 0), vs(d), 0},
            far_pair{Vector2d(1, 0), vs(d + offset), 1};
        const Contact list[2] = {far_first ? far_pair : near_pair,
                                 far_first ? near_pair : far_pair};
        const StepChoice ch = choose_step(list, LocalDirection::kLeft, p);
        ASSERT_TRUE(ch.has_contact);
        ASSERT_FALSE(ch.blocked);
        d -= 0.1 * ch.direction.x();  // the obstacle is at +x
        min_d = std::min(min_d, d);
      }
      EXPECT_NEAR(d, f, 0.05) << "start " << d0 << " far pair first " << far_first;
      EXPECT_GE(min_d, std::min(d0, f) - 0.02) << "start " << d0;  // never closer than needed
    }
  // A contact that is not a twin (its tangent line differs by more than the crossing
  // tolerance) still vetoes a rotation that would cross its tangent, when it is near
  // enough for the crossing rate (0.087 here): with a look-ahead of 20 V and no rate floor
  // the 4.5 V pair (margin 1.5 V <= 20 x 0.087) vetoes; with the default 0.75 V it does not,
  // nor with a 20 V look-ahead at the default veto_min_rate (0.087 < 0.25: a slant).
  const double g = -5 * kPi / 180;
  const Contact pair[2] = {{Vector2d(1, 0), 4.0, 0}, {Vector2d(std::cos(g), std::sin(g)), 4.5, 1}};
  EXPECT_FALSE(is_twin(pair[0], pair[1], p.crossing_tolerance));
  PlannerParams wide = p;
  wide.veto_lookahead_v = 20;
  EXPECT_FALSE(choose_step(pair, LocalDirection::kLeft, wide).rotation_dropped);
  wide.veto_min_rate = 0;
  const StepChoice ch = choose_step(pair, LocalDirection::kLeft, wide);
  EXPECT_EQ(ch.chosen, 0);
  EXPECT_TRUE(ch.rotation_dropped);
  EXPECT_LE(ch.direction.dot(pair[1].normal), p.crossing_tolerance);
  EXPECT_FALSE(choose_step(pair, LocalDirection::kLeft, p).rotation_dropped);
  // Twin geometry: same line within the tolerance, pointing the same way.
  const Contact a{Vector2d(0, 1), 3, 0};
  EXPECT_TRUE(is_twin(a, Contact{Vector2d(0.015, 1).normalized(), 4, 1}, 0.02));
  EXPECT_FALSE(is_twin(a, Contact{Vector2d(0.03, 1).normalized(), 4, 1}, 0.02));
  EXPECT_FALSE(is_twin(a, Contact{Vector2d(0, -1), 4, 1}, 0.02));
}

// A passage: the wall followed is below (N = -y, at the reference), the far wall above
// converges on the way ahead (its normal tilted towards the motion). The far wall vetoes
// the move along the near wall only once its margin to the reference is within
// veto_lookahead_v times the rate at which that move approaches it; with an unbounded
// look-ahead (the paper's rule, every sensed contact vetoes) the follower turns back.
TEST(StepPlanner, FarWallOfAPassageVetoesOnlyWhenNearForItsSlant) {
  PlannerParams p;  // veto_lookahead_v = 0.75 V
  const Contact near_wall{Vector2d(0, -1), 3.0, 0};
  for (double slant_deg : {5.0, 17.0, 30.0, 60.0})
    for (double far_vs : {3.1, 3.4, 3.8, 4.3, 4.9}) {
      const double a = slant_deg * kPi / 180;
      const Contact far_wall{Vector2d(std::sin(a), std::cos(a)), far_vs, 1};
      const Contact list[2] = {far_wall, near_wall};
      // Moving along the near wall (+x) approaches the far one at rate sin(a) per unit.
      const double rate = std::sin(a);
      // The far wall's Vs, extrapolated over the look-ahead at that rate, reaches the
      // reference: it is in the way.
      // A far wall (Vs > reference) only when approached at d . N >= veto_min_rate.
      const bool expect_veto = rate > p.crossing_tolerance && rate >= p.veto_min_rate &&
                               far_vs - p.veto_lookahead_v * rate <= 3.0;
      const StepChoice ch = choose_step(list, LocalDirection::kLeft, p);
      ASSERT_TRUE(ch.has_contact);
      if (expect_veto) {
        EXPECT_EQ(ch.chosen, 0) << slant_deg << " deg, " << far_vs
                                << " V";  // turns with the far wall
        EXPECT_LT(ch.tangent.x(), 0.9);
      } else {
        EXPECT_EQ(ch.chosen, 1) << slant_deg << " deg, " << far_vs
                                << " V";  // on along the near wall
        EXPECT_NEAR(ch.tangent.x(), 1.0, 1e-12);
      }
      PlannerParams paper = p;  // the paper's literal rule: every sensed contact vetoes
      paper.veto_lookahead_v = 1e9;
      paper.veto_min_rate = 0;
      EXPECT_EQ(choose_step(list, LocalDirection::kLeft, paper).chosen, 0);
    }
}

// The look-ahead is a time to reach the following distance: a far wall seen by a pair of
// small lever (near J1: few mm per rad) is as far away in C-space as one seen by a pair of
// large lever at a margin larger by the levers' ratio. Below veto_lever_ref_m, walls at
// the same margin / lever get the same decision; a smaller lever never vetoes where a
// larger one at the same margin does not; levers at or above the reference (and unknown
// levers, 0) keep the look-ahead in volts.
TEST(StepPlanner, FarWallLookAheadScalesWithThePairsLever) {
  PlannerParams p;  // veto_lever_ref_m = 0.5 m
  ASSERT_GT(p.veto_lever_ref_m, 0);
  const Contact near_wall{Vector2d(0, -1), 3.0, 0};
  auto vetoed = [&](double slant_deg, double vs, double lever) {
    const double a = slant_deg * kPi / 180;
    const Contact far_wall{Vector2d(std::sin(a), std::cos(a)), vs, 1, lever};
    const Contact list[2] = {far_wall, near_wall};
    return choose_step(list, LocalDirection::kLeft, p).chosen == 0;
  };
  int vetoes_at_ref = 0, vetoes_small = 0;
  for (double slant_deg : {30.0, 60.0, 89.0})
    for (double margin : {0.05, 0.1, 0.2, 0.4, 0.6, 0.7}) {
      const bool at_ref = vetoed(slant_deg, 3.0 + margin, p.veto_lever_ref_m);
      EXPECT_EQ(vetoed(slant_deg, 3.0 + margin, 0.0), at_ref);  // unknown lever
      EXPECT_EQ(vetoed(slant_deg, 3.0 + margin, 2.0), at_ref);  // above the reference
      vetoes_at_ref += at_ref;
      for (double lever : {0.05, 0.1, 0.25}) {
        const bool small = vetoed(slant_deg, 3.0 + margin * lever / p.veto_lever_ref_m, lever);
        EXPECT_EQ(small, at_ref) << slant_deg << " deg, margin " << margin << " V, lever "
                                 << lever;  // the same time to reach it
        if (!at_ref) EXPECT_FALSE(vetoed(slant_deg, 3.0 + margin, lever));
        vetoes_small += vetoed(slant_deg, 3.0 + margin, lever);
      }
    }
  // Both kinds of decision occur, and at the same margin small levers veto less.
  EXPECT_GT(vetoes_at_ref, 0);
  EXPECT_LT(vetoes_at_ref, 18);
  EXPECT_LT(vetoes_small, 3 * vetoes_at_ref);
}

// A parallel corridor: both walls' tangents cross nothing; the nearer wall (lower Vs) is
// the one followed, whatever the contact order.
TEST(StepPlanner, NearerWallOfAParallelCorridorIsFollowed) {
  const PlannerParams p;
  const Contact below{Vector2d(0, -1), 3.0, 0}, above{Vector2d(0, 1), 4.0, 1};
  for (bool above_first : {true, false}) {
    const Contact list[2] = {above_first ? above : below, above_first ? below : above};
    const StepChoice ch = choose_step(list, LocalDirection::kLeft, p);
    EXPECT_FALSE(ch.blocked);
    EXPECT_NEAR(ch.tangent.x(), 1.0, 1e-12) << above_first;  // along the lower wall, +x
    const Contact swapped[2] = {Contact{below.normal, 4.0, 0}, Contact{above.normal, 3.0, 1}};
    EXPECT_NEAR(choose_step(swapped, LocalDirection::kLeft, p).tangent.x(), -1.0, 1e-12);
  }
}

// Continuity: the follower stays with the wall it followed at the last step when the
// other wall of a corridor comes nearer (it drifted off centre); without a followed wall,
// or with continuity off, the nearer wall wins.
TEST(StepPlanner, FollowedWallIsKeptWhenTheOtherComesNearer) {
  PlannerParams p;  // follow_continuity_deg = 90
  const Contact below{Vector2d(0, -1), 3.6, 0}, above{Vector2d(0, 1), 3.3, 1};
  const Contact list[2] = {above, below};
  EXPECT_NEAR(choose_step(list, LocalDirection::kLeft, p, below.normal).tangent.x(), 1.0, 1e-12);
  // The followed wall's normal turning round a convex corner (60 deg off) still counts.
  const Vector2d turned(std::sin(kPi / 3), -std::cos(kPi / 3));
  EXPECT_EQ(choose_step(list, LocalDirection::kLeft, p, turned).chosen, 1);
  EXPECT_NEAR(choose_step(list, LocalDirection::kLeft, p).tangent.x(), -1.0, 1e-12);
  p.follow_continuity_deg = 0;
  EXPECT_NEAR(choose_step(list, LocalDirection::kLeft, p, below.normal).tangent.x(), -1.0, 1e-12);
  // Continuity orders the candidates; it never overrides a veto: the followed wall's
  // tangent runs into a near wall ahead (a concave corner), so the follower turns with it.
  const Contact ahead{Vector2d(1, 0), 3.0, 2};
  const Contact corner[2] = {below, ahead};
  const StepChoice ch = choose_step(corner, LocalDirection::kLeft, PlannerParams{}, below.normal);
  EXPECT_EQ(ch.chosen, 1);
  EXPECT_NEAR(ch.tangent.y(), 1.0, 1e-12);
}

}  // namespace
}  // namespace skinsim::controller
