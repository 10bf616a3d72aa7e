// Checks that span the skin layout, the arm and the controller, and the cost table against
// the co-simulation's programs (private to scenario/src; called from visit(Scenario)).
#pragma once

#include "skinsim/scenario/scenario.h"
#include "skinsim/scenario/visitor.h"

namespace skinsim::scenario {

// The planner's assumed link dimensions reach every sensor site the layout puts on the arm.
void check_sensor_sites(ParamVisitor& v, const Scenario& s);
// hardware.costs has every operation the Senscon and Planner programs execute.
void check_program_costs(ParamVisitor& v, const Scenario& s);

}  // namespace skinsim::scenario
