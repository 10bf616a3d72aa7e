// The contract between the study runner and what a study measures. A study names a base
// scenario and parameters to sweep; every swept parameter is a scenario key path, so a
// case is the base scenario with one "key.path=value" override per parameter. An
// evaluator (one per study kind: "run" = the co-simulation, "interference" = the
// module-interference bench) turns one case into named metrics. Evaluators are pure
// functions of their CaseInput: the same case gives the same metrics on any rank/thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "skinsim/scenario/scenario.h"
#include "skinsim/worlds/params.h"

namespace skinsim::sweep {

// Kind "worlds": which generated world the case runs (docs/studies.md).
struct WorldCase {
  worlds::WorldGenParams params;  // the study's worlds section
  std::uint64_t seed = 0;         // worlds.seed
  std::size_t index = 0;          // the world's index in the set
};

// Kind "faults": the change a case makes to the base scenario (docs/verification.md).
struct CampaignChange {
  std::string name;    // "dead_led module 2 pair 3", "controller.senscon.dwell_s=0.0025"
  bool fault = false;  // a faults: entry (its record is the run's last fault), else a mutation
};

struct CaseInput {
  std::size_t index = 0;   // 0-based position of the case in the study's case list
  std::uint64_t seed = 0;  // derived from the study seed and the index only
  std::vector<std::pair<std::string, std::string>> sets;  // key path -> value, study order
  scenario::Scenario scenario;     // the base scenario with `sets` (and study.fidelity) applied
  bool shuffle = false;            // run and worlds: --shuffle with the case's seed
  std::optional<WorldCase> world;  // kind "worlds" only
  // Kind "faults": the base scenario without the case's change (the study's fixed
  // parameters and fidelity applied), the fault-free run every case is compared with; and
  // the case's change (nullopt: the fault-free case itself).
  std::optional<scenario::Scenario> baseline;
  std::optional<CampaignChange> change;
  double stall_timeout_s = 0;  // co-simulating kinds: stall_stop.h (0 = no watch)
};

struct CaseMetrics {
  // Numeric results in a fixed order (the CSV columns), e.g. {"error_counts_max", 3.0}.
  std::vector<std::pair<std::string, double>> values;
  // Text results, e.g. {"result", "reached"}.
  std::vector<std::pair<std::string, std::string>> labels;
  // Numeric series kept in the case file but not in the table, e.g. the path of a failed
  // world for the gallery (kind "worlds"). Finite values only.
  std::vector<std::pair<std::string, std::vector<double>>> series;
};

using CaseEvaluator = std::function<CaseMetrics(const CaseInput&)>;

// The evaluator for a study kind; throws InputError for an unknown kind.
CaseEvaluator evaluator_for(const std::string& kind);
// The known kinds, sorted.
std::vector<std::string> evaluator_kinds();

}  // namespace skinsim::sweep
