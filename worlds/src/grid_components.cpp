// Flood fill of grid cells into connected components (see grid_components.h).
#include "skinsim/worlds/grid_components.h"

#include <stdexcept>

namespace skinsim::worlds {

// Breadth-first fill from each unvisited cell in row order; an explicit queue, no recursion.
GridComponents grid_components(const std::vector<std::uint8_t>& in_set, int n1, int n2,
                               bool eight_connected) {
  const std::size_t cells = static_cast<std::size_t>(n1) * static_cast<std::size_t>(n2);
  if (n1 < 0 || n2 < 0 || in_set.size() != cells)
    throw std::invalid_argument("grid_components: set size does not match the grid");
  GridComponents c;
  c.n1 = n1;
  c.n2 = n2;
  c.id.assign(cells, -1);
  std::vector<std::size_t> queue;
  queue.reserve(cells);
  const int steps = eight_connected ? 8 : 4;
  static constexpr int kD1[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kD2[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (std::size_t start = 0; start < cells; ++start) {
    if (!in_set[start] || c.id[start] >= 0) continue;
    const int label = c.count();
    c.size.push_back(0);
    queue.clear();
    queue.push_back(start);
    c.id[start] = label;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t k = queue[head];
      const int i1 = static_cast<int>(k % static_cast<std::size_t>(n1));
      const int i2 = static_cast<int>(k / static_cast<std::size_t>(n1));
      for (int d = 0; d < steps; ++d) {
        const int j1 = i1 + kD1[d], j2 = i2 + kD2[d];
        if (j1 < 0 || j2 < 0 || j1 >= n1 || j2 >= n2) continue;
        const std::size_t m = static_cast<std::size_t>(j2) * n1 + j1;
        if (!in_set[m] || c.id[m] >= 0) continue;
        c.id[m] = label;
        queue.push_back(m);
      }
    }
    c.size[static_cast<std::size_t>(label)] = queue.size();
  }
  return c;
}

}  // namespace skinsim::worlds
