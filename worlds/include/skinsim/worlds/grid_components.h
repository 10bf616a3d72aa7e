// Connected components of a set of grid cells (flood fill), for the oracle and the Bug2
// bound. Components are numbered 0, 1, ... in the order of their first cell in row order
// (i2, then i1), so the numbering is a function of the set alone.
#pragma once

#include <cstdint>
#include <vector>

namespace skinsim::worlds {

struct GridComponents {
  int n1 = 0, n2 = 0;
  std::vector<int> id;            // per cell (index i2 * n1 + i1): component, -1 outside
  std::vector<std::size_t> size;  // cells per component
  int count() const { return static_cast<int>(size.size()); }
  int at(int i1, int i2) const { return id[static_cast<std::size_t>(i2) * n1 + i1]; }
};

// Components of the cells with in_set[cell] != 0, 8-connected (diagonal neighbours join)
// or 4-connected.
GridComponents grid_components(const std::vector<std::uint8_t>& in_set, int n1, int n2,
                               bool eight_connected);

}  // namespace skinsim::worlds
