// The dead-zone test of a contact: planar geometry on the true poses.
#include "contact_cause.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace skinsim::scheduler::cosim {
namespace {

// The link's rectangle, counter-clockwise.
std::array<Eigen::Vector2d, 4> corners(const models::LinkBox& b) {
  const Eigen::Vector2d n(-b.axis.y(), b.axis.x());
  const Eigen::Vector2d end = b.start + b.length_m * b.axis;
  const double h = 0.5 * b.width_m;
  return {b.start - h * n, end - h * n, end + h * n, b.start + h * n};
}

// The point of segment ab nearest to p.
Eigen::Vector2d on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// The point of the rectangle (as a filled box) nearest to p.
Eigen::Vector2d on_box(const models::LinkBox& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d n(-b.axis.y(), b.axis.x());
  const Eigen::Vector2d d = p - b.start;
  const double s = std::clamp(d.dot(b.axis), 0.0, b.length_m);
  const double w = std::clamp(d.dot(n), -0.5 * b.width_m, 0.5 * b.width_m);
  return b.start + s * b.axis + w * n;
}

}  // namespace

Eigen::Vector2d nearest_point_to_link(const models::WorldPart& part, const models::LinkBox& link) {
  if (part.is_circle) {
    const Eigen::Vector2d q = on_box(link, part.centre_m);
    const Eigen::Vector2d d = q - part.centre_m;
    const double n = d.norm();
    return n > 0 ? Eigen::Vector2d(part.centre_m + part.radius_m / n * d) : part.centre_m;
  }
  // Two convex polygons apart: the nearest pair has a vertex of one of them.
  Eigen::Vector2d best = part.outline.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& v : part.outline) {
    const double d = (on_box(link, v) - v).norm();
    if (d < best_d) best_d = d, best = v;
  }
  const auto box = corners(link);
  const std::size_t n = part.outline.size();
  for (const auto& c : box)
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d q = on_segment(part.outline[i], part.outline[(i + 1) % n], c);
      const double d = (q - c).norm();
      if (d < best_d) best_d = d, best = q;
    }
  return best;
}

ContactCause contact_cause(const models::ArmKinematics& kin,
                           const hardware_models::SkinLayout& layout, const BeamReach& beam,
                           const models::WorldPart& part, bool fore,
                           std::span<const models::JointAngles> history, double spacing_s) {
  ContactCause out;
  out.dead_zone = true;
  const double cos_half = std::cos(beam.half_angle_rad);
  // Newest first: the last time a beam held the point.
  for (std::size_t k = history.size(); k-- > 0;) {
    const models::JointAngles& q = history[k];
    const Eigen::Vector2d p = nearest_point_to_link(part, fore ? kin.forearm(q) : kin.upper_arm(q));
    for (int i = 0; i < layout.size(); ++i) {
      const hardware_models::PairPose pose = layout.pose(kin, q, i);
      const Eigen::Vector2d led = pose.led.position.head<2>();
      const Eigen::Vector2d axis = pose.led.normal.head<2>().normalized();
      const Eigen::Vector2d v = p - led;
      const double r = v.norm();
      if (r > 0 && r <= beam.range_m && v.dot(axis) >= cos_half * r) {
        out.dead_zone = false;
        out.seeing_pair = i;
        out.seen_before_s = static_cast<double>(history.size() - 1 - k) * spacing_s;
        return out;
      }
    }
  }
  return out;
}

std::string contact_reason(const ContactCause& c, const std::string& name, bool fore,
                           double history_s) {
  const char* link = fore ? "forearm" : "upper arm";
  char buf[320];
  if (c.dead_zone)
    std::snprintf(buf, sizeof buf,
                  "the arm touched an obstacle (%s, %s) in a dead zone of the skin: its point "
                  "nearest the %s was in no pair's beam in the last %.2f s",
                  name.c_str(), link, link, history_s);
  else
    std::snprintf(buf, sizeof buf,
                  "the arm touched an obstacle (%s, %s); its point nearest the %s was in pair "
                  "%d's beam %.3f s before",
                  name.c_str(), link, link, c.seeing_pair, c.seen_before_s);
  return buf;
}

}  // namespace skinsim::scheduler::cosim
