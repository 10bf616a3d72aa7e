// Study files: what a good file gives, and the exact FILE:LINE:COL errors of bad ones.
#include <gtest/gtest.h>

#include "skinsim/sweep/study.h"
#include "sweep_test_util.h"

namespace skinsim::sweep {
namespace {

using testing::errors_of;
using testing::TempDir;

TEST(StudyParse, ReadsEveryKindOfParameterAndPlot) {
  TempDir dir;
  dir.write("base.yaml", "name: base\n");
  const auto file = dir.write("sub/study.yaml",
                              "study:\n"
                              "  name: demo\n"
                              "  kind: selftest\n"
                              "  base_scenario: ../base.yaml\n"
                              "  fidelity: circuit\n"
                              "  seed: 42\n"
                              "  samples: 3\n"
                              "parameters:\n"
                              "  - {key: arm.geometry.l1_m, values: [0.4, 0.42]}\n"
                              "  - {key: computers.planner.phase, range: [0, 1e-3], steps: 3}\n"
                              "  - {key: sim.seed, range: [1, 3], steps: 3}\n"
                              "  - {key: world.arm_albedo, random: {min: 0.2, max: 0.8}}\n"
                              "plots:\n"
                              "  - {type: line, x: arm.geometry.l1_m, y: sum, series: sim.seed}\n"
                              "  - {type: map, x: arm.geometry.l1_m, y: sim.seed, z: wave}\n");
  const StudyLoadResult r = load_study(file);
  ASSERT_TRUE(r.ok()) << scenario::format(r.diagnostics);
  const Study& s = r.study;
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.kind, "selftest");
  EXPECT_EQ(s.fidelity, hardware_models::Fidelity::kCircuit);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.samples, 3u);
  EXPECT_EQ(s.base_scenario, (dir.path() / "base.yaml").lexically_normal());
  ASSERT_EQ(s.parameters.size(), 4u);
  EXPECT_EQ(s.parameters[0].values, (std::vector<std::string>{"0.4", "0.42"}));
  EXPECT_EQ(s.parameters[0].unit, "m");
  // A duration range is spelt in exact durations; an integer range in integers.
  EXPECT_EQ(s.parameters[1].type, "duration");
  EXPECT_EQ(s.parameters[1].values, (std::vector<std::string>{"0 s", "500 us", "1 ms"}));
  EXPECT_EQ(s.parameters[2].values, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(s.parameters[3].mode, Parameter::Mode::kRandom);
  EXPECT_DOUBLE_EQ(s.parameters[3].min, 0.2);
  EXPECT_DOUBLE_EQ(s.parameters[3].max, 0.8);
  ASSERT_EQ(s.plots.size(), 2u);
  EXPECT_EQ(s.plots[0].series, "sim.seed");
  EXPECT_EQ(s.plots[1].z, "wave");
  double x = 0;
  ASSERT_TRUE(numeric_value(s.parameters[1], "500 us", x));
  EXPECT_DOUBLE_EQ(x, 5e-4);
}

TEST(StudyParse, UnknownScenarioKeyAtItsPositionWithSuggestion) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: selftest, base_scenario: base.yaml}\n"
                      "parameters:\n"
                      "  - key: arm.geometry.l1_m\n"
                      "    values: [0.4]\n"
                      "  - key: hardware.reciever.amp_gain\n"
                      "    values: [10, 20]\n"),
            "study.yaml:5:10: error: parameters[1].key: unknown scenario key "
            "'hardware.reciever.amp_gain' (did you mean 'hardware.receiver.amp_gain'?)");
}

TEST(StudyParse, BadValueReportedAtTheValueWithTheLoadersReason) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: selftest, base_scenario: base.yaml}\n"
                      "parameters:\n"
                      "  - {key: world.arm_albedo, values: [0.5, 1.5, abc]}\n"),
            "study.yaml:3:43: error: parameters[0].values[1]: world.arm_albedo: expected a "
            "number in [0, 1], got 1.5\n"
            "study.yaml:3:48: error: parameters[0].values[2]: world.arm_albedo: expected a "
            "number, got 'abc'");
}

TEST(StudyParse, UnknownStudyKeysAndBadChoices) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study:\n"
                      "  nmae: s\n"
                      "  kind: rnu\n"
                      "  base_scenario: base.yaml\n"
                      "parameters:\n"
                      "  - {key: sim.seed, values: [1], stesp: 2}\n"
                      "plot: []\n"),
            // A missing key is reported at its map (the first key of a block map).
            "study.yaml:2:3: error: study.nmae: unknown key; did you mean 'name'?\n"
            "study.yaml:2:3: error: study.name: missing required key\n"
            "study.yaml:3:9: error: study.kind: expected one of 'faults', 'interference', 'run', "
            "'selftest', 'timing', 'worlds', got 'rnu'; did you mean 'run'?\n"
            "study.yaml:6:34: error: parameters[0].stesp: unknown key; did you mean 'steps'?\n"
            "study.yaml:7:1: error: plot: unknown key; did you mean 'plots'?");
}

// study.fidelity is a choice read once at load; kind interference refuses envelope at it
// (the envelope model cannot represent the beat between two modules).
TEST(StudyParse, FidelityIsAChoiceAndInterferenceNeedsCircuit) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: run, base_scenario: base.yaml, fidelity: envlope}\n"
                      "parameters:\n"
                      "  - {key: sim.seed, values: [1]}\n"),
            "study.yaml:1:65: error: study.fidelity: expected one of 'circuit', 'envelope', got "
            "'envlope'; did you mean 'envelope'?");
  const std::string interference =
      "study:\n"
      "  name: s\n"
      "  kind: interference\n"
      "  base_scenario: base.yaml\n"
      "  fidelity: ";
  const std::string params = "\nparameters:\n  - {key: interference.df_hz, values: [300]}\n";
  EXPECT_EQ(errors_of(dir, interference + "envelope" + params),
            "study.yaml:5:13: error: study.fidelity: kind 'interference' needs fidelity circuit: "
            "the envelope model has no foreign pulse train and cannot represent the beat between "
            "two modules' frequencies (docs/interference.md)");
  EXPECT_EQ(errors_of(dir, interference + "circuit" + params), "");
  dir.write("base.yaml", "name: base\n");
  const StudyLoadResult none =
      load_study(dir.write("study.yaml",
                           "study: {name: s, kind: run, base_scenario: base.yaml}\nparameters:\n"
                           "  - {key: sim.seed, values: [1]}\n"));
  ASSERT_TRUE(none.ok()) << scenario::format(none.diagnostics);
  EXPECT_FALSE(none.study.fidelity.has_value());  // each case's own sim.fidelity
}

TEST(StudyParse, RangeRandomAndPlotRules) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: selftest, base_scenario: base.yaml}\n"
                      "parameters:\n"
                      "  - {key: sim.seed, range: [1, 2]}\n"
                      "  - {key: sim.seed, range: [1, 2], steps: 3}\n"
                      "  - {key: sim.fidelity, random: {min: 0, max: 1}}\n"
                      "  - {key: world.arm_albedo, random: {min: 0.5, max: 0.1}}\n"
                      "plots:\n"
                      "  - {type: line, x: sim.sed, y: sum}\n"
                      "  - {type: map, x: sim.seed, y: sim.seed, z: summ}\n"),
            "study.yaml:1:8: error: study.samples: missing: random parameters need the number "
            "of samples per grid point\n"
            "study.yaml:3:5: error: parameters[0].steps: missing required key\n"
            "study.yaml:4:28: error: parameters[1].range: 'sim.seed' is an integer key; the "
            "range gives 1.5 (choose ends and steps that give whole numbers)\n"
            "study.yaml:5:33: error: parameters[2].random: 'sim.fidelity' is a text key; ranges "
            "and random samples need a number, integer or duration key\n"
            "study.yaml:6:53: error: parameters[3].random.max: must be greater than min\n"
            "study.yaml:8:21: error: plots[0].x: not a swept parameter: 'sim.sed'; did you mean "
            "'sim.seed'?\n"
            "study.yaml:9:46: error: plots[1].z: unknown metric 'summ' of kind 'selftest'; did "
            "you mean 'sum'?");
}

TEST(StudyParse, FileLevelProblems) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir, "study: [1, 2\n"),
            "study.yaml:2:1: error: malformed YAML: end of sequence flow not found");
  EXPECT_EQ(errors_of(dir, ""),
            "study.yaml: error: empty study: expected a map with 'study' and 'parameters'");
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: run, base_scenario: nothere.yaml}\n"
                      "parameters: []\n"),
            "study.yaml:1:44: error: study.base_scenario: cannot read the base scenario '" +
                (dir.path() / "nothere.yaml").string() +
                "'\nstudy.yaml:2:13: error: parameters: expected a non-empty list of parameters "
                "({key, values} | {key, range, steps} | {key, random}), got a list");
}

TEST(StudyParse, SectionKeyAndDuplicates) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: selftest, base_scenario: base.yaml}\n"
                      "parameters:\n"
                      "  - {key: hardware.receiver, values: [1]}\n"
                      "  - {key: sim.seed, values: [1]}\n"
                      "  - {key: sim.seed, values: [2]}\n"),
            "study.yaml:3:11: error: parameters[0].key: 'hardware.receiver' is a section or "
            "list of the scenario, not a value\n"
            "study.yaml:5:11: error: parameters[2].key: 'sim.seed' is swept twice");
}

TEST(StudyParse, BaseScenarioErrorsCarryTheirOwnPositions) {
  TempDir dir;
  dir.write("bad.yaml", "name: b\nsim:\n  sed: 3\n");
  const auto file = dir.write("s.yaml",
                              "study: {name: s, kind: selftest, base_scenario: bad.yaml}\n"
                              "parameters: [{key: sim.seed, values: [1]}]\n");
  const StudyLoadResult r = load_study(file);
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0].line, 1);
  EXPECT_EQ(r.diagnostics[0].col, 49);
  EXPECT_EQ(r.diagnostics[1].file, (dir.path() / "bad.yaml").string());
  EXPECT_EQ(r.diagnostics[1].line, 3);
  EXPECT_NE(r.diagnostics[1].message.find("did you mean 'seed'"), std::string::npos);
}

}  // namespace
}  // namespace skinsim::sweep

namespace skinsim::sweep {
namespace {

TEST(StudyParse, ShuffleIsAFlagOfTheStudy) {
  testing::TempDir dir;
  dir.write("base.yaml", "name: base\n");
  const auto file = dir.write("study.yaml",
                              "study: {name: s, kind: run, base_scenario: base.yaml, shuffle: "
                              "true}\nparameters:\n  - {key: sim.seed, values: [1]}\n");
  const StudyLoadResult r = load_study(file);
  ASSERT_TRUE(r.ok()) << scenario::format(r.diagnostics);
  EXPECT_TRUE(r.study.shuffle);
  const auto bad = dir.write("bad.yaml",
                             "study: {name: s, kind: run, base_scenario: base.yaml, shuffle: "
                             "yes}\nparameters:\n  - {key: sim.seed, values: [1]}\n");
  const std::string e = scenario::format(load_study(bad).diagnostics);
  EXPECT_NE(e.find("study.shuffle: expected true or false, got 'yes'"), std::string::npos) << e;
}

// The case count is bounded before anything is allocated: 10^11 samples, or a grid whose
// product is too large, is an error at the largest factor's value.
TEST(StudyParse, CaseCountBeyondTheLimitIsRefusedAtItsKey) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: selftest, base_scenario: base.yaml,\n"
                      "        samples: 100000000000}\n"
                      "parameters:\n"
                      "  - {key: world.arm_albedo, random: {min: 0.2, max: 0.8}}\n"),
            "study.yaml:2:18: error: study.samples: expected at most 1e+06 cases in all, got "
            "1e+11 (study.samples 1e+11)");
  EXPECT_EQ(errors_of(dir,
                      "study: {name: s, kind: selftest, base_scenario: base.yaml}\n"
                      "parameters:\n"
                      "  - {key: world.arm_albedo, range: [0, 1], steps: 1000}\n"
                      "  - {key: sim.seed, range: [1, 5000], steps: 5000}\n"),
            "study.yaml:4:46: error: parameters[1].steps: expected at most 1e+06 cases in all, "
            "got 5e+06 (parameters[0].steps 1000 x parameters[1].steps 5000)");
}

}  // namespace
}  // namespace skinsim::sweep
