// Step planner: tangent choice among several contacts, Rot, command bytes.
#include "skinsim/controller/step_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "skinsim/core/error.h"

namespace skinsim::controller {

LocalDirection opposite(LocalDirection d) {
  return d == LocalDirection::kLeft ? LocalDirection::kRight : LocalDirection::kLeft;
}

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

Eigen::Vector2d oriented_tangent(const Eigen::Vector2d& n, LocalDirection dir) {
  return dir == LocalDirection::kLeft ? Eigen::Vector2d(-n.y(), n.x())
                                      : Eigen::Vector2d(n.y(), -n.x());
}

bool crosses(const Eigen::Vector2d& d, const Contact& c, double tolerance) {
  return d.dot(c.normal) > tolerance;
}

bool vetoes(const Eigen::Vector2d& d, const Contact& c, const PlannerParams& p) {
  const double rate = d.dot(c.normal);
  if (c.vs_v > p.reference_v && rate < p.veto_min_rate) return false;  // passed at a slant
  return rate > p.crossing_tolerance && c.vs_v - p.reference_v <= lookahead_v(c, p) * rate;
}

double lookahead_v(const Contact& c, const PlannerParams& p) {
  if (!(p.veto_lever_ref_m > 0) || !(c.lever_m > 0) || c.lever_m >= p.veto_lever_ref_m)
    return p.veto_lookahead_v;
  return p.veto_lookahead_v * c.lever_m / p.veto_lever_ref_m;
}

bool continues(const Contact& c, const Eigen::Vector2d& followed, const PlannerParams& p) {
  if (followed.norm() == 0 || !(p.follow_continuity_deg > 0)) return false;
  return c.normal.dot(followed) >= std::cos(p.follow_continuity_deg * std::numbers::pi / 180.0);
}

bool is_twin(const Contact& a, const Contact& b, double tolerance) {
  const Eigen::Vector2d t(-a.normal.y(), a.normal.x());
  return a.normal.dot(b.normal) > 0 && std::abs(t.dot(b.normal)) <= tolerance;
}

double rotation_deg(double vs_v, const PlannerParams& p) {
  const double r = p.kp_deg_per_v * (p.reference_v - vs_v);
  return std::clamp(r, -p.max_rotation_deg, p.max_rotation_deg);
}

// The paper's Fig. 13 rule, then Rot.
StepChoice choose_step(std::span<const Contact> contacts, LocalDirection dir,
                       const PlannerParams& p, const Eigen::Vector2d& followed) {
  StepChoice out;
  if (contacts.empty()) return out;
  for (const Contact& c : contacts)
    if (!c.normal.allFinite() || std::abs(c.normal.norm() - 1.0) > 1e-6 || !std::isfinite(c.vs_v))
      throw InputError("step planner: contact normal must be a finite unit vector");
  out.has_contact = true;
  const double tol = p.crossing_tolerance;
  double best_violation = 1e300;
  // Candidates nearest first (lowest Vs; ties in contact order): in a passage both walls'
  // tangents may cross nothing, and the wall the arm keeps its distance to is the near one.
  std::vector<std::size_t> order(contacts.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto group = [&](std::size_t k) { return continues(contacts[k], followed, p) ? 0 : 1; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (group(a) != group(b)) return group(a) < group(b);
    return contacts[a].vs_v < contacts[b].vs_v;
  });
  for (const std::size_t i : order) {
    const Eigen::Vector2d t = oriented_tangent(contacts[i].normal, dir);
    double worst = -1e300;  // largest crossing of a vetoing contact's tangent
    bool vetoed = false;
    for (std::size_t j = 0; j < contacts.size(); ++j)
      if (j != i && vetoes(t, contacts[j], p)) {
        worst = std::max(worst, t.dot(contacts[j].normal));
        vetoed = true;
      }
    if (!vetoed) {  // crosses nothing in the way: the paper's choice
      out.chosen = static_cast<int>(i);
      out.blocked = false;
      break;
    }
    if (worst < best_violation) {
      best_violation = worst;
      out.chosen = static_cast<int>(i);
      out.blocked = true;
    }
  }
  const Contact& c = contacts[static_cast<std::size_t>(out.chosen)];
  out.tangent = oriented_tangent(c.normal, dir);
  // Twins: contacts on the same tangent line (other pairs seeing the same surface). Rot
  // deliberately crosses that line, so a twin neither vetoes it nor is ignored: the nearest
  // of them (lowest Vs) sets Rot.
  auto twin = [&](const Contact& o) { return is_twin(c, o, tol); };
  double vs = c.vs_v;
  for (const Contact& o : contacts)
    if (twin(o)) vs = std::min(vs, o.vs_v);
  out.rot_deg = rotation_deg(vs, p);
  const double sign = dir == LocalDirection::kLeft ? 1.0 : -1.0;
  out.direction = rotate(out.tangent, sign * out.rot_deg * std::numbers::pi / 180.0);
  if (!out.blocked)
    for (std::size_t j = 0; j < contacts.size(); ++j)
      if (static_cast<int>(j) != out.chosen && !twin(contacts[j]) &&
          vetoes(out.direction, contacts[j], p)) {
        out.direction = out.tangent;
        out.rotation_dropped = true;
        break;
      }
  return out;
}

// Quantised, saturated command bytes.
VelocityBytes velocity_bytes(const Eigen::Vector2d& direction, double speed_deg_s,
                             const PlannerParams& p) {
  if (!direction.allFinite() || !std::isfinite(speed_deg_s) || speed_deg_s < 0)
    throw InputError("velocity bytes: non-finite direction or negative speed");
  if (!(p.velocity_scale_deg_s > 0)) throw InputError("velocity bytes: scale must be > 0");
  const double n = direction.norm();
  if (n == 0 || speed_deg_s == 0) return {};
  const double speed = std::min(speed_deg_s, p.max_speed_deg_s);
  Eigen::Vector2d counts = direction / n * speed / p.velocity_scale_deg_s;
  const double m = counts.cwiseAbs().maxCoeff();
  if (m > 127.0) counts *= 127.0 / m;
  auto q = [](double c) {
    return static_cast<std::int8_t>(std::clamp(std::lround(c), -127L, 127L));
  };
  return VelocityBytes{q(counts.x()), q(counts.y())};
}

}  // namespace skinsim::controller
