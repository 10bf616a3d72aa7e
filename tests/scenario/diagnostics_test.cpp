// The loader's error messages, exact text including line and column, for every kind of
// bad input. Positions are counted by hand from the YAML in each test (1-based).
#include <gtest/gtest.h>

#include "skinsim/core/error.h"
#include "test_util.h"

namespace skinsim::scenario {
namespace {
using test::diagnostics_of;

TEST(Diagnostics, UnknownKeyWithDidYouMean) {
  EXPECT_EQ(diagnostics_of("arm:\n  geometry:\n    l1m: 0.5\n"),
            "t.yaml:3:5: error: arm.geometry.l1m: unknown key; did you mean 'l1_m'?");
  EXPECT_EQ(diagnostics_of("hardwre: {}\n"),
            "t.yaml:1:1: error: hardwre: unknown key; did you mean 'hardware'?");
}

TEST(Diagnostics, UnknownKeyFarFromEveryKeyHasNoSuggestion) {
  EXPECT_EQ(diagnostics_of("name: x\ncolour: red\n"), "t.yaml:2:1: error: colour: unknown key");
}

TEST(Diagnostics, MissingRequiredKeyInListElement) {
  EXPECT_EQ(diagnostics_of("world:\n  obstacles:\n    - name: box1\n      x_m: 0.5\n"),
            "t.yaml:3:7: error: world.obstacles[0].shape: missing required key");
  EXPECT_EQ(diagnostics_of("host:\n  targets:\n    - {theta1_deg: 70}\n"),
            "t.yaml:3:7: error: host.targets[0].theta2_deg: missing required key");
}

TEST(Diagnostics, MisspelledRequiredKeyGivesBothProblems) {
  EXPECT_EQ(diagnostics_of("world:\n  obstacles:\n    - shap: box\n"),
            "t.yaml:3:7: error: world.obstacles[0].shap: unknown key; did you mean 'shape'?\n"
            "t.yaml:3:7: error: world.obstacles[0].shape: missing required key");
}

TEST(Diagnostics, WrongTypes) {
  EXPECT_EQ(diagnostics_of("sim:\n  seed: abc\n"),
            "t.yaml:2:9: error: sim.seed: expected an integer, got 'abc'");
  EXPECT_EQ(diagnostics_of("hardware:\n  receiver:\n    c2_f: [1]\n"),
            "t.yaml:3:11: error: hardware.receiver.c2_f: expected a number (F), got a list");
  EXPECT_EQ(
      diagnostics_of("arm:\n  servo:\n    gravity_compensation: yes\n"),
      "t.yaml:3:27: error: arm.servo.gravity_compensation: expected true or false, got 'yes'");
  EXPECT_EQ(diagnostics_of("hardware:\n  layout:\n    modules: 2.5\n"),
            "t.yaml:3:14: error: hardware.layout.modules: expected an integer, got '2.5'");
}

TEST(Diagnostics, NonFiniteNumberIsRejected) {
  EXPECT_EQ(diagnostics_of("arm:\n  geometry:\n    l1_m: .inf\n"),
            "t.yaml:3:11: error: arm.geometry.l1_m: expected a number (m), got '.inf'");
  EXPECT_EQ(diagnostics_of("arm:\n  geometry:\n    l1_m: 1e999\n"),
            "t.yaml:3:11: error: arm.geometry.l1_m: expected a number (m), got '1e999'");
}

TEST(Diagnostics, OutOfRange) {
  EXPECT_EQ(diagnostics_of("world:\n  obstacles:\n    - shape: box\n      albedo: 1.5\n"),
            "t.yaml:4:15: error: world.obstacles[0].albedo: expected a number in [0, 1], got 1.5");
}

TEST(Diagnostics, NegativeLengthAndCapacitance) {
  EXPECT_EQ(diagnostics_of("arm:\n  geometry:\n    l2_m: -0.3\n"),
            "t.yaml:3:11: error: arm.geometry.l2_m: expected a number in (0, 10] (m), got -0.3");
  EXPECT_EQ(
      diagnostics_of("hardware:\n  receiver:\n    c2_f: -13e-9\n"),
      "t.yaml:3:11: error: hardware.receiver.c2_f: expected a number in (0, 1] (F), got -13e-9");
}

TEST(Diagnostics, ZeroPeriod) {
  EXPECT_EQ(diagnostics_of("computers:\n  planner:\n    period: 0\n"),
            "t.yaml:3:13: error: computers.planner.period: expected a duration in [1e-04 s, 1e+06 "
            "s], got 0");
  // Senscon's period 0 is its free-running loop, so it is allowed there.
  EXPECT_EQ(diagnostics_of("computers:\n  senscon:\n    period: 0\n"), "");
}

TEST(Diagnostics, BadDurationString) {
  EXPECT_EQ(diagnostics_of("host:\n  leg_timeout: 5 parsecs\n"),
            "t.yaml:2:16: error: host.leg_timeout: expected a duration such as '36 ms', '1.6ms', "
            "'5 us', '250 ns', '0.02 s' or a number of seconds, got '5 parsecs'");
}

TEST(Diagnostics, FractionalNanosecondDuration) {
  EXPECT_EQ(diagnostics_of("computers:\n  puma:\n    period: 0.5 ns\n"),
            "t.yaml:3:13: error: computers.puma.period: expected a whole number of nanoseconds, "
            "got '0.5 ns'");
  EXPECT_EQ(diagnostics_of("computers:\n  puma:\n    period: 1.0000000001\n"),
            "t.yaml:3:13: error: computers.puma.period: expected a whole number of nanoseconds, "
            "got '1.0000000001'");
}

TEST(Diagnostics, MalformedYamlGivesParserPosition) {
  // The flow sequence is still open at the end of the text: line 2, column 1.
  EXPECT_EQ(diagnostics_of("arm: [1, 2\n"),
            "t.yaml:2:1: error: malformed YAML: end of sequence flow not found");
}

TEST(Diagnostics, DuplicateKey) {
  EXPECT_EQ(diagnostics_of("sim:\n  seed: 1\n  seed: 2\n"),
            "t.yaml:3:3: error: sim.seed: duplicate key (first given at line 2)");
}

TEST(Diagnostics, ListWhereMapExpectedAndMapWhereListExpected) {
  EXPECT_EQ(diagnostics_of("arm:\n  servo: [1, 2]\n"),
            "t.yaml:2:10: error: arm.servo: expected a map, got a list");
  EXPECT_EQ(diagnostics_of("world:\n  obstacles: {shape: box}\n"),
            "t.yaml:2:14: error: world.obstacles: expected a list, got a map");
  EXPECT_EQ(diagnostics_of("world:\n  obstacles:\n    - 5\n"),
            "t.yaml:3:7: error: world.obstacles[0]: expected a map, got '5'");
}

TEST(Diagnostics, NonMapRoot) {
  EXPECT_EQ(diagnostics_of("- 1\n- 2\n"),
            "t.yaml:1:1: error: expected a map of sections (name, arm, world, hardware, ...) at "
            "the top level, got a list");
  EXPECT_EQ(diagnostics_of("hello\n"),
            "t.yaml:1:1: error: expected a map of sections (name, arm, world, hardware, ...) at "
            "the top level, got 'hello'");
}

TEST(Diagnostics, EmptyFileAndSeveralDocuments) {
  const std::string empty =
      "t.yaml: error: empty scenario: expected a map of sections (write {} to take every default)";
  EXPECT_EQ(diagnostics_of(""), empty);
  EXPECT_EQ(diagnostics_of("# only a comment\n\n"), empty);
  EXPECT_EQ(diagnostics_of("{}\n"), "");
  // The second document starts at its '---' on line 2.
  EXPECT_EQ(diagnostics_of("name: a\n---\nname: b\n"),
            "t.yaml:2:1: error: expected one YAML document, found several");
  // yaml-cpp 0.7's LoadAll loops forever on a leading ','; this loader reports it.
  EXPECT_EQ(diagnostics_of(",\n"), "t.yaml:1:1: error: malformed YAML: unexpected ','");
}

TEST(Diagnostics, MissingFile) {
  const LoadResult r = load_scenario("/nonexistent/dir/x.yaml");
  EXPECT_EQ(format(r.diagnostics),
            "/nonexistent/dir/x.yaml: error: cannot open scenario file: no such file");
}

TEST(Diagnostics, AdcWithZeroBits) {
  EXPECT_EQ(diagnostics_of("hardware:\n  adc:\n    bits: 0\n"),
            "t.yaml:3:11: error: hardware.adc.bits: expected an integer in [1, 8], got 0");
}

TEST(Diagnostics, EnumValueNotAmongChoices) {
  EXPECT_EQ(diagnostics_of("sim:\n  fidelity: circut\n"),
            "t.yaml:2:13: error: sim.fidelity: expected one of 'circuit', 'envelope', got "
            "'circut'; did you mean 'circuit'?");
  EXPECT_EQ(diagnostics_of("controller:\n  planner:\n    local_direction: up\n"),
            "t.yaml:3:22: error: controller.planner.local_direction: expected one of 'left', "
            "'right', got 'up'");
}

TEST(Diagnostics, CrossFieldPulseWidthAgainstVcoPeriod) {
  // Module 4 runs fastest: 11400 Hz * 1.14 = 12996 Hz, period 76.9468 us < 100 us.
  EXPECT_EQ(diagnostics_of("hardware:\n  receiver:\n    pulse_width_s: 1e-4\n"),
            "t.yaml:3:20: error: hardware.receiver.pulse_width_s: expected less than the shortest "
            "VCO period, of modules[4]: 1/(f0_hz (1 + vco_clamp)) = 7.69468e-05 s, got 1e-04");
  // Just below the period is fine, just above is not.
  EXPECT_EQ(diagnostics_of("hardware:\n  receiver:\n    pulse_width_s: 7.69e-5\n"), "");
  EXPECT_NE(diagnostics_of("hardware:\n  receiver:\n    pulse_width_s: 7.70e-5\n"), "");
}

TEST(Diagnostics, CrossFieldJointLimits) {
  EXPECT_EQ(diagnostics_of("arm:\n  geometry:\n    theta1_min_deg: 120\n"),
            "t.yaml:3:21: error: arm.geometry.theta1_min_deg: expected less than theta1_max_deg "
            "(110), got 120");
}

TEST(Diagnostics, CrossSectionTaskOperationsMustBeInTheCostTable) {
  const std::string yaml =
      "timing:\n"
      "  tasks:\n"
      "    - name: poll\n"
      "      resource: senscon\n"
      "      period: 20 ms\n"
      "      operations: [port_write, tangent*80, warp_drive]\n";
  EXPECT_EQ(diagnostics_of(yaml),
            "t.yaml:6:19: error: timing.tasks[0].operations: expected operations of "
            "hardware.costs, as 'op' or 'op*count', got 'warp_drive'");
}

TEST(Diagnostics, PeriodicTaskNeedsAPeriod) {
  EXPECT_EQ(diagnostics_of("timing:\n  tasks:\n    - {name: a, resource: planner}\n"),
            "t.yaml:3:7: error: timing.tasks[0].period: expected a period >= 1 us for a periodic "
            "task, got 0 ns");
}

TEST(Diagnostics, EveryProblemIsReportedInFileOrder) {
  const std::string yaml =
      "sim:\n"
      "  seed: -1\n"
      "arm:\n"
      "  geometry:\n"
      "    l1_m: 0\n"
      "  servoo: {}\n";
  EXPECT_EQ(diagnostics_of(yaml),
            "t.yaml:2:9: error: sim.seed: expected an integer >= 0, got -1\n"
            "t.yaml:5:11: error: arm.geometry.l1_m: expected a number in (0, 10] (m), got 0\n"
            "t.yaml:6:3: error: arm.servoo: unknown key; did you mean 'servo'?");
}

TEST(Diagnostics, BadSetPath) {
  EXPECT_EQ(
      diagnostics_of("{}", {"arm.geometri.l1_m=3"}),
      "--set arm.geometri.l1_m=3: error: arm.geometri: unknown key; did you mean 'geometry'?");
  EXPECT_EQ(diagnostics_of("{}", {"a..b=1"}),
            "--set a..b=1: error: bad key path 'a..b': expected a key name at position 3");
  EXPECT_EQ(diagnostics_of("{}", {"sim.seed"}),
            "--set sim.seed: error: expected key.path=value, got 'sim.seed'");
  EXPECT_EQ(diagnostics_of("{}", {"hardware.modules[7].f0_hz=1"}),
            "--set hardware.modules[7].f0_hz=1: error: hardware.modules[7]: index out of range: "
            "the list has 5 elements (replace the whole list to add elements)");
}

TEST(Diagnostics, BadSetValue) {
  EXPECT_EQ(diagnostics_of("{}", {"hardware.adc.bits=0"}),
            "--set hardware.adc.bits=0: error: hardware.adc.bits: expected an integer in [1, 8], "
            "got 0");
  EXPECT_EQ(diagnostics_of("{}", {"sim.seed=["}),
            "--set sim.seed=[: error: sim.seed: malformed value: end of sequence flow not found");
}

TEST(Diagnostics, SetBreakingACrossFieldCheckIsNamed) {
  // 180 kHz * 1.14 = 205.2 kHz: period 4.87329 us, shorter than the 5 us pulse.
  EXPECT_EQ(diagnostics_of("{}", {"hardware.modules[4].f0_hz=180000"}),
            "--set hardware.modules[4].f0_hz=180000: error: hardware.receiver.pulse_width_s: "
            "expected less than the shortest VCO period, of modules[4]: 1/(f0_hz (1 + vco_clamp)) "
            "= 4.87329e-06 s, got 5e-06");
}

TEST(Diagnostics, SetCanRepairAFileCheck) {
  // The file's pulse is too long; the --set shortens it: the final values are consistent.
  EXPECT_EQ(diagnostics_of("hardware:\n  receiver:\n    pulse_width_s: 1e-4\n",
                           {"hardware.receiver.pulse_width_s=4e-6"}),
            "");
}

TEST(Diagnostics, ThrowingLoaderListsEveryDiagnostic) {
  try {
    load_scenario_or_throw("/nonexistent/dir/x.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/dir/x.yaml: error: cannot open scenario file: no such file");
  }
}

}  // namespace
}  // namespace skinsim::scenario
