// DPP where the follower must treat a passage as closed, and with several pairs seeing the
// same surface (twins). A passage narrower than twice the following distance cannot be
// entered at that distance: the follower turns at it and keeps following the merged
// boundary, so a target behind it is (for this follower) unreachable, found in finite time
// and without contact. References are independent of the planner: flood fills of the grid
// (plain, and over cells whose clearance is at least the following distance or the sensor
// range), the cells of the pocket, and the grid's own clearance for collisions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "grid_world.h"
#include "skinsim/controller/dpp.h"

namespace skinsim::controller {
namespace {

using Eigen::Vector2d;
using test::GridWorld;
using test::IdealSensor;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kN = 180;                                      // cells of 1 deg, rectangle
constexpr double kFollow = 1.0, kRange = 2.5, kStep = 0.25;  // cells
constexpr int kStepCap = 60000;

PlannerParams params() {
  PlannerParams p;
  p.theta1_min_deg = p.theta2_min_deg = -90;
  p.theta1_max_deg = p.theta2_max_deg = -90 + kN;
  p.target_tolerance_deg = 0.5;
  p.mline_tolerance_deg = 0.25;
  p.hit_return_tolerance_deg = 1.0;
  p.limit_follow_deg = kFollow;
  p.limit_sense_deg = kRange;
  p.stop_radius_deg = 1.0;
  p.hit_return_window_deg = 4.0;
  return p;
}

// The ideal sensor (contacts nearest first, or farthest first if `reversed`: the step
// planner's choice must not hinge on the order), optionally with a twin for every contact: a
// second pair seeing the same surface from 0.6 cell farther (same normal, higher Vs),
// listed first.
std::vector<Contact> sense(const IdealSensor& s, const Vector2d& pos, bool twins, bool reversed) {
  std::vector<Contact> c = s.sense(pos);
  if (reversed) std::reverse(c.begin(), c.end());
  if (!twins) return c;
  std::vector<Contact> out;
  for (const Contact& k : c) {
    const double vs = k.vs_v + 2 * 0.6 / (kRange - kFollow);
    if (vs < 5) out.push_back(Contact{k.normal, vs, k.id + 100000});
    out.push_back(k);
  }
  return out;
}

struct Outcome {
  DppMode mode = DppMode::kMoveToTarget;
  int steps = 0;
  bool collided = false;
  std::vector<Vector2d> path;  // cells
};

Outcome run(const GridWorld& w, const Vector2d& s, const Vector2d& t, bool twins,
            bool reversed = false) {
  const Dpp dpp(params());
  const IdealSensor sensor(w, kFollow, kRange);
  auto rad = [](const Vector2d& u) -> Vector2d { return (Vector2d::Constant(-90) + u) * kDeg; };
  DppState st = dpp.start(rad(s), rad(t));
  Outcome o;
  Vector2d pos = s;
  for (o.steps = 0; o.steps < kStepCap; ++o.steps) {
    const std::vector<Contact> cs = sense(sensor, pos, twins, reversed);
    const DppOutput out = dpp.update(st, rad(pos), cs);
    if (out.mode == DppMode::kReached || out.mode == DppMode::kUnreachable) break;
    pos += kStep * out.direction;
    o.path.push_back(pos);
    if (w.occ_at(pos) || w.clearance(pos, 2) <= 0) o.collided = true;
  }
  o.mode = st.mode;
  return o;
}

// A square ring [60, 120)^2, 6 cells thick, cut by a slot `top` cells wide through its top
// wall and one `bottom` cells wide through its bottom wall (both centred at x = 90 + shift):
// two C-shaped obstacles facing each other across two passages; T in the pocket between.
GridWorld split_ring(int top, int bottom, int shift) {
  GridWorld w(kN, false);
  for (int y = 60; y < 120; ++y)
    for (int x = 60; x < 120; ++x) {
      const bool wall = x < 66 || x >= 114 || y < 66 || y >= 114;
      const int slot = y >= 114 ? top : bottom, x0 = 90 + shift - slot / 2;
      const bool cut = (y < 66 || y >= 114) && x >= x0 && x < x0 + slot;
      if (wall && !cut) w.set(x, y, true);
    }
  w.compute_field(6.0);
  return w;
}
GridWorld split_ring(int slot) { return split_ring(slot, slot, 0); }

bool in_pocket(const Vector2d& p) { return p.x() > 66 && p.x() < 114 && p.y() > 66 && p.y() < 114; }

TEST(DppPassage, NarrowerThanTwiceTheFollowingDistanceIsClosed) {
  const Vector2d s(20.3, 90.4), t(90.2, 90.3);
  for (bool twins : {false, true}) {
    // One cell < 2 x following distance: closed for the follower.
    const GridWorld narrow = split_ring(1);
    ASSERT_TRUE(narrow.seen(narrow.flood(20, 90, 0.0), 90, 90));       // a point could pass
    ASSERT_FALSE(narrow.seen(narrow.flood(20, 90, kFollow), 90, 90));  // the follower cannot
    const Outcome o = run(narrow, s, t, twins);
    EXPECT_EQ(dpp_mode_name(o.mode), std::string("unreachable")) << "twins " << twins;
    EXPECT_LT(o.steps, kStepCap);
    EXPECT_FALSE(o.collided);
    EXPECT_TRUE(std::none_of(o.path.begin(), o.path.end(), in_pocket)) << "entered the pocket";
    // Eight cells > 2 x sensor range: open, the follower goes in and reaches T.
    const GridWorld wide = split_ring(8);
    ASSERT_TRUE(wide.seen(wide.flood(20, 90, kRange), 90, 90));
    const Outcome ow = run(wide, s, t, twins);
    EXPECT_EQ(dpp_mode_name(ow.mode), std::string("reached")) << "twins " << twins;
    EXPECT_FALSE(ow.collided);
  }
}

// Brute force over a family of split rings: slot widths 1..8 cells (the two slots may
// differ), slots shifted along the walls, S on every side, twins or not. Every run must end
// (no step cap) without contact; the verdict must match the grid where it is decided: both
// slots narrower than twice the following distance (no path with clearance >= the
// following distance): unreachable; a slot at least twice the sensor range wide (a path
// with clearance >= the range): reached.
TEST(DppPassage, SplitRingFamilyTerminates) {
  int runs = 0, decided = 0, wrong = 0, capped = 0, collided = 0, max_steps = 0;
  const Vector2d t(90.2, 90.3);
  const Vector2d starts[] = {
      {20.3, 90.4}, {160.6, 91.2}, {89.4, 20.7}, {92.1, 165.3}, {30.2, 150.8}};
  for (int top = 1; top <= 8; ++top)
    for (int bottom : {1, 3, 8})
      for (int shift : {-12, 0, 9}) {
        GridWorld w = split_ring(top, bottom, shift);
        for (const Vector2d& s : starts)
          for (int variant = 0; variant < 3; ++variant) {  // plain, twins, reversed order
            const bool twins = variant == 1, reversed = variant == 2;
            ++runs;
            const int sx = w.cell_of(s.x()), sy = w.cell_of(s.y());
            const bool closed = !w.seen(w.flood(sx, sy, kFollow), 90, 90);
            const bool open = w.seen(w.flood(sx, sy, kRange), 90, 90);
            const Outcome o = run(w, s, t, twins, reversed);
            max_steps = std::max(max_steps, o.steps);
            capped += o.steps >= kStepCap;
            collided += o.collided;
            EXPECT_LT(o.steps, kStepCap)
                << top << " " << bottom << " " << shift << " " << s.transpose();
            EXPECT_FALSE(o.collided) << top << " " << bottom << " " << shift;
            if (closed || open) {
              ++decided;
              const DppMode expected = open ? DppMode::kReached : DppMode::kUnreachable;
              wrong += o.mode != expected;
              EXPECT_EQ(dpp_mode_name(o.mode), std::string(dpp_mode_name(expected)))
                  << "slots " << top << "/" << bottom << " shift " << shift << " S "
                  << s.transpose() << " twins " << twins;
            }
          }
      }
  std::printf(
      "[ dpp ] split rings: %d runs (%d decided by the grid); wrong %d, step cap %d, "
      "collisions %d, max steps %d\n",
      runs, decided, wrong, capped, collided, max_steps);
}

// The random rectangle worlds of dpp_test.cpp (closed with a radius-3 disk), every contact
// with a twin: the verdict must match the flood fill (worlds where eroding the free space by
// the sensor range changes it are skipped), with no step cap and no contact.
TEST(DppPassage, RandomWorldsWithTwinPairs) {
  int worlds = 0, wrong = 0, capped = 0, collided = 0, max_steps = 0;
  for (std::uint64_t seed = 1; worlds < 150 && seed < 3000; ++seed) {
    Rng rng(seed, "dpp_twin_world");
    GridWorld w(kN, false);
    w.generate(rng);
    auto pick = [&](Vector2d& out) {
      for (int k = 0; k < 2000; ++k) {
        const int x = static_cast<int>(rng.below(kN)), y = static_cast<int>(rng.below(kN));
        if (w.centre_clearance(x, y) >= 3.0) {
          out = Vector2d(x + 0.5 + rng.uniform(-0.25, 0.25), y + 0.5 + rng.uniform(-0.25, 0.25));
          return true;
        }
      }
      return false;
    };
    Vector2d s, t;
    if (!pick(s) || !pick(t) || (t - s).norm() < 10) continue;
    const int sx = w.cell_of(s.x()), sy = w.cell_of(s.y());
    const int tx = w.cell_of(t.x()), ty = w.cell_of(t.y());
    const bool reachable = w.seen(w.flood(sx, sy, 0.0), tx, ty);
    if (w.seen(w.flood(sx, sy, kRange), tx, ty) != reachable) continue;
    ++worlds;
    const Outcome o = run(w, s, t, true);
    const DppMode expected = reachable ? DppMode::kReached : DppMode::kUnreachable;
    max_steps = std::max(max_steps, o.steps);
    capped += o.steps >= kStepCap;
    collided += o.collided;
    wrong += o.mode != expected;
    EXPECT_EQ(dpp_mode_name(o.mode), std::string(dpp_mode_name(expected))) << "seed " << seed;
    EXPECT_FALSE(o.collided) << "seed " << seed;
  }
  std::printf("[ dpp ] twin pairs: %d worlds; wrong %d, step cap %d, collisions %d, max steps %d\n",
              worlds, wrong, capped, collided, max_steps);
  EXPECT_EQ(worlds, 150);
}

}  // namespace
}  // namespace skinsim::controller
