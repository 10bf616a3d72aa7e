// The effective configuration: reference.yaml is the defaults, to_yaml loads back to an
// equal Scenario (compared leaf by leaf, bit for bit, by an independent visitor), and the
// hash identifies the configuration, not its spelling.
#include <gtest/gtest.h>

#include <cmath>

#include <fstream>
#include <sstream>

#include "test_util.h"

namespace skinsim::scenario {
namespace {
using test::flatten;

const char* kRich = R"(name: rich
description: "obstacles, targets, tasks: \"quoted\" and a tab\t"
world:
  obstacles:
    - {name: box1, shape: box, x_m: 0.55, y_m: 0.3, size_x_m: 0.1, size_y_m: 0.25, albedo: 0.8}
    - {name: post, shape: cylinder, x_m: -0.4, y_m: 0.5, radius_m: 0.03, specular: true}
    - name: "C"
      shape: polygon
      x_m: -0.6
      y_m: -0.9
      points_m: [0, 0, 0.3, 0, 0.3, 0.1, 0.1, 0.1, 0.1, 0.3, 0, 0.3]
      albedo: 0.05
host:
  start_theta1_deg: 0
  start_theta2_deg: 0
  targets:
    - {theta1_deg: 70, theta2_deg: 70}
    - {theta1_deg: 0, theta2_deg: 0, kp_deg_per_v: 25}
hardware:
  modules:
    - {f0_hz: 9000.5, phase0: 0.25}
    - {f0_hz: 9600}
    - {f0_hz: 10200}
    - {f0_hz: 10800}
    - {f0_hz: 11400, phase0: 0.1}
timing:
  tasks:
    - name: poll
      resource: senscon
      activation: loop
      operations: [port_write*80, port_read*80, table_lookup*80, tangent*80, shm_write*80]
      writes: [sensor_data]
    - name: step
      resource: planner
      period: 1.6 ms
      offset: 250 ns
      operations: [planner_step]
      reads: [sensor_data, arm_position]
      writes: [command]
    - {name: servo, resource: puma, period: 36 ms, reads: [command], writes: [arm_position]}
  chains:
    - {name: reaction, steps: [poll, step, servo]}
  constraints:
    - {name: step_deadline, kind: deadline, target: step, bound: 1.6 ms}
    - {name: react, kind: reaction, target: reaction, bound: 100 ms}
    - {name: settle, kind: settling, target: adc, counts: 1}
expect:
  leg_results: [reached, reached]
  min_clearance_m: 0.01
sim:
  seed: 18446744073709551
  max_time: 0.02 s
)";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RoundTrip, ReferenceFileLoadsCleanAndIsTheDefaults) {
  const LoadResult r = load_scenario(SKINSIM_SOURCE_DIR "/scenarios/reference.yaml");
  ASSERT_TRUE(r.ok()) << format(r.diagnostics);
  EXPECT_EQ(flatten(r.scenario), flatten(Scenario{}));
  // Spot checks against the spec's numbers, independent of any visitor.
  EXPECT_EQ(r.scenario.arm.geometry.l1_m, 0.4318);
  EXPECT_EQ(r.scenario.hardware.receiver.c2_f, 13e-9);
  EXPECT_EQ(r.scenario.hardware.modules.at(4).f0_hz, 11400.0);
  EXPECT_EQ(r.scenario.computers.planner.period.count_ns(), 1'600'000);
  EXPECT_EQ(r.scenario.computers.puma.period.count_ns(), 36'000'000);
}

TEST(RoundTrip, ReferenceFileSpellsOutEveryKey) {
  // The file after its header is exactly the printed defaults: no key is missing.
  std::string text = read_file(SKINSIM_SOURCE_DIR "/scenarios/reference.yaml");
  const auto end = text.find("# ---\n");
  ASSERT_NE(end, std::string::npos) << "reference.yaml lost its '# ---' header end";
  text.erase(0, end + 6);
  EXPECT_EQ(text, to_yaml(Scenario{})) << "regenerate scenarios/reference.yaml (see its header)";
}

TEST(RoundTrip, RichScenarioLoadsClean) {
  const LoadResult r = load_scenario_from_string(kRich, "rich.yaml");
  ASSERT_TRUE(r.ok()) << format(r.diagnostics);
  const Scenario& s = r.scenario;
  ASSERT_EQ(s.world.obstacles.size(), 3u);
  EXPECT_EQ(s.world.obstacles[2].points_m.size(), 12u);
  EXPECT_EQ(s.world.obstacles[1].shape, models::ObstacleShape::kCylinder);
  EXPECT_TRUE(s.world.obstacles[1].specular);
  EXPECT_EQ(s.host.targets.at(1).kp_deg_per_v, 25.0);
  EXPECT_EQ(s.timing.tasks.at(1).offset.count_ns(), 250);
  EXPECT_EQ(s.timing.tasks.at(0).activation, Activation::kLoop);
  EXPECT_EQ(s.sim.seed, 18446744073709551u);
  EXPECT_EQ(s.sim.max_time.count_ns(), 20'000'000);
  EXPECT_EQ(s.description, "obstacles, targets, tasks: \"quoted\" and a tab\t");
  EXPECT_EQ(s.hardware.modules[0].f0_hz, 9000.5);
  EXPECT_EQ(s.hardware.modules[1].phase0, 0.0);  // element fields absent: element defaults
}

TEST(RoundTrip, ToYamlLoadsBackEqual) {
  for (const std::string& yaml : {std::string("{}"), std::string(kRich)}) {
    const LoadResult a = load_scenario_from_string(yaml, "a.yaml");
    ASSERT_TRUE(a.ok()) << format(a.diagnostics);
    const std::string printed = to_yaml(a.scenario);
    const LoadResult b = load_scenario_from_string(printed, "b.yaml");
    ASSERT_TRUE(b.ok()) << format(b.diagnostics) << "\n" << printed;
    EXPECT_EQ(flatten(b.scenario), flatten(a.scenario));
    EXPECT_EQ(to_yaml(b.scenario), printed);
  }
}

TEST(RoundTrip, AwkwardValuesSurvive) {
  Scenario s;
  s.name = "line1\nline2 \"q\" \\ back: # not a comment";
  s.description = std::string("nul\0byte", 8) + " and \x7f";
  s.arm.geometry.l1_m = 0.1 + 0.2;  // 0.30000000000000004
  s.arm.dynamics.m12_const_kgm2 = -0.0;
  s.arm.dynamics.m_sin_kgm2 = 5e-324;                    // smallest subnormal
  s.arm.dynamics.g1_cos_kgm = std::nextafter(1e4, 0.0);  // 17 digits, just inside its bound
  s.host.abort_at = SimTime::ns(1);
  s.expect.leg_results = {LegOutcome::kReached};
  s.host.targets = {TargetParams{1, 2, 0}};
  const LoadResult r = load_scenario_from_string(to_yaml(s), "awkward.yaml");
  ASSERT_TRUE(r.ok()) << format(r.diagnostics);
  EXPECT_EQ(flatten(r.scenario), flatten(s));
}

TEST(Hash, StableAndSensitiveToValuesNotSpelling) {
  const std::string h = scenario_hash(Scenario{});
  EXPECT_EQ(h.size(), 64u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(scenario_hash(Scenario{}), h);
  // The same configuration spelled differently hashes the same.
  const LoadResult a = load_scenario_from_string("computers: {puma: {period: 0.036}}", "a");
  const LoadResult b =
      load_scenario_from_string("computers:\n  puma:\n    period: 36000 us\n", "b");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(scenario_hash(a.scenario), h);
  EXPECT_EQ(scenario_hash(b.scenario), h);
  // Any change of value changes it.
  Scenario c;
  c.hardware.receiver.c2_f = 13.000000000000002e-9;
  EXPECT_NE(scenario_hash(c), h);
  Scenario d;
  d.sim.seed = 2;
  EXPECT_NE(scenario_hash(d), h);
}

TEST(Hash, IsSha256OfTheYaml) {
  // Independent reference: the sha256sum tool over the same text.
  const std::string yaml = to_yaml(Scenario{});
  const std::string path = SKINSIM_BINARY_DIR "/scenario_hash_check.yaml";
  std::ofstream(path) << yaml;
  FILE* p = popen(("sha256sum " + path).c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[65] = {};
  ASSERT_EQ(fread(buf, 1, 64, p), 64u);
  pclose(p);
  EXPECT_EQ(scenario_hash(Scenario{}), std::string(buf));
}

}  // namespace
}  // namespace skinsim::scenario
