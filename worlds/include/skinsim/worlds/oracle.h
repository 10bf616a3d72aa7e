// The oracle of a world (docs/worlds.md): whether S and T are connected in the true
// configuration space, decided on a grid map so that the grid can never make the label
// wrong. Every pose is within half a cell diagonal d of its nearest cell, and no point of
// the arm moves more than L |dq| (L = arm_lipschitz_m), so the distance to the obstacles
// changes by at most L |dq|. With margin = L d + the clearance's accuracy:
//   reached      S and T connect (8-neighbours) over cells with clearance >= f + margin
//                (f = the following distance) that also lie >= limit margin inside the
//                joint limits: the segments between them keep clearance >= f.
//   unreachable  S and T do not connect over the cells that are not solid. A cell is solid
//                when the arm with every link shrunk by L d on each side still meets an
//                obstacle (an exact planar test): then every pose within d of it collides,
//                so the nearest cells of any collision-free path are never solid.
//   ambiguous    neither (dropped by the generator).
// (The map's negative clearances are ODE penetration depths, which are not Lipschitz in
// the joint angles; the solid test does not use them.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skinsim/models/arm_params.h"
#include "skinsim/models/cspace.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/leg_outcome.h"

namespace skinsim::worlds {

// How accurately World::clearance_m reports a distance (world.h: within 0.25 mm; the
// models' tests hold it to 0.5 mm, which is what the oracle assumes).
inline constexpr double kClearanceAccuracy_m = 0.5e-3;

// A Lipschitz constant (m per rad of Euclidean joint motion) of the arm's clearance: the
// largest |dp/dq| over the arm's points, bounded by the Frobenius norm of each point's
// Jacobian, sqrt(|p|^2 + |p - elbow|^2) for forearm points and |p| for upper-arm points,
// with |p - elbow| and |p| taken at the link boxes' farthest corners.
double arm_lipschitz_m(const models::ArmGeometryParams& arm);

// L x half the diagonal of a grid cell (step_deg in both joints): the solid test's erosion.
double oracle_erosion_m(const models::ArmGeometryParams& arm, double step_deg);
// oracle_erosion_m + kClearanceAccuracy_m: the reached graph's margin.
double oracle_margin_m(const models::ArmGeometryParams& arm, double step_deg);

enum class Label { kReached, kUnreachable, kAmbiguous };
// The leg outcome a label expects (kNone for ambiguous, which the generator drops).
scenario::LegOutcome leg_outcome_of(Label l);
// "reached" | "unreachable" (the outcomes' spellings) | "ambiguous".
const char* label_name(Label l);

struct OracleInput {
  double following_distance_m = 0.0635;
  double margin_m = 0.0;        // oracle_margin_m(arm, map step)
  double limit_margin_deg = 0;  // reached paths keep this far inside the joint limits
};

struct OracleLabel {
  Label label = Label::kAmbiguous;
  std::string why;  // one sentence: which graph connects or separates S and T
  // Cells of S's component in the reached graph (0 when S is not in it) and of S's and T's
  // components in the collision-free graph.
  std::size_t reach_component_cells = 0;
  std::size_t s_free_cells = 0, t_free_cells = 0;
};

// Labels the pair (s, t), joint angles in rad; each is taken at its nearest grid cell (a
// pose within half a cell diagonal of it, which the margin covers). `solid` is
// solid_cells() of the map's world. A pose outside the map or the joint limits is
// ambiguous.
OracleLabel label_world(const models::CspaceMap& map, const std::vector<std::uint8_t>& solid,
                        const models::JointAngles& s, const models::JointAngles& t,
                        const OracleInput& in);

// The cells of the reached graph: clearance >= f + margin and at least limit_margin_deg
// inside the joint limits (the distance to the limits is concave on the rectangle, so a
// segment between two such cells keeps it too). 1 = in the graph; index = map.index(i1, i2).
std::vector<std::uint8_t> reach_cells(const models::CspaceMap& map, const OracleInput& in);
// The cells of the collision-free graph: inside the joint limits and not solid.
std::vector<std::uint8_t> free_cells(const models::CspaceMap& map,
                                     const std::vector<std::uint8_t>& solid);

// The solid cells of `map` for `world` (1 = solid; index = map.index(i1, i2)): the arm's
// link rectangles shrunk by oracle_erosion_m(arm, map step) on every side meet one of the
// world's convex parts (separating-axis test for outlines, point-rectangle distance for
// discs). Only cells with clearance <= 0 are tested (a free arm cannot hold a meeting
// shrunk arm).
std::vector<std::uint8_t> solid_cells(const models::World& world, const models::CspaceMap& map);
// The same test at one pose, with the erosion given.
bool shrunk_arm_meets(const models::World& world, const models::JointAngles& q, double erosion_m);

// The nearest grid cell of a pose (rad), or false when it lies outside the map.
bool nearest_cell(const models::CspaceMap& map, const models::JointAngles& q, int& i1, int& i2);

}  // namespace skinsim::worlds
