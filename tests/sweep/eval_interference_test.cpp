// Study kind "interference" (sweep/src/eval_interference.cpp): cases built from scenario
// key paths give the bench's metrics, deterministically, with the circuit model whatever
// sim.fidelity says (study.fidelity envelope is refused at load: study_parse_test).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "skinsim/core/error.h"
#include "skinsim/scenario/load.h"
#include "skinsim/sweep/case_evaluator.h"
#include "skinsim/sweep/study.h"
#include "sweep_test_util.h"

namespace skinsim::sweep {
namespace {

// A case of the default scenario with `sets` applied through the scenario loader, as the
// study runner builds it.
CaseInput make_case(std::vector<std::pair<std::string, std::string>> sets) {
  std::vector<std::string> text = {"interference.settle=2 ms", "interference.duration=6 ms",
                                   "interference.sample_period=50 us"};
  for (const auto& [k, v] : sets) text.push_back(k + "=" + v);
  const scenario::LoadResult r = scenario::load_defaults(text);
  EXPECT_TRUE(r.ok()) << scenario::format(r.diagnostics);
  CaseInput in;
  in.sets = std::move(sets);
  in.scenario = r.scenario;
  return in;
}

std::map<std::string, double> values(const CaseMetrics& m) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : m.values) out[k] = v;
  return out;
}

TEST(EvalInterference, FacingModulesAreHitAndFarPosesAreNot) {
  const CaseEvaluator eval = evaluator_for("interference");
  // Facing (theta2 = 153 deg: pairs 0/3 and 2/13 see each other directly), beat at 300 Hz,
  // no obstacle of the victim's own: false detections.
  const CaseMetrics facing =
      eval(make_case({{"interference.theta2_deg", "153"}, {"interference.df_hz", "300"}}));
  const auto f = values(facing);
  for (const char* name :
       {"error_counts_max", "error_counts_mean_abs", "false_detections", "missed_detections",
        "vco_pull_hz", "coupling_per_m2", "foreign_photocurrent_a", "samples"})
    ASSERT_TRUE(f.count(name)) << name;
  EXPECT_GT(f.at("coupling_direct_per_m2"), 100.0);
  EXPECT_EQ(f.at("victim_pair"), 3.0);
  EXPECT_EQ(f.at("aggressor_pair"), 13.0);
  EXPECT_GT(f.at("error_counts_max"), 20.0);
  EXPECT_GT(f.at("false_detections"), 0.0);
  EXPECT_EQ(f.at("samples"), 81.0);  // 2 ms .. 6 ms every 50 us
  std::map<std::string, std::string> labels(facing.labels.begin(), facing.labels.end());
  EXPECT_EQ(labels.at("light_path"), "direct");
  EXPECT_EQ(labels.at("within_joint_limits"), "no");
  EXPECT_EQ(labels.at("fidelity"), "circuit");
  // The arm at 90 deg: nothing faces, nothing changes.
  const auto far =
      values(eval(make_case({{"interference.theta2_deg", "90"}, {"interference.df_hz", "300"}})));
  EXPECT_EQ(far.at("coupling_per_m2"), 0.0);
  EXPECT_EQ(far.at("error_counts_max"), 0.0);
  EXPECT_EQ(far.at("false_detections"), 0.0);
}

TEST(EvalInterference, SameCaseSameMetrics) {
  const CaseEvaluator eval = evaluator_for("interference");
  const CaseInput in = make_case({{"interference.df_hz", "150"},
                                  {"interference.coupling_scale", "0.01"},
                                  {"interference.victim_signal.source", "target"}});
  const CaseMetrics a = eval(in), b = eval(in);
  ASSERT_EQ(a.values.size(), b.values.size());
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    EXPECT_EQ(a.values[i].first, b.values[i].first);
    EXPECT_EQ(a.values[i].second, b.values[i].second) << a.values[i].first;
  }
  EXPECT_EQ(a.labels, b.labels);
}

TEST(EvalInterference, BadKeysAreScenarioErrors) {
  const scenario::LoadResult r = scenario::load_defaults({"interference.aggressor_module=0"});
  EXPECT_FALSE(r.ok());
  const scenario::LoadResult r2 = scenario::load_defaults({"interference.victim_module=5"});
  EXPECT_FALSE(r2.ok());
  const scenario::LoadResult r3 = scenario::load_defaults({"interference.coupling=laser"});
  EXPECT_FALSE(r3.ok());
}

// The plot names a study may use are checked when the study is loaded: every value the
// evaluator reports is accepted, a name it never reports is refused at its position.
TEST(EvalInterference, StudyPlotsKnowEveryReportedMetric) {
  const CaseMetrics m = evaluator_for("interference")(make_case({{"interference.df_hz", "0"}}));
  testing::TempDir dir;
  dir.write("base.yaml", "name: base\n");
  const std::string head =
      "study: {name: s, kind: interference, base_scenario: base.yaml}\n"
      "parameters:\n  - {key: interference.df_hz, values: [0, 10]}\n"
      "plots:\n";
  std::string plots;
  for (const auto& [name, value] : m.values)
    plots += "  - {type: line, x: interference.df_hz, y: " + name + "}\n";
  const StudyLoadResult good = load_study(dir.write("good.yaml", head + plots));
  EXPECT_TRUE(good.ok()) << scenario::format(good.diagnostics);
  const auto bad_file =
      dir.write("bad.yaml", head + "  - {type: line, x: interference.df_hz, y: error_max}\n");
  const StudyLoadResult bad = load_study(bad_file);
  ASSERT_EQ(bad.diagnostics.size(), 1u);
  EXPECT_EQ(bad.diagnostics[0].line, 5);
  EXPECT_EQ(bad.diagnostics[0].col, 44);  // the "error_max" value
  EXPECT_NE(bad.diagnostics[0].message.find("error_max"), std::string::npos)
      << bad.diagnostics[0].message;
}

}  // namespace
}  // namespace skinsim::sweep
