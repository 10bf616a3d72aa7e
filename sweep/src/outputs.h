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

// Kind "worlds": the C-space plot of every case whose outcome is not "correct" (the path
// over the true C-space map, S, T, hit and leave points; title: world id, expected, got),
// as dir/<world id>.png, or <world id>-case<index>.png when a world has several cases;
// drawn on `jobs` threads (0 = the hardware threads). Returns the files, relative to the
// study folder ("gallery/world-0007.png"), in case order.
std::vector<std::string> write_gallery(const Study& study, const std::vector<CaseRecord>& records,
                                       const std::filesystem::path& dir, unsigned jobs, bool quiet);
// Kind "worlds": summary.json's "tally": counts of the outcomes, the worst path/bound
// ratio and the longest time to a verdict (over cases with a verdict), the smallest
// clearance, and the failures (index, world, expected, got, outcome).
nlohmann::json worlds_tally(const std::vector<CaseRecord>& records);

// Kind "faults": summary.json's "campaign": the cases (the fault-free base apart), their
// count per class, how many were caught (by the analysis, a monitor or the run verdict),
// the fractions caught of all and of those with a consequence (caught + missed), the
// base's class and every case not caught.
nlohmann::json campaign_tally(const std::vector<CaseRecord>& records);
// Kind "faults": campaign.md, the score and the table of every case (docs/verification.md).
std::string campaign_markdown(const Study& study, const std::vector<CaseRecord>& records);

// The unit a metric's name ends with ("min_clearance_m" -> "m"), "" when none is known.
std::string unit_of_metric(const std::string& name);

}  // namespace skinsim::sweep::detail
