// Shared command-line options for every command that takes a scenario:
//   skinsim CMD FILE [--set key.path=value]...
// Usage in a cmd_*.cpp:
//   auto opts = std::make_shared<ScenarioOptions>();
//   add_scenario_options(sub, *opts);
//   sub.callback([&ctx, opts] { const Scenario s = load_from_options(*opts); ... });
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli.h"
#include "skinsim/scenario/load.h"

namespace skinsim::apps {

struct ScenarioOptions {
  std::string file;               // the scenario file (positional, required)
  std::vector<std::string> sets;  // "key.path=value" overrides, applied in order
};

// Adds the positional FILE and the repeatable --set option to `sub`.
inline void add_scenario_options(CLI::App& sub, ScenarioOptions& opts) {
  sub.add_option("file", opts.file, "Scenario YAML file")->required();
  sub.add_option("--set", opts.sets, "Override one key after loading: key.path=value (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
}

// Loads the scenario; throws skinsim::InputError listing every diagnostic (exit code 2).
// The sets of cli_limits() come last (cli.h).
inline scenario::Scenario load_from_options(const ScenarioOptions& opts) {
  std::vector<std::string> sets = opts.sets;
  const auto& forced = cli_limits().scenario_sets;
  sets.insert(sets.end(), forced.begin(), forced.end());
  return scenario::load_scenario_or_throw(opts.file, sets);
}

}  // namespace skinsim::apps
