// A study stopped by SIGINT/SIGTERM (core/interrupt.h): the finished cases stay in
// DIR/cases, DIR/incomplete.json says where it stopped, Interrupted is thrown, and the
// same study run again resumes and publishes without incomplete.json. Also the output
// folder rule for studies (traces/output_dir.h).
#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>

#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/sweep/runner.h"
#include "skinsim/traces/output_dir.h"
#include "sweep_test_util.h"

namespace skinsim::sweep {
namespace {

using testing::slurp;
using testing::TempDir;

// 6 cases of the selftest kind.
Study six_cases(const TempDir& dir) {
  dir.write("base.yaml", "name: base\n");
  return load_study_or_throw(
      dir.write("study.yaml",
                "study: {name: six, kind: selftest, base_scenario: base.yaml, seed: 3}\n"
                "parameters:\n"
                "  - {key: world.arm_albedo, values: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}\n"));
}

RunnerOptions one_thread(const std::filesystem::path& out) {
  RunnerOptions o;
  o.out_dir = out;
  o.jobs = 1;
  o.quiet = true;
  o.plots = false;
  o.software_version = "test";
  return o;
}

TEST(RunnerInterrupt, SignalKeepsFinishedCasesAndRecordsWhereItStopped) {
  set_interrupt_signal_for_test(0);
  TempDir dir;
  const Study s = six_cases(dir);
  RunnerOptions o = one_thread(dir.path() / "out");
  o.evaluator = [](const CaseInput& in) {
    if (in.index == 2) set_interrupt_signal_for_test(SIGTERM);  // arrives during case 2
    return evaluator_for("selftest")(in);
  };
  try {
    run_study(s, o);
    FAIL() << "expected Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.exit_code(), 143);
    EXPECT_NE(std::string(e.what()).find("3 of 6 cases finished"), std::string::npos) << e.what();
  }
  set_interrupt_signal_for_test(0);
  const auto out = dir.path() / "out";
  EXPECT_FALSE(std::filesystem::exists(out / "results.csv"));
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(std::filesystem::exists(out / "cases" / (std::to_string(i) + ".json")), i <= 2) << i;
  const auto note = nlohmann::json::parse(slurp(out / "incomplete.json"));
  EXPECT_EQ(note["stopped_by"], "SIGTERM");
  EXPECT_EQ(note["cases"], 6);
  EXPECT_EQ(note["finished_cases"], 3);
  EXPECT_EQ(traces::output_marker_command(out), "study");

  RunnerOptions again = one_thread(out);
  const auto r = run_study(s, again);
  EXPECT_EQ(r.resumed, 3u);
  EXPECT_EQ(r.computed, 3u);
  EXPECT_TRUE(std::filesystem::exists(out / "results.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "incomplete.json"));
}

TEST(RunnerInterrupt, AFolderOfAnotherCommandNeedsForceAndAForeignOneIsNeverReplaced) {
  set_interrupt_signal_for_test(0);
  TempDir dir;
  const Study s = six_cases(dir);
  dir.write("run/.skinsim-output", "skinsim run\n");
  dir.write("run/summary.json", "{}\n");
  EXPECT_THROW(run_study(s, one_thread(dir.path() / "run")), InputError);
  EXPECT_EQ(slurp(dir.path() / "run/summary.json"), "{}\n");
  RunnerOptions forced = one_thread(dir.path() / "run");
  forced.force = true;
  run_study(s, forced);
  EXPECT_NE(slurp(dir.path() / "run/summary.json"), "{}\n");  // the study's own summary
  EXPECT_EQ(traces::output_marker_command(dir.path() / "run"), "study");

  dir.write("mine/thesis.tex", "precious");
  RunnerOptions foreign = one_thread(dir.path() / "mine");
  foreign.force = true;
  EXPECT_THROW(run_study(s, foreign), InputError);
  EXPECT_EQ(slurp(dir.path() / "mine/thesis.tex"), "precious");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "mine/cases"));
}

}  // namespace
}  // namespace skinsim::sweep
