// S and T on the map (see start_target.h).
#include "start_target.h"

#include <cmath>
#include <vector>

#include "skinsim/core/units.h"
#include "skinsim/worlds/bug2_bound.h"
#include "skinsim/worlds/grid_components.h"

namespace skinsim::worlds::detail {
namespace {

models::JointAngles pose(const models::CspaceMap& m, int i1, int i2) {
  return models::from_degrees(m.theta1_deg(i1), m.theta2_deg(i2));
}

}  // namespace

// The graphs once, then S draws and T draws from the matching cell lists.
std::optional<StartTarget> pick_start_target(Rng& rng, const models::CspaceMap& map,
                                             const std::vector<std::uint8_t>& solid,
                                             const OracleInput& in, bool enclosed,
                                             bool want_blocked) {
  const GridComponents reach = grid_components(reach_cells(map, in), map.n1, map.n2, true);
  const GridComponents free = grid_components(free_cells(map, solid), map.n1, map.n2, true);
  std::vector<std::size_t> cells;
  for (std::size_t k = 0; k < reach.id.size(); ++k)
    if (reach.id[k] >= 0) cells.push_back(k);
  if (cells.empty()) return std::nullopt;
  const auto n1 = static_cast<std::size_t>(map.n1);
  const double min_cells = kMinStartTargetDeg / map.grid.step_deg;
  for (int s_draw = 0; s_draw < 8; ++s_draw) {
    const std::size_t s = cells[rng.below(cells.size())];
    const int s1 = static_cast<int>(s % n1), s2 = static_cast<int>(s / n1);
    std::vector<std::size_t> targets;
    for (const std::size_t t : cells) {
      const int t1 = static_cast<int>(t % n1), t2 = static_cast<int>(t / n1);
      if (std::hypot(t1 - s1, t2 - s2) < min_cells) continue;
      const bool ok = enclosed ? free.id[t] != free.id[s] : reach.id[t] == reach.id[s];
      if (ok) targets.push_back(t);
    }
    if (targets.empty()) continue;
    for (int t_draw = 0; t_draw < (enclosed ? 1 : 64); ++t_draw) {
      const std::size_t t = targets[rng.below(targets.size())];
      const int t1 = static_cast<int>(t % n1), t2 = static_cast<int>(t / n1);
      if (enclosed || segment_blocked(map, pose(map, s1, s2), pose(map, t1, t2),
                                      in.following_distance_m) == want_blocked)
        return StartTarget{s1, s2, t1, t2};
    }
  }
  return std::nullopt;
}

}  // namespace skinsim::worlds::detail
