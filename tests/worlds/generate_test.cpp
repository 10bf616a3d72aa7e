// The world generator: reproducible per (seed, index), files that load back as the same
// world, S and T with the stated clearance, labels of both kinds with most S-T lines
// blocked, and impossible requests refused.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <regex>
#include <set>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"
#include "skinsim/worlds/generate.h"
#include "skinsim/worlds/world_file.h"

namespace skinsim::worlds {
namespace {

const scenario::Scenario& reference() {
  static const scenario::Scenario s = scenario::load_defaults().scenario;
  return s;
}

// A coarse oracle grid keeps the 50-world statistics test fast; the default is 1 deg.
WorldGenParams coarse() {
  WorldGenParams p;
  p.grid_step_deg = 2.0;
  p.threads = 2;
  return p;
}

TEST(Generate, SameSeedSameBytesAndWorldIIndependentOfTheSet) {
  WorldGenParams p;
  p.threads = 2;
  const std::string a = world_scenario_yaml(generate_world(p, reference(), 11, 3));
  p.threads = 1;
  p.count = 40;
  p.first = 2;
  const std::string b = world_scenario_yaml(generate_world(p, reference(), 11, 3));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, world_scenario_yaml(generate_world(p, reference(), 12, 3)));
  EXPECT_NE(a, world_scenario_yaml(generate_world(p, reference(), 11, 4)));
}

TEST(Generate, FilesLoadAsTheSameWorldWithTheStatedClearance) {
  const WorldGenParams p;
  const double f = units::in_to_m(reference().hardware.optics.nominal_distance_in);
  for (std::size_t i = 0; i < 4; ++i) {
    const GeneratedWorld w = generate_world(p, reference(), 3, i);
    const std::string text = world_scenario_yaml(w);
    const auto r = scenario::load_scenario_from_string(text, w.id + ".yaml");
    ASSERT_TRUE(r.ok()) << scenario::format(r.diagnostics) << "\n" << text;
    scenario::Scenario expect = reference();
    apply_world(w, expect);
    EXPECT_EQ(scenario::to_yaml(r.scenario), scenario::to_yaml(expect)) << text;
    EXPECT_EQ(r.scenario.expect.leg_results, std::vector{leg_outcome_of(w.label)});
    EXPECT_NE(leg_outcome_of(w.label), scenario::LegOutcome::kNone);  // never ambiguous
    EXPECT_NE(text.find("# " + w.id), std::string::npos);
    EXPECT_NE(text.find("seed 3, index " + std::to_string(i)), std::string::npos);
    // S and T inside the limits, at least f + margin from every obstacle (the file's world).
    const models::World world(r.scenario.world, r.scenario.arm.geometry);
    const auto s =
        models::from_degrees(r.scenario.host.start_theta1_deg, r.scenario.host.start_theta2_deg);
    const auto t = models::from_degrees(r.scenario.host.targets.at(0).theta1_deg,
                                        r.scenario.host.targets.at(0).theta2_deg);
    EXPECT_TRUE(world.kinematics().within_limits(s));
    EXPECT_TRUE(world.kinematics().within_limits(t));
    EXPECT_GE(world.clearance_m(s), f + w.margin_m);
    EXPECT_GE(world.clearance_m(t), f + w.margin_m);
    EXPECT_GE(w.world.obstacles.size(), 1u);
    EXPECT_LE(w.world.obstacles.size(), 4u);
  }
}

// Numbers in a generated file are plain YAML 1.1 floats (PyYAML reads "5e-04" as a string):
// every exponent follows a decimal point, and the file loads back to the same numbers.
TEST(Generate, SmallNumbersAreYamlOneOneFloats) {
  GeneratedWorld w = generate_world(WorldGenParams{}, reference(), 2, 24);
  ASSERT_FALSE(w.world.obstacles.empty());
  auto& o = w.world.obstacles[0];
  o.shape = models::ObstacleShape::kPolygon;
  o.points_m = {5e-4, -8e-4, 0.05, 0.0, 0.0, 0.05};
  const std::string text = world_scenario_yaml(w);
  EXPECT_NE(text.find("5.0e-04, -8.0e-04"), std::string::npos) << text;
  // A mantissa without a point right before an exponent: what YAML 1.1 does not resolve.
  EXPECT_FALSE(std::regex_search(text, std::regex(R"((^|[^0-9.])[0-9]+e[-+])"))) << text;
  const auto r = scenario::load_scenario_from_string(text, w.id + ".yaml");
  ASSERT_TRUE(r.ok()) << scenario::format(r.diagnostics);
  EXPECT_EQ(r.scenario.world.obstacles[0].points_m, o.points_m);
}

TEST(Generate, FiftyWorldsHaveBothLabelsMostLinesBlockedAndEveryShape) {
  const WorldGenParams p = coarse();
  std::map<std::string, int> labels;
  std::set<std::string> shapes, placements;
  int blocked = 0;
  std::size_t obstacles = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < 50; ++i) {
    const GeneratedWorld w = generate_world(p, reference(), 2024, i);
    ++labels[label_name(w.label)];
    blocked += w.bound.mline_blocked;
    obstacles += w.world.obstacles.size();
    shapes.insert(w.shapes.begin(), w.shapes.end());
    placements.insert(w.placements.begin(), w.placements.end());
    EXPECT_GE(w.bound.bound_rad, w.bound.distance_rad);
    EXPECT_EQ(w.bound.mline_blocked, w.bound.bound_rad > w.bound.distance_rad);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("50 worlds at 2 deg: %.1f s; reached %d, unreachable %d, blocked %d, obstacles %zu\n",
              s, labels["reached"], labels["unreachable"], blocked, obstacles);
  EXPECT_GE(labels["reached"], 10);
  EXPECT_GE(labels["unreachable"], 5);
  EXPECT_EQ(labels["ambiguous"], 0);
  EXPECT_GE(blocked, 40);
  EXPECT_EQ(shapes.size(), 7u);
  EXPECT_EQ(placements.size(), 4u);
}

TEST(Generate, ImpossibleRequestsAreInputErrors) {
  auto with = [](int lo, int hi) {
    WorldGenParams p;
    p.min_obstacles = lo;
    p.max_obstacles = hi;
    return p;
  };
  for (const auto& p : {with(0, 0), with(3, 2), with(1, kMaxObstacles + 1), with(-1, 2)})
    EXPECT_THROW(generate_world(p, reference(), 1, 0), InputError);
  WorldGenParams zero;
  zero.count = 0;
  EXPECT_THROW(check_params(zero), InputError);
  WorldGenParams step;
  step.grid_step_deg = 5;
  EXPECT_THROW(check_params(step), InputError);
  EXPECT_EQ(parse_obstacle_range("1..4"), std::make_pair(1, 4));
  EXPECT_EQ(parse_obstacle_range("3"), std::make_pair(3, 3));
  for (const char* bad : {"", "1..", "..4", "1-4", "a..b", "1..4x"})
    EXPECT_THROW(parse_obstacle_range(bad), InputError) << bad;
  // Joint limits 1 deg wide leave no S and T 20 deg apart: the attempt budget runs out.
  const scenario::Scenario tiny =
      scenario::load_defaults({"arm.geometry.theta1_min_deg=0", "arm.geometry.theta1_max_deg=1",
                               "arm.geometry.theta2_min_deg=0", "arm.geometry.theta2_max_deg=1"})
          .scenario;
  WorldGenParams few;
  few.attempts = 3;
  try {
    generate_world(few, tiny, 1, 0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("within 3 attempts"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skinsim::worlds
