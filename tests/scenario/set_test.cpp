// --set overrides: applied in order after the file, checked like the file, patching list
// elements by index or replacing whole lists.
#include <gtest/gtest.h>

#include "test_util.h"

namespace skinsim::scenario {
namespace {

Scenario loaded(const std::string& yaml, const std::vector<std::string>& sets) {
  LoadResult r = load_scenario_from_string(yaml, "t.yaml", sets);
  EXPECT_TRUE(r.ok()) << format(r.diagnostics);
  return r.scenario;
}

TEST(Set, ScalarsOfEveryKind) {
  const Scenario s = loaded(
      "{}", {"arm.geometry.l1_m=0.42", "hardware.adc.bits=6",
             "arm.servo.gravity_compensation=false", "controller.planner.local_direction=right",
             "computers.planner.period=2 ms", "name=\"my run\""});
  EXPECT_EQ(s.arm.geometry.l1_m, 0.42);
  EXPECT_EQ(s.hardware.adc.bits, 6);
  EXPECT_FALSE(s.arm.servo.gravity_compensation);
  EXPECT_EQ(s.controller.planner.local_direction, controller::LocalDirection::kRight);
  EXPECT_EQ(s.computers.planner.period.count_ns(), 2'000'000);
  EXPECT_EQ(s.name, "my run");
}

TEST(Set, OverridesTheFileAndLaterSetsWin) {
  const Scenario s = loaded("sim:\n  seed: 7\n  max_time: 10 s\n", {"sim.seed=8", "sim.seed=9"});
  EXPECT_EQ(s.sim.seed, 9u);
  EXPECT_EQ(s.sim.max_time.count_ns(), 10'000'000'000);  // untouched by the --set
}

TEST(Set, PatchesOneListElementAndKeepsTheOthers) {
  const Scenario s = loaded("{}", {"hardware.modules[2].f0_hz=12345"});
  ASSERT_EQ(s.hardware.modules.size(), 5u);
  EXPECT_EQ(s.hardware.modules[2].f0_hz, 12345.0);
  EXPECT_EQ(s.hardware.modules[1].f0_hz, 9600.0);
  EXPECT_EQ(s.hardware.modules[3].f0_hz, 10800.0);
}

TEST(Set, PatchOfAnElementFromTheFileKeepsItsOtherFields) {
  const Scenario s =
      loaded("world:\n  obstacles:\n    - {shape: box, x_m: 0.5, y_m: -0.5, albedo: 0.3}\n",
             {"world.obstacles[0].x_m=0.6"});
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_EQ(s.world.obstacles[0].x_m, 0.6);
  EXPECT_EQ(s.world.obstacles[0].albedo, 0.3);
}

TEST(Set, ReplacesAWholeListWithAFlowValue) {
  const Scenario s = loaded(
      "{}", {"host.targets=[{theta1_deg: 70, theta2_deg: 70}, {theta1_deg: 0, theta2_deg: 0}]",
             "host.targets[1].kp_deg_per_v=25"});
  ASSERT_EQ(s.host.targets.size(), 2u);
  EXPECT_EQ(s.host.targets[0].theta1_deg, 70.0);
  EXPECT_EQ(s.host.targets[1].kp_deg_per_v, 25.0);
}

TEST(Set, ASectionAsAFlowMap) {
  const Scenario s = loaded("{}", {"arm.geometry={l1_m: 0.42, l2_m: 0.41}"});
  EXPECT_EQ(s.arm.geometry.l1_m, 0.42);
  EXPECT_EQ(s.arm.geometry.l2_m, 0.41);
  EXPECT_EQ(s.arm.geometry.elbow_tail_m, 0.149);
}

TEST(Set, ErrorsNameTheSetAndAreAllReported) {
  const LoadResult r = load_scenario_from_string("sim:\n  seed: x\n", "t.yaml",
                                                 {"sim.sed=3", "hardware.layout.modules=0"});
  EXPECT_EQ(format(r.diagnostics),
            "t.yaml:2:9: error: sim.seed: expected an integer, got 'x'\n"
            "--set sim.sed=3: error: sim.sed: unknown key; did you mean 'seed'?\n"
            "--set hardware.layout.modules=0: error: hardware.layout.modules: expected an integer "
            "in [5, 5], got 0");
}

TEST(Set, PathIntoAListWithoutIndexIsExplained) {
  EXPECT_EQ(test::diagnostics_of("{}", {"world.obstacles.x_m=1"}),
            "--set world.obstacles.x_m=1: error: world.obstacles: expected a list; address an "
            "element as obstacles[i], got 'x_m'");
}

TEST(Set, DefaultsWithSets) {
  const LoadResult r = load_defaults({"sim.seed=5"});
  ASSERT_TRUE(r.ok()) << format(r.diagnostics);
  EXPECT_EQ(r.scenario.sim.seed, 5u);
}

}  // namespace
}  // namespace skinsim::scenario
