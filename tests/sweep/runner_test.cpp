// The runner: identical results for any thread count, resume after an interruption
// without recomputing finished cases, stale case files recomputed, folder checks, and the
// table and summary against an independent evaluation of the selftest formula.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "skinsim/core/error.h"
#include "skinsim/core/rng.h"
#include "skinsim/sweep/cases.h"
#include "skinsim/sweep/runner.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/hash.h"
#include "sweep_test_util.h"

namespace skinsim::sweep {
namespace {

using testing::slurp;
using testing::TempDir;

// 3 albedos × 4 phases = 12 cases of the selftest kind, with two plots.
Study small_study(const TempDir& dir, const std::string& albedos = "[0.25, 0.5, 0.75]") {
  dir.write("base.yaml", "name: base\n");
  const auto file =
      dir.write("study.yaml",
                "study: {name: small, kind: selftest, base_scenario: base.yaml, "
                "seed: 5}\n"
                "parameters:\n"
                "  - {key: world.arm_albedo, values: " +
                    albedos +
                    "}\n"
                    "  - {key: computers.planner.phase, range: [0, 0.3], steps: 4}\n"
                    "plots:\n"
                    "  - {type: line, x: computers.planner.phase, y: sum, series: "
                    "world.arm_albedo}\n"
                    "  - {type: map, x: world.arm_albedo, y: computers.planner.phase, "
                    "z: wave}\n");
  return load_study_or_throw(file);
}

RunnerOptions options(const std::filesystem::path& out, unsigned jobs) {
  RunnerOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.quiet = true;
  o.software_version = "test";
  return o;
}

// The selftest evaluator wrapped to count (and remember) the cases it evaluates.
struct Counting {
  std::atomic<int> calls{0};
  std::mutex mutex;
  std::set<std::size_t> indices;
  CaseEvaluator evaluator() {
    return [this](const CaseInput& in) {
      ++calls;
      {
        std::lock_guard<std::mutex> lock(mutex);
        indices.insert(in.index);
      }
      return evaluator_for("selftest")(in);
    };
  }
};

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}

TEST(Runner, TableAndSummaryMatchTheSelftestFormula) {
  TempDir dir;
  const Study s = small_study(dir);
  const auto r = run_study(s, options(dir.path() / "out", 2));
  EXPECT_EQ(r.cases, 12u);
  EXPECT_EQ(r.computed, 12u);
  const std::string csv = slurp(dir.path() / "out/results.csv");
  const auto rows = csv_rows(csv);
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"index", "world.arm_albedo", "computers.planner.phase_s",
                                      "sum", "product", "wave", "noise", "sign"}));
  const double albedo[] = {0.25, 0.5, 0.75}, phase_s[] = {0, 0.1, 0.2, 0.3};
  double sum_min = 1e9, sum_max = -1e9, sum_total = 0;
  for (int i = 0; i < 12; ++i) {
    const double a = albedo[i / 4], p = phase_s[i % 4];
    const auto& row = rows[static_cast<std::size_t>(i) + 1];
    ASSERT_EQ(row.size(), 8u);
    EXPECT_EQ(std::stoi(row[0]), i);
    EXPECT_DOUBLE_EQ(std::stod(row[1]), a);
    EXPECT_NEAR(std::stod(row[2]), p, 1e-12);
    EXPECT_NEAR(std::stod(row[3]), a + p, 1e-12);
    EXPECT_NEAR(std::stod(row[4]), a * p, 1e-12);
    EXPECT_NEAR(std::stod(row[5]), std::sin(a) + std::sin(2 * p), 1e-12);
    EXPECT_EQ(std::stod(row[6]),
              Rng(case_seed(5, static_cast<std::size_t>(i)), "selftest").uniform());
    EXPECT_EQ(row[7], "positive");
    sum_min = std::min(sum_min, a + p), sum_max = std::max(sum_max, a + p), sum_total += a + p;
  }
  const auto summary = nlohmann::json::parse(slurp(dir.path() / "out/summary.json"));
  EXPECT_EQ(summary["case_count"], 12);
  EXPECT_EQ(summary["study_hash"], r.study_hash);
  EXPECT_EQ(summary["results_sha256"], traces::sha256_hex(csv));
  EXPECT_NEAR(summary["metrics"]["sum"]["min"].get<double>(), sum_min, 1e-12);
  EXPECT_NEAR(summary["metrics"]["sum"]["max"].get<double>(), sum_max, 1e-12);
  EXPECT_NEAR(summary["metrics"]["sum"]["mean"].get<double>(), sum_total / 12, 1e-12);
  EXPECT_EQ(summary["labels"]["sign"]["positive"], 12);
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out/cases" / (std::to_string(i) + ".json")));
  if (traces::gnuplot_available()) {
    for (const char* f : {"plots/plot0_line_sum.png", "plots/plot0_line_sum.svg",
                          "plots/plot1_map_wave.png", "plots/plot1_map_wave.svg"})
      EXPECT_GT(std::filesystem::file_size(dir.path() / "out" / f), 1000u) << f;
    // The scripts (issue 19 part 4): one viridis palette, values printed on the map's cells,
    // readable labels with units, a marker shape per series.
    const std::string line = slurp(dir.path() / "out/plots/plot0_line_sum.gp");
    const std::string map = slurp(dir.path() / "out/plots/plot1_map_wave.gp");
    for (const std::string* gp : {&line, &map})
      EXPECT_EQ(gp->find("rgbformulae"), std::string::npos);
    EXPECT_NE(map.find("set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 "
                       "'#5ec962', 1 '#fde725')"),
              std::string::npos);
    EXPECT_NE(map.find("with labels"), std::string::npos) << map;
    EXPECT_NE(map.find("set cbrange ["), std::string::npos);
    EXPECT_NE(line.find("set xlabel 'phase [s]'"), std::string::npos) << line;
    EXPECT_NE(line.find("title 'arm albedo = 0.25'"), std::string::npos) << line;
    std::set<std::string> shapes;
    for (std::size_t at = 0; (at = line.find(" pt ", at)) != std::string::npos; ++at)
      shapes.insert(line.substr(at + 4, 2));
    EXPECT_EQ(shapes.size(), 3u) << line;  // three albedos, three shapes
  }
}

// A map whose values are all equal has no colour bar of an invented range: it says the value.
TEST(Runner, ConstantMapSaysItsValueInsteadOfAColourBar) {
  if (!traces::gnuplot_available()) GTEST_SKIP() << "no gnuplot";
  TempDir dir;
  dir.write("base.yaml", "name: base\n");
  const auto file = dir.write(
      "study.yaml",
      "study: {name: flat, kind: selftest, base_scenario: base.yaml, seed: 5}\n"
      "parameters:\n  - {key: world.arm_albedo, values: [0.25, 0.5]}\n"
      "  - {key: computers.planner.phase, values: [0, 0]}\n"
      "plots:\n  - {type: map, x: world.arm_albedo, y: computers.planner.phase, z: product}\n");
  run_study(load_study_or_throw(file), options(dir.path() / "out", 1));  // product = a * 0
  const std::string map = slurp(dir.path() / "out/plots/plot0_map_product.gp");
  EXPECT_NE(map.find("unset colorbox"), std::string::npos) << map;
  EXPECT_NE(map.find("'every cell: 0'"), std::string::npos) << map;
}

TEST(Runner, ResultsIdenticalForOneAndTwoThreads) {
  TempDir dir;
  Study s = small_study(dir);
  RunnerOptions one = options(dir.path() / "j1", 1), two = options(dir.path() / "j2", 2);
  one.plots = two.plots = false;
  const auto r1 = run_study(s, one), r2 = run_study(s, two);
  EXPECT_EQ(slurp(dir.path() / "j1/results.csv"), slurp(dir.path() / "j2/results.csv"));
  EXPECT_EQ(r1.results_sha256, r2.results_sha256);
  for (std::size_t i = 0; i < 12; ++i) {
    const std::string f = "cases/" + std::to_string(i) + ".json";
    EXPECT_EQ(slurp(dir.path() / "j1" / f), slurp(dir.path() / "j2" / f)) << f;
  }
}

TEST(Runner, InterruptedStudyResumesWithoutRecomputing) {
  TempDir dir;
  const Study s = small_study(dir);
  RunnerOptions full = options(dir.path() / "full", 1);
  full.plots = false;
  run_study(s, full);

  Counting first;
  RunnerOptions o = options(dir.path() / "out", 1);
  o.plots = false;
  o.evaluator = first.evaluator();
  o.stop_after = 5;
  const auto r1 = run_study(s, o);
  EXPECT_TRUE(r1.interrupted);
  EXPECT_EQ(first.calls, 5);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out/results.csv"));  // nothing half-done

  Counting second;
  o.evaluator = second.evaluator();
  o.stop_after.reset();
  o.resume = true;
  const auto r2 = run_study(s, o);
  EXPECT_FALSE(r2.interrupted);
  EXPECT_EQ(r2.resumed, 5u);
  EXPECT_EQ(second.calls, 7);
  for (std::size_t i : first.indices) EXPECT_EQ(second.indices.count(i), 0u) << i;
  EXPECT_EQ(slurp(dir.path() / "out/results.csv"), slurp(dir.path() / "full/results.csv"));

  // A complete folder run again recomputes nothing and gives the same bytes.
  Counting third;
  o.evaluator = third.evaluator();
  run_study(s, o);
  EXPECT_EQ(third.calls, 0);
  EXPECT_EQ(slurp(dir.path() / "out/results.csv"), slurp(dir.path() / "full/results.csv"));
}

TEST(Runner, CaseFileWithWrongIdIsRecomputed) {
  TempDir dir;
  const Study s = small_study(dir);
  RunnerOptions o = options(dir.path() / "out", 2);
  o.plots = false;
  run_study(s, o);
  const std::string before = slurp(dir.path() / "out/results.csv");
  auto j = nlohmann::json::parse(slurp(dir.path() / "out/cases/3.json"));
  j["id"] = std::string(64, '0');
  j["values"][0][1] = 1e6;  // a wrong value that must not reach the table
  dir.write("out/cases/3.json", j.dump());
  dir.write("out/cases/7.json", "{ truncated");
  Counting c;
  o.evaluator = c.evaluator();
  const auto r = run_study(s, o);
  EXPECT_EQ(r.recomputed_stale, 2u);
  EXPECT_EQ(c.indices, (std::set<std::size_t>{3, 7}));
  EXPECT_EQ(slurp(dir.path() / "out/results.csv"), before);
}

// The checksum: a metric edited (or removed) by hand, id and index intact, is recomputed
// and the table is the original one.
TEST(Runner, EditedMetricInACaseFileIsRecomputed) {
  TempDir dir;
  const Study s = small_study(dir);
  RunnerOptions o = options(dir.path() / "out", 2);
  o.plots = false;
  run_study(s, o);
  const std::string before = slurp(dir.path() / "out/results.csv");
  const std::string summary = slurp(dir.path() / "out/summary.json");
  auto j = nlohmann::json::parse(slurp(dir.path() / "out/cases/4.json"));
  ASSERT_TRUE(j.contains("sha256"));
  j["values"][0][1] = j["values"][0][1].get<double>() + 1.0;  // a plausible wrong value
  dir.write("out/cases/4.json", j.dump(2));
  auto k = nlohmann::json::parse(slurp(dir.path() / "out/cases/9.json"));
  k["values"].erase(0);  // a metric removed
  dir.write("out/cases/9.json", k.dump(2));
  Counting c;
  o.evaluator = c.evaluator();
  o.resume = true;
  const auto r = run_study(s, o);
  EXPECT_EQ(r.recomputed_stale, 2u);
  EXPECT_EQ(c.indices, (std::set<std::size_t>{4, 9}));
  EXPECT_EQ(slurp(dir.path() / "out/results.csv"), before);
  EXPECT_EQ(slurp(dir.path() / "out/summary.json"), summary);
}

TEST(Runner, FolderOfAnotherStudyNeedsForce) {
  TempDir dir;
  RunnerOptions o = options(dir.path() / "out", 1);
  o.plots = false;
  run_study(small_study(dir), o);
  const Study other = small_study(dir, "[0.1, 0.2]");
  try {
    run_study(other, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds the results of a different study"),
              std::string::npos)
        << e.what();
  }
  o.force = true;
  const auto r = run_study(other, o);
  EXPECT_EQ(r.computed, 8u);
  EXPECT_EQ(csv_rows(slurp(dir.path() / "out/results.csv")).size(), 9u);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out/cases/8.json"));  // old cases gone

  RunnerOptions fresh = options(dir.path() / "nothere", 1);
  fresh.resume = true;
  EXPECT_THROW(run_study(other, fresh), InputError);
  dir.write("notastudy/file.txt", "x");
  EXPECT_THROW(run_study(other, options(dir.path() / "notastudy", 1)), InputError);
}

TEST(Runner, EvaluatorFailureKeepsFinishedCasesAndWritesNoResults) {
  TempDir dir;
  const Study s = small_study(dir);
  RunnerOptions o = options(dir.path() / "out", 1);
  o.evaluator = [](const CaseInput& in) -> CaseMetrics {
    if (in.index == 4) throw NumericalError("test", 0.0, "case 4 fails");
    return evaluator_for("selftest")(in);
  };
  EXPECT_THROW(run_study(s, o), NumericalError);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out/results.csv"));
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out/cases" / (std::to_string(i) + ".json")));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out/cases/4.json"));
}

}  // namespace
}  // namespace skinsim::sweep
