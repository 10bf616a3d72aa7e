// DPP path planner (paper section 3.1, Lumelsky's Bug2 for the configuration point).
//
// A state machine: it is given the start S and the target T, then at every planner step
// the current joint position and the sensed contacts (tangent.h / step_planner.h), and it
// returns the desired motion direction in (theta1, theta2). It never sees the obstacles.
//
//   MoveToTarget: move along the M-line towards T. A contact that is at or inside the
//     following distance (Vs <= reference_v) and whose tangent the M-line motion would
//     cross (d . N > crossing_tolerance) is a hit: record H and its distance to T along
//     the M-line, switch to Follow.
//   Follow: step along the tangent in the local direction (step_planner.h). The point
//     leaves at L when it meets the M-line (within mline_tolerance, or crossing it between
//     two steps) at a point closer to T than H by more than mline_tolerance and the motion
//     towards T there is vetoed by no contact (step_planner.h: a near one, or a far one
//     in the way at that crossing rate, so that it does not leave towards a surface just
//     beyond the following distance and hit it again at once); or when it passes within
//     target_capture_deg of T itself, closer than H, with the way to T free (the M-line
//     ends at T; a follower that keeps more than its nominal distance passes T beside the
//     M-line's end without crossing it). Back at H with no leave point:
//     unreachable. "Back at H" (after having been more than 2 hit_return_tolerance away):
//     within hit_return_tolerance of H, or crossing the gate through H along the hit
//     contact's normal (H +- 2 hit_return_tolerance N_H), so that a contour that comes
//     back at a slightly different distance from the obstacle is still recognised; or
//     crossing the M-line on the stretch
//     behind H (between H and where the point last joined the M-line: S or the last leave point,
//     and at most 5 hit_return_window_deg behind H: a boundary met far behind H is not the closing
//     loop), from the obstacle's side to the side the point turned to at H (right to left for
//     "left"), after a path of at least 4 hit_return_window_deg since H.
//     The stretch behind H was free when the point came along it, so only the closing contour meets
//     it there; a follower regulated on Vs under a sampled, lagging servo keeps a slightly
//     different distance on the way back and may close its loop several degrees behind H (a
//     crossing, not a proximity test). On the first loop round (rectangle, before any turn back,
//     after a path of 4 pi hit_return_window_deg since H) such a crossing also counts up to 2
//     windows beyond H (closer to T: the leave test refused it, so a contact vetoes the way to T
//     there, as at H; a loop closing on the obstacle's side of H crosses the M-line just beyond
//     it). With no contact at all while following, the heading turns towards the obstacle side (cw
//     for left) at lost_contact_turn_rate rad per rad travelled; the same when the surface followed
//     at the last step is out of view and only other surfaces (normals more than
//     follow_continuity_deg off) farther than the following distance are seen (lost at its convex
//     corner; the followed normal turns with the heading).
//   Closed loops (rectangle only): while following, the point comes back within
//     hit_return_tolerance of its own path of at least 6 hit_return_window_deg ago, not
//     moving against the way it moved there (more than 120 deg off: coming back the other
//     way is the way out of a dead-end corridor, which Bug2 follows in and out), far from H, after
//     having gone at least 4 windows away from it, with no return to H recognised: it is going
//     round a closed loop that does not pass H (it entered a pocket through a passage it cannot
//     leave at its following distance); or it has travelled 30 windows of path without leaving a
//     disc of 3 windows, or of 3 / lost_contact_turn_rate (the circle a follower with no contact
//     turns on; it dithers or circles in place). The first time, the point turns back: it follows
//     in the other local direction, retraces its way out, passes H (returns are not tested until it
//     has been within 4 windows of H and left that disc again) and goes round the other side of the
//     obstacle, where a leave point or the return to H decides as before. A second closed
//     loop means the boundary met from H, followed both ways round at the follower's
//     distance, has no leave point: unreachable (in finite time, not at the host's leg
//     timeout).
//   Grazing leave (rectangle): a leave point that was also the loop's closing crossing
//     (the M-line crossing up to 2 windows beyond H on the first loop round, where the way
//     to T was not vetoed), followed within 2 hit_return_window_deg of path by a hit on a
//     surface whose normal is within follow_continuity_deg of the one followed there, is
//     the return to H: unreachable. The M-line grazed the boundary the point had followed
//     all the way round (in a concave corner the follower keeps a little more than its
//     nominal distance, so its crossing fell just outside the surface the M-line meets
//     again at once); Bug2 from the new hit would go round the same boundary again.
//   Reached: within target_tolerance of T.
// Joint limits (rectangle C-space) are known obstacles: each limit within limit_sense_deg
// is added as a contact with normal towards the limit and a Vs that equals reference_v at
// limit_follow_deg and 5 V at limit_sense_deg (linear), so the rectangle's edges are
// followed like any obstacle boundary.
//
// Torus (PlannerParams::torus): angles are unlimited and positions are given unwrapped
// (continuous). The M-line choices are the four geodesic arcs from the current start to T
// on the torus, one per rotation sense of each joint ("sign pattern" (+,+), (+,-), (-,+),
// (-,-); for +, the joint turns by the representative of T - S in (0, 2 pi], for - in
// (-2 pi, 0]). Rule implemented:
//   1. Take the shortest untried pattern's arc from the current start; it and all its
//      lattice translates (the M-line images through the identifications) count as the
//      M-line; distance to T is measured along the arc.
//   2. Bug2 as above, with "back at H" tested on the torus (positions mod 2 pi).
//   3. Back at H in the same lift: the arc is blocked (as in the plane). Back at H in a
//      different lift (the boundary is a non-contractible loop): the first time, reverse
//      the local direction and follow the loop the other way (returns are not tested
//      again until 4 hit_return_window_deg of path later); the next return in a different
//      lift blocks the arc.
//   4. A blocked arc's pattern is marked tried; the next pattern's arc starts from the
//      current point. All four tried: unreachable.
#pragma once

#include <Eigen/Dense>
#include <span>
#include <vector>

#include "skinsim/controller/controller_params.h"
#include "skinsim/controller/step_planner.h"

namespace skinsim::controller {

enum class DppMode { kMoveToTarget, kFollow, kReached, kUnreachable };
const char* dpp_mode_name(DppMode m);

struct DppState {
  DppMode mode = DppMode::kMoveToTarget;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  Eigen::Vector2d mline_from = Eigen::Vector2d::Zero();  // current M-line (a lift on a torus)
  Eigen::Vector2d mline_to = Eigen::Vector2d::Zero();
  Eigen::Vector2d hit = Eigen::Vector2d::Zero();
  Eigen::Vector2d hit_normal = Eigen::Vector2d::Zero();  // normal of the contact hit at H
  double hit_dist = 0;                                   // H's distance to T along the M-line, rad
  double stretch_dist = 0;  // distance to T where this M-line stretch began (S or the last L)
  LocalDirection dir = LocalDirection::kLeft;
  bool away_from_hit = false;
  bool reversed = false;  // torus: direction reversed after a non-contractible loop
  int pattern = 0;        // torus: bit 0 joint-1 sense (1 = -), bit 1 joint-2 sense
  unsigned tried = 0;     // torus: patterns found blocked
  bool has_prev = false;
  Eigen::Vector2d prev = Eigen::Vector2d::Zero();
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();
  Eigen::Vector2d followed = Eigen::Vector2d::Zero();  // normal of the contact followed last step
  double path_rad = 0;                                 // C-space path length so far
  double path_at_hit = 0;                              // path_rad when H was recorded
  double path_at_reverse = 0;  // path_rad when the local direction was reversed
  // Rectangle: the follow path since H, a point per trail_step of path (for loop closing).
  std::vector<Eigen::Vector2d> trail;
  std::vector<double> trail_path;             // path_rad at each trail point
  bool turned_back = false;                   // rectangle: direction reversed after a closed loop
  bool near_hit = false, passed_hit = false;  // the retrace came near H / went past it
  double path_at_turn = 0;                    // path_rad when it turned back
  // Rectangle: the last leave point, when it was also the loop's closing crossing (its
  // H, the surface followed there), for a re-hit just after it ("Grazing leave" above).
  struct LeftFollow {
    bool valid = false;
    double path_at_leave = 0;
    Eigen::Vector2d hit = Eigen::Vector2d::Zero(), followed = Eigen::Vector2d::Zero();
  } left_follow;
  int hits = 0, leaves = 0, blocked_steps = 0;
  // Losses of contact while following: steps that chose no contact to follow (none in view,
  // or the surface followed out of view with only far ones left: lost_followed) right after
  // a step that followed one. Reset to "no contact held" at each hit.
  int contact_losses = 0;
  bool contact_held = false;
  const char* reason = "";  // why reached/unreachable
};

struct DppOutput {
  DppMode mode = DppMode::kMoveToTarget;
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit, or zero when done
  double speed_fraction = 0;                            // 0..1 of max speed (ramps down near T)
  bool hit = false, leave = false;
  StepChoice step;  // when following
};

class Dpp {
 public:
  // Validates the parameters (InputError).
  explicit Dpp(const PlannerParams& p);

  // A run from s to t (radians; InputError if not finite). On a rectangle a target or
  // start outside the joint limits is unreachable at once.
  DppState start(const Eigen::Vector2d& s_rad, const Eigen::Vector2d& t_rad) const;
  // One planner step at position `pos_rad` with the sensed contacts.
  DppOutput update(DppState& s, const Eigen::Vector2d& pos_rad,
                   std::span<const Contact> sensed) const;
  // The joint limits near `pos_rad` as contacts (none on a torus).
  std::vector<Contact> limit_contacts(const Eigen::Vector2d& pos_rad) const;

  const PlannerParams& params() const { return p_; }

 private:
  struct Probe {
    bool on = false;
    double dist_to_goal = 0;
    int crossing = 0;  // +1: crossed from right to left of the M-line, -1: left to right
    int approach = 0;  // the same for the side the point came from (on the line, not across)
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  };
  Probe probe_mline(const DppState& s, const Eigen::Vector2d& prev,
                    const Eigen::Vector2d& pos) const;
  bool crosses_gate(const DppState& s, const Eigen::Vector2d& prev,
                    const Eigen::Vector2d& pos) const;
  bool blocked(const Eigen::Vector2d& d, std::span<const Contact> contacts) const;
  bool vetoed(const Eigen::Vector2d& d, std::span<const Contact> contacts) const;
  bool lost_followed(const DppState& s, std::span<const Contact> contacts) const;
  void note_hit_distance(DppState& s, const Eigen::Vector2d& pos) const;
  bool back_at_hit(const DppState& s, const Eigen::Vector2d& prev, const Eigen::Vector2d& pos,
                   const Probe& pr, Eigen::Vector2d& shift, bool approaching = false) const;
  void remember_left_follow(DppState& s, bool closing) const;
  bool closes_grazing_leave(DppState& s) const;
  void begin_pattern(DppState& s, const Eigen::Vector2d& from) const;
  bool fail_arc(DppState& s, const Eigen::Vector2d& pos) const;
  bool closed_own_loop(DppState& s, const Eigen::Vector2d& pos) const;
  double along_distance(const DppState& s, const Eigen::Vector2d& pos) const;

  PlannerParams p_;
  LocalDirection dir_;
  double target_tol_, mline_tol_, return_tol_, return_window_;
  Eigen::Vector2d lo_, hi_;
};

}  // namespace skinsim::controller
