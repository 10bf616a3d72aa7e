// skinsim run's viewer and plot data come from the run's own records (report::TracedSeries,
// fed as the traces are written) and its gnuplots are started ahead: the outputs must be
// what the readers of the finished run's files make of them (viewer_data, run_plot_scripts
// on the files), byte for byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "skinsim/report/run_plots.h"
#include "skinsim/report/viewer_data.h"
#include "skinsim/report/viewer_page.h"
#include "skinsim/simulation/simulation.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/gnuplot.h"

#include "short_run.h"

namespace skinsim {
namespace {

namespace fs = std::filesystem;

using testing::kRectangle;
using testing::kShort;

fs::path temp_dir(const std::string& name) {
  return testing::run_dir("skinsim_traced_outputs_test", name);
}

TEST(TracedOutputs, ViewerIsTheViewerOfTheRunsFiles) {
  SimulationOptions o;
  o.out = temp_dir("viewer");
  o.plots = false;
  Simulation sim(kRectangle, kShort, o);
  sim.run();
  const std::string page = traces::read_file(*o.out / "viewer.html");
  // The reference: the page `skinsim view` makes from the folder's files.
  const std::string from_files =
      report::viewer_html(report::viewer_data(sim.initial_scenario(), *o.out));
  EXPECT_EQ(page.size(), from_files.size());
  EXPECT_TRUE(page == from_files);
  fs::remove_all(*o.out);
}

TEST(TracedOutputs, PlotDataAreThoseOfTheRunsFiles) {
  if (!traces::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  SimulationOptions o;
  o.out = temp_dir("plots");
  o.viewer = false;
  Simulation sim(kRectangle, kShort, o);
  sim.run();
  // The reference: the plots' data and scripts made again from a copy of the traces.
  const fs::path copy = temp_dir("plots_copy");
  fs::create_directories(copy);
  for (const char* f : {"signals.csv", "planner.csv", "adc_samples.csv.gz"})
    fs::copy_file(*o.out / f, copy / f);
  const std::string cspace = traces::read_file(*o.out / "cspace_path.gp");
  const std::string title = cspace.substr(0, cspace.find("set xlabel"));
  report::RunVerdict v{"", ""};  // only the title depends on it: compared apart
  const auto scripts = report::run_plot_scripts(sim.initial_scenario(), copy, v);
  int dat_files = 0;
  for (const auto& e : fs::directory_iterator(copy)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".dat") continue;
    ++dat_files;
    EXPECT_TRUE(traces::read_file(e.path()) == traces::read_file(*o.out / name)) << name;
  }
  EXPECT_GE(dat_files, 10);
  EXPECT_EQ(scripts.at(1).name, "workspace.gp");
  EXPECT_EQ(scripts.at(1).text, traces::read_file(*o.out / "workspace.gp"));
  for (const char* f : {"cspace_path.png", "cspace_path.svg", "workspace.png"})
    EXPECT_GT(fs::file_size(*o.out / f), 1000u) << f;
  for (const auto& e : fs::directory_iterator(*o.out)) {  // no fifo, no stderr file left
    EXPECT_TRUE(fs::is_regular_file(e.symlink_status())) << e.path();
    EXPECT_EQ(e.path().string().find(".stderr"), std::string::npos) << e.path();
  }
  fs::remove_all(*o.out);
  fs::remove_all(copy);
}

TEST(TracedOutputs, FailedRunLeavesNoGnuplotBehind) {
  if (!traces::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  SimulationOptions o;
  o.out = temp_dir("unused");
  {
    Simulation sim(kRectangle, kShort, o);  // the gnuplots started, never given a script
  }
  EXPECT_FALSE(fs::exists(*o.out));
  for (const auto& e : fs::directory_iterator(o.out->parent_path()))
    EXPECT_EQ(e.path().filename().string().find(o.out->filename().string() + ".tmp-"),
              std::string::npos)
        << e.path();
}

}  // namespace
}  // namespace skinsim
