// What the run viewer (viewer.html, docs/viewer.md) shows, gathered from a run folder: the
// scenario's arm, skin, obstacles and targets, the true C-space map, and every row of
// signals.csv, planner.csv, adc_samples.csv and every change of digital.vcd (packed by
// viewer_pack.h; the page decimates only when it draws).
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "skinsim/scenario/scenario.h"

namespace skinsim::report {

class TracedSeries;

// The page's data object (format_version 1). Reads signals.csv and planner.csv (required),
// adc_samples.csv, digital.vcd and summary.json (each optional) in `run_dir`. Throws
// skinsim::InputError naming a missing or unreadable trace.
// `tap`: the run's own ADC and digital series (traced_series.h), taken instead of reading
// adc_samples.csv and digital.vcd when they read back the same.
nlohmann::json viewer_data(const scenario::Scenario& s, const std::filesystem::path& run_dir,
                           TracedSeries* tap = nullptr);
// The same in two steps: everything but "summary" (a run packs it before its summary.json
// is written), then "summary" from summary.json (nothing when there is none).
nlohmann::json viewer_series(const scenario::Scenario& s, const std::filesystem::path& run_dir,
                             TracedSeries* tap = nullptr);
void add_viewer_summary(nlohmann::json& data, const std::filesystem::path& summary_file);

}  // namespace skinsim::report
