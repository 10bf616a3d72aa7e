// Receiver and optics values that each pass their own range can still make a receiver that
// cannot be calibrated (no pulse photocurrent up to 1 A locks the PLL; no rise of v1 at the
// nominal current). That shows only when the calibration runs, so `validate` runs it as
// `run` does (module 0, circuit steady states: a few seconds) when the scenario sets a
// hardware.receiver or hardware.optics key, and reports a failure at that key.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "skinsim/scenario/load.h"

namespace skinsim::simulation {

// The calibration's failure as a diagnostic at the last --set of a receiver or optics key,
// else at the first such key of `file` (FILE:LINE:COL); nothing when it calibrates or no
// such key is set.
std::optional<scenario::Diagnostic> check_calibration(const std::string& file,
                                                      const std::vector<std::string>& sets,
                                                      const scenario::Scenario& s);

}  // namespace skinsim::simulation
