// Checks of the host's start and target poses against the joint limits and the world.
#pragma once

#include "skinsim/scenario/scenario.h"
#include "skinsim/scenario/visitor.h"

namespace skinsim::scenario {

// Reports (v.error) a start or target pose outside the joint limits or touching an obstacle.
void check_host_poses(ParamVisitor& v, const Scenario& s);

}  // namespace skinsim::scenario
