// A study file (STUDY.yaml, docs/studies.md): a base scenario, the parameters to sweep
// (value lists, ranges, seeded random samples) and the plots to draw. Every problem is a
// scenario::Diagnostic "FILE:LINE:COL: error: MESSAGE" at the study file's position of
// the offending entry; each swept key and value is checked by the scenario loader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/scenario/load.h"
#include "skinsim/worlds/params.h"

namespace skinsim::sweep {

struct Parameter {
  enum class Mode { kValues, kRange, kRandom };
  std::string key;  // scenario key path, e.g. "computers.planner.phase"
  Mode mode = Mode::kValues;
  // kValues, kRange: the values as scenario text (what "--set key=VALUE" takes), in order.
  std::vector<std::string> values;
  double min = 0, max = 0;  // kRange: the ends; kRandom: the sampling interval
  std::string type;         // the scenario key's type: number, integer, duration, text, ...
  std::string unit;         // the key's unit ("s" for durations), "" when none
};

struct Plot {
  std::string type;  // "line" | "map"
  std::string x, y, z,
      series;  // line: x param, y metric, series param ("" = none); map: x, y params, z metric
};

// A study has at most this many cases (worlds x grid x samples); the loader refuses more
// at the key that contributes most, before any case is built (docs/studies.md).
inline constexpr double kMaxStudyCases = 1e6;

// Kind "worlds": the set of generated worlds the cases run (worlds x the parameter grid).
struct WorldsSpec {
  std::uint64_t seed = 0;
  worlds::WorldGenParams params;  // count, first, obstacles, step_deg, attempts
};

// Kind "faults": one case of the campaign after the fault-free one, as the --set it makes
// of the base scenario (a fault: key "faults", the base's faults and this one).
struct CampaignEntry {
  std::string name;        // "dead_led module 2 pair 3", "controller.senscon.dwell_s=2.5 ms"
  std::string key, value;  // the case's set
  bool fault = false;      // a faults: entry (else a mutation)
};

struct Study {
  std::string file;  // the study file as named (diagnostics)
  std::string name, kind;
  // Set into every case's scenario sim.fidelity; nullopt = each case's own.
  std::optional<hardware_models::Fidelity> fidelity;
  // Kinds run and worlds: each case's co-simulation permutes its simultaneous events of
  // equal priority (`skinsim run --shuffle`) with the case's seed.
  bool shuffle = false;
  std::filesystem::path base_scenario;   // resolved against the study file's folder
  std::string base_scenario_as_written;  // as in the study file
  std::string base_scenario_text;        // the base scenario file's bytes
  std::string base_scenario_hash;        // scenario::scenario_hash of the loaded base
  std::uint64_t seed = 0;
  std::size_t samples = 0;  // random samples per grid point (needed with random parameters)
  std::vector<Parameter> parameters;
  std::vector<Plot> plots;
  std::optional<WorldsSpec> worlds;     // kind "worlds" only
  std::vector<CampaignEntry> campaign;  // kind "faults" only (case 0: the fault-free base)
  std::string source_text;              // the study file's bytes (copied into the output folder)
};

struct StudyLoadResult {
  Study study;
  std::vector<scenario::Diagnostic> diagnostics;
  bool ok() const { return diagnostics.empty(); }
};

// Reads and checks a study file.
StudyLoadResult load_study(const std::filesystem::path& file);
// Same from text; `file_name` is used in diagnostics, `base_dir` resolves base_scenario.
StudyLoadResult load_study_from_string(std::string_view text, const std::string& file_name,
                                       const std::filesystem::path& base_dir);
// load_study, throwing skinsim::InputError (every diagnostic) on any problem.
Study load_study_or_throw(const std::filesystem::path& file);

// The scenario text of the number `x` as a value of `p` (a number, an integer key's
// rounded value, a duration key's rounded to the nanosecond): range and random values.
std::string parameter_value_text(const Parameter& p, double x);

// The numeric value of a parameter value for tables and plots: a number as such, a
// duration in seconds, true/false as 1/0; false if the value is not numeric.
bool numeric_value(const Parameter& p, const std::string& value, double& out);

}  // namespace skinsim::sweep
