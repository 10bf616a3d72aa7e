// The final outputs of a study (private to sweep/src): the results table, the JSON summary
// and the plots, all from the case records in index order.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case_store.h"
#include "skinsim/sweep/study.h"

namespace skinsim::sweep::detail {

// results.csv: a header, then one row per case in index order: index, each swept
// parameter, each metric value, each metric label. Units in the header where known.
std::string results_csv(const Study& study, const std::vector<CaseRecord>& records);
// summary.json's content (results_sha256 = SHA-256 of the results.csv text given).
nlohmann::json summary_json(const Study& study, const std::string& study_hash,
                            const std::vector<CaseRecord>& records, const std::string& csv,
                            const std::string& software_version);
// Draws every plot of the study into `dir` (PNG and SVG via gnuplot); returns the files.
// Throws InputError for a plot naming a metric no case reported.
std::vector<std::string> write_plots(const Study& study, const std::vector<CaseRecord>& records,
                                     const std::filesystem::path& dir);

// The unit a metric's name ends with ("min_clearance_m" -> "m"), "" when none is known.
std::string unit_of_metric(const std::string& name);

}  // namespace skinsim::sweep::detail
