// The run viewer page, viewer.html (docs/viewer.md): the template report/viewer/viewer.html
// and its script report/viewer/viewer.js, embedded into the library at build time
// (report/viewer/embed.cmake), filled with a run's data (viewer_data.h).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "skinsim/scenario/scenario.h"

namespace skinsim::report {

// The page with `data` in it: one file, no outside reference.
std::string viewer_html(const nlohmann::json& data);
// Reads the run folder `run_dir` and writes the page to `file` (atomically).
void write_viewer(const scenario::Scenario& s, const std::filesystem::path& run_dir,
                  const std::filesystem::path& file);
// Writes the page of `data` (viewer_data.h; freed once it is text) to `file` (atomically).
void write_viewer_page(nlohmann::json&& data, const std::filesystem::path& file);

}  // namespace skinsim::report
