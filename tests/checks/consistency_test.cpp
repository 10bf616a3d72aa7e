// The consistency checks (checks/consistency.h): no finding on the reference, paper and
// timing-fault scenarios (no false alarm); each check's fault scenario under
// scenarios/faults/check_*.yaml caught with its id; each limit against an independent
// reference (closed forms, the interference study's measured facing range).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "skinsim/checks/consistency.h"
#include "skinsim/core/units.h"
#include "skinsim/scenario/load.h"

namespace skinsim::checks {
namespace {

namespace fs = std::filesystem;

scenario::Scenario load(const std::string& relative, const std::vector<std::string>& sets = {}) {
  return scenario::load_scenario_or_throw(fs::path(SKINSIM_SOURCE_DIR) / relative, sets);
}

scenario::Scenario defaults(const std::vector<std::string>& sets) {
  const scenario::LoadResult r = scenario::load_defaults(sets);
  if (!r.ok()) throw std::runtime_error(scenario::format(r.diagnostics));
  return r.scenario;
}

std::vector<std::string> ids(const std::vector<Finding>& fs) {
  std::vector<std::string> out;
  for (const auto& f : fs) out.push_back(f.id);
  return out;
}

double value(const Finding& f, const std::string& name) {
  for (const auto& v : f.values)
    if (v.name == name) return v.value;
  ADD_FAILURE() << f.id << " has no value " << name;
  return NAN;
}

TEST(Consistency, NoFindingOnTheReferencePaperTimingFaultAndWorldScenarios) {
  std::vector<fs::path> files = {fs::path(SKINSIM_SOURCE_DIR) / "scenarios/reference.yaml"};
  for (const char* dir : {"scenarios/paper", "scenarios/worlds", "scenarios/faults"})
    for (const auto& e : fs::directory_iterator(fs::path(SKINSIM_SOURCE_DIR) / dir))
      if (e.path().extension() == ".yaml" && e.path().filename().string().rfind("check_", 0) != 0)
        files.push_back(e.path());
  ASSERT_GE(files.size(), 20u);
  for (const auto& f : files) {
    const auto found = check_consistency(scenario::load_scenario_or_throw(f));
    std::string text;
    for (const auto& x : found) text += format(x) + "\n";
    EXPECT_TRUE(found.empty()) << f << "\n" << text;
  }
}

TEST(Consistency, EachCheckFaultScenarioIsCaughtWithItsId) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"check_unpolled_module.yaml", {"poll.unpolled-pair"}},
      {"check_dead_zone.yaml", {"coverage.dead-zone", "coverage.dead-zone"}},
      {"check_equal_vco_rates.yaml", {"vco.rates-too-close"}},
      {"check_adc_reference.yaml", {"adc.lsb-mismatch"}},
      {"check_velocity_scale.yaml", {"planner.velocity-scale-mismatch"}},
      {"check_planner_geometry.yaml", {"planner.geometry-mismatch", "planner.geometry-mismatch"}},
  };
  for (const auto& [file, want] : cases) {
    const auto found = check_consistency(load("scenarios/faults/" + file));
    EXPECT_EQ(ids(found), want) << file;
  }
}

TEST(Consistency, PollCheckNamesExactlyThePairsMissingFromTheTable) {
  EXPECT_TRUE(check_poll_table(defaults({"controller.senscon.poll_order=module_major"})).empty());
  // Every pair once, pair-major, but module 3's pair 7; module 0's pair 0 read twice.
  std::string order = "[0,0";
  for (int p = 0; p < 16; ++p)
    for (int m = 0; m < 5; ++m)
      if (!(m == 3 && p == 7)) order += "," + std::to_string(m) + "," + std::to_string(p);
  const auto found = check_poll_table(defaults(
      {"controller.senscon.poll_order=custom", "controller.senscon.custom_order=" + order + "]"}));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(value(found[0], "module"), 3);
  EXPECT_EQ(value(found[0], "unpolled_pairs"), 1);
  EXPECT_EQ(value(found[0], "poll_entries"), 80);
  EXPECT_NE(found[0].message.find("pair 7 "), std::string::npos) << found[0].message;
}

// The forearm's dead zones between beams at distance d: spacing - 2 d tan(half angle)
// (docs/optics.md; the widest sits next to a corner, up to 0.45 mm wider in the reference).
TEST(Consistency, CoverageLimitIsTheCalibrationSquareAgainstTheClosedFormGap) {
  const double spacing = 0.4323 + 0.149;  // forearm length with the tail: 16 pairs
  const double gap = spacing / 16 - 2 * units::in_to_m(2.5) * std::tan(units::deg_to_rad(5));
  ASSERT_NEAR(gap, 0.02522, 1e-4);
  const std::vector<std::string> narrow = {"hardware.layout.beam_half_angle_deg=5",
                                           "controller.planner.beam_half_angle_deg=5"};
  auto with = [&](double size_in) {
    std::vector<std::string> sets = narrow;
    sets.push_back("hardware.optics.calibration_size_in=" + std::to_string(size_in));
    return check_coverage(defaults(sets));
  };
  // A 0.9 in (22.9 mm) square fits in the 25.2 mm gaps of both forearm faces.
  std::vector<std::string> faces;
  for (const auto& f : with(0.9)) {
    faces.push_back(f.component);
    if (f.component.find("forearm.upper") != std::string::npos) {
      EXPECT_GE(value(f, "widest_dead_zone"), 1000 * gap - 0.3);
      EXPECT_LE(value(f, "widest_dead_zone"), 1000 * gap + 0.8);
      EXPECT_NEAR(value(f, "limit"), 22.86, 1e-9);
    }
  }
  EXPECT_NE(std::find(faces.begin(), faces.end(), "hardware.layout (forearm.upper, module 2)"),
            faces.end());
  EXPECT_NE(std::find(faces.begin(), faces.end(), "hardware.layout (forearm.lower, module 3)"),
            faces.end());
  // A 1.1 in (27.9 mm) square does not fit in the forearm's gaps.
  for (const auto& f : with(1.1))
    EXPECT_EQ(f.component.find("forearm.upper"), std::string::npos) << format(f);
}

TEST(Consistency, VcoRatesWithinTheCaptureRangeAreFoundOnlyWhereTheLightReaches) {
  // Modules 3 and 4 (the wrist fan lights the forearm's lower face inside the limits):
  // 149 Hz apart is within the 150 Hz capture range, 151 Hz is not.
  auto tip = [](double f4) {
    return check_vco_rates(defaults({"hardware.modules[4].f0_hz=" + std::to_string(f4)}));
  };
  const auto close = tip(10800 + 149);
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(close[0].id, "vco.rates-too-close");
  EXPECT_NEAR(value(close[0], "df"), 149, 1e-9);
  EXPECT_GE(value(close[0], "foreign_light_over_lock_threshold"), kForeignLightFloor);
  EXPECT_TRUE(tip(10800 + 151).empty());
  // Modules 0 and 2 face each other only beyond the +-135 deg elbow limit...
  EXPECT_TRUE(check_vco_rates(defaults({"hardware.modules[2].f0_hz=9000"})).empty());
  // ...at theta2 = 150 ... 156 deg (the interference study's pair search, 1 deg steps).
  const auto wide =
      check_vco_rates(defaults({"hardware.modules[2].f0_hz=9000", "arm.geometry.theta2_max_deg=170",
                                "controller.planner.theta2_max_deg=170"}));
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_GE(value(wide[0], "theta2"), 150);
  EXPECT_LE(value(wide[0], "theta2"), 156);
  // 80 to 290x the lock threshold there (docs/interference.md, "Where modules face").
  EXPECT_GE(value(wide[0], "foreign_light_over_lock_threshold"), 50);
}

// A vco_drift fault counts with every rate it reaches: module 3 drifting up by 550 Hz comes
// to 50 Hz of module 4 (the pair of the test above), by 440 Hz to 160 Hz (outside); two
// drifts of one module add up. Down by 550 Hz it comes to 50 Hz of module 2 instead, whose
// light never reaches it (the forearm's other face): nothing.
TEST(Consistency, VcoRatesCountTheRatesTheDriftsReach) {
  auto drift = [](const std::string& faults) {
    return check_vco_rates(defaults({"faults=[" + faults + "]"}));
  };
  const auto close = drift("{kind: vco_drift, module: 3, offset_hz: 550, from: 1 s, until: 2 s}");
  ASSERT_EQ(close.size(), 1u);
  EXPECT_NEAR(value(close[0], "df"), 50, 1e-9);
  EXPECT_TRUE(drift("{kind: vco_drift, module: 3, offset_hz: 440}").empty());
  const auto two = drift(
      "{kind: vco_drift, module: 3, offset_hz: 300}, {kind: vco_drift, module: 3, offset_hz: 200}");
  ASSERT_EQ(two.size(), 1u);
  EXPECT_NEAR(value(two[0], "df"), 100, 1e-9);
  EXPECT_TRUE(drift("{kind: vco_drift, module: 3, offset_hz: -550}").empty());
}

TEST(Consistency, AdcCheckComparesSensconsVoltsPerCodeWithVrefOver2PowBits) {
  EXPECT_TRUE(check_adc_lsb(defaults({})).empty());
  // 8 bits at 5.12 V: an LSB of 20 mV, as Senscon is told.
  EXPECT_TRUE(check_adc_lsb(defaults({"hardware.adc.bits=8", "hardware.adc.vref_v=5.12",
                                      "controller.senscon.adc_volts_per_code=0.02"}))
                  .empty());
  const auto found = check_adc_lsb(defaults({"hardware.adc.vref_v=4.096"}));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_DOUBLE_EQ(value(found[0], "adc_lsb"), 0.016);
  EXPECT_NE(found[0].message.find("1.221"), std::string::npos) << found[0].message;
}

TEST(Consistency, PlannerCheckNamesEachKeyThatDiffersFromTheArm) {
  EXPECT_TRUE(check_planner_model(defaults({})).empty());
  const auto found = check_planner_model(defaults({"controller.planner.theta2_max_deg=130",
                                                   "controller.planner.beam_half_angle_deg=12",
                                                   "arm.servo.velocity_scale_deg_s=0.5"}));
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].component, "controller.planner.beam_half_angle_deg");
  EXPECT_EQ(found[1].component, "controller.planner.theta2_max_deg");
  EXPECT_EQ(found[2].id, "planner.velocity-scale-mismatch");
  EXPECT_DOUBLE_EQ(value(found[2], "speed_ratio"), 2.0);
  // A torus planner on a limited arm.
  const auto torus = check_planner_model(defaults({"controller.planner.torus=true"}));
  ASSERT_EQ(torus.size(), 1u);
  EXPECT_EQ(torus[0].component, "controller.planner.torus");
}

}  // namespace
}  // namespace skinsim::checks
