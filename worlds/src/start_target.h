// Drawing S and T on a labelled C-space map (private to worlds/src; docs/worlds.md).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/models/cspace.h"
#include "skinsim/worlds/oracle.h"

namespace skinsim::worlds::detail {

// S and T at least this far apart (deg, Euclidean in the two joints).
inline constexpr double kMinStartTargetDeg = 20.0;

struct StartTarget {
  int s1 = 0, s2 = 0, t1 = 0, t2 = 0;  // grid cells
};

// S uniform over the reached graph's cells; T uniform over the reached graph's cells that
// make the label certain: with `enclosed`, those outside S's collision-free region
// (unreachable), otherwise those of S's reached component whose segment from S is blocked
// as `want_blocked` says (up to 64 draws). Up to 8 draws of S. nullopt when none fits.
std::optional<StartTarget> pick_start_target(Rng& rng, const models::CspaceMap& map,
                                             const std::vector<std::uint8_t>& solid,
                                             const OracleInput& in, bool enclosed,
                                             bool want_blocked);

}  // namespace skinsim::worlds::detail
