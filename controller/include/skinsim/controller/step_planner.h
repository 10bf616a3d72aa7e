// Step planner (paper section 3.3, SYSTEM.md section 7).
//
// A contact is a C-space half-plane: its obstacle normal N (unit, tangent.h) points into
// the obstacle, so locally the obstacle is {d : d . N > 0} around the current point.
// Local direction "left" (the arm goes round the obstacle clockwise, obstacle on its
// right) follows T = N rotated +90 deg; "right" follows N rotated -90 deg.
//
// Several contacts (Fig. 13): the candidate moves are the oriented tangents T_i. A move d
// CROSSES contact j's tangent when d . N_j > crossing_tolerance (it enters j's obstacle
// half-plane). The chosen move is the first candidate (in contact order) that crosses no
// other contact's tangent; if every candidate crosses some tangent (the arm is wedged) the
// candidate with the smallest largest crossing d . N_j is taken and `blocked` is set.
//
// Distance keeping: the chosen tangent is rotated by Rot = Kp (reference_v - Vs) degrees
// of the chosen contact's Vs, clipped to +-max_rotation_deg; ccw for "left", cw for
// "right", so Rot > 0 (too close, Vs < 3 V) always turns away from the obstacle. Contacts
// on the chosen tangent line (twins, is_twin: other pairs seeing the same surface) count as
// one: Rot uses the lowest Vs among them. If another contact that is not a twin vetoes
// the rotated move, the rotation is dropped (a twin's tangent is the line
// that Rot deliberately crosses).
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <span>
#include <string>

#include "skinsim/controller/controller_params.h"

namespace skinsim::controller {

LocalDirection opposite(LocalDirection d);

struct Contact {
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit, into the obstacle
  double vs_v = 3.0;                                 // analog out of the sensing pair
  int id = -1;                                       // pair index (or -1: joint limit, test)
  double lever_m = 0;  // m per rad along `normal` (0: unknown, e.g. a joint limit: not scaled)
};

// v rotated by `angle_rad` ccw.
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle_rad);
// The tangent to follow for `dir`: N rotated +90 deg (left) or -90 deg (right).
Eigen::Vector2d oriented_tangent(const Eigen::Vector2d& normal, LocalDirection dir);
// Whether the move d enters contact c's obstacle half-plane.
bool crosses(const Eigen::Vector2d& d, const Contact& c, double tolerance);
// Whether the move d is vetoed by contact c: it crosses c's tangent and c is near enough
// for that crossing rate (Vs - reference_v <= veto_lookahead_v * d . N); a contact beyond
// the reference only when d . N >= veto_min_rate.
bool vetoes(const Eigen::Vector2d& d, const Contact& c, const PlannerParams& p);
// c's look-ahead (V): veto_lookahead_v, times lever / veto_lever_ref_m below that lever.
double lookahead_v(const Contact& c, const PlannerParams& p);
// Whether b lies on a's tangent line (its normal points the same way, within `tolerance`
// of a's tangent on either side): another pair seeing the same surface. a is its own twin.
bool is_twin(const Contact& a, const Contact& b, double tolerance);
// Whether c continues the surface followed at the last step (unit normal `followed`, zero:
// none): its normal within follow_continuity_deg of it (never when that is 0).
bool continues(const Contact& c, const Eigen::Vector2d& followed, const PlannerParams& p);
// Rot = Kp (reference - Vs) in degrees, clipped.
double rotation_deg(double vs_v, const PlannerParams& p);

struct StepChoice {
  bool has_contact = false;  // false: no contacts given, nothing chosen
  int chosen = -1;           // index into the contacts
  bool blocked = false;      // every candidate crosses some tangent
  bool rotation_dropped = false;
  double rot_deg = 0;
  Eigen::Vector2d tangent = Eigen::Vector2d::Zero();    // chosen oriented tangent
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // after the rotation, unit
};

// The move for the contacts (InputError for a non-finite or non-unit normal). `followed`:
// the normal of the surface followed at the last step (zero: none); contacts within
// follow_continuity_deg of it are tried first, so that in a passage the follower stays
// with its wall when the other comes nearer.
StepChoice choose_step(std::span<const Contact> contacts, LocalDirection dir,
                       const PlannerParams& p,
                       const Eigen::Vector2d& followed = Eigen::Vector2d::Zero());

struct VelocityBytes {
  std::int8_t joint1 = 0, joint2 = 0;
};
// The two signed command bytes for a joint-space move `direction` (unit, or zero) at
// `speed_deg_s` (clipped to max_speed_deg_s): counts = round(v / velocity_scale_deg_s);
// if a count would exceed +-127 both are scaled down together (direction kept) first.
VelocityBytes velocity_bytes(const Eigen::Vector2d& direction, double speed_deg_s,
                             const PlannerParams& p);

}  // namespace skinsim::controller
