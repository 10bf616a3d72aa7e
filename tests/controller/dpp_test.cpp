// DPP (Bug2 for the configuration point) on random C-space worlds with an ideal proximity
// sensor (grid_world.h): it must reach the target exactly when the flood fill says it is
// reachable, say unreachable otherwise, always terminate, never touch an obstacle, and (on
// the rectangle) stay within Bug2's bound  path <= D + sum_i n_i p_i / 2.
//
// Bound bookkeeping: the follower sees obstacles closer than its sensor range as one, so
// an obstacle i is an 8-connected component of the cells within the sensor range of the
// obstacle cells; the one touching the rectangle's edge (with the outside) is the outer
// obstacle. p_i is the staircase length of its cells' boundary with free cells, plus
// 2 pi (d0 + 1) per original component in it (the point follows an offset contour at
// distance d0; offsetting a polygon by d adds at most 2 pi d to its perimeter), plus
// 4 x range per bridge between merged components. n_i counts the M-line's crossings of the set
// within d0 + 0.25 cells of the component (where a hit can happen), sampled every 0.05 cells. When
// T is inside an obstacle n_i is odd and the point goes round that obstacle once in full:
// the bound uses ceil(n_i / 2) p_i, which equals n_i p_i / 2 for even n_i.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>

#include "grid_world.h"
#include "skinsim/controller/dpp.h"

namespace skinsim::controller {
namespace {

using Eigen::Vector2d;
using test::GridWorld;
using test::IdealSensor;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kN = 180;
constexpr double kFollow = 1.0, kRange = 2.5, kStep = 0.25;  // cells
constexpr int kStepCap = 60000;

struct Setup {
  double cell_deg, lo_deg;
  bool torus;
};
const Setup kRect{1.0, -90.0, false};
const Setup kTorus{2.0, -180.0, true};

PlannerParams grid_params(const Setup& s, const char* dir = "left") {
  PlannerParams p;
  p.torus = s.torus;
  p.local_direction = *value_of(kLocalDirectionNames, dir);
  p.theta1_min_deg = p.theta2_min_deg = s.lo_deg;
  p.theta1_max_deg = p.theta2_max_deg = s.lo_deg + kN * s.cell_deg;
  p.target_tolerance_deg = 0.5 * s.cell_deg;
  p.mline_tolerance_deg = 0.25 * s.cell_deg;
  p.hit_return_tolerance_deg = 1.0 * s.cell_deg;
  p.limit_follow_deg = kFollow * s.cell_deg;
  p.limit_sense_deg = kRange * s.cell_deg;
  p.stop_radius_deg = s.cell_deg;
  p.hit_return_window_deg = 4 * s.cell_deg;
  // Pure Bug2, whose bound is asserted: the capture leave near T (a new M-line from where
  // the follower passes T) is a physical-loop measure outside Bug2's accounting; it is
  // checked through the co-simulation on generated worlds (worlds_ci_planning).
  p.target_capture_deg = 0;
  return p;
}

struct Outcome {
  DppMode mode = DppMode::kMoveToTarget;
  int steps = 0;
  double path = 0;  // cells
  bool collided = false;
  double min_clearance = 1e300;
  int hits = 0, leaves = 0;
  Vector2d final_pos = Vector2d::Zero();  // cells, lifted
};

// Runs the DPP from S to T (cell units) in world w.
Outcome run(const GridWorld& w, const Setup& su, const Vector2d& s, const Vector2d& t,
            const char* dir = "left", bool dump_this = false) {
  const PlannerParams p = grid_params(su, dir);
  const Dpp dpp(p);
  const IdealSensor sensor(w, kFollow, kRange);
  auto rad = [&](const Vector2d& u) -> Vector2d {
    return (Vector2d::Constant(su.lo_deg) + u * su.cell_deg) * kDeg;
  };
  DppState st = dpp.start(rad(s), rad(t));
  Outcome o;
  Vector2d pos = s;
  // Debugging aid: SKINSIM_DPP_DUMP_SEED=<seed> SKINSIM_DPP_DUMP=<file> SKINSIM_DPP_WORLD=<file>
  // write that world's path (cell units) with the DPP state, and its obstacle cells, S, T.
  std::FILE* dump = dump_this ? std::fopen(std::getenv("SKINSIM_DPP_DUMP"), "w") : nullptr;
  for (o.steps = 0; o.steps < kStepCap; ++o.steps) {
    const std::vector<Contact> contacts = sensor.sense(pos);
    const DppOutput out = dpp.update(st, rad(pos), contacts);
    if (dump)
      std::fprintf(dump, "%g %g %d %zu %d %d %u %d %g %g\n", pos.x(), pos.y(),
                   static_cast<int>(out.mode), contacts.size(), out.step.chosen, st.pattern,
                   st.tried, st.reversed ? 1 : 0, st.hit.x() / kDeg, st.hit.y() / kDeg);
    if (out.mode == DppMode::kReached || out.mode == DppMode::kUnreachable) break;
    pos += kStep * out.direction;
    o.path += kStep * out.direction.norm();
    const double c = w.clearance(pos, 2);
    o.min_clearance = std::min(o.min_clearance, c);
    if (w.occ_at(pos) || (!w.torus() && c <= 0)) o.collided = true;
  }
  if (dump) std::fclose(dump);
  o.final_pos = pos;
  o.mode = st.mode;
  o.hits = st.hits;
  o.leaves = st.leaves;
  return o;
}

// Bug2's bound for the M-line S-T (rectangle), see the file comment.
double bug2_bound(const GridWorld& w, const Vector2d& s, const Vector2d& t) {
  const int n = w.n();
  auto idx = [&](int x, int y) { return static_cast<std::size_t>(y * n + x); };
  // Distance of each cell centre to the obstacles (and the rectangle's edge).
  std::vector<double> dist(static_cast<std::size_t>(n * n));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) dist[idx(x, y)] = w.centre_clearance(x, y);
  // Obstacles as the follower sees them: 8-connected components of the cells within the
  // sensor range of an obstacle (obstacles closer than that merge); the one touching the
  // rectangle's edge is the outer obstacle, id 0.
  std::vector<int> id(static_cast<std::size_t>(n * n), -1);
  std::vector<int> members;  // original 8-connected obstacle components per merged id
  int next = 1;
  bool outer_seen = false;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      if (dist[idx(x, y)] > kRange || id[idx(x, y)] >= 0) continue;
      std::vector<std::pair<int, int>> stack{{x, y}}, comp;
      bool edge = false;
      id[idx(x, y)] = next;
      while (!stack.empty()) {
        auto [cx, cy] = stack.back();
        stack.pop_back();
        comp.emplace_back(cx, cy);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= n || ny >= n) {
              edge = true;
              continue;
            }
            if (dist[idx(nx, ny)] > kRange || id[idx(nx, ny)] >= 0) continue;
            id[idx(nx, ny)] = next;
            stack.emplace_back(nx, ny);
          }
      }
      if (edge) {
        for (auto [cx, cy] : comp) id[idx(cx, cy)] = 0;
        outer_seen = true;
      }
      ++next;
    }
  (void)outer_seen;
  auto mid = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= n || y >= n) return 0;
    return id[idx(x, y)];
  };
  // Member count: original obstacle components (8-connected cells) per merged id.
  std::map<int, int> count;
  {
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(n * n), 0);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (!w.occ(x, y) || seen[idx(x, y)]) continue;
        ++count[mid(x, y)];
        std::vector<std::pair<int, int>> stack{{x, y}};
        seen[idx(x, y)] = 1;
        while (!stack.empty()) {
          auto [cx, cy] = stack.back();
          stack.pop_back();
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = cx + dx, ny = cy + dy;
              if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
              if (!w.occ(nx, ny) || seen[idx(nx, ny)]) continue;
              seen[idx(nx, ny)] = 1;
              stack.emplace_back(nx, ny);
            }
        }
      }
  }
  std::map<int, double> perim;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      if (w.occ(x, y)) continue;
      const int nb[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (auto& c : nb)
        if (w.occ(c[0], c[1])) perim[mid(c[0], c[1])] += 1;
    }
  const double dn = kFollow + 0.25;
  std::map<int, int> crossings;
  std::map<int, bool> inside;
  const double len = (t - s).norm();
  const int samples = static_cast<int>(len / 0.05) + 1;
  for (int k = 0; k <= samples; ++k) {
    const Vector2d q = s + (t - s) * (static_cast<double>(k) / samples);
    std::map<int, double> d;
    const int cx = w.cell_of(q.x()), cy = w.cell_of(q.y());
    for (int y = cy - 3; y <= cy + 3; ++y)
      for (int x = cx - 3; x <= cx + 3; ++x) {
        if (!w.occ(x, y)) continue;
        const double ddx = std::max({x - q.x(), 0.0, q.x() - (x + 1)});
        const double ddy = std::max({y - q.y(), 0.0, q.y() - (y + 1)});
        const int l = mid(x, y);
        const double e = std::sqrt(ddx * ddx + ddy * ddy);
        if (!d.count(l) || e < d[l]) d[l] = e;
      }
    const double edge = std::min({q.x(), n - q.x(), q.y(), n - q.y()});
    if (!d.count(0) || edge < d[0]) d[0] = edge;
    for (auto& [l, p] : perim) {
      (void)p;
      const bool in = d.count(l) && d[l] <= dn;
      if (in != inside[l]) ++crossings[l];
      inside[l] = in;
    }
  }
  double bound = len;
  for (auto& [l, p] : perim) {
    const int m = std::max(1, count[l]);
    const double contour = p + m * 2 * std::numbers::pi * (kFollow + 1) + (m - 1) * 4 * kRange;
    bound += (crossings[l] + 1) / 2 * contour;
  }
  return bound;
}

struct Tally {
  int accepted = 0, rejected = 0, reachable = 0, unreachable = 0, target_in_obstacle = 0;
  int wrong = 0, capped = 0, collided = 0, bound_violations = 0, max_steps = 0;
  double worst_ratio = 0, min_clearance = 1e300;
  std::uint64_t worst_seed = 0;
  double worst_excess = 0;  // (path - D) / (bound - D) over worlds with a detour
};

// One random world: generate, pick S and T, decide reachability, run, check.
bool random_world(std::uint64_t seed, const Setup& su, Tally& tally) {
  Rng rng(seed, su.torus ? "dpp_torus_world" : "dpp_rect_world");
  GridWorld w(kN, su.torus);
  w.generate(rng);
  auto pick_free = [&](Vector2d& out) {
    for (int k = 0; k < 2000; ++k) {
      const int x = static_cast<int>(rng.below(kN)), y = static_cast<int>(rng.below(kN));
      const Vector2d c(x + 0.5 + rng.uniform(-0.25, 0.25), y + 0.5 + rng.uniform(-0.25, 0.25));
      if (w.centre_clearance(x, y) >= 3.0) {
        out = c;
        return true;
      }
    }
    return false;
  };
  Vector2d s, t;
  if (!pick_free(s)) return false;
  // With a ring, put S or T inside it half of the time (if that spot is free).
  if (w.has_ring() && rng.uniform() < 0.5) {
    const Vector2d c = w.ring_centre() + Vector2d(rng.uniform(-3, 3), rng.uniform(-3, 3));
    if (!w.torus()) {
      const Vector2d cc = c.cwiseMax(Vector2d(1, 1)).cwiseMin(Vector2d(kN - 1, kN - 1));
      if (w.clearance(cc) >= 3.0) s = cc;
    } else if (w.clearance(c) >= 3.0) {
      s = c;
    }
  }
  const bool t_in_obstacle = rng.uniform() < 0.15;
  if (t_in_obstacle) {
    bool found = false;
    for (int k = 0; k < 2000 && !found; ++k) {
      const int x = static_cast<int>(rng.below(kN)), y = static_cast<int>(rng.below(kN));
      if (w.occ(x, y)) t = Vector2d(x + 0.5, y + 0.5), found = true;
    }
    if (!found) return false;
  } else if (!pick_free(t)) {
    return false;
  }
  if ((t - s).norm() < 10) return false;
  // The oracle: plain flood fill of free cells; the world is used only if the verdict is
  // the same when the free space is eroded by the sensor range (so that the following
  // distance cannot change the answer).
  const auto plain = w.flood(w.cell_of(s.x()), w.cell_of(s.y()), 0.0);
  const bool reachable = w.seen(plain, w.cell_of(t.x()), w.cell_of(t.y()));
  if (!t_in_obstacle) {
    const auto eroded = w.flood(w.cell_of(s.x()), w.cell_of(s.y()), kRange);
    if (w.seen(eroded, w.cell_of(t.x()), w.cell_of(t.y())) != reachable) {
      ++tally.rejected;
      return false;
    }
  }
  ++tally.accepted;
  (reachable ? tally.reachable : tally.unreachable)++;
  tally.target_in_obstacle += t_in_obstacle;
  const bool dump = std::getenv("SKINSIM_DPP_DUMP_SEED") && std::getenv("SKINSIM_DPP_DUMP") &&
                    std::getenv("SKINSIM_DPP_WORLD") &&
                    std::strtoull(std::getenv("SKINSIM_DPP_DUMP_SEED"), nullptr, 10) == seed;
  if (dump) {  // debugging aid: the obstacle cells
    std::FILE* f = std::fopen(std::getenv("SKINSIM_DPP_WORLD"), "w");
    for (int y = 0; y < kN; ++y)
      for (int x = 0; x < kN; ++x)
        if (w.occ(x, y)) std::fprintf(f, "%d %d\n", x, y);
    std::fprintf(f, "\n\n%g %g\n%g %g\n", s.x(), s.y(), t.x(), t.y());
    std::fclose(f);
  }
  const Outcome o = run(w, su, s, t, "left", dump);
  tally.max_steps = std::max(tally.max_steps, o.steps);
  tally.min_clearance = std::min(tally.min_clearance, o.min_clearance);
  const DppMode expected = reachable ? DppMode::kReached : DppMode::kUnreachable;
  if (o.steps >= kStepCap) ++tally.capped;
  if (o.collided) ++tally.collided;
  if (o.mode != expected) ++tally.wrong;
  EXPECT_EQ(dpp_mode_name(o.mode), std::string(dpp_mode_name(expected)))
      << "seed " << seed << " S=" << s.transpose() << " T=" << t.transpose() << " steps=" << o.steps
      << " hits=" << o.hits << " leaves=" << o.leaves;
  EXPECT_FALSE(o.collided) << "seed " << seed;
  if (!su.torus) {
    const double bound = bug2_bound(w, s, t);
    if (o.path / bound > tally.worst_ratio)
      tally.worst_ratio = o.path / bound, tally.worst_seed = seed;
    if (o.path > bound) ++tally.bound_violations;
    const double d = (t - s).norm();
    if (bound > d + 1e-9 && o.hits > 0)
      tally.worst_excess = std::max(tally.worst_excess, (o.path - d) / (bound - d));
    EXPECT_LE(o.path, bound) << "seed " << seed;
  }
  return true;
}

void report(const char* name, const Tally& t) {
  std::printf(
      "[ dpp ] %s: %d worlds (%d reachable, %d unreachable, %d with T inside an obstacle), %d "
      "rejected as ambiguous; wrong %d, step cap %d, collisions %d, bound violations %d; "
      "worst path/bound %.3f (seed %llu), worst detour/(bound - D) %.3f, min clearance %.2f cells, "
      "max steps %d\n",
      name, t.accepted, t.reachable, t.unreachable, t.target_in_obstacle, t.rejected, t.wrong,
      t.capped, t.collided, t.bound_violations, t.worst_ratio,
      static_cast<unsigned long long>(t.worst_seed), t.worst_excess, t.min_clearance, t.max_steps);
}

// No obstacles: straight along the M-line, no hit.
TEST(Dpp, EmptyRectangleIsAStraightLine) {
  GridWorld w(kN, false);
  w.compute_field(6.0);
  const Vector2d s(20.3, 20.6), t(150.2, 120.7);
  const Outcome o = run(w, kRect, s, t);
  EXPECT_EQ(o.mode, DppMode::kReached);
  EXPECT_EQ(o.hits, 0);
  EXPECT_NEAR(o.path, (t - s).norm(), 0.75);
}

// Torus rule: a band round the torus blocks the short arc (+theta2); the DPP follows the
// band once each way (non-contractible loop), gives that arc up, and reaches T the other
// way round (through the identification theta2 = -180 = 180 deg).
TEST(Dpp, TorusBandIsPassedTheOtherWayRound) {
  GridWorld w(kN, true);
  for (int x = 0; x < kN; ++x)
    for (int y = 80; y < 100; ++y) w.set(x, y, true);
  w.compute_field(6.0);
  const Vector2d s(90.4, 60.3), t(95.6, 120.2);
  const auto fill = w.flood(90, 60, 0.0);
  ASSERT_TRUE(w.seen(fill, 95, 120));
  const Outcome o = run(w, kTorus, s, t);
  EXPECT_EQ(o.mode, DppMode::kReached);
  EXPECT_FALSE(o.collided);
  EXPECT_NEAR(o.final_pos.y(), 120.2 - kN, 1.0);  // arrived through the wrap
  // The same world on a rectangle: the band separates S and T.
  GridWorld r(kN, false);
  for (int x = 0; x < kN; ++x)
    for (int y = 80; y < 100; ++y) r.set(x, y, true);
  r.compute_field(6.0);
  EXPECT_EQ(run(r, kRect, s, t).mode, DppMode::kUnreachable);
}

// Two bands cut the torus into two annuli: T in the other one is unreachable, on all four
// arcs.
TEST(Dpp, TorusTwoBandsUnreachable) {
  GridWorld w(kN, true);
  for (int x = 0; x < kN; ++x)
    for (int y = 40; y < 50; ++y) w.set(x, y, true), w.set(x, y + 90, true);
  w.compute_field(6.0);
  const Vector2d s(30.5, 90.5), t(120.5, 10.5);
  ASSERT_FALSE(w.seen(w.flood(30, 90, 0.0), 120, 10));
  const Outcome o = run(w, kTorus, s, t);
  EXPECT_EQ(o.mode, DppMode::kUnreachable);
  EXPECT_FALSE(o.collided);
}

TEST(Dpp, RandomRectangleWorlds) {
  Tally t;
  for (std::uint64_t seed = 1; t.accepted < 500 && seed < 5000; ++seed)
    random_world(seed, kRect, t);
  report("rectangle", t);
  EXPECT_EQ(t.accepted, 500);
  EXPECT_GT(t.reachable, 100);
  EXPECT_GT(t.unreachable, 50);
  EXPECT_EQ(t.wrong + t.capped + t.collided + t.bound_violations, 0);
}

TEST(Dpp, RandomTorusWorlds) {
  Tally t;
  for (std::uint64_t seed = 1; t.accepted < 300 && seed < 5000; ++seed)
    random_world(seed, kTorus, t);
  report("torus", t);
  EXPECT_EQ(t.accepted, 300);
  EXPECT_GT(t.unreachable, 20);
  EXPECT_EQ(t.wrong + t.capped + t.collided, 0);
}

// The followed surface goes out of view at its convex corner while a far, different
// surface is in view: the follower turns round the corner (the no-contact turn, towards
// the obstacle side) instead of taking the other surface's tangent. A near other surface
// (at the following distance) is followed as before.
TEST(Dpp, LostFollowedSurfaceTurnsRoundItsCorner) {
  PlannerParams p;
  const Dpp dpp(p);
  DppState s = dpp.start(Vector2d(0, 0), Vector2d(1.0, 0));
  const Contact wall_ahead{Vector2d(1, 0), 3.0, 0};  // blocks the M-line: the hit
  DppOutput o = dpp.update(s, Vector2d(0, 0), std::span<const Contact>(&wall_ahead, 1));
  ASSERT_EQ(o.mode, DppMode::kFollow);
  ASSERT_TRUE(o.hit);
  const Vector2d heading = o.direction;  // up the wall (left: wall on the right)
  EXPECT_NEAR(heading.y(), 1.0, 1e-9);
  // The wall is gone; only a far surface facing the other way (up, N = +y) is seen.
  const Contact far_other{Vector2d(0, 1), 4.2, 1};
  const Vector2d pos(0, 0.01);
  DppState lost = s;
  o = dpp.update(lost, pos, std::span<const Contact>(&far_other, 1));
  ASSERT_EQ(o.mode, DppMode::kFollow);
  EXPECT_FALSE(o.step.has_contact);
  // Turned cw (towards the wall side, +x) by lost_contact_turn_rate x 0.01 rad.
  const double turn = std::atan2(heading.x() * o.direction.y() - heading.y() * o.direction.x(),
                                 heading.dot(o.direction));
  EXPECT_NEAR(turn, -p.lost_contact_turn_rate * 0.01, 1e-9);
  // The same surface at the following distance is taken.
  const Contact near_other{Vector2d(0, 1), 3.0, 1};
  DppState near = s;
  o = dpp.update(near, pos, std::span<const Contact>(&near_other, 1));
  EXPECT_TRUE(o.step.has_contact);
  EXPECT_NEAR(o.direction.x(), -1.0, 1e-9);
  // With continuity off, the far surface's tangent is taken too (the earlier rule).
  p.follow_continuity_deg = 0;
  const Dpp off(p);
  DppState s_off = off.start(Vector2d(0, 0), Vector2d(1.0, 0));
  off.update(s_off, Vector2d(0, 0), std::span<const Contact>(&wall_ahead, 1));
  o = off.update(s_off, pos, std::span<const Contact>(&far_other, 1));
  EXPECT_TRUE(o.step.has_contact);
}

// Drives the point along straight runs through the given corners (steps of 0.004 rad), with
// one contact at the following distance whose normal is the run's direction turned cw (the
// obstacle on the right of a "left" follower); stops early when the mode leaves kFollow.
DppMode drive(const Dpp& dpp, DppState& s, const std::vector<Vector2d>& corners) {
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const Vector2d d = corners[k + 1] - corners[k];
    const int n = static_cast<int>(std::ceil(d.norm() / 0.004));
    const Vector2d u = d.normalized();
    const Contact c{Vector2d(u.y(), -u.x()), 3.0, 0};
    for (int i = 1; i <= n; ++i) {
      const DppOutput o =
          dpp.update(s, corners[k] + d * (double(i) / n), std::span<const Contact>(&c, 1));
      if (o.mode != DppMode::kFollow) return o.mode;
    }
  }
  return s.mode;
}

TEST(Dpp, LoopClosingJustBeyondHIsTheReturn) {
  // H at the origin on a wall (N = +x), T inside the obstacle; the loop round it comes back
  // up 3.6 deg (0.063 rad) on the obstacle side of H: outside the 1 deg return tolerance and
  // the +-2 deg gate, across the M-line just beyond H (closer to T) with the way to T vetoed.
  const Dpp dpp{PlannerParams{}};
  DppState s = dpp.start(Vector2d(-0.5, 0), Vector2d(0.25, 0));
  const Contact wall{Vector2d(1, 0), 3.0, 0};
  ASSERT_TRUE(dpp.update(s, Vector2d(0, 0), std::span<const Contact>(&wall, 1)).hit);
  const std::vector<Vector2d> loop = {{0, 0},      {0, 0.3},      {0.5, 0.3},
                                      {0.5, -0.3}, {0.063, -0.3}, {0.063, 0.05}};
  EXPECT_EQ(drive(dpp, s, loop), DppMode::kUnreachable);
  EXPECT_GT(s.path_rad, 2.1);  // ended at the closing crossing, not before
  // 3 windows (9 deg) beyond H it is not the return: following goes on.
  DppState far = dpp.start(Vector2d(-0.5, 0), Vector2d(0.25, 0));
  dpp.update(far, Vector2d(0, 0), std::span<const Contact>(&wall, 1));
  const std::vector<Vector2d> wide = {{0, 0},      {0, 0.3},      {0.5, 0.3},
                                      {0.5, -0.3}, {0.157, -0.3}, {0.157, 0.05}};
  EXPECT_EQ(drive(dpp, far, wide), DppMode::kFollow);
}

// seed 8 world-0073: the arm runs on 2.2 deg past H (up the wall, against the follow
// direction) while the first follow commands take hold, then follows back down through H:
// not a loop round anything (4 deg of path), so not "back at H".
TEST(Dpp, OvershootPastHAndBackIsNotTheReturn) {
  const Dpp dpp{PlannerParams{}};
  DppState s = dpp.start(Vector2d(-0.5, 0), Vector2d(0.9, 0));
  const Contact wall{Vector2d(1, 0), 3.0, 0};
  ASSERT_TRUE(dpp.update(s, Vector2d(0, 0), std::span<const Contact>(&wall, 1)).hit);
  const Vector2d overshoot(-0.03, 0.025);  // 2.2 deg from H
  for (int i = 1; i <= 10; ++i)
    ASSERT_EQ(dpp.update(s, overshoot * (i / 10.0), std::span<const Contact>(&wall, 1)).mode,
              DppMode::kFollow);
  // Back down along the wall, through the gate at H and on.
  for (int i = 1; i <= 40; ++i) {
    const Vector2d pos(0, overshoot.y() - 0.0025 * i);
    ASSERT_EQ(dpp.update(s, pos, std::span<const Contact>(&wall, 1)).mode, DppMode::kFollow)
        << "at " << pos.transpose();
  }
  // A real loop round the wall's obstacle still closes at H (the control).
  DppState loop = dpp.start(Vector2d(-0.5, 0), Vector2d(0.9, 0));
  ASSERT_TRUE(dpp.update(loop, Vector2d(0, 0), std::span<const Contact>(&wall, 1)).hit);
  const std::vector<Vector2d> round = {{0, 0},     {0, -0.3}, {0.5, -0.3},
                                       {0.5, 0.3}, {0, 0.3},  {0, -0.05}};
  EXPECT_EQ(drive(dpp, loop, round), DppMode::kUnreachable);
}

TEST(Dpp, FarSideOfAThinObstacleIsNotTheReturn) {
  // An obstacle 0.08 rad thick: its far side crosses the M-line 4.6 deg beyond H, moving
  // down (the other way from the closing loop's crossing), with the way to T blocked there.
  const Dpp dpp{PlannerParams{}};
  DppState s = dpp.start(Vector2d(-0.5, 0), Vector2d(0.9, 0));
  const Contact wall{Vector2d(1, 0), 3.0, 0};
  ASSERT_TRUE(dpp.update(s, Vector2d(0, 0), std::span<const Contact>(&wall, 1)).hit);
  const std::vector<Vector2d> up_over_down = {{0, 0}, {0, 0.4}, {0.08, 0.4}, {0.08, 0.1}};
  ASSERT_EQ(drive(dpp, s, up_over_down), DppMode::kFollow);
  // Down across y = 0 at x = 0.08 with a second wall ahead (+x) vetoing the way to T.
  const Contact both[2] = {{Vector2d(-1, 0), 3.0, 0}, {Vector2d(1, 0), 3.0, 1}};
  for (int i = 1; i <= 50; ++i) {
    const DppOutput o = dpp.update(s, Vector2d(0.08, 0.1 - 0.004 * i), both);
    ASSERT_EQ(o.mode, DppMode::kFollow) << "at step " << i;
  }
}

TEST(Dpp, DeadEndCorridorIsFollowedOutNotTurnedBackIn) {
  // Into a corridor and back out along its own path (0.01 rad beside it, within the 1 deg
  // tolerance), far from H: the way out, not a closed loop.
  const Dpp dpp{PlannerParams{}};
  DppState out = dpp.start(Vector2d(-0.5, 0), Vector2d(0.9, 0));
  const Contact wall{Vector2d(1, 0), 3.0, 0};
  ASSERT_TRUE(dpp.update(out, Vector2d(0, 0), std::span<const Contact>(&wall, 1)).hit);
  DppState loop = out;
  const std::vector<Vector2d> corridor = {{0, 0}, {0, 0.5}, {0.6, 0.5}, {0.6, 0.51}, {0.1, 0.51}};
  EXPECT_EQ(drive(dpp, out, corridor), DppMode::kFollow);
  EXPECT_FALSE(out.turned_back);
  // Control: round a closed loop onto its own path the same way: turned back.
  const std::vector<Vector2d> closed = {{0, 0},     {0, 0.5},     {0.6, 0.5},  {0.6, 0.8},
                                        {0.3, 0.8}, {0.3, 0.495}, {0.5, 0.495}};
  drive(dpp, loop, closed);
  EXPECT_TRUE(loop.turned_back);
}

// seed 11 world-0013: round the whole boundary from H, the loop comes back onto the M-line
// 3.6 deg beyond H with the way to T free there (the follower keeps a little more than its
// distance in a concave corner), leaves, and meets the same surface again at once. Bug2 from
// that new hit would go round the same boundary again (twice the path); it is the return.
namespace grazing {
// The loop round H's obstacle, then up-left onto the M-line at x = x_cross with a far surface
// (normal (1, 1)/sqrt 2, 4.5 V) in view that does not veto the way to T (+x); returns the leave's
// output.
DppOutput loop_and_leave(const Dpp& dpp, DppState& s, double x_cross) {
  const Contact wall{Vector2d(1, 0), 3.0, 0};
  EXPECT_TRUE(dpp.update(s, Vector2d(0, 0), std::span<const Contact>(&wall, 1)).hit);
  const std::vector<Vector2d> loop = {
      {0, 0}, {0, 0.3}, {0.5, 0.3}, {0.5, -0.3}, {x_cross + 0.015, -0.3}};
  EXPECT_EQ(drive(dpp, s, loop), DppMode::kFollow);
  const Contact far{Vector2d(0.7, 0.7).normalized(), 4.5, 0};
  DppOutput o;
  for (int i = 1; i <= 100 && !o.leave; ++i) {
    const Vector2d pos(x_cross + 0.015 - 0.0002 * i, -0.3 + 0.004 * i);
    o = dpp.update(s, pos, std::span<const Contact>(&far, 1));
    EXPECT_EQ(o.mode, o.leave ? DppMode::kMoveToTarget : DppMode::kFollow)
        << "at " << pos.transpose();
  }
  return o;
}
}  // namespace grazing

TEST(Dpp, GrazingLeaveAtTheClosingCrossingIsTheReturn) {
  const Dpp dpp{PlannerParams{}};
  const Contact near{Vector2d(0.7, 0.7).normalized(), 2.9, 0};
  DppState s = dpp.start(Vector2d(-0.5, 0), Vector2d(0.25, 0));
  ASSERT_TRUE(grazing::loop_and_leave(dpp, s, 0.063).leave);
  const double path_at_leave = s.path_rad;
  const DppOutput o =
      dpp.update(s, s.prev + Vector2d(0.004, 0), std::span<const Contact>(&near, 1));
  EXPECT_TRUE(o.hit);
  EXPECT_EQ(o.mode, DppMode::kUnreachable) << s.reason;
  EXPECT_LT(s.path_rad - path_at_leave, 0.01);
  EXPECT_EQ(s.hit, Vector2d(0, 0));  // H stays the loop's

  // Controls. The way to T free for 3 windows (9 deg) before the surface: a new hit.
  DppState later = dpp.start(Vector2d(-0.5, 0), Vector2d(0.25, 0));
  ASSERT_TRUE(grazing::loop_and_leave(dpp, later, 0.063).leave);
  const double x_leave = later.prev.x();
  for (int i = 1; i <= 39; ++i)
    ASSERT_EQ(dpp.update(later, Vector2d(x_leave + 0.004 * i, 0), {}).mode, DppMode::kMoveToTarget);
  DppOutput o2 = dpp.update(later, Vector2d(x_leave + 0.16, 0), std::span<const Contact>(&near, 1));
  EXPECT_TRUE(o2.hit);
  EXPECT_EQ(o2.mode, DppMode::kFollow);
  // A surface facing another way (a different obstacle across the M-line): a new hit.
  DppState other = dpp.start(Vector2d(-0.5, 0), Vector2d(0.25, 0));
  ASSERT_TRUE(grazing::loop_and_leave(dpp, other, 0.063).leave);
  const Contact across{Vector2d(0.6, -0.8), 2.9, 0};
  o2 = dpp.update(other, other.prev + Vector2d(0.004, 0), std::span<const Contact>(&across, 1));
  EXPECT_TRUE(o2.hit);
  EXPECT_EQ(o2.mode, DppMode::kFollow);
  // A leave 9 deg beyond H is not the closing crossing: the re-hit is a new hit.
  DppState beyond = dpp.start(Vector2d(-0.5, 0), Vector2d(0.25, 0));
  ASSERT_TRUE(grazing::loop_and_leave(dpp, beyond, 0.157).leave);
  o2 = dpp.update(beyond, Vector2d(beyond.prev.x() + 0.004, 0), std::span<const Contact>(&near, 1));
  EXPECT_TRUE(o2.hit);
  EXPECT_EQ(o2.mode, DppMode::kFollow);
}
}  // namespace
}  // namespace skinsim::controller
