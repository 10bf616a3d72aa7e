// Leg outcomes (scenario::LegOutcome): every spelling round-trips through to_string and
// parse and through a scenario file's expect.leg_results; a misspelt or empty entry is an
// error at its own FILE:LINE:COL naming the key and the allowed values. Positions are
// counted by hand from the YAML in each test (1-based).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "skinsim/scenario/leg_outcome.h"
#include "test_util.h"

namespace skinsim::scenario {
namespace {
using test::diagnostics_of;
using test::flatten;

// Every outcome a leg can end with, written out here rather than taken from the table.
const std::vector<LegOutcome> kEnded = {LegOutcome::kReached, LegOutcome::kUnreachable,
                                        LegOutcome::kCollision, LegOutcome::kAborted,
                                        LegOutcome::kTimeout};

TEST(LegOutcome, EveryOutcomeRoundTripsThroughItsSpelling) {
  std::set<std::string> spellings;
  for (const LegOutcome o : kEnded) {
    const std::string s = to_string(o);
    EXPECT_FALSE(s.empty());
    EXPECT_EQ(parse_leg_outcome(s), o) << s;
    spellings.insert(s);
  }
  EXPECT_EQ(spellings,
            (std::set<std::string>{"reached", "unreachable", "collision", "aborted", "timeout"}));
  EXPECT_EQ(kLegOutcomeNames.size(), kEnded.size());
  // An unended leg prints as nothing (the reports' old empty string) and is never parsed.
  EXPECT_EQ(to_string(LegOutcome::kNone), "");
  EXPECT_EQ(parse_leg_outcome(""), std::nullopt);
  EXPECT_EQ(parse_leg_outcome("Reached"), std::nullopt);
}

TEST(LegOutcome, VerdictsAndRunEndersSplitTheOutcomes) {
  for (const LegOutcome o : kEnded) EXPECT_NE(is_verdict(o), ends_run(o)) << to_string(o);
  EXPECT_TRUE(is_verdict(LegOutcome::kReached) && is_verdict(LegOutcome::kUnreachable));
  EXPECT_FALSE(is_verdict(LegOutcome::kNone) || ends_run(LegOutcome::kNone));
}

TEST(LegOutcome, ExpectedLegResultsLoadAsEnumsAndRoundTrip) {
  std::string yaml = "host:\n  targets:\n";
  for (std::size_t i = 0; i < kEnded.size(); ++i)
    yaml += "    - {theta1_deg: 10, theta2_deg: 20}\n";
  yaml += "expect:\n  leg_results: [reached, unreachable, collision, aborted, timeout]\n";
  const LoadResult r = load_scenario_from_string(yaml, "t.yaml");
  ASSERT_TRUE(r.ok()) << format(r.diagnostics);
  EXPECT_EQ(r.scenario.expect.leg_results, kEnded);
  const std::string text = to_yaml(r.scenario);
  EXPECT_NE(text.find("leg_results: [\"reached\", \"unreachable\", \"collision\", \"aborted\", "
                      "\"timeout\"]"),
            std::string::npos)
      << text;
  const LoadResult again = load_scenario_from_string(text, "again.yaml");
  ASSERT_TRUE(again.ok()) << format(again.diagnostics);
  EXPECT_EQ(again.scenario.expect.leg_results, kEnded);
  EXPECT_EQ(flatten(again.scenario), flatten(r.scenario));
}

TEST(LegOutcome, MisspeltExpectedResultIsAnErrorAtItsPosition) {
  const std::string targets =
      "host:\n  targets:\n    - {theta1_deg: 10, theta2_deg: 20}\n"
      "    - {theta1_deg: 20, theta2_deg: 10}\n";
  EXPECT_EQ(diagnostics_of(targets + "expect:\n  leg_results: [reached, reachd]\n"),
            "t.yaml:6:26: error: expect.leg_results[1]: expected one of 'reached', "
            "'unreachable', 'collision', 'aborted', 'timeout', got 'reachd'; did you mean "
            "'reached'?");
  // The unended outcome has no spelling a file could give.
  EXPECT_EQ(diagnostics_of(targets + "expect:\n  leg_results: [\"\", timeout]\n"),
            "t.yaml:6:17: error: expect.leg_results[0]: expected one of 'reached', "
            "'unreachable', 'collision', 'aborted', 'timeout', got ''");
  // Both entries bad: both reported, each at its own column.
  EXPECT_EQ(diagnostics_of(targets + "expect:\n  leg_results: [hit, 3]\n"),
            "t.yaml:6:17: error: expect.leg_results[0]: expected one of 'reached', "
            "'unreachable', 'collision', 'aborted', 'timeout', got 'hit'\n"
            "t.yaml:6:22: error: expect.leg_results[1]: expected one of 'reached', "
            "'unreachable', 'collision', 'aborted', 'timeout', got '3'");
}

TEST(LegOutcome, ASetOverrideIsCheckedAlike) {
  const std::string yaml = "host:\n  targets:\n    - {theta1_deg: 10, theta2_deg: 20}\n";
  const LoadResult ok = load_scenario_from_string(yaml, "t.yaml", {"expect.leg_results=[timeout]"});
  ASSERT_TRUE(ok.ok()) << format(ok.diagnostics);
  EXPECT_EQ(ok.scenario.expect.leg_results, std::vector{LegOutcome::kTimeout});
  const std::string bad = diagnostics_of(yaml, {"expect.leg_results=[tiemout]"});
  EXPECT_NE(bad.find("expect.leg_results[0]: expected one of 'reached', 'unreachable', "
                     "'collision', 'aborted', 'timeout', got 'tiemout'; did you mean 'timeout'?"),
            std::string::npos)
      << bad;
}

}  // namespace
}  // namespace skinsim::scenario
