// Plots of a co-simulation run (SYSTEM.md section 12): the configuration-space plot of the
// paper's Fig. 16 (the path over the true C-space obstacle image, contour-following points
// marked, hit and leave points, the verdict and its cause in the title) and workspace
// snapshots of the arm with their times, the pairs lit at each and their beams, the
// obstacles and the target poses. Drawn with gnuplot in batch from the run's own traces.
// Legend entries only for what the run has (no "leave L" without a leave point).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "skinsim/scenario/scenario.h"

namespace skinsim::report {

// What the plots say of the run's end: summary.json's result and the cause (the reason of
// the leg that ended the run).
struct RunVerdict {
  std::string result;  // "reached", "unreachable", "timeout", ...
  std::string cause;   // e.g. "leave point not found: back at the hit point"
};

// One gnuplot script of the run's plots.
struct PlotScript {
  std::string name;  // "cspace_path.gp"
  std::string text;
};

class TracedSeries;

// The gnuplot processes of write_run_plots started ahead (traces::GnuplotProcess), one per
// script, in `dir`: made before the run, their start-up overlaps the simulation. Without
// one, write_run_plots starts gnuplot when its script is ready.
class RunPlotters {
 public:
  explicit RunPlotters(const std::filesystem::path& dir);
  ~RunPlotters();  // the processes not used are ended
  RunPlotters(const RunPlotters&) = delete;
  RunPlotters& operator=(const RunPlotters&) = delete;
  // Draws `script` (in `dir`) with its process started ahead, or as run_gnuplot.
  void run(const std::filesystem::path& dir, const std::string& name, const std::string& script);

 private:
  struct Processes;
  std::unique_ptr<Processes> processes_;
};

// Writes the plots' data files into `dir` (from signals.csv, planner.csv, adc_samples.csv
// there; the samples from `tap` instead when given, traced_series.h) and returns the
// scripts, not yet run (the tests read them).
std::vector<PlotScript> run_plot_scripts(const scenario::Scenario& s,
                                         const std::filesystem::path& dir, const RunVerdict& v,
                                         const TracedSeries* tap = nullptr);

// The same, run through gnuplot: cspace_path.png/.svg and workspace.png in `dir`. Throws
// traces::GnuplotError or InputError.
// `plotters`: the processes started ahead in `dir`.
void write_run_plots(const scenario::Scenario& s, const std::filesystem::path& dir,
                     const RunVerdict& v, const TracedSeries* tap = nullptr,
                     RunPlotters* plotters = nullptr);

}  // namespace skinsim::report
