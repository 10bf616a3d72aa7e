// The check of the faults' targets against the hardware (keys_faults.cpp).
#pragma once

#include "skinsim/scenario/scenario.h"
#include "skinsim/scenario/visitor.h"

namespace skinsim::scenario {

// Each fault's module, pair and bit exist in hardware.layout and hardware.adc; errors at the
// fault's key ("faults[2].pair").
void check_fault_targets(ParamVisitor& v, const Scenario& s);

}  // namespace skinsim::scenario
