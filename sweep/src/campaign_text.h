// Kind "faults" (private to sweep/src): a fault as the flow YAML of a faults: entry and as
// a short name, for the campaign's cases (docs/verification.md, "Fault campaigns").
#pragma once

#include <string>

#include "skinsim/scenario/fault_params.h"

namespace skinsim::sweep::detail {

// "{kind: degraded_led, module: 2, pair: 3, factor: 0.5, from: 0 s, until: 0 s}": the keys
// the kind takes, loadable back to the same entry.
std::string fault_yaml(const scenario::FaultParams& f);
// "degraded_led module 2 pair 3 x 0.5", with " from 1 s" / " until 2 s" when given.
std::string fault_name(const scenario::FaultParams& f);

}  // namespace skinsim::sweep::detail
