// The conservative flood-fill oracle (see oracle.h).
#include "skinsim/worlds/oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "skinsim/core/units.h"
#include "skinsim/worlds/grid_components.h"

namespace skinsim::worlds {
namespace {

// The joint limits as the map sees them: the rectangle of the cells marked in limits (on or
// inside the true limits, so distances to it are conservative).
struct LimitBox {
  double t1_min, t1_max, t2_min, t2_max;
};

LimitBox limit_box(const models::CspaceMap& m) {
  LimitBox b{HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  for (int i2 = 0; i2 < m.n2; ++i2)
    for (int i1 = 0; i1 < m.n1; ++i1) {
      if (!m.limits_ok(i1, i2)) continue;
      b.t1_min = std::min(b.t1_min, m.theta1_deg(i1));
      b.t1_max = std::max(b.t1_max, m.theta1_deg(i1));
      b.t2_min = std::min(b.t2_min, m.theta2_deg(i2));
      b.t2_max = std::max(b.t2_max, m.theta2_deg(i2));
    }
  return b;
}

// Distance (deg) of a pose to the nearest side of the box; negative outside.
double box_distance_deg(const LimitBox& b, double t1, double t2) {
  return std::min({t1 - b.t1_min, b.t1_max - t1, t2 - b.t2_min, b.t2_max - t2});
}

}  // namespace

// Farthest link-box corners from the shoulder and the elbow give each point's |dp/dq|.
double arm_lipschitz_m(const models::ArmGeometryParams& a) {
  const double upper = std::hypot(a.l1_m, 0.5 * a.upper_width_m);
  const double fore = std::hypot(std::max(a.l2_m, a.elbow_tail_m), 0.5 * a.fore_width_m);
  return std::max(upper, std::hypot(a.l1_m + fore, fore));
}

// How far any arm point moves within half a cell diagonal of joint motion.
double oracle_erosion_m(const models::ArmGeometryParams& arm, double step_deg) {
  const double half_diagonal_rad = units::deg_to_rad(step_deg) * std::sqrt(2.0) / 2.0;
  return arm_lipschitz_m(arm) * half_diagonal_rad;
}

// The erosion plus what the clearance itself may be off by.
double oracle_margin_m(const models::ArmGeometryParams& arm, double step_deg) {
  return oracle_erosion_m(arm, step_deg) + kClearanceAccuracy_m;
}

scenario::LegOutcome leg_outcome_of(Label l) {
  switch (l) {
    case Label::kReached:
      return scenario::LegOutcome::kReached;
    case Label::kUnreachable:
      return scenario::LegOutcome::kUnreachable;
    case Label::kAmbiguous:
      break;
  }
  return scenario::LegOutcome::kNone;
}

const char* label_name(Label l) {
  if (l == Label::kAmbiguous) return "ambiguous";
  return name_of(scenario::kLegOutcomeNames, leg_outcome_of(l)).data();  // literals: terminated
}

// Rounds to the nearest grid index in each joint; false when the pose is off the map.
bool nearest_cell(const models::CspaceMap& map, const models::JointAngles& q, int& i1, int& i2) {
  const double s = map.grid.step_deg;
  const double x = (units::rad_to_deg(q.theta1_rad) - map.grid.theta1_min_deg) / s;
  const double y = (units::rad_to_deg(q.theta2_rad) - map.grid.theta2_min_deg) / s;
  if (!(x > -0.5 && y > -0.5 && x < map.n1 - 0.5 && y < map.n2 - 0.5)) return false;
  i1 = std::clamp(static_cast<int>(std::lround(x)), 0, map.n1 - 1);
  i2 = std::clamp(static_cast<int>(std::lround(y)), 0, map.n2 - 1);
  return true;
}

// Cells far enough from obstacles and from the joint limits for a path at distance f.
std::vector<std::uint8_t> reach_cells(const models::CspaceMap& map, const OracleInput& in) {
  const LimitBox box = limit_box(map);
  std::vector<std::uint8_t> out(map.clearance_m.size(), 0);
  const double need = in.following_distance_m + in.margin_m;
  for (int i2 = 0; i2 < map.n2; ++i2)
    for (int i1 = 0; i1 < map.n1; ++i1) {
      const std::size_t k = map.index(i1, i2);
      out[k] = map.limits_ok(i1, i2) && map.clearance_m[k] >= need &&
               box_distance_deg(box, map.theta1_deg(i1), map.theta2_deg(i2)) >= in.limit_margin_deg;
    }
  return out;
}

// Cells that a collision-free path could pass through (all but the solid ones).
std::vector<std::uint8_t> free_cells(const models::CspaceMap& map,
                                     const std::vector<std::uint8_t>& solid) {
  std::vector<std::uint8_t> out(map.clearance_m.size(), 0);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = map.in_limits[k] && !solid.at(k);
  return out;
}

// Reached if connected in the reach graph, unreachable if separated in the free graph.
OracleLabel label_world(const models::CspaceMap& map, const std::vector<std::uint8_t>& solid,
                        const models::JointAngles& s, const models::JointAngles& t,
                        const OracleInput& in) {
  OracleLabel r;
  int s1 = 0, s2 = 0, t1 = 0, t2 = 0;
  if (!nearest_cell(map, s, s1, s2) || !nearest_cell(map, t, t1, t2) || !map.limits_ok(s1, s2) ||
      !map.limits_ok(t1, t2)) {
    r.why = "S or T lies outside the map or the joint limits";
    return r;
  }
  const LimitBox box = limit_box(map);
  const double s_limit =
      box_distance_deg(box, units::rad_to_deg(s.theta1_rad), units::rad_to_deg(s.theta2_rad));
  const double t_limit =
      box_distance_deg(box, units::rad_to_deg(t.theta1_rad), units::rad_to_deg(t.theta2_rad));
  const GridComponents reach = grid_components(reach_cells(map, in), map.n1, map.n2, true);
  const int rs = reach.at(s1, s2), rt = reach.at(t1, t2);
  if (rs >= 0) r.reach_component_cells = reach.size[static_cast<std::size_t>(rs)];
  char f_text[32];
  std::snprintf(f_text, sizeof f_text, "%.4f", in.following_distance_m + in.margin_m);
  if (rs >= 0 && rs == rt && s_limit >= in.limit_margin_deg && t_limit >= in.limit_margin_deg) {
    r.label = Label::kReached;
    r.why = "S and T connect over " + std::to_string(r.reach_component_cells) +
            " cells with clearance >= " + std::string(f_text) + " m (following distance + margin)";
    return r;
  }
  const GridComponents free = grid_components(free_cells(map, solid), map.n1, map.n2, true);
  const int fs = free.at(s1, s2), ft = free.at(t1, t2);
  if (fs >= 0) r.s_free_cells = free.size[static_cast<std::size_t>(fs)];
  if (ft >= 0) r.t_free_cells = free.size[static_cast<std::size_t>(ft)];
  if (fs >= 0 && ft >= 0 && fs != ft) {
    r.label = Label::kUnreachable;
    r.why =
        "S and T do not connect over the cells that are not solid (solid: the shrunk arm "
        "still collides, so every pose near the cell does); S's region " +
        std::to_string(r.s_free_cells) + " cells, T's " + std::to_string(r.t_free_cells);
    return r;
  }
  r.why = fs < 0 || ft < 0 ? "S or T is in collision"
                           : "S and T connect only through cells closer than the following "
                             "distance + margin";
  return r;
}

}  // namespace skinsim::worlds
