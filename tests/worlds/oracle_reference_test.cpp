// The oracle against independent references: the Lipschitz constant behind its margin on
// random pose pairs, and its labels against a flood fill of the closed-form clearance
// (analytic_world.h, no ODE) on a grid four times finer, for random small worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "analytic_world.h"
#include "skinsim/core/rng.h"
#include "skinsim/core/units.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"
#include "skinsim/worlds/generate.h"
#include "skinsim/worlds/oracle.h"

namespace skinsim::worlds {
namespace {

using testing::AnalyticWorld;
using units::deg_to_rad;

// Union-find flood fill written for this test: a root per cell of the `ok` cells joined
// through 8-neighbours (-1 for cells not ok).
std::vector<int> roots(const std::vector<std::uint8_t>& ok, int n1, int n2) {
  std::vector<int> parent(ok.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int i2 = 0; i2 < n2; ++i2)
    for (int i1 = 0; i1 < n1; ++i1) {
      const int k = i2 * n1 + i1;
      if (!ok[k]) continue;
      for (const auto& [d1, d2] : {std::pair{1, 0}, {0, 1}, {1, 1}, {-1, 1}}) {
        const int j1 = i1 + d1, j2 = i2 + d2;
        if (j1 < 0 || j1 >= n1 || j2 >= n2 || !ok[j2 * n1 + j1]) continue;
        parent[find(k)] = find(j2 * n1 + j1);
      }
    }
  std::vector<int> out(ok.size(), -1);
  for (std::size_t k = 0; k < ok.size(); ++k)
    if (ok[k]) out[k] = find(static_cast<int>(k));
  return out;
}

scenario::Scenario small_range_base() {
  return scenario::load_defaults(
             {"arm.geometry.theta1_min_deg=-20", "arm.geometry.theta1_max_deg=55",
              "arm.geometry.theta2_min_deg=-45", "arm.geometry.theta2_max_deg=40"})
      .scenario;
}

TEST(Lipschitz, ClearanceChangesByAtMostLTimesTheJointMotion) {
  const scenario::Scenario base = scenario::load_defaults().scenario;
  const auto& arm = base.arm.geometry;
  const double L = arm_lipschitz_m(arm);
  EXPECT_GT(L, 0.9);  // the wrist is ~0.87 m out and turns with both joints
  EXPECT_LT(L, 1.0);
  WorldGenParams p;
  p.max_obstacles = 4;
  Rng rng(7, "lipschitz-test");
  double worst_ratio = 0;  // largest |dc| / |dq| seen (closed form)
  int colliding = 0;
  for (std::size_t w = 0; w < 3; ++w) {
    const GeneratedWorld g = generate_world(p, base, 99, w);
    const models::World world(g.world, arm);
    const AnalyticWorld ref(g.world, arm);
    for (int k = 0; k < 1500; ++k) {
      const double a1 = deg_to_rad(rng.uniform(-110, 110)), a2 = deg_to_rad(rng.uniform(-135, 135));
      const double dir = rng.uniform(0, 2 * units::kPi), len = deg_to_rad(rng.uniform(0.01, 3.0));
      const double b1 = a1 + len * std::cos(dir), b2 = a2 + len * std::sin(dir);
      const double ca = world.clearance_m({a1, a2}), cb = world.clearance_m({b1, b2});
      // World's distances (not its penetration depths, which are not Lipschitz: the oracle
      // does not use them) within its accuracy at both ends.
      if (ca > 0 && cb > 0)
        EXPECT_LE(std::abs(ca - cb), L * len + 2 * kClearanceAccuracy_m)
            << g.id << " at (" << a1 << ", " << a2 << ") -> (" << b1 << ", " << b2 << ")";
      else
        ++colliding;
      const double ra = ref.clearance(a1, a2), rb = ref.clearance(b1, b2);
      EXPECT_LE(std::abs(ra - rb), L * len + 1e-12);
      worst_ratio = std::max(worst_ratio, std::abs(ra - rb) / len);
    }
  }
  EXPECT_GT(colliding, 10);         // penetration depths were exercised
  EXPECT_GT(worst_ratio, 0.5 * L);  // and the bound is not vacuous
}

TEST(Oracle, EveryPoseNearASolidCellCollides) {
  const scenario::Scenario base = scenario::load_defaults().scenario;
  const auto& arm = base.arm.geometry;
  WorldGenParams p;
  p.max_obstacles = 4;
  Rng rng(8, "solid-test");
  int solid = 0, tried = 0;
  for (std::size_t w = 0; w < 3; ++w) {
    const GeneratedWorld g = generate_world(p, base, 42, w);
    const models::World world(g.world, arm);
    const AnalyticWorld ref(g.world, arm);
    const double step = g.grid_step_deg, e = oracle_erosion_m(arm, step);
    for (int k = 0; k < 4000; ++k) {
      const double c1 = rng.uniform(-110, 110), c2 = rng.uniform(-135, 135);
      if (!shrunk_arm_meets(world, models::from_degrees(c1, c2), e)) continue;
      ++solid;
      for (int j = 0; j < 5; ++j, ++tried) {  // anywhere in the cell's square
        const double q1 = deg_to_rad(c1 + step * rng.uniform(-0.5, 0.5));
        const double q2 = deg_to_rad(c2 + step * rng.uniform(-0.5, 0.5));
        EXPECT_EQ(ref.clearance(q1, q2), 0.0) << g.id << " near (" << c1 << ", " << c2 << ")";
        EXPECT_TRUE(world.in_collision({q1, q2})) << g.id << " near (" << c1 << ", " << c2 << ")";
      }
    }
  }
  EXPECT_GT(solid, 500);
  EXPECT_GT(tried, 2500);
}

TEST(Oracle, SegmentsBetweenReachCellsKeepTheFollowingDistance) {
  // The reached graph's promise pose by pose: between two 8-neighbour cells of it, every
  // pose is at least f from the obstacles (closed form). Tested where it is tight: cells
  // within 5 mm of the graph's threshold, and their neighbours in the graph.
  const scenario::Scenario base = scenario::load_defaults().scenario;
  const auto& arm = base.arm.geometry;
  WorldGenParams p;
  p.max_obstacles = 4;
  Rng rng(9, "segment-test");
  int tested = 0;
  double tightest = HUGE_VAL;  // smallest clearance - f seen on a segment
  for (std::size_t w = 0; w < 3; ++w) {
    const GeneratedWorld g = generate_world(p, base, 77, w);
    const AnalyticWorld ref(g.world, arm);
    OracleInput in;
    in.following_distance_m = g.following_distance_m;
    in.margin_m = g.margin_m;
    in.limit_margin_deg = g.limit_margin_deg;
    const std::vector<std::uint8_t> reach = reach_cells(g.map, in);
    const auto& m = g.map;
    for (int i2 = 0; i2 < m.n2; ++i2)
      for (int i1 = 0; i1 < m.n1; ++i1) {
        if (!reach[m.index(i1, i2)] ||
            m.clearance_at(i1, i2) > in.following_distance_m + in.margin_m + 0.005)
          continue;
        for (const auto& [d1, d2] :
             {std::pair{1, 0}, {0, 1}, {1, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}, {-1, -1}}) {
          const int j1 = i1 + d1, j2 = i2 + d2;
          if (j1 < 0 || j2 < 0 || j1 >= m.n1 || j2 >= m.n2 || !reach[m.index(j1, j2)]) continue;
          const double u = rng.uniform();
          const double t1 = m.theta1_deg(i1) + u * (m.theta1_deg(j1) - m.theta1_deg(i1));
          const double t2 = m.theta2_deg(i2) + u * (m.theta2_deg(j2) - m.theta2_deg(i2));
          const double c = ref.clearance(deg_to_rad(t1), deg_to_rad(t2));
          tightest = std::min(tightest, c - in.following_distance_m);
          EXPECT_GE(c, in.following_distance_m) << g.id << " at (" << t1 << ", " << t2 << ")";
          ++tested;
        }
      }
  }
  std::printf("segments: %d tested, tightest clearance f + %.4f m\n", tested, tightest);
  EXPECT_GT(tested, 2000);
  EXPECT_LT(tightest, 0.02);  // near f + margin: the test looked where it is tight
}

TEST(Oracle, LabelsAgreeWithAFineClosedFormFloodFill) {
  // Small joint ranges keep a grid four times finer than the oracle's cheap; every world
  // is checked at its own S and T and at 500 random pairs of cells, so the labels near its
  // narrow passages are put to the test too.
  const scenario::Scenario base = small_range_base();
  const auto& arm = base.arm.geometry;
  const double L = arm_lipschitz_m(arm);
  WorldGenParams p;
  p.max_obstacles = 4;
  Rng rng(17, "fine-flood-test");
  int reached = 0, unreachable = 0, own_unreachable = 0;
  for (std::size_t w = 0; w < 8; ++w) {
    const GeneratedWorld g = generate_world(p, base, 5, w);
    const AnalyticWorld ref(g.world, arm);
    const double h = g.grid_step_deg / 4;
    const int n1 = static_cast<int>(std::lround((arm.theta1_max_deg - arm.theta1_min_deg) / h)) + 1;
    const int n2 = static_cast<int>(std::lround((arm.theta2_max_deg - arm.theta2_min_deg) / h)) + 1;
    const double fine_margin = L * deg_to_rad(h) * std::sqrt(2.0) / 2;
    std::vector<std::uint8_t> near_f(static_cast<std::size_t>(n1) * n2), surely_free(near_f.size());
    for (int i2 = 0; i2 < n2; ++i2)
      for (int i1 = 0; i1 < n1; ++i1) {
        const double t1 = arm.theta1_min_deg + i1 * h, t2 = arm.theta2_min_deg + i2 * h;
        const double lim = std::min({t1 - arm.theta1_min_deg, arm.theta1_max_deg - t1,
                                     t2 - arm.theta2_min_deg, arm.theta2_max_deg - t2});
        const double cl = ref.clearance(deg_to_rad(t1), deg_to_rad(t2));
        const std::size_t k = static_cast<std::size_t>(i2) * n1 + i1;
        // A true path at clearance >= f (limit margin kept) passes only such fine cells.
        near_f[k] = cl >= g.following_distance_m - fine_margin &&
                    lim >= g.limit_margin_deg - h * std::sqrt(2.0) / 2;
        // A path through such cells is truly collision-free.
        surely_free[k] = cl >= fine_margin + 1e-9;
      }
    const std::vector<int> near_root = roots(near_f, n1, n2);
    const std::vector<int> free_root = roots(surely_free, n1, n2);
    auto fine = [&](double t1, double t2) {
      return static_cast<std::size_t>(std::lround((t2 - arm.theta2_min_deg) / h)) * n1 +
             static_cast<std::size_t>(std::lround((t1 - arm.theta1_min_deg) / h));
    };
    OracleInput in;
    in.following_distance_m = g.following_distance_m;
    in.margin_m = g.margin_m;
    in.limit_margin_deg = g.limit_margin_deg;
    for (int k = -1; k < 500; ++k) {
      double s1 = g.start_theta1_deg, s2 = g.start_theta2_deg;
      double t1 = g.target_theta1_deg, t2 = g.target_theta2_deg;
      if (k >= 0) {  // random cells of the oracle's grid
        s1 = g.map.theta1_deg(static_cast<int>(rng.below(g.map.n1)));
        s2 = g.map.theta2_deg(static_cast<int>(rng.below(g.map.n2)));
        t1 = g.map.theta1_deg(static_cast<int>(rng.below(g.map.n1)));
        t2 = g.map.theta2_deg(static_cast<int>(rng.below(g.map.n2)));
      }
      const Label l = label_world(g.map, g.solid, models::from_degrees(s1, s2),
                                  models::from_degrees(t1, t2), in)
                          .label;
      const std::size_t a = fine(s1, s2), b = fine(t1, t2);
      if (l == Label::kReached) {
        ++reached;
        EXPECT_TRUE(near_root[a] >= 0 && near_root[a] == near_root[b])
            << g.id << ": (" << s1 << ", " << s2 << ") -> (" << t1 << ", " << t2 << ") reached";
      } else if (l == Label::kUnreachable) {
        ++unreachable;
        own_unreachable += k < 0;
        EXPECT_FALSE(free_root[a] >= 0 && free_root[a] == free_root[b])
            << g.id << ": (" << s1 << ", " << s2 << ") -> (" << t1 << ", " << t2 << ") unreachable";
      }
      if (k < 0) {
        EXPECT_EQ(l, g.label) << g.id;
      }
    }
    EXPECT_GE(ref.clearance(deg_to_rad(g.start_theta1_deg), deg_to_rad(g.start_theta2_deg)),
              g.following_distance_m + g.margin_m - kClearanceAccuracy_m);
    EXPECT_GE(ref.clearance(deg_to_rad(g.target_theta1_deg), deg_to_rad(g.target_theta2_deg)),
              g.following_distance_m + g.margin_m - kClearanceAccuracy_m);
  }
  std::printf("fine flood fill: %d reached, %d unreachable labels checked\n", reached, unreachable);
  EXPECT_GT(reached, 500);
  EXPECT_GT(unreachable, 100);
  EXPECT_GT(own_unreachable, 0);
}

}  // namespace
}  // namespace skinsim::worlds
