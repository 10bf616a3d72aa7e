// Bug2's path-length bound on the C-space map (see bug2_bound.h).
#include "skinsim/worlds/bug2_bound.h"

#include <algorithm>
#include <cmath>

#include "skinsim/core/units.h"
#include "skinsim/worlds/grid_components.h"
#include "skinsim/worlds/oracle.h"

namespace skinsim::worlds {
namespace {

struct Pt {
  double x, y;
};

// Where the contour crosses the edge a-b (values ga, gb of opposite signs).
Pt crossing(Pt a, Pt b, double ga, double gb) {
  const double u = ga / (ga - gb);
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
}

double dist(Pt a, Pt b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The rectangle of in-limit cells (index bounds); empty when no cell is in limits.
struct IndexBox {
  int a1 = 0, b1 = -1, a2 = 0, b2 = -1;
};

// The in-limit cells at least margin_deg inside the rectangle the in-limit cells span.
IndexBox in_limit_box(const models::CspaceMap& m, double margin_deg) {
  IndexBox all{m.n1, -1, m.n2, -1};
  for (int i2 = 0; i2 < m.n2; ++i2)
    for (int i1 = 0; i1 < m.n1; ++i1)
      if (m.limits_ok(i1, i2)) {
        all.a1 = std::min(all.a1, i1), all.b1 = std::max(all.b1, i1);
        all.a2 = std::min(all.a2, i2), all.b2 = std::max(all.b2, i2);
      }
  if (all.b1 < 0) return all;
  // The margin in whole cells, rounded up: a cell is kept only when it is margin_deg inside.
  const int k = static_cast<int>(std::ceil(margin_deg / m.grid.step_deg - 1e-9));
  IndexBox b{m.n1, -1, m.n2, -1};
  for (int i2 = all.a2 + k; i2 <= all.b2 - k; ++i2)
    for (int i1 = all.a1 + k; i1 <= all.b1 - k; ++i1)
      if (m.limits_ok(i1, i2)) {
        b.a1 = std::min(b.a1, i1), b.b1 = std::max(b.b1, i1);
        b.a2 = std::min(b.a2, i2), b.b2 = std::max(b.b2, i2);
      }
  return b;
}

// Free length (cell units) of the stretch between two neighbouring boundary cells.
double free_fraction(double ga, double gb) {
  if (ga >= 0 && gb >= 0) return 1.0;
  if (ga < 0 && gb < 0) return 0.0;
  const double pos = std::max(ga, gb), neg = std::min(ga, gb);
  return pos / (pos - neg);
}

}  // namespace

double marching_square_length(double g00, double g10, double g11, double g01) {
  const Pt p[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const double g[4] = {g00, g10, g11, g01};
  Pt cut[4];
  bool has[4] = {false, false, false, false};
  int n = 0;
  for (int e = 0; e < 4; ++e) {  // edge e joins corner e and corner e+1
    const int a = e, b = (e + 1) % 4;
    if ((g[a] < 0) != (g[b] < 0)) {
      cut[e] = crossing(p[a], p[b], g[a], g[b]);
      has[e] = true;
      ++n;
    }
  }
  if (n == 2) {
    Pt q[2];
    int k = 0;
    for (int e = 0; e < 4; ++e)
      if (has[e]) q[k++] = cut[e];
    return dist(q[0], q[1]);
  }
  if (n == 4) {   // saddle: cut off the two non-negative corners
    if (g00 < 0)  // 00 and 11 negative: corners 10 (edges 0, 1) and 01 (edges 2, 3) cut off
      return dist(cut[0], cut[1]) + dist(cut[2], cut[3]);
    return dist(cut[3], cut[0]) + dist(cut[1], cut[2]);  // corners 00 and 11 cut off
  }
  return 0.0;
}

// Components, their merge with the limit region, perimeters, then the M-line crossings.
Bug2Bound bug2_bound(const models::CspaceMap& map, const models::JointAngles& s,
                     const models::JointAngles& t, double f, double limit_margin_deg) {
  Bug2Bound out;
  out.distance_rad = std::hypot(t.theta1_rad - s.theta1_rad, t.theta2_rad - s.theta2_rad);
  const IndexBox box = in_limit_box(map, limit_margin_deg);
  const double h = units::deg_to_rad(map.grid.step_deg);
  auto inside = [&](int i1, int i2) {
    return i1 >= box.a1 && i1 <= box.b1 && i2 >= box.a2 && i2 <= box.b2 && map.limits_ok(i1, i2);
  };
  auto g = [&](int i1, int i2) { return map.clearance_at(i1, i2) - f; };
  std::vector<std::uint8_t> mask(map.clearance_m.size(), 0);
  for (int i2 = 0; i2 < map.n2; ++i2)
    for (int i1 = 0; i1 < map.n1; ++i1) mask[map.index(i1, i2)] = inside(i1, i2) && g(i1, i2) < 0;
  const GridComponents comp = grid_components(mask, map.n1, map.n2, true);
  // Obstacle k = component k, except those touching the limits, which join the last one.
  const int limits = comp.count();
  std::vector<int> group(static_cast<std::size_t>(comp.count()), -1);
  for (int i2 = 0; i2 < map.n2; ++i2)
    for (int i1 = 0; i1 < map.n1; ++i1) {
      const int c = comp.at(i1, i2);
      if (c < 0) continue;
      const bool border =
          !inside(i1 - 1, i2) || !inside(i1 + 1, i2) || !inside(i1, i2 - 1) || !inside(i1, i2 + 1);
      if (border) group[static_cast<std::size_t>(c)] = limits;
    }
  std::vector<int> index_of(static_cast<std::size_t>(limits) + 1, -1);
  for (int c = 0; c < limits; ++c) {
    if (group[static_cast<std::size_t>(c)] == limits) continue;
    index_of[static_cast<std::size_t>(c)] = static_cast<int>(out.obstacles.size());
    out.obstacles.push_back({0, 0, false, comp.size[static_cast<std::size_t>(c)]});
  }
  const int limit_obstacle = static_cast<int>(out.obstacles.size());
  out.obstacles.push_back({0, 0, true, 0});
  for (int c = 0; c < limits; ++c)
    if (group[static_cast<std::size_t>(c)] == limits) {
      index_of[static_cast<std::size_t>(c)] = limit_obstacle;
      out.obstacles.back().cells += comp.size[static_cast<std::size_t>(c)];
    }
  auto obstacle_of_cell = [&](int i1, int i2) {
    if (!inside(i1, i2)) return limit_obstacle;
    const int c = comp.at(i1, i2);
    return c < 0 ? -1 : index_of[static_cast<std::size_t>(c)];
  };
  // Interior contours: every square of four in-limit cells with an obstacle corner.
  for (int i2 = box.a2; i2 < box.b2; ++i2)
    for (int i1 = box.a1; i1 < box.b1; ++i1) {
      if (!inside(i1, i2) || !inside(i1 + 1, i2) || !inside(i1 + 1, i2 + 1) || !inside(i1, i2 + 1))
        continue;
      int owner = -1;
      for (const auto& [j1, j2] : {std::pair{i1, i2}, {i1 + 1, i2}, {i1 + 1, i2 + 1}, {i1, i2 + 1}})
        if (owner < 0) owner = obstacle_of_cell(j1, j2);
      if (owner < 0) continue;
      out.obstacles[static_cast<std::size_t>(owner)].perimeter_rad +=
          h * marching_square_length(g(i1, i2), g(i1 + 1, i2), g(i1 + 1, i2 + 1), g(i1, i2 + 1));
    }
  // The limit rectangle's free stretches (its boundary cells, walked side by side).
  double edge = 0;
  for (int i1 = box.a1; i1 < box.b1; ++i1)
    edge += free_fraction(g(i1, box.a2), g(i1 + 1, box.a2)) +
            free_fraction(g(i1, box.b2), g(i1 + 1, box.b2));
  for (int i2 = box.a2; i2 < box.b2; ++i2)
    edge += free_fraction(g(box.a1, i2), g(box.a1, i2 + 1)) +
            free_fraction(g(box.b1, i2), g(box.b1, i2 + 1));
  out.obstacles[static_cast<std::size_t>(limit_obstacle)].perimeter_rad += h * edge;

  // Crossings of the segment S-T, sampled every quarter cell at the nearest cell.
  const double step = 0.25 * h;
  const int samples = std::max(2, static_cast<int>(std::ceil(out.distance_rad / step)) + 1);
  int prev = -2;
  for (int k = 0; k < samples; ++k) {
    const double u = static_cast<double>(k) / (samples - 1);
    const models::JointAngles q{s.theta1_rad + u * (t.theta1_rad - s.theta1_rad),
                                s.theta2_rad + u * (t.theta2_rad - s.theta2_rad)};
    int i1 = 0, i2 = 0;
    const int cur = nearest_cell(map, q, i1, i2) ? obstacle_of_cell(i1, i2) : limit_obstacle;
    if (prev != -2 && cur != prev) {
      if (prev >= 0) ++out.obstacles[static_cast<std::size_t>(prev)].crossings;
      if (cur >= 0) ++out.obstacles[static_cast<std::size_t>(cur)].crossings;
    }
    prev = cur;
  }
  out.bound_rad = out.distance_rad;
  for (const Bug2Obstacle& o : out.obstacles) {
    out.bound_rad += 0.5 * o.crossings * o.perimeter_rad;
    out.mline_blocked = out.mline_blocked || o.crossings > 0;
  }
  return out;
}

// Same samples and cell classes as the bound's crossing count.
bool segment_blocked(const models::CspaceMap& map, const models::JointAngles& s,
                     const models::JointAngles& t, double f) {
  const double h = units::deg_to_rad(map.grid.step_deg);
  const double d = std::hypot(t.theta1_rad - s.theta1_rad, t.theta2_rad - s.theta2_rad);
  const int samples = std::max(2, static_cast<int>(std::ceil(d / (0.25 * h))) + 1);
  for (int k = 0; k < samples; ++k) {
    const double u = static_cast<double>(k) / (samples - 1);
    const models::JointAngles q{s.theta1_rad + u * (t.theta1_rad - s.theta1_rad),
                                s.theta2_rad + u * (t.theta2_rad - s.theta2_rad)};
    int i1 = 0, i2 = 0;
    if (!nearest_cell(map, q, i1, i2) || !map.limits_ok(i1, i2) || map.clearance_at(i1, i2) < f)
      return true;
  }
  return false;
}

double bug2_bound_rad(const models::CspaceMap& map, const models::JointAngles& s,
                      const models::JointAngles& t, double f, double limit_margin_deg) {
  return bug2_bound(map, s, t, f, limit_margin_deg).bound_rad;
}

double bug2_bound_over_rad(const models::CspaceMap& map, const models::JointAngles& s,
                           const models::JointAngles& t, double f_lo, double f_hi, double step,
                           double limit_margin_deg) {
  double worst = bug2_bound_rad(map, s, t, f_lo, limit_margin_deg);
  if (!(f_hi > f_lo) || !(step > 0)) return worst;
  const int n = static_cast<int>(std::ceil((f_hi - f_lo) / step - 1e-9));
  for (int k = 1; k <= n; ++k) {
    const double f = k == n ? f_hi : f_lo + k * step;
    worst = std::max(worst, bug2_bound_rad(map, s, t, f, limit_margin_deg));
  }
  return worst;
}

}  // namespace skinsim::worlds
