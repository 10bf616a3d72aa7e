// The evaluators behind evaluator_for(), one per study kind (internal to sweep/).
#pragma once

#include "skinsim/sweep/case_evaluator.h"

namespace skinsim::sweep {

// kind "run": the co-simulation of the case's scenario; metrics from its result.
CaseMetrics evaluate_run_case(const CaseInput& input);
// kind "interference": the module-interference bench of the case's scenario.
CaseMetrics evaluate_interference_case(const CaseInput& input);

}  // namespace skinsim::sweep
