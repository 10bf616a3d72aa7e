// summary.json's "tally" of a kind "worlds" study (see outputs.h).
#include <algorithm>
#include <cmath>

#include "outputs.h"
#include "worlds_case.h"

namespace skinsim::sweep::detail {

// Counts by outcome; extremes over the cases that have the quantity.
nlohmann::json worlds_tally(const std::vector<CaseRecord>& records) {
  std::size_t correct = 0, wrong = 0, timeout = 0, contact = 0, error = 0;
  double worst_ratio = NAN, worst_closing = NAN, min_clearance = NAN, max_time = NAN;
  std::size_t over_bound = 0, over_closing = 0;
  std::size_t flagged = 0, flagged_contact = 0;  // worlds `skinsim check` flags (sharp corner)
  auto take_max = [](double& acc, double x) {
    if (std::isfinite(x)) acc = std::isnan(acc) ? x : std::max(acc, x);
  };
  nlohmann::json failures = nlohmann::json::array();
  for (const CaseRecord& r : records) {
    const std::string outcome = label_of(r.metrics, "outcome");
    correct += outcome == "correct";
    wrong += outcome == "wrong";
    timeout += outcome == "timeout";
    contact += outcome == "contact";
    const bool sharp = value_of(r.metrics, "sharp_corner") == 1;
    flagged += sharp;
    flagged_contact += sharp && outcome == "contact";
    error +=
        outcome != "correct" && outcome != "wrong" && outcome != "timeout" && outcome != "contact";
    if (outcome == "correct" || outcome == "wrong") {
      const double ratio = value_of(r.metrics, "path_bound_ratio");
      const double closing = value_of(r.metrics, "path_closing_bound_ratio");
      take_max(worst_ratio, ratio);
      take_max(worst_closing, closing);
      over_bound += ratio > 1;
      over_closing += closing > 1;
      take_max(max_time, value_of(r.metrics, "time_to_verdict_s"));
    }
    const double c = value_of(r.metrics, "min_clearance_m");
    if (std::isfinite(c))
      min_clearance = std::isnan(min_clearance) ? c : std::min(min_clearance, c);
    if (outcome != "correct")
      failures.push_back({{"index", r.c.index},
                          {"world", label_of(r.metrics, "world_id")},
                          {"expected", label_of(r.metrics, "expected")},
                          {"got", label_of(r.metrics, "got")},
                          {"outcome", outcome},
                          {"sharp_corner", sharp}});
  }
  auto number_or_null = [](double x) {
    return std::isnan(x) ? nlohmann::json() : nlohmann::json(x);
  };
  return {{"cases", records.size()},
          {"correct", correct},
          {"wrong", wrong},
          {"timeout", timeout},
          {"contact", contact},
          {"contact_unflagged", contact - flagged_contact},
          {"sharp_corner_worlds", flagged},
          {"sharp_corner_contacts", flagged_contact},
          {"error", error},
          {"worst_path_bound_ratio", number_or_null(worst_ratio)},
          {"over_bound", over_bound},
          {"worst_path_closing_bound_ratio", number_or_null(worst_closing)},
          {"over_closing_bound", over_closing},
          {"min_clearance_m", number_or_null(min_clearance)},
          {"max_time_to_verdict_s", number_or_null(max_time)},
          {"failures", failures}};
}

}  // namespace skinsim::sweep::detail
