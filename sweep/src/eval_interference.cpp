// Placeholder until the interference bench lands (replaced by its owner).
#include "evaluators.h"

#include "skinsim/core/error.h"

namespace skinsim::sweep {

CaseMetrics evaluate_interference_case(const CaseInput&) {
  throw InputError("study kind 'interference' is not built yet");
}

}  // namespace skinsim::sweep
