// Every key path of a scenario (private to sweep/src): what a study may sweep. Collected
// by visiting the base scenario with the scenario library's own visit(), so list elements
// are those of the base scenario ("hardware.modules[0].f0_hz" .. "[4]").
#pragma once

#include <map>
#include <string>
#include <vector>

#include "skinsim/scenario/scenario.h"

namespace skinsim::sweep::detail {

struct KeyInfo {
  std::string type;  // number | integer | boolean | text | duration | numbers | texts
  std::string unit;  // "m", "Hz", ...; "s" for durations; "" when none
};

struct ScenarioKeys {
  std::map<std::string, KeyInfo> leaves;  // settable key paths
  std::vector<std::string> containers;    // sections and lists ("hardware", "world.obstacles")
};

// The keys of `s` (sections and list elements as `s` has them).
ScenarioKeys collect_scenario_keys(const scenario::Scenario& s);

}  // namespace skinsim::sweep::detail
