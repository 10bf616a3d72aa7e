// Study kind "faults": the faults: and mutations: sections and their diagnostics, the cases
// (the fault-free base first, each entry alone), the classification against the
// fault-free run on hand-made checked runs, and a short campaign through the real checks
// (analysis, monitors, verdict) with its tally and table.
#include <gtest/gtest.h>

#include <map>

#include <nlohmann/json.hpp>

#include "../../sweep/src/campaign_check.h"
#include "../../sweep/src/campaign_text.h"
#include "../../sweep/src/fault_generator.h"
#include "skinsim/scenario/load.h"
#include "skinsim/sweep/cases.h"
#include "skinsim/sweep/runner.h"
#include "skinsim/traces/json_io.h"
#include "sweep_test_util.h"

namespace skinsim::sweep {
namespace {

using testing::errors_of;
using testing::slurp;
using testing::TempDir;

constexpr const char* kHeader = "study: {name: f, kind: faults, base_scenario: base.yaml}\n";

TEST(FaultsKind, CasesAreTheBaseThenEachEntryAlone) {
  TempDir dir;
  dir.write("base.yaml",
            "name: base\nfaults:\n  - {kind: adc_bit_flip, bit: 0, from: 1 s, until: 2 s}\n");
  const Study s = load_study_or_throw(
      dir.write("study.yaml", std::string(kHeader) +
                                  "parameters:\n  - {key: sim.max_time, values: [3 s]}\n"
                                  "faults:\n"
                                  "  - {kind: degraded_led, module: 2, pair: 14, factor: 0.25}\n"
                                  "  - {kind: planner_step_late, delay: 2 ms, from: 1 s}\n"
                                  "mutations: [\"controller.senscon.dwell_s=0.0025\"]\n"));
  ASSERT_EQ(s.campaign.size(), 3u);
  EXPECT_EQ(s.campaign[0].name, "degraded_led module 2 pair 14 x 0.25");
  EXPECT_TRUE(s.campaign[0].fault);
  EXPECT_EQ(s.campaign[1].name, "planner_step_late by 2 ms from 1 s");
  EXPECT_EQ(s.campaign[2].name, "controller.senscon.dwell_s=0.0025");
  EXPECT_FALSE(s.campaign[2].fault);
  const auto cases = enumerate_cases(s);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(case_count(s), 4u);
  // The fixed parameter in every case, the fault-free one included.
  ASSERT_EQ(cases[0].sets.size(), 1u);
  EXPECT_EQ(cases[0].sets[0], std::make_pair(std::string("sim.max_time"), std::string("3 s")));
  for (std::size_t i = 1; i < 4; ++i) {
    ASSERT_EQ(cases[i].sets.size(), 2u);
    EXPECT_EQ(cases[i].sets[0], cases[0].sets[0]);
  }
  // A fault joins the base's own faults; the case's scenario has both, the case's last.
  const auto r = scenario::load_scenario_from_string(slurp(dir.path() / "base.yaml"), "base",
                                                     set_strings(cases[1].sets));
  ASSERT_TRUE(r.ok()) << scenario::format(r.diagnostics);
  ASSERT_EQ(r.scenario.faults.size(), 2u);
  EXPECT_EQ(r.scenario.faults[0].kind, scenario::FaultKind::kAdcBitFlip);
  EXPECT_EQ(r.scenario.faults[0].until, SimTime::s(2));
  EXPECT_EQ(r.scenario.faults[1].kind, scenario::FaultKind::kDegradedLed);
  EXPECT_DOUBLE_EQ(r.scenario.faults[1].factor, 0.25);
  EXPECT_EQ(cases[3].sets[1].first, "controller.senscon.dwell_s");
  // The entries are part of the study hash.
  const Study other = load_study_or_throw(dir.write(
      "other.yaml", std::string(kHeader) + "parameters:\n  - {key: sim.max_time, values: [3 s]}\n"
                                           "mutations: [\"controller.senscon.dwell_s=0.0025\"]\n"));
  EXPECT_NE(study_hash(s), study_hash(other));
}

// The random faults: the same for the same seed, every kind as often, each fault a valid
// scenario entry (loaded back through the scenario's own keys and target checks), windows
// inside the spec's ranges; and a random_faults: section makes one case per fault.
TEST(FaultsKind, RandomFaultsAreSeededBalancedAndValid) {
  detail::RandomFaultsSpec spec;
  spec.seed = 7;
  spec.count = 3 * scenario::kFaultKindNames.size();
  const auto a = detail::random_faults(spec, {});
  ASSERT_EQ(a.size(), spec.count);
  std::map<scenario::FaultKind, int> kinds;
  std::string list = "faults:\n";
  for (const auto& f : a) {
    ++kinds[f.kind];
    list += "  - " + detail::fault_yaml(f) + "\n";
    if (f.until > SimTime::ns(0)) {
      EXPECT_LT(f.from, spec.from_max);
      EXPECT_GE(f.until - f.from, SimTime::ms(10));
      EXPECT_LE(f.until - f.from, spec.length_max + SimTime::us(1));
    }
  }
  EXPECT_EQ(kinds.size(), scenario::kFaultKindNames.size());
  for (const auto& [kind, n] : kinds) EXPECT_EQ(n, 3);
  const auto loaded = scenario::load_scenario_from_string(list, "random.yaml", {});
  ASSERT_TRUE(loaded.ok()) << scenario::format(loaded.diagnostics);
  EXPECT_EQ(loaded.scenario.faults.size(), a.size());
  const auto b = detail::random_faults(spec, {});
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(detail::fault_yaml(a[i]), detail::fault_yaml(b[i]));
  spec.seed = 8;
  const auto c = detail::random_faults(spec, {});
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    same += detail::fault_yaml(a[i]) == detail::fault_yaml(c[i]);
  EXPECT_LT(same, 3);

  TempDir dir;
  dir.write("base.yaml", "name: base\n");
  const Study s = load_study_or_throw(
      dir.write("study.yaml", std::string(kHeader) + "random_faults: {seed: 7, count: 5}\n"));
  ASSERT_EQ(s.campaign.size(), 5u);
  EXPECT_EQ(s.campaign[0].name.rfind("random 0: ", 0), 0u) << s.campaign[0].name;
  EXPECT_EQ(
      errors_of(dir, std::string(kHeader) + "random_faults: {seed: 1, count: 0}\n"),
      "study.yaml:2:33: error: random_faults.count: expected an integer in [1, 10000], got 0");
}

TEST(FaultsKind, Diagnostics) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir,
                      "study: {name: f, kind: run, base_scenario: base.yaml}\n"
                      "parameters:\n  - {key: sim.seed, values: [1]}\n"
                      "faults: [{kind: dead_led, module: 0, pair: 0}]\n"),
            "study.yaml:4:9: error: faults: only with kind 'faults'");
  EXPECT_EQ(errors_of(dir, kHeader),
            "study.yaml:1:24: error: study.kind: kind 'faults' needs a non-empty faults: or "
            "mutations: list");
  // The scenario's own fault keys, at their positions; the hardware's targets at the entry.
  EXPECT_EQ(errors_of(dir, std::string(kHeader) + "faults:\n  - {kind: dead_led, module: 0}\n"
                                                  "  - {kind: dead_led, module: 0, pair: 16}\n"),
            "study.yaml:3:5: error: faults[0].pair: missing required key\n"
            "study.yaml:4:5: error: faults[1]: faults[0].pair: expected a pair of "
            "hardware.layout.pairs_per_module (0..15), got 16");
  EXPECT_EQ(errors_of(dir, std::string(kHeader) +
                               "mutations: [\"sim.sed=2\", \"sim.seed\", \"sim.seed=-1\"]\n"),
            "study.yaml:2:13: error: mutations[0]: unknown scenario key 'sim.sed' (did you mean "
            "'sim.seed'?)\n"
            "study.yaml:2:26: error: mutations[1]: expected KEY=VALUE (as --set takes it), got "
            "'sim.seed'\n"
            "study.yaml:2:38: error: mutations[2]: sim.seed: expected an integer >= 0, got -1");
  EXPECT_EQ(
      errors_of(dir, std::string(kHeader) + "parameters:\n  - {key: sim.seed, values: [1, 2]}\n"
                                            "mutations: [\"sim.seed=3\"]\n"),
      "study.yaml:3:5: error: parameters[0]: kind 'faults' takes fixed overrides only "
      "({key, values: [one value]}): its cases are the faults: and mutations: entries");
}

// Hand-made checked runs: a verdict failure of `property` at `t`.
detail::CheckedRun with_verdict(detail::CheckedRun r, const std::string& property, double t) {
  r.verdict.push_back({property, "planner", property + " failed", t});
  return r;
}

detail::CheckedRun sound(double clearance_m = 0.032) {
  detail::CheckedRun r;
  r.ran = true;
  r.trace_sha256 = "base";
  r.run.min_clearance_m = clearance_m;
  scheduler::LegResult l;
  l.result = scenario::LegOutcome::kReached;
  l.end = SimTime::s(10);
  l.path_length_rad = 3;
  r.run.legs.push_back(l);
  for (int i = 0; i <= 10; ++i)  // a straight path at one point per second
    r.run.path.push_back({SimTime::s(i), 0.1 * i, 0.0, "follow"});
  return r;
}

TEST(FaultsKind, ClassifiesAgainstTheFaultFreeRun) {
  const scenario::Scenario sc = scenario::load_defaults().scenario;  // limit 0.25 x 63.5 mm
  const detail::CheckedRun base = sound();
  // The base itself: no alarm, or a false alarm naming its failure.
  EXPECT_EQ(detail::classify(base, base, sc, true, false).klass, "no-alarm");
  const auto false_alarm =
      detail::classify(with_verdict(base, "max_lost_contacts", 3), base, sc, true, false);
  EXPECT_EQ(false_alarm.klass, "false-alarm");
  EXPECT_EQ(false_alarm.check, "max_lost_contacts");
  // A check the base fails as well catches nothing.
  const detail::CheckedRun noisy = with_verdict(base, "max_lost_contacts", 3);
  detail::CheckedRun same = with_verdict(noisy, "max_lost_contacts", 4);
  same.trace_sha256 = "base";
  EXPECT_EQ(detail::classify(same, noisy, sc, false, true).klass, "consequence-free");
  // Layers in order analysis, monitor, verdict; every layer that caught it listed.
  detail::CheckedRun caught = with_verdict(base, "contact", 5);
  caught.monitors.push_back({"planner_step_deadline", "monitor: planner.step", "late", 2});
  const auto k = detail::classify(caught, base, sc, false, true);
  EXPECT_EQ(k.klass, "monitor");
  EXPECT_EQ(k.caught_by, "monitor+verdict");
  EXPECT_EQ(k.text, "late");
  EXPECT_DOUBLE_EQ(k.time_s, 2);
  // Identical traces: consequence-free whatever else.
  EXPECT_EQ(detail::classify(sound(), base, sc, false, true).klass, "consequence-free");
  // The clearance margin: 32 - 15.875 mm fault-free; at 30 mm 12 % of it is used
  // (consequence-free), at 20 mm 74 % (missed: no check failed).
  detail::CheckedRun closer = sound(0.030);
  closer.trace_sha256 = "other";
  const auto near = detail::classify(closer, base, sc, false, true);
  EXPECT_EQ(near.klass, "consequence-free");
  EXPECT_NEAR(near.margin_used, (0.032 - 0.030) / (0.032 - 0.015875), 1e-12);
  closer.run.min_clearance_m = 0.020;
  const auto far = detail::classify(closer, base, sc, false, true);
  EXPECT_EQ(far.klass, "missed");
  EXPECT_NEAR(far.margin_used, (0.032 - 0.020) / (0.032 - 0.015875), 1e-12);
  EXPECT_NE(far.text.find("min clearance 20 mm against 32 mm"), std::string::npos) << far.text;
  // The path compared by shape: the same poses later (a pause) deviate by nothing; a pose
  // 2 deg off the line by 2 deg.
  detail::CheckedRun late = sound();
  late.trace_sha256 = "other";
  for (auto& p : late.run.path) p.t = p.t + SimTime::s(3);
  EXPECT_NEAR(detail::classify(late, base, sc, false, true).path_deviation_deg, 0.0, 1e-12);
  late.run.path[5].theta2_rad = 2 * 3.14159265358979323846 / 180;
  EXPECT_NEAR(detail::classify(late, base, sc, false, true).path_deviation_deg, 2.0, 1e-9);
}

// A short campaign on the timing faults' motion scenario: the seeded faults' changes are
// caught by the analysis, a late planner by the monitors, the base raises no alarm.
TEST(FaultsKind, CampaignThroughTheChecks) {
  TempDir dir;
  const std::string motion = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/faults/motion.yaml";
  const Study s = load_study_or_throw(
      dir.write("study.yaml", "study: {name: c, kind: faults, base_scenario: " + motion +
                                  "}\n"
                                  "parameters:\n  - {key: sim.max_time, values: [1 s]}\n"
                                  "faults:\n  - {kind: planner_step_late, delay: 1 ms}\n"
                                  "mutations: [\"controller.senscon.dwell_s=0.0025\"]\n"));
  RunnerOptions o;
  o.out_dir = dir.path() / "out";
  o.jobs = 2;
  o.quiet = true;
  run_study(s, o);
  const nlohmann::json sum = traces::read_json_file(o.out_dir / "summary.json");
  const nlohmann::json& t = sum.at("campaign");
  EXPECT_EQ(t.at("cases"), 2);
  EXPECT_EQ(t.at("caught"), 2);
  EXPECT_EQ(t.at("base").at("class"), "no-alarm");
  const std::string csv = slurp(o.out_dir / "results.csv");
  EXPECT_NE(csv.find("planner_no_overrun (planner.step)"), std::string::npos) << csv;
  EXPECT_NE(csv.find("poll_within_servo_cycle (senscon.poll): the analysis' worst case 42.288 ms"),
            std::string::npos)
      << csv;
  const std::string md = slurp(o.out_dir / "campaign.md");
  EXPECT_NE(md.find("2 caught (100.0 %)"), std::string::npos) << md;
}

}  // namespace
}  // namespace skinsim::sweep
