// The gnuplot scripts of a run's plots (report/run_plots.h), read as text: legend entries
// only for what the traces hold, distinct start and target markers, the verdict in the
// C-space title, time labels and lit beams on the workspace snapshots, one palette.
#include "skinsim/report/run_plots.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "skinsim/scenario/load.h"
#include "skinsim/traces/atomic_file.h"

namespace skinsim::report {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("skinsim_run_plots_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Three recorder rows, two planner rows (a hit; a leave when `leave`), two ADC samples.
void write_traces(const fs::path& d, bool leave) {
  traces::write_file_atomic(d / "signals.csv",
                            "# skinsim signal trace v1\n# types: int,real,real,text\n"
                            "time_ns,theta1_rad,theta2_rad,mode\n"
                            "0,0,0,move_to_target\n1000000000,0.2,0.1,follow\n"
                            "2500000000,0.3,0.2,follow\n");
  traces::write_file_atomic(d / "planner.csv",
                            "# skinsim signal trace v1\n# types: int,real,real,int,int\n"
                            "time_ns,reported1_rad,reported2_rad,hit,leave\n"
                            "900000000,0.19,0.1,1,0\n2400000000,0.3,0.2,0," +
                                std::string(leave ? "1" : "0") + "\n");
  traces::write_file_atomic(d / "adc_samples.csv",
                            "# skinsim signal trace v1\n# types: int,int,int,int\n"
                            "time_ns,module,pair,sensing\n0,0,3,0\n900000000,2,5,1\n");
}

scenario::Scenario rectangle() {
  return scenario::load_scenario_or_throw(
      fs::path(SKINSIM_SOURCE_DIR) / "scenarios/paper/rectangle.yaml", {});
}

// Every legend title of a script's plot command.
std::set<std::string> titles(const std::string& script) {
  std::set<std::string> out;
  const std::regex re(" title '([^']*)'");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), re);
       it != std::sregex_iterator(); ++it)
    out.insert((*it)[1]);
  return out;
}

TEST(RunPlots, LegendListsOnlyWhatHappenedAndTheVerdictIsInTheTitle) {
  const scenario::Scenario s = rectangle();
  for (const bool leave : {false, true}) {
    const fs::path d = scratch(leave ? "leave" : "noleave");
    write_traces(d, leave);
    const auto scripts = run_plot_scripts(s, d, {"unreachable", "leg 0 unreachable: no leave"});
    ASSERT_EQ(scripts.size(), 2u);
    const std::string& cs = scripts[0].text;
    const auto t = titles(cs);
    EXPECT_EQ(t.count("leave L"), leave ? 1u : 0u) << cs;
    EXPECT_EQ(fs::exists(d / "plot_leaves.dat"), leave);
    EXPECT_EQ(t.count("hit H"), 1u);
    EXPECT_EQ(t.count("start S"), 1u);
    EXPECT_EQ(t.count("targets T1-T2"), 1u);  // the rectangle has two legs
    EXPECT_NE(cs.find("'verdict: unreachable (leg 0 unreachable: no leave)'"), std::string::npos);
    // Start and targets: two layers with two point types.
    const std::regex start(R"('plot_start.dat' using 1:2 with points pt (\d+))"),
        target(R"('plot_targets.dat' using 1:2 with points pt (\d+))");
    std::smatch a, b;
    ASSERT_TRUE(std::regex_search(cs, a, start));
    ASSERT_TRUE(std::regex_search(cs, b, target));
    EXPECT_NE(a[1], b[1]);
    EXPECT_NE(cs.find("set label 'T2'"), std::string::npos);
  }
}

TEST(RunPlots, WorkspaceSnapshotsCarryTimesBeamsAndTheTargetPoses) {
  const fs::path d = scratch("ws");
  write_traces(d, false);
  const auto scripts = run_plot_scripts(rectangle(), d, {"reached", ""});
  const std::string& ws = scripts[1].text;
  EXPECT_NE(scripts[0].text.find("'verdict: reached'"), std::string::npos);
  // One label per snapshot (three rows: three snapshots), in seconds from the start.
  for (const char* label : {"'1: 0.0 s'", "'2: 1.0 s'", "'3: 2.5 s'"})
    EXPECT_NE(ws.find(label), std::string::npos) << label << "\n" << ws;
  const auto t = titles(ws);
  EXPECT_EQ(t.count("target pose"), 1u);
  EXPECT_EQ(t.count("beam of a lit pair, sensing"), 1u);  // module 2 from 0.9 s on
  EXPECT_EQ(t.count("beam of a lit pair, nothing in range"), 1u);
  // 3 snapshots: module 0 lit at all three, module 2 at the last two: 5 beams, 3 lines each.
  std::size_t beams = 0;
  for (const char* f : {"plot_ws_beams_on.dat", "plot_ws_beams_off.dat"}) {
    const std::string text = traces::read_file(d / f);
    beams += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n') - 1) / 3;
  }
  EXPECT_EQ(beams, 5u);
}

TEST(RunPlots, OnePaletteOfColourBlindSafeColours) {
  const fs::path d = scratch("palette");
  write_traces(d, true);
  const std::set<std::string> allowed{"#808080", "#3b528b", "#9db4d9", "#21918c", "#440154",
                                      "#5ec962", "#000000", "#e6a100", "#cccccc", "#ffffff"};
  for (const auto& p : run_plot_scripts(rectangle(), d, {"reached", ""})) {
    const std::regex re("#[0-9a-fA-F]{6}");
    for (auto it = std::sregex_iterator(p.text.begin(), p.text.end(), re);
         it != std::sregex_iterator(); ++it)
      EXPECT_EQ(allowed.count(it->str()), 1u) << p.name << ": " << it->str();
  }
}

}  // namespace
}  // namespace skinsim::report
