// Bug2's upper bound on the path length (Lumelsky & Stepanov 1987), on the true C-space map
// at the following distance (docs/worlds.md):
//   bound = D + sum_i n_i p_i / 2
// D = |T - S| (rad, Euclidean in (theta1, theta2)); the obstacles are the components of the
// cells with clearance < f (8-connected), the region outside the joint limits being one
// more obstacle that absorbs every component touching the limits; p_i = the perimeter of
// obstacle i (rad): its contour at clearance f by marching squares (linear interpolation,
// the saddles joined as the 8-connectivity joins them) plus, for the joint-limit obstacle,
// the free stretches of the limit rectangle; n_i = the number of times the segment S-T
// crosses obstacle i's boundary (sampled every quarter cell, nearest cell).
#pragma once

#include <cstddef>
#include <vector>

#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/cspace.h"

namespace skinsim::worlds {

struct Bug2Obstacle {
  double perimeter_rad = 0;
  int crossings = 0;          // n_i
  bool joint_limits = false;  // the region outside the limits (with what touches it)
  std::size_t cells = 0;      // grid cells at clearance < f (0 for the bare limit region)
};

struct Bug2Bound {
  double distance_rad = 0;              // D
  double bound_rad = 0;                 // D + sum n_i p_i / 2
  bool mline_blocked = false;           // the segment S-T meets an obstacle (some n_i > 0)
  std::vector<Bug2Obstacle> obstacles;  // components in order of first cell; limits last
};

// The bound for s, t (rad) on `map` (any grid; its cells outside the joint limits, and the
// rectangle of in-limit cells' outside, count as the joint-limit obstacle). The limits are
// followed at limit_margin_deg inside (the planner's `limit_follow_deg`): cells nearer the
// limit rectangle than that count as the joint-limit obstacle too, as they do for the
// follower (a passage between an obstacle and a limit narrower than that is closed).
Bug2Bound bug2_bound(const models::CspaceMap& map, const models::JointAngles& s,
                     const models::JointAngles& t, double following_distance_m,
                     double limit_margin_deg = 0);
double bug2_bound_rad(const models::CspaceMap& map, const models::JointAngles& s,
                      const models::JointAngles& t, double following_distance_m,
                      double limit_margin_deg = 0);

// The largest bound_rad of bug2_bound at the following distances f_lo, f_lo + step, ...,
// f_hi (f_hi included; f_lo alone when f_hi <= f_lo): the bound for a follower whose
// distance to the surfaces lies anywhere in [f_lo, f_hi], for which a passage narrower
// than f_hi may be closed (components merge, the M-line's crossings change).
double bug2_bound_over_rad(const models::CspaceMap& map, const models::JointAngles& s,
                           const models::JointAngles& t, double f_lo_m, double f_hi_m,
                           double step_m, double limit_margin_deg = 0);

// True when the segment s-t meets an obstacle of the bound (a sample of it every quarter
// cell whose nearest cell has clearance < f or lies outside the joint limits): the
// M-line is blocked exactly when bug2_bound(...).mline_blocked at limit margin 0.
bool segment_blocked(const models::CspaceMap& map, const models::JointAngles& s,
                     const models::JointAngles& t, double following_distance_m);

// The length (in cell units) of the contour {g = 0} inside one grid square with corner
// values g00 (i1, i2), g10 (i1+1, i2), g11, g01; a saddle keeps the negative corners joined.
double marching_square_length(double g00, double g10, double g11, double g01);

}  // namespace skinsim::worlds
