// Plots of a co-simulation run (SYSTEM.md section 12): the configuration-space plot of the
// paper's Fig. 16 (the path over the true C-space obstacle image, contour-following points
// marked, hit and leave points) and workspace snapshots of the arm, the obstacles and the
// beams that sensed something. Drawn with gnuplot in batch from the run's own traces.
#pragma once

#include <filesystem>

#include "skinsim/scenario/scenario.h"

namespace skinsim::report {

// Reads signals.csv, planner.csv and adc_samples.csv in `dir` and writes cspace_path.png,
// cspace_path.svg and workspace.png there. Throws traces::GnuplotError or InputError.
void write_run_plots(const scenario::Scenario& s, const std::filesystem::path& dir);

}  // namespace skinsim::report
