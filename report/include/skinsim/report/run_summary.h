// summary.json of a run (SYSTEM.md section 12, issue 6) and the check of the scenario's
// expect block.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/cosim.h"

namespace skinsim::report {

struct Expectation {
  bool met = true;
  std::vector<std::string> failures;  // one readable line per unmet expectation
};

// Compares the run with expect: (leg results, clearance strictly above the bound, no contact).
Expectation check_expectations(const scenario::Scenario& s, const scheduler::CosimResult& r);

// Everything but wall_time_s and trace_sha256 (added by the caller once the traces exist).
nlohmann::json run_summary(const scenario::Scenario& s, const scheduler::CosimResult& r,
                           const Expectation& e, std::optional<std::uint64_t> shuffle_seed);

}  // namespace skinsim::report
