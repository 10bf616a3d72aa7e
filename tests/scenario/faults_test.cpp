// The faults: section: every kind loads with its keys and prints back to the same values,
// the hash covers it, and bad faults are errors at the key with file, line and column
// (positions counted by hand from the YAML of each test, 1-based).
#include <gtest/gtest.h>

#include "skinsim/scenario/load.h"
#include "test_util.h"

namespace skinsim::scenario {
namespace {
using test::diagnostics_of;

const char* kAllKinds =
    "faults:\n"
    "  - { kind: dead_led, module: 1, pair: 3, from: 0.5 s, until: 1 s }\n"
    "  - { kind: dead_detector, module: 4, pair: 15 }\n"
    "  - { kind: degraded_led, module: 0, pair: 0, factor: 0.25, from: 2 ms }\n"
    "  - { kind: adc_bit_stuck, bit: 7, value: 1 }\n"
    "  - { kind: adc_bit_flip, bit: 0, from: 10 ms, until: 20 ms }\n"
    "  - { kind: planner_step_skipped, from: 1 s, until: 1.1 s }\n"
    "  - { kind: planner_step_late, delay: 3 ms }\n"
    "  - { kind: servo_command_dropped, from: 36 ms, until: 72 ms }\n"
    "  - { kind: servo_command_duplicated }\n"
    "  - { kind: detector_blinded, module: 2, pair: 9, ambient_a: 1e-4, ripple_a: 1e-6 }\n"
    "  - { kind: select_bit_stuck, bit: 6, value: 1, from: 1 s, until: 2 s }\n"
    "  - { kind: clock_drift, computer: puma, drift_ppm: -500 }\n"
    "  - { kind: vco_drift, module: 3, offset_hz: 450, from: 1 s, until: 5 s }\n"
    "  - { kind: module_reset, module: 4, from: 3 s, until: 3.5 s }\n";

TEST(Faults, EveryKindLoadsWithItsKeys) {
  const LoadResult r = load_scenario_from_string(kAllKinds, "t.yaml", {});
  ASSERT_TRUE(r.ok()) << format(r.diagnostics);
  const auto& f = r.scenario.faults;
  ASSERT_EQ(f.size(), 14u);
  EXPECT_EQ(f[0].kind, FaultKind::kDeadLed);
  EXPECT_EQ(f[0].module, 1);
  EXPECT_EQ(f[0].pair, 3);
  EXPECT_EQ(f[0].from, SimTime::ms(500));
  EXPECT_EQ(f[0].until, SimTime::s(1));
  EXPECT_EQ(f[1].kind, FaultKind::kDeadDetector);
  EXPECT_EQ(f[1].until, SimTime::ns(0));  // absent: to the end
  EXPECT_EQ(f[2].factor, 0.25);
  EXPECT_EQ(f[3].bit, 7);
  EXPECT_EQ(f[3].value, 1);
  EXPECT_EQ(f[4].kind, FaultKind::kAdcBitFlip);
  EXPECT_EQ(f[6].delay, SimTime::ms(3));
  EXPECT_EQ(f[8].kind, FaultKind::kServoCommandDuplicated);
  EXPECT_EQ(f[9].kind, FaultKind::kDetectorBlinded);
  EXPECT_EQ(f[9].module, 2);
  EXPECT_EQ(f[9].pair, 9);
  EXPECT_EQ(f[9].ambient_a, 1e-4);
  EXPECT_EQ(f[9].ripple_a, 1e-6);
  EXPECT_EQ(f[10].kind, FaultKind::kSelectBitStuck);
  EXPECT_EQ(f[10].bit, 6);
  EXPECT_EQ(f[10].value, 1);
  EXPECT_EQ(f[11].computer, FaultComputer::kPuma);
  EXPECT_EQ(f[11].drift_ppm, -500.0);
  EXPECT_EQ(f[12].module, 3);
  EXPECT_EQ(f[12].offset_hz, 450.0);
  EXPECT_EQ(f[13].kind, FaultKind::kModuleReset);
  EXPECT_EQ(f[13].module, 4);
  EXPECT_EQ(f[13].until, SimTime::ms(3500));
  // Active on [from, until).
  EXPECT_FALSE(f[0].active(SimTime::ns(499999999)));
  EXPECT_TRUE(f[0].active(SimTime::ms(500)));
  EXPECT_FALSE(f[0].active(SimTime::s(1)));
  EXPECT_TRUE(f[1].active(SimTime::s(100000)));
}

TEST(Faults, PrintedScenarioLoadsBackToTheSameFaultsAndTheHashCoversThem) {
  const LoadResult r = load_scenario_from_string(kAllKinds, "t.yaml", {});
  ASSERT_TRUE(r.ok());
  const LoadResult back = load_scenario_from_string(to_yaml(r.scenario), "back.yaml", {});
  ASSERT_TRUE(back.ok()) << format(back.diagnostics);
  EXPECT_EQ(test::flatten(back.scenario), test::flatten(r.scenario));
  EXPECT_EQ(scenario_hash(back.scenario), scenario_hash(r.scenario));
  Scenario other = r.scenario;
  other.faults[5].until = SimTime::ms(1101);
  EXPECT_NE(scenario_hash(other), scenario_hash(r.scenario));
  other.faults.clear();
  EXPECT_EQ(scenario_hash(other), scenario_hash(Scenario{}));
  EXPECT_NE(scenario_hash(r.scenario), scenario_hash(Scenario{}));
}

TEST(Faults, APairTheLayoutDoesNotHaveIsAnErrorAtTheKey) {
  EXPECT_EQ(diagnostics_of("faults:\n  - kind: dead_led\n    module: 2\n    pair: 16\n"),
            "t.yaml:4:11: error: faults[0].pair: expected a pair of "
            "hardware.layout.pairs_per_module (0..15), got 16");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: dead_detector, module: 5, pair: 0}\n"),
            "t.yaml:2:35: error: faults[0].module: expected a module of hardware.layout "
            "(0..4), got 5");
}

TEST(Faults, ABitTheAdcDoesNotHaveIsAnErrorAtTheKey) {
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: adc_bit_flip, bit: 8}\n"),
            "t.yaml:2:31: error: faults[0].bit: expected a bit of the 8-bit ADC "
            "(hardware.adc.bits: 0..7), got 8");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: adc_bit_stuck, bit: 7, value: 1}\n"), "");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: adc_bit_stuck, bit: 3, value: 2}\n"),
            "t.yaml:2:42: error: faults[0].value: expected an integer in [0, 1], got 2");
}

TEST(Faults, AWindowEndingBeforeItStartsIsAnError) {
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: planner_step_skipped, from: 2 s, until: 1 s}\n"),
            "t.yaml:2:52: error: faults[0].until: expected a time after from (2000000000 ns), "
            "or 0 for the end of the run, got 1000000000 ns");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: planner_step_skipped, from: 2 s, until: 2 s}\n"),
            "t.yaml:2:52: error: faults[0].until: expected a time after from (2000000000 ns), "
            "or 0 for the end of the run, got 2000000000 ns");
}

TEST(Faults, KindsTargetsAndParametersAreChecked) {
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: dead_pixel}\n"),
            "t.yaml:2:12: error: faults[0].kind: expected one of 'dead_led', 'dead_detector', "
            "'degraded_led', 'adc_bit_stuck', 'adc_bit_flip', 'planner_step_skipped', "
            "'planner_step_late', 'servo_command_dropped', 'servo_command_duplicated', "
            "'detector_blinded', 'select_bit_stuck', 'clock_drift', 'vco_drift', "
            "'module_reset', got 'dead_pixel'");
  // A bad kind says nothing of the other keys (which it would not know).
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: dead_pixel, module: 1, bit: 2}\n"),
            "t.yaml:2:12: error: faults[0].kind: expected one of 'dead_led', 'dead_detector', "
            "'degraded_led', 'adc_bit_stuck', 'adc_bit_flip', 'planner_step_skipped', "
            "'planner_step_late', 'servo_command_dropped', 'servo_command_duplicated', "
            "'detector_blinded', 'select_bit_stuck', 'clock_drift', 'vco_drift', "
            "'module_reset', got 'dead_pixel'");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: dead_led, module: 0}\n"),
            "t.yaml:2:5: error: faults[0].pair: missing required key");
  EXPECT_EQ(diagnostics_of("faults:\n  - {module: 0, pair: 1}\n"),
            "t.yaml:2:5: error: faults[0].kind: missing required key");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: adc_bit_flip, bit: 1, pair: 3}\n"),
            "t.yaml:2:40: error: faults[0].pair: not a key of kind adc_bit_flip (it takes bit, "
            "from, until)");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: degraded_led, module: 0, pair: 1, factor: 1}\n"),
            "t.yaml:2:54: error: faults[0].factor: expected a number in (0, 1), got 1");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: planner_step_late, delay: 0 s}\n"),
            "t.yaml:2:38: error: faults[0].delay: expected a duration in (0 s, 1e+06 s], got 0 s");
}

// The kinds of the second part (detector_blinded .. module_reset): their targets and sizes.
TEST(Faults, TheNewKindsTargetsAndSizesAreCheckedAtTheKey) {
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: detector_blinded, module: 1, pair: 16, "
                           "ambient_a: 1e-5}\n"),
            "t.yaml:2:47: error: faults[0].pair: expected a pair of "
            "hardware.layout.pairs_per_module (0..15), got 16");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: detector_blinded, module: 1, pair: 2}\n"),
            "t.yaml:2:5: error: faults[0].ambient_a: missing required key");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: detector_blinded, module: 1, pair: 2, "
                           "ambient_a: 0}\n"),
            "t.yaml:2:61: error: faults[0].ambient_a: expected a number in (0, 0.001] (A), got 0");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: module_reset, module: 5}\n"),
            "t.yaml:2:34: error: faults[0].module: expected a module of hardware.layout "
            "(0..4), got 5");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: vco_drift, module: 7, offset_hz: 100}\n"),
            "t.yaml:2:31: error: faults[0].module: expected a module of hardware.layout "
            "(0..4), got 7");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: vco_drift, module: 1, offset_hz: 0}\n"),
            "t.yaml:2:45: error: faults[0].offset_hz: expected an offset other than 0 (a VCO "
            "that does not drift)");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: select_bit_stuck, bit: 8, value: 0}\n"),
            "t.yaml:2:35: error: faults[0].bit: expected a bit of the 8-bit select bus (0..7), "
            "got 8");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: select_bit_stuck, bit: 2}\n"),
            "t.yaml:2:5: error: faults[0].value: missing required key");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: clock_drift, computer: senscon, drift_ppm: 5}\n"),
            "t.yaml:2:35: error: faults[0].computer: expected one of 'planner', 'puma', got "
            "'senscon'");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: clock_drift, computer: puma, drift_ppm: 2e5}\n"),
            "t.yaml:2:52: error: faults[0].drift_ppm: expected a number in [-1e+05, 1e+05] (ppm), "
            "got 2e5");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: module_reset, module: 1, from: 3 s, until: 1 s}\n"),
            "t.yaml:2:55: error: faults[0].until: expected a time after from (3000000000 ns), "
            "or 0 for the end of the run, got 1000000000 ns");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: module_reset, module: 1, pair: 3}\n"),
            "t.yaml:2:43: error: faults[0].pair: not a key of kind module_reset (it takes "
            "module, from, until)");
  EXPECT_EQ(diagnostics_of("faults:\n  - {kind: clock_drift, computer: puma, drift_ppm: 9, "
                           "bit: 1}\n"),
            "t.yaml:2:60: error: faults[0].bit: not a key of kind clock_drift (it takes "
            "computer, drift_ppm, from, until)");
}

// A --set of one key of a fault patches that key and keeps the fault's kind (the kind was
// read as "" from the patch, and the element dropped silently: issue 16 part 2).
TEST(Faults, ASetOfOneFaultKeyPatchesItAndKeepsTheKind) {
  const LoadResult r = load_scenario_from_string(
      kAllKinds, "t.yaml",
      {"faults[0].pair=7", "faults[3].bit=2", "faults[6].delay=5 ms", "faults[4].until=0.5"});
  ASSERT_TRUE(r.ok()) << format(r.diagnostics);
  const auto& f = r.scenario.faults;
  EXPECT_EQ(f[0].kind, FaultKind::kDeadLed);
  EXPECT_EQ(f[0].module, 1);
  EXPECT_EQ(f[0].pair, 7);
  EXPECT_EQ(f[0].until, SimTime::s(1));
  EXPECT_EQ(f[3].bit, 2);
  EXPECT_EQ(f[3].value, 1);
  EXPECT_EQ(f[6].delay, SimTime::ms(5));
  EXPECT_EQ(f[4].until, SimTime::ms(500));
  // The patched window is checked too.
  EXPECT_EQ(diagnostics_of(kAllKinds, {"faults[0].until=0.2"}),
            "--set faults[0].until=0.2: error: faults[0].until: expected a time after from "
            "(500000000 ns), or 0 for the end of the run, got 200000000 ns");
}

// A key the kind does not read is refused where it is given, whatever other --set follows
// (it was a cross-field check, which the pass after the sets re-derived without it).
TEST(Faults, AKeyOfAnotherKindIsRefusedInTheFileAndInASet) {
  const std::string file = "faults:\n  - {kind: dead_led, module: 2, pair: 8, bit: 3}\n";
  const std::string refused =
      "t.yaml:2:47: error: faults[0].bit: not a key of kind dead_led (it takes module, pair, "
      "from, until)";
  EXPECT_EQ(diagnostics_of(file), refused);
  EXPECT_EQ(diagnostics_of(file, {"sim.seed=2"}), refused);
  EXPECT_EQ(diagnostics_of(kAllKinds, {"faults[0].bit=3"}),
            "--set faults[0].bit=3: error: faults[0].bit: not a key of kind dead_led (it takes "
            "module, pair, from, until)");
}

}  // namespace
}  // namespace skinsim::scenario
