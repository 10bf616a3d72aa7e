// Study kind "worlds": the worlds section and its diagnostics, cases = worlds x grid with
// the world varying slowest, hashes and ids that see the worlds, and the runner's outputs
// (world column, series kept in the case files across a resume, tally, gallery) with an
// evaluator that fakes the co-simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "skinsim/sweep/cases.h"
#include "skinsim/sweep/runner.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/output_dir.h"
#include "sweep_test_util.h"

namespace skinsim::sweep {
namespace {

using testing::errors_of;
using testing::slurp;
using testing::TempDir;

Study worlds_study(const TempDir& dir, const std::string& worlds, const std::string& params) {
  dir.write("base.yaml", "name: base\n");
  return load_study_or_throw(dir.write("study.yaml",
                                       "study: {name: w, kind: worlds, base_scenario: base.yaml}\n"
                                       "worlds: " +
                                           worlds + "\n" + params));
}

TEST(WorldsKind, CasesAreWorldsTimesTheGridWorldSlowest) {
  TempDir dir;
  const Study s = worlds_study(dir, "{seed: 4, count: 3, first: 10, obstacles: 2..3}",
                               "parameters:\n  - {key: sim.seed, values: [1, 2]}\n");
  ASSERT_TRUE(s.worlds);
  EXPECT_EQ(s.worlds->seed, 4u);
  EXPECT_EQ(s.worlds->params.min_obstacles, 2);
  EXPECT_EQ(s.worlds->params.max_obstacles, 3);
  const auto cases = enumerate_cases(s);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(case_count(s), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(cases[i].world, 10 + i / 2);
    EXPECT_EQ(cases[i].sets.at(0).second, i % 2 ? "2" : "1");
  }
  EXPECT_NE(cases[0].id, cases[2].id);  // same sets, other world
  // The worlds section is part of the study hash; without parameters one case per world.
  const Study other = worlds_study(dir, "{seed: 5, count: 3, first: 10, obstacles: 2..3}",
                                   "parameters:\n  - {key: sim.seed, values: [1, 2]}\n");
  EXPECT_NE(study_hash(s), study_hash(other));
  const Study bare = worlds_study(dir, "{seed: 4, count: 2}", "");
  EXPECT_EQ(case_count(bare), 2u);
  EXPECT_EQ(bare.worlds->params.min_obstacles, 1);
  EXPECT_EQ(bare.worlds->params.max_obstacles, 4);
}

TEST(WorldsKind, WorldsSectionDiagnostics) {
  TempDir dir;
  EXPECT_EQ(errors_of(dir, "study: {name: w, kind: worlds, base_scenario: base.yaml}\n"),
            "study.yaml:1:1: error: worlds: missing required section (kind worlds: {seed, count})");
  EXPECT_EQ(errors_of(dir,
                      "study: {name: w, kind: worlds, base_scenario: base.yaml}\n"
                      "worlds: {seed: 1, count: 2, obstacles: 0..0}\n"),
            "study.yaml:2:9: error: worlds: worlds: obstacles 0..0: every world needs at least "
            "1 obstacle (MIN >= 1)");
  EXPECT_EQ(errors_of(dir,
                      "study: {name: w, kind: worlds, base_scenario: base.yaml}\n"
                      "worlds: {seed: 1, count: 0, obstacles: 1-4}\n"),
            "study.yaml:2:26: error: worlds.count: expected an integer in [1, 1e+05], got 0\n"
            "study.yaml:2:40: error: worlds.obstacles: worlds: obstacles: expected MIN..MAX or "
            "N (whole numbers), got '1-4'");
  EXPECT_EQ(errors_of(dir,
                      "study: {name: w, kind: run, base_scenario: base.yaml}\n"
                      "worlds: {seed: 1, count: 2}\n"
                      "parameters:\n  - {key: sim.seed, values: [1]}\n"),
            "study.yaml:2:9: error: worlds: only with kind 'worlds'");
  EXPECT_EQ(errors_of(dir,
                      "study: {name: w, kind: worlds, base_scenario: base.yaml}\n"
                      "worlds: {seed: 1, count: 2, cuont: 3}\n"
                      "parameters:\n  - {key: host.start_theta1_deg, values: [1]}\n"),
            "study.yaml:2:29: error: worlds.cuont: unknown key; did you mean 'count'?\n"
            "study.yaml:4:11: error: parameters[0].key: 'host.start_theta1_deg' is set by each "
            "generated world (kind worlds)");
}

// Fakes a world's run: world 1 fails (a timeout with a short path), world 0 is correct.
CaseMetrics fake_world(const CaseInput& in) {
  CaseMetrics m;
  const bool fail = in.world->index == 1;
  m.values = {{"correct", fail ? 0.0 : 1.0},
              {"min_clearance_m", fail ? 0.03 : 0.05},
              {"time_to_verdict_s", fail ? std::nan("") : 12.5},
              {"path_bound_ratio", fail ? 9.0 : 0.4},
              {"path_closing_bound_ratio", fail ? 8.0 : 1.5}};
  m.labels = {{"world_id", "world-000" + std::to_string(in.world->index)},
              {"expected", "reached"},
              {"got", fail ? "timeout" : "reached"},
              {"outcome", fail ? "timeout" : "correct"}};
  if (fail)
    m.series = {{"path_theta1_deg", {0, 10, 20}},
                {"path_theta2_deg", {0, 5, 5}},
                {"path_mode", {0, 1, 1}},
                {"hit_theta1_deg", {10}},
                {"hit_theta2_deg", {5}}};
  return m;
}

// Fakes three runs: world 0 correct with a corner `skinsim check` flags, world 1 a contact
// in a flagged world, world 2 a contact in an unflagged one.
CaseMetrics fake_contacts(const CaseInput& in) {
  CaseMetrics m;
  const std::size_t i = in.world->index;
  const bool contact = i > 0;
  m.values = {{"correct", contact ? 0.0 : 1.0},
              {"sharp_corner", i < 2 ? 1.0 : 0.0},
              {"min_clearance_m", contact ? 0.0 : 0.02}};
  m.labels = {{"world_id", "world-000" + std::to_string(i)},
              {"expected", "reached"},
              {"got", contact ? "collision" : "reached"},
              {"outcome", contact ? "contact" : "correct"}};
  return m;
}

// Contacts in worlds the corner check flags are told apart from the others.
TEST(WorldsKind, TallySeparatesContactsTheCornerCheckNamed) {
  TempDir dir;
  const Study s = worlds_study(dir, "{seed: 3, count: 3}", "");
  RunnerOptions o;
  o.out_dir = dir.path() / "out";
  o.jobs = 1;
  o.quiet = true;
  o.plots = false;
  o.evaluator = &fake_contacts;
  run_study(s, o);
  const auto t = nlohmann::json::parse(slurp(o.out_dir / "summary.json")).at("tally");
  EXPECT_EQ(t.at("contact"), 2);
  EXPECT_EQ(t.at("sharp_corner_worlds"), 2);
  EXPECT_EQ(t.at("sharp_corner_contacts"), 1);
  EXPECT_EQ(t.at("contact_unflagged"), 1);
  ASSERT_EQ(t.at("failures").size(), 2u);
  EXPECT_EQ(t.at("failures")[0].at("sharp_corner"), true);
  EXPECT_EQ(t.at("failures")[1].at("sharp_corner"), false);
}

TEST(WorldsKind, RunnerWritesWorldColumnTallyAndGallery) {
  TempDir dir;
  const Study s = worlds_study(dir, "{seed: 3, count: 2}", "");
  RunnerOptions o;
  o.out_dir = dir.path() / "out";
  o.jobs = 2;
  o.quiet = true;
  o.evaluator = &fake_world;
  run_study(s, o);
  const std::string csv = slurp(o.out_dir / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,world,correct,min_clearance_m,time_to_verdict_s,path_bound_ratio,"
            "path_closing_bound_ratio,world_id,expected,got,outcome");
  EXPECT_NE(csv.find("\n1,1,0,0.03,nan,9,8,world-0001,reached,timeout,timeout\n"),
            std::string::npos)
      << csv;
  const auto summary = nlohmann::json::parse(slurp(o.out_dir / "summary.json"));
  const auto& t = summary.at("tally");
  EXPECT_EQ(t.at("correct"), 1);
  EXPECT_EQ(t.at("timeout"), 1);
  EXPECT_EQ(t.at("wrong"), 0);
  EXPECT_EQ(t.at("worst_path_bound_ratio"), 0.4);  // the timeout has no verdict
  EXPECT_EQ(t.at("over_bound"), 0);
  EXPECT_EQ(t.at("worst_path_closing_bound_ratio"), 1.5);
  EXPECT_EQ(t.at("over_closing_bound"), 1);
  EXPECT_EQ(t.at("min_clearance_m"), 0.03);
  EXPECT_EQ(t.at("max_time_to_verdict_s"), 12.5);
  ASSERT_EQ(t.at("failures").size(), 1u);
  EXPECT_EQ(t.at("failures")[0].at("world"), "world-0001");
  EXPECT_EQ(summary.at("worlds").at("obstacles"), "1..4");
  // The path stays in the failed case's file (and only there).
  const auto case1 = nlohmann::json::parse(slurp(o.out_dir / "cases" / "1.json"));
  EXPECT_EQ(case1.at("world"), 1);
  EXPECT_EQ(case1.at("series").at(0).at(1), nlohmann::json({0, 10, 20}));
  EXPECT_FALSE(nlohmann::json::parse(slurp(o.out_dir / "cases" / "0.json")).contains("series"));
  if (traces::gnuplot_available()) {
    EXPECT_EQ(summary.at("gallery"), nlohmann::json({"gallery/world-0001.png"}));
    EXPECT_TRUE(std::filesystem::exists(o.out_dir / "gallery" / "world-0001.png"));
    EXPECT_EQ(traces::list_files(o.out_dir / "gallery").size(), 1u);  // no data left behind
  }
  // A resume loads both cases (series included) and gives the same table.
  o.evaluator = [](const CaseInput&) -> CaseMetrics { throw std::runtime_error("recomputed"); };
  const StudyRunResult again = run_study(s, o);
  EXPECT_EQ(again.resumed, 2u);
  EXPECT_EQ(slurp(o.out_dir / "results.csv"), csv);
}

}  // namespace
}  // namespace skinsim::sweep
