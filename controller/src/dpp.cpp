// Bug2 for the configuration point, on a rectangle or a torus (see dpp.h for the rules).
#include "skinsim/controller/dpp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"

namespace skinsim::controller {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * kPi;
constexpr double kNoReflectionV = 5.0;  // analog out with nothing in the beam
constexpr double kDeg = kPi / 180.0;

// Each component reduced to (-pi, pi].
Eigen::Vector2d wrap(const Eigen::Vector2d& v) {
  Eigen::Vector2d w;
  for (int k = 0; k < 2; ++k) {
    double x = std::fmod(v[k], kTwoPi);
    if (x > kPi) x -= kTwoPi;
    if (x <= -kPi) x += kTwoPi;
    w[k] = x;
  }
  return w;
}

// The representative of x in (0, 2 pi] (positive sense) or (-2 pi, 0] (negative sense).
double sense_delta(double x, bool negative) {
  double d = std::fmod(x, kTwoPi);
  if (d <= 0) d += kTwoPi;  // (0, 2 pi]
  return negative ? d - kTwoPi : d;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

const char* dpp_mode_name(DppMode m) {
  switch (m) {
    case DppMode::kMoveToTarget:
      return "move_to_target";
    case DppMode::kFollow:
      return "follow";
    case DppMode::kReached:
      return "reached";
    case DppMode::kUnreachable:
      return "unreachable";
  }
  return "?";
}

Dpp::Dpp(const PlannerParams& p) : p_(p), dir_(p.local_direction) {
  // What the schema guarantees (keys_controller.cpp).
  auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  SKINSIM_INVARIANT(positive(p.target_tolerance_deg) && positive(p.mline_tolerance_deg) &&
                        positive(p.hit_return_tolerance_deg) && positive(p.max_speed_deg_s) &&
                        positive(p.stop_radius_deg) && positive(p.hit_return_window_deg) &&
                        std::isfinite(p.lost_contact_turn_rate) &&
                        std::isfinite(p.crossing_tolerance) &&
                        std::isfinite(p.target_capture_deg) && p.target_capture_deg >= 0 &&
                        p.crossing_tolerance >= 0,
                    "planner tolerances, speeds and rates finite and positive");
  SKINSIM_INVARIANT(
      p.torus || (positive(p.limit_follow_deg) && p.limit_sense_deg > p.limit_follow_deg &&
                  p.theta1_min_deg < p.theta1_max_deg && p.theta2_min_deg < p.theta2_max_deg),
      "planner joint limits with min < max and 0 < limit_follow < limit_sense");
  target_tol_ = p.target_tolerance_deg * kDeg;
  mline_tol_ = p.mline_tolerance_deg * kDeg;
  return_tol_ = p.hit_return_tolerance_deg * kDeg;
  return_window_ = p.hit_return_window_deg * kDeg;
  lo_ = Eigen::Vector2d(p.theta1_min_deg, p.theta2_min_deg) * kDeg;
  hi_ = Eigen::Vector2d(p.theta1_max_deg, p.theta2_max_deg) * kDeg;
}

// The joint limits within limit_sense_deg, as contacts pointing at the limit.
std::vector<Contact> Dpp::limit_contacts(const Eigen::Vector2d& pos) const {
  std::vector<Contact> out;
  if (p_.torus) return out;
  const double sense = p_.limit_sense_deg * kDeg, follow = p_.limit_follow_deg * kDeg;
  auto vs = [&](double d) {
    return p_.reference_v + (d - follow) / (sense - follow) * (kNoReflectionV - p_.reference_v);
  };
  for (int k = 0; k < 2; ++k) {
    const double d_lo = pos[k] - lo_[k], d_hi = hi_[k] - pos[k];
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e[k] = 1;
    if (d_lo <= sense) out.push_back(Contact{-e, vs(d_lo), -1 - 2 * k});
    if (d_hi <= sense) out.push_back(Contact{e, vs(d_hi), -2 - 2 * k});
  }
  return out;
}

// The M-line arc of the current pattern from `from` (torus), or S-T (rectangle).
void Dpp::begin_pattern(DppState& s, const Eigen::Vector2d& from) const {
  s.mline_from = from;
  if (!p_.torus) {
    s.mline_to = s.target;
  } else {
    const Eigen::Vector2d d = s.target - from;
    s.mline_to = from + Eigen::Vector2d(sense_delta(d.x(), s.pattern & 1),
                                        sense_delta(d.y(), (s.pattern & 2) != 0));
  }
  s.stretch_dist = (s.mline_to - s.mline_from).norm();
}

DppState Dpp::start(const Eigen::Vector2d& s_rad, const Eigen::Vector2d& t_rad) const {
  if (!s_rad.allFinite() || !t_rad.allFinite()) throw InputError("dpp: non-finite start/target");
  DppState s;
  s.target = t_rad;
  s.dir = dir_;
  s.heading = Eigen::Vector2d::Zero();
  if (p_.torus) {
    // Shortest of the four arcs first.
    double best = 1e300;
    for (int k = 0; k < 4; ++k) {
      s.pattern = k;
      begin_pattern(s, s_rad);
      const double len = (s.mline_to - s.mline_from).norm();
      if (len < best - 1e-12) best = len, s.tried = static_cast<unsigned>(k);
    }
    s.pattern = static_cast<int>(s.tried);
    s.tried = 0;
  }
  begin_pattern(s, s_rad);
  if (!p_.torus) {
    auto inside = [&](const Eigen::Vector2d& x) {
      return (x.array() >= lo_.array()).all() && (x.array() <= hi_.array()).all();
    };
    if (!inside(t_rad) || !inside(s_rad)) {
      s.mode = DppMode::kUnreachable;
      s.reason = "start or target outside the joint limits";
    }
  }
  return s;
}

// A near contact whose tangent the move d crosses.
bool Dpp::blocked(const Eigen::Vector2d& d, std::span<const Contact> contacts) const {
  for (const Contact& c : contacts)
    if (c.vs_v <= p_.reference_v && crosses(d, c, p_.crossing_tolerance)) return true;
  return false;
}

// A contact that vetoes the move d (step_planner.h): near, or in the way at that rate.
bool Dpp::vetoed(const Eigen::Vector2d& d, std::span<const Contact> contacts) const {
  for (const Contact& c : contacts)
    if (vetoes(d, c, p_)) return true;
  return false;
}

// Whether the point has gone away from H, and (turned back) passed near it on the retrace.
void Dpp::note_hit_distance(DppState& s, const Eigen::Vector2d& pos) const {
  const Eigen::Vector2d lifted = pos - s.hit;
  const Eigen::Vector2d dh = p_.torus ? wrap(lifted) : lifted;
  if (dh.norm() > 2 * return_tol_) s.away_from_hit = true;
  // Turned back: the retrace passes H once on its way round the other side.
  if (s.turned_back && !s.passed_hit) {
    if (dh.norm() <= 4 * return_window_) s.near_hit = true;
    if (s.near_hit && dh.norm() > 4 * return_window_) s.passed_hit = true;
  }
}

// Back at H (dpp.h): within the tolerance, through the gate, or the closing M-line crossing;
// `shift` is the lift of H it came back to (torus). `approaching`: a point on the M-line
// within its tolerance counts by the side it came from (a leave is taken there, before the
// crossing itself).
bool Dpp::back_at_hit(const DppState& s, const Eigen::Vector2d& prev, const Eigen::Vector2d& pos,
                      const Probe& pr, Eigen::Vector2d& shift, bool approaching) const {
  const Eigen::Vector2d lifted = pos - s.hit;
  const Eigen::Vector2d dh = p_.torus ? wrap(lifted) : lifted;
  shift = lifted - dh;
  const bool settled = !s.reversed || s.path_rad - s.path_at_reverse >= 4 * return_window_;
  const bool retracing = s.turned_back && !s.passed_hit;
  // On the first loop round (rectangle), after a path of a circle round the window, the
  // closing crossing may also fall up to 2 windows beyond H (closer to T; where the leave
  // is refused, the way to T is vetoed there, as it was at H).
  const double beyond = !p_.torus && !s.reversed && !s.turned_back &&
                                s.path_rad - s.path_at_hit >= 2 * kPi * 2 * return_window_
                            ? 2 * return_window_
                            : 0.0;
  // A loop round anything is longer than 4 windows: the f-contour of the smallest
  // obstacle image is 2 pi f / lever long (26 deg at the arm's largest lever). Less is
  // the arm's own lag: it runs on past H before the first follow command takes hold,
  // more than 2 tolerances away, and the follower brings it back through H.
  const bool looped = s.path_rad - s.path_at_hit >= 4 * return_window_;
  if (!s.away_from_hit || !settled || retracing || !looped) return false;
  if (dh.norm() <= return_tol_ || crosses_gate(s, prev, pos)) return true;
  if (pr.on && pr.dist_to_goal >= s.hit_dist - beyond - mline_tol_ &&
      pr.dist_to_goal <= std::min(s.stretch_dist, s.hit_dist + 5 * return_window_) + mline_tol_ &&
      (approaching ? pr.approach : pr.crossing) == (s.dir == LocalDirection::kLeft ? 1 : -1)) {
    shift = pr.shift;
    return true;
  }
  return false;
}

// At a leave point (rectangle): what a grazing leave's re-hit needs (dpp.h).
void Dpp::remember_left_follow(DppState& s, bool closing) const {
  DppState::LeftFollow& m = s.left_follow;
  m.valid = !p_.torus && closing;
  m.path_at_leave = s.path_rad;
  m.hit = s.hit;
  m.followed = s.followed;
}

// At a hit: true (unreachable) when it ends a grazing leave that was also the loop's
// closing crossing (dpp.h).
bool Dpp::closes_grazing_leave(DppState& s) const {
  DppState::LeftFollow& m = s.left_follow;
  const bool grazing = m.valid && s.path_rad - m.path_at_leave <= 2 * return_window_ &&
                       m.followed.norm() > 0 && s.hit_normal.norm() > 0 &&
                       s.hit_normal.dot(m.followed) >= std::cos(p_.follow_continuity_deg * kDeg);
  m.valid = false;
  if (!grazing) return false;
  s.hit = m.hit;
  s.mode = DppMode::kUnreachable;
  s.reason =
      "back at the hit point with no leave point (the leave at its closing crossing met "
      "the same surface again at once)";
  return true;
}

// Distance to T along the current M-line from the projection of pos.
double Dpp::along_distance(const DppState& s, const Eigen::Vector2d& pos) const {
  const Eigen::Vector2d ab = s.mline_to - s.mline_from;
  const double len = ab.norm();
  if (len == 0) return (pos - s.mline_to).norm();
  const double t = std::clamp((pos - s.mline_from).dot(ab) / (len * len), 0.0, 1.0);
  return (1 - t) * len;
}

// Whether the point is on (or crossed, since prev) the M-line or one of its torus images.
Dpp::Probe Dpp::probe_mline(const DppState& s, const Eigen::Vector2d& prev,
                            const Eigen::Vector2d& pos) const {
  Probe best;
  const Eigen::Vector2d ab = s.mline_to - s.mline_from;
  const double len = ab.norm();
  if (len == 0) return best;
  const Eigen::Vector2d u = ab / len;
  Eigen::Vector2d w0 = Eigen::Vector2d::Zero();
  int span = 0;
  if (p_.torus) {
    const Eigen::Vector2d mid = 0.5 * (s.mline_from + s.mline_to);
    w0 = ((pos - mid) / kTwoPi).array().round().matrix();
    span = 1;
  }
  double best_abs = 1e300;
  for (int i = -span; i <= span; ++i)
    for (int j = -span; j <= span; ++j) {
      const Eigen::Vector2d shift = (w0 + Eigen::Vector2d(i, j)) * kTwoPi;
      const Eigen::Vector2d a = s.mline_from + shift;
      const double sd_pos = cross(u, pos - a), sd_prev = cross(u, prev - a);
      double t;
      const int crossing = sd_prev < 0 && sd_pos > 0 ? 1 : (sd_prev > 0 && sd_pos < 0 ? -1 : 0);
      if (std::abs(sd_pos) <= mline_tol_) {
        t = (pos - a).dot(u) / len;
      } else if (crossing != 0) {
        const double f = sd_prev / (sd_prev - sd_pos);
        t = (prev + f * (pos - prev) - a).dot(u) / len;
      } else {
        continue;
      }
      if (t < 0 || t > 1 || std::abs(sd_pos) >= best_abs) continue;
      best_abs = std::abs(sd_pos);
      best.on = true;
      best.dist_to_goal = (1 - t) * len;
      best.shift = shift;
      best.crossing = crossing;
      best.approach = sd_prev < 0 ? 1 : (sd_prev > 0 ? -1 : 0);
    }
  return best;
}

// Whether the motion prev -> pos crosses the gate H +- 2 tol N_H (nearest torus image).
bool Dpp::crosses_gate(const DppState& s, const Eigen::Vector2d& prev,
                       const Eigen::Vector2d& pos) const {
  if (s.hit_normal.norm() == 0 || prev == pos) return false;
  Eigen::Vector2d h = s.hit;
  if (p_.torus) h += ((pos - s.hit) / kTwoPi).array().round().matrix() * kTwoPi;
  const Eigen::Vector2d g0 = h - 2 * return_tol_ * s.hit_normal;
  const Eigen::Vector2d g = 4 * return_tol_ * s.hit_normal, m = pos - prev;
  const double den = cross(m, g);
  if (den == 0) return false;
  const double a = cross(g0 - prev, g) / den;  // along the motion
  const double b = cross(g0 - prev, m) / den;  // along the gate
  return a > 0 && a <= 1 && b >= 0 && b <= 1;
}

// The current arc is blocked: next pattern (torus) or unreachable. True if a new arc began.
bool Dpp::fail_arc(DppState& s, const Eigen::Vector2d& pos) const {
  if (!p_.torus) {
    s.mode = DppMode::kUnreachable;
    s.reason = "back at the hit point with no leave point";
    return false;
  }
  s.tried |= 1u << s.pattern;
  double best = 1e300;
  int next = -1;
  for (int k = 0; k < 4; ++k) {
    if (s.tried & (1u << k)) continue;
    DppState probe = s;
    probe.pattern = k;
    begin_pattern(probe, pos);
    const double len = (probe.mline_to - probe.mline_from).norm();
    if (len < best - 1e-12) best = len, next = k;
  }
  if (next < 0) {
    s.mode = DppMode::kUnreachable;
    s.reason = "all four M-line arcs of the torus blocked";
    return false;
  }
  s.pattern = next;
  begin_pattern(s, pos);
  s.mode = DppMode::kMoveToTarget;
  s.dir = dir_;
  s.reversed = false;
  return true;
}

// Records the follow path and tells whether the point is back on its own path of at least
// 6 return windows ago, not moving against the way it moved there, far from H, after going 4
// windows away from it (a loop that does not pass H), or has travelled 30 windows of path within a
// small disc (rectangle only).
bool Dpp::closed_own_loop(DppState& s, const Eigen::Vector2d& pos) const {
  if (p_.torus) return false;
  const double since_hit = s.path_rad - std::max(s.path_at_hit, s.path_at_turn);
  const double skip = 6 * return_window_;  // the start of the follow is near H
  const double trail_step = 0.5 * return_tol_;
  if (since_hit < skip) return false;
  if (!s.trail.empty() && (pos - s.trail.back()).norm() < trail_step) return false;
  if ((pos - s.hit).norm() > 4 * return_window_) {
    for (std::size_t i = 0; i < s.trail.size(); ++i) {
      if (s.path_rad - s.trail_path[i] < skip) break;
      if ((pos - s.trail[i]).norm() > return_tol_) continue;
      // Round a loop, not back out of a dead-end corridor: not moving against the way it
      // moved there (more than 120 deg off).
      if (i + 1 < s.trail.size()) {
        const Eigen::Vector2d now = pos - s.trail.back(), then = s.trail[i + 1] - s.trail[i];
        if (now.dot(then) < -0.5 * now.norm() * then.norm()) continue;
      }
      // A loop, not a dither: the path since went well away from the point.
      double reach = 0;
      for (std::size_t j = i; j < s.trail.size(); ++j)
        reach = std::max(reach, (s.trail[j] - s.trail[i]).norm());
      if (reach >= 4 * return_window_) return true;
    }
  }
  // Stuck: 30 windows of path without leaving a small disc: 3 windows, or the circle that a
  // follower with no contact turns on (diameter 2 / lost_contact_turn_rate), with a margin.
  const double disc =
      std::max(3 * return_window_, 3.0 / std::max(std::abs(p_.lost_contact_turn_rate), 1e-9));
  double spread = 0;
  bool long_enough = false;
  for (std::size_t i = s.trail.size(); i-- > 0;) {
    spread = std::max(spread, (pos - s.trail[i]).norm());
    if (spread > disc) break;
    if (s.path_rad - s.trail_path[i] >= 30 * return_window_) {
      long_enough = true;
      break;
    }
  }
  if (long_enough) return true;
  s.trail.push_back(pos);
  s.trail_path.push_back(s.path_rad);
  return false;
}

// Whether the surface followed at the last step is out of view while contacts remain,
// none of them at or inside the following distance (rectangle and torus alike).
bool Dpp::lost_followed(const DppState& s, std::span<const Contact> contacts) const {
  if (s.followed.norm() == 0 || contacts.empty() || !(p_.follow_continuity_deg > 0)) return false;
  for (const Contact& c : contacts)
    if (c.vs_v <= p_.reference_v || continues(c, s.followed, p_)) return false;
  return true;
}

DppOutput Dpp::update(DppState& s, const Eigen::Vector2d& pos,
                      std::span<const Contact> sensed) const {
  if (!pos.allFinite()) throw InputError("dpp: non-finite position");
  DppOutput out;
  const Eigen::Vector2d prev = s.has_prev ? s.prev : pos;
  const double moved = (pos - prev).norm();
  s.path_rad += moved;
  s.prev = pos;
  s.has_prev = true;
  if (s.mode == DppMode::kReached || s.mode == DppMode::kUnreachable) {
    out.mode = s.mode;
    return out;
  }
  std::vector<Contact> contacts(sensed.begin(), sensed.end());
  for (const Contact& c : limit_contacts(pos)) contacts.push_back(c);

  const Eigen::Vector2d to_target =
      p_.torus ? wrap(s.target - pos) : Eigen::Vector2d(s.target - pos);
  if (to_target.norm() <= target_tol_) {
    s.mode = DppMode::kReached;
    s.reason = "target reached";
    out.mode = s.mode;
    return out;
  }

  for (int pass = 0; pass < 3; ++pass) {
    if (s.mode == DppMode::kMoveToTarget) {
      const Eigen::Vector2d d = s.mline_to - pos;
      const Eigen::Vector2d dir = d.norm() > 0 ? Eigen::Vector2d(d.normalized()) : d;
      if (!blocked(dir, contacts)) {
        out.mode = s.mode;
        out.direction = dir;
        out.speed_fraction = std::min(1.0, d.norm() / (p_.stop_radius_deg * kDeg));
        s.heading = dir;
        return out;
      }
      s.mode = DppMode::kFollow;
      s.hit = pos;
      s.hit_normal = Eigen::Vector2d::Zero();
      s.followed = Eigen::Vector2d::Zero();
      for (const Contact& c : contacts)
        if (c.vs_v <= p_.reference_v && crosses(dir, c, p_.crossing_tolerance)) {
          s.hit_normal = c.normal;
          break;
        }
      s.hit_dist = along_distance(s, pos);
      ++s.hits;
      out.hit = true;
      if (closes_grazing_leave(s)) {
        out.mode = s.mode;
        return out;
      }
      {
        s.path_at_hit = s.path_rad;
        if (s.turned_back) s.dir = dir_;  // each obstacle starts in the local direction
        s.turned_back = s.near_hit = s.passed_hit = false;
        s.trail.clear();
        s.trail_path.clear();
        s.away_from_hit = false;
        s.reversed = false;
        s.contact_held = false;
      }
    }
    if (s.mode != DppMode::kFollow) break;
    if (!out.hit) {
      const Probe pr = probe_mline(s, prev, pos);
      note_hit_distance(s, pos);
      Eigen::Vector2d shift = Eigen::Vector2d::Zero();
      const bool back = back_at_hit(s, prev, pos, pr, shift);
      // Leave point?
      if (pr.on && pr.dist_to_goal < s.hit_dist - mline_tol_) {
        const Eigen::Vector2d goal = s.mline_to + pr.shift;
        const Eigen::Vector2d dir = (goal - pos).normalized();
        if (!vetoed(dir, contacts)) {
          Eigen::Vector2d unused;
          remember_left_follow(s, back || back_at_hit(s, prev, pos, pr, unused, true));
          s.mline_from += pr.shift;
          s.mline_to += pr.shift;
          s.mode = DppMode::kMoveToTarget;
          s.stretch_dist = pr.dist_to_goal;
          ++s.leaves;
          out.leave = true;
          continue;  // move towards T this step
        }
      }
      // Passing close by T (the M-line's end, where a crossing may fall just beyond it):
      // leave straight for T when no contact vetoes the way.
      const double capture = p_.target_capture_deg * kDeg;
      if (to_target.norm() <= capture && to_target.norm() < s.hit_dist - mline_tol_ &&
          !vetoed(to_target.normalized(), contacts)) {
        s.left_follow.valid = false;  // a new M-line: not the one the follow was on
        s.mline_from = pos;
        s.mline_to = pos + to_target;
        s.mode = DppMode::kMoveToTarget;
        s.stretch_dist = to_target.norm();
        ++s.leaves;
        out.leave = true;
        continue;
      }
      if (back) {
        const bool essential = p_.torus && shift.norm() > kPi;
        if (!essential && !s.reversed) {
          if (fail_arc(s, pos)) continue;
          out.mode = s.mode;
          return out;
        }
        if (essential && !s.reversed) {
          s.dir = opposite(s.dir);
          s.reversed = true;
          s.path_at_reverse = s.path_rad;
          s.away_from_hit = false;
        } else if (essential && s.reversed) {
          if (fail_arc(s, pos)) continue;
          out.mode = s.mode;
          return out;
        } else {
          s.away_from_hit = false;  // reversed, passing back through H in its own lift
        }
      }
    }
    if (closed_own_loop(s, pos)) {
      if (s.turned_back) {
        // Both ways round from H, the boundary closed on itself with no leave point.
        s.mode = DppMode::kUnreachable;
        s.reason = "no leave point either way round from the hit point (both ways closed)";
        out.mode = s.mode;
        return out;
      }
      // Trapped in a pocket (or dithering): retrace in the other local direction, back out
      // the way it came, past H and round the other side of the obstacle.
      s.turned_back = true;
      s.near_hit = s.passed_hit = false;
      s.dir = opposite(s.dir);
      s.path_at_turn = s.path_rad;
      s.trail.clear();
      s.trail_path.clear();
    }
    // Follow the boundary. The surface followed gone and only other, far ones in view: it
    // is lost (its convex corner), not replaced; turn round the corner as with no contact.
    const bool lost = lost_followed(s, contacts);
    if (!lost) out.step = choose_step(contacts, s.dir, p_, s.followed);
    if (s.contact_held && !out.step.has_contact) ++s.contact_losses;
    s.contact_held = out.step.has_contact;
    const double sign = s.dir == LocalDirection::kLeft ? -1.0 : 1.0;
    if (out.step.has_contact) {
      s.heading = out.step.direction;
      s.followed = contacts[static_cast<std::size_t>(out.step.chosen)].normal;
      if (out.step.blocked) ++s.blocked_steps;
    } else if (s.heading.norm() > 0) {
      s.heading = rotate(s.heading, sign * p_.lost_contact_turn_rate * moved).normalized();
      // The corner's surface lies on the obstacle side of the heading.
      if (s.followed.norm() > 0) s.followed = rotate(s.heading, sign * kPi / 2);
    }
    out.mode = s.mode;
    out.direction = s.heading;
    out.speed_fraction = 1.0;
    return out;
  }
  out.mode = s.mode;
  return out;
}

}  // namespace skinsim::controller
