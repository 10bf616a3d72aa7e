// The true C-space obstacle map of a scenario's world on the plots' and the viewer's grid
// (1 deg over the joint limits), computed once per world and shared: the plots and the
// viewer both draw it, and a run starts it on a thread of its own while it simulates
// (simulation.cpp), so it is ready when they are written.
#pragma once

#include <memory>

#include "skinsim/models/cspace.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::report {

// The map of `s.world` for `s.arm.geometry` on `threads` threads; a later call for the same
// world and arm (compared by their YAML text) returns the same map, waiting for a
// computation in progress. The last few worlds are kept.
std::shared_ptr<const models::CspaceMap> obstacle_map(const scenario::Scenario& s, int threads = 2);

}  // namespace skinsim::report
