// The cone culling's geometry (see optics.h, Optics::set_cone_culling): convex prisms
// through the arm's plane and exact tests that the bundle's cone misses them.
#include "optics_culling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "optics_ray_filter.h"

namespace skinsim::hardware_models::detail {
namespace {
// True when the outline is an axis-aligned rectangle given by its four distinct corners
// (then the prism's corners are every lo / hi combination); sets lo and hi.
bool outline_is_box(std::span<const Eigen::Vector2d> outline, double half_depth, Prism& p) {
  if (outline.size() != 4) return false;
  double lo[2] = {outline[0].x(), outline[0].y()}, hi[2] = {lo[0], lo[1]};
  for (const Eigen::Vector2d& v : outline)
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
  for (std::size_t i = 0; i < 4; ++i) {
    for (int k = 0; k < 2; ++k)
      if (outline[i][k] != lo[k] && outline[i][k] != hi[k]) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (outline[i] == outline[j]) return false;
  }
  for (int k = 0; k < 2; ++k) {
    p.lo[k] = lo[k];
    p.hi[k] = hi[k];
  }
  p.lo[2] = -half_depth;
  p.hi[2] = half_depth;
  return true;
}

}  // namespace

// Max over the prism's corners of n . corner (an axis-aligned box: the same value from
// the per-axis maxima, see box_support).
double support(const Prism& p, const Eigen::Vector3d& n) {
  if (p.is_box) return box_support(p.lo, p.hi, n.data());
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& c : p.corners) m = std::max(m, n.x() * c.x() + n.y() * c.y() + n.z() * c.z());
  return m;
}

// The prism over a planar convex outline (ccw), z in [-half_depth, half_depth].
void prism_from_outline(std::span<const Eigen::Vector2d> outline, double half_depth, Prism& p) {
  p.corners.clear();
  p.normals.clear();
  p.normal_support.clear();
  p.outline.assign(outline.begin(), outline.end());
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = outline[i];
    p.corners.emplace_back(a.x(), a.y(), -half_depth);
    p.corners.emplace_back(a.x(), a.y(), half_depth);
    const Eigen::Vector2d e = outline[(i + 1) % n] - a;
    const double len = e.norm();
    if (len > 0.0) {  // outward (ccw); the edge's own corners are the farthest along it
      p.normals.emplace_back(e.y() / len, -e.x() / len, 0.0);
      p.normal_support.push_back(p.normals.back().x() * a.x() + p.normals.back().y() * a.y());
    }
  }
  p.normals.emplace_back(0.0, 0.0, 1.0);
  p.normals.emplace_back(0.0, 0.0, -1.0);
  p.normal_support.push_back(half_depth);
  p.normal_support.push_back(half_depth);
  p.ball_centre.setZero();
  for (const auto& c : p.corners) p.ball_centre += c;
  p.ball_centre /= static_cast<double>(p.corners.size());
  p.ball_radius_m = 0.0;
  for (const auto& c : p.corners)
    p.ball_radius_m = std::max(p.ball_radius_m, (c - p.ball_centre).norm());
  p.is_box = outline_is_box(outline, half_depth, p);
}

// True when the prism's ball lies outside the cone {o + t u : angle(u, a) <= theta,
// 0 <= t <= range} by more than margin: beyond the range, or farther than radius + margin
// from the cone's lateral surface. The distance of the centre from it, d sin(phi - theta)
// (phi = angle of the centre off the axis), is the true one when the lateral surface is
// nearest and smaller when the apex is, so the test never calls a reachable prism missed.
// A cheap first test; cone_misses decides the rest.
bool ball_misses(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                 double sin_theta, double range, const Prism& p, double margin) {
  const Eigen::Vector3d v = p.ball_centre - o;
  const double d2 = v.squaredNorm(), along = v.dot(a);
  if (std::sqrt(d2) - p.ball_radius_m > range + margin) return true;
  const double across = std::sqrt(std::max(0.0, d2 - along * along));
  return across * cos_theta - along * sin_theta > p.ball_radius_m + margin;
}

// True when the prism's outline lies outside the cone's planar wedge by more than margin.
// Needs an axis in the plane (a.z = 0): then every point q of the cone projects into the
// wedge {x : angle(x - o, a) <= theta} (the projection shortens |q - o| but keeps (q - o).a),
// and a z-extrusion whose outline misses the wedge misses the cone. The wedge is the
// intersection of two half-planes bounded by its edges (theta < 90 deg).
bool wedge_misses(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                  double sin_theta, const Prism& p, double margin) {
  if (a.z() != 0.0 || !(cos_theta > 0.0)) return false;
  const Eigen::Vector2d ax(a.x(), a.y()), perp(-a.y(), a.x());
  const Eigen::Vector2d m_plus = -sin_theta * ax + cos_theta * perp;
  const Eigen::Vector2d m_minus = -sin_theta * ax - cos_theta * perp;
  double min_plus = std::numeric_limits<double>::infinity(), min_minus = min_plus;
  for (const Eigen::Vector2d& v : p.outline) {
    const Eigen::Vector2d r(v.x() - o.x(), v.y() - o.y());
    min_plus = std::min(min_plus, r.dot(m_plus));
    min_minus = std::min(min_minus, r.dot(m_minus));
  }
  return min_plus > margin || min_minus > margin;
}

// True when the cone {o + t u : angle(u, a) <= theta, 0 <= t <= range} is certainly
// separated from the convex hull of `p` by at least `margin`: some plane with normal n (a
// face normal of the prism, the reversed axis, or the direction to the prism) has the cone
// on one side and every corner farther than margin on the other.
// The plane behind the apex (n = a) is tested only with `apex_plane` (else the caller has
// tested it with behind_apex).
bool cone_misses(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                 double sin_theta, double range, const Prism& p, double margin, bool apex_plane) {
  // Support of the cone along unit n: max over the cone of n.(x - o) = range max(0, n.u*),
  // n.u* = cos(max(0, psi - theta)) with psi the angle between n and the axis.
  auto cone_support = [&](const Eigen::Vector3d& n) {
    const double c = std::clamp(n.dot(a), -1.0, 1.0);
    if (c >= cos_theta) return range;
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    return range * std::max(0.0, c * cos_theta + s * sin_theta);
  };
  // Separated along unit n when the prism lies entirely below the cone: max over corners
  // of n.(c - o) < min over the cone of n.(x - o) = -support(-n), by the margin.
  // (max n.c - n.o rounds differently from max n.(c - o), by ~1e-16 m: far inside the margin.)
  auto separated_by = [&](const Eigen::Vector3d& n, double prism_support) {
    return prism_support - n.dot(o) + margin < -cone_support(-n);
  };
  auto separated = [&](const Eigen::Vector3d& n) { return separated_by(n, support(p, n)); };
  if ((apex_plane && separated(a)) || separated(-a)) return true;  // behind the apex / beyond
  const Eigen::Vector3d to = p.ball_centre - o;                    // towards the corners' mean
  if (to.norm() > 0.0 && separated(-to.normalized())) return true;
  for (std::size_t k = 0; k < p.normals.size(); ++k)
    if (separated_by(p.normals[k], p.normal_support[k])) return true;
  return false;
}

// cone_misses' first plane alone: the prism lies behind the plane through the apex normal
// to the axis (the same arithmetic). Cheap, and true for the link a bundle leaves.
bool behind_apex(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                 double sin_theta, double range, const Prism& p, double margin) {
  const Eigen::Vector3d n = -a;  // cone_support(-a) as cone_misses computes it
  const double c = std::clamp(n.dot(a), -1.0, 1.0);
  double cone_support = range;
  if (!(c >= cos_theta)) {
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    cone_support = range * std::max(0.0, c * cos_theta + s * sin_theta);
  }
  return support(p, a) - a.dot(o) + margin < -cone_support;
}

// The prism's axis-aligned bounding box, grown by pad on every side.
Aabb bounds(const Prism& p, double pad) {
  Eigen::Vector3d lo = p.corners.front(), hi = lo;
  for (const auto& c : p.corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  return {0.5 * (lo + hi), 0.5 * (hi - lo) + Eigen::Vector3d::Constant(pad),
          Eigen::Matrix3d::Identity()};
}

// A link's box in its own frame (tighter than axis-aligned when the link is oblique).
Aabb link_bounds(const models::LinkBox& box, double pad) {
  Eigen::Matrix3d axes;
  axes << box.axis.x(), box.axis.y(), 0.0, -box.axis.y(), box.axis.x(), 0.0, 0.0, 0.0, 1.0;
  const Eigen::Vector2d c = box.start + 0.5 * box.length_m * box.axis;
  return {Eigen::Vector3d(c.x(), c.y(), 0.0),
          Eigen::Vector3d(0.5 * box.length_m + pad, 0.5 * box.width_m + pad,
                          0.5 * models::kLinkThickness_m + pad),
          axes};
}

// Places origin o in box b's frame (once per bundle, for the ray filter).
PlacedBox place(const Aabb& b, const Eigen::Vector3d& o) {
  const Eigen::Vector3d ol = b.axes * (o - b.centre);
  return {&b, ol};
}

// True when p lies inside the link's box by at least margin on every side.
bool deep_inside(const models::LinkBox& box, const Eigen::Vector3d& p, double margin) {
  const Eigen::Vector2d r = p.head<2>() - box.start;
  const double along = r.dot(box.axis);
  const double across = r.x() * -box.axis.y() + r.y() * box.axis.x();
  return along > margin && along < box.length_m - margin &&
         std::abs(across) < 0.5 * box.width_m - margin &&
         std::abs(p.z()) < 0.5 * models::kLinkThickness_m - margin;
}

// How far the link's box reaches in front of the plane through p with unit normal n (max
// over the box of n . (x - p): from its centre, the half-extents along its three axes).
double link_front_m(const models::LinkBox& box, const Eigen::Vector3d& p,
                    const Eigen::Vector3d& n) {
  const Eigen::Vector2d across(-box.axis.y(), box.axis.x());
  const Eigen::Vector2d c = box.start + 0.5 * box.length_m * box.axis;
  const double n_axis = n.x() * box.axis.x() + n.y() * box.axis.y();
  const double n_across = n.x() * across.x() + n.y() * across.y();
  return n.x() * (c.x() - p.x()) + n.y() * (c.y() - p.y()) - n.z() * p.z() +
         0.5 * (std::abs(n_axis) * box.length_m + std::abs(n_across) * box.width_m +
                std::abs(n.z()) * models::kLinkThickness_m);
}

// True when the link box (planar rectangle) and the axis-aligned box b overlap in the plane.
bool overlaps(const models::LinkBox& box, const Aabb& b) {
  const Eigen::Vector2d n(-box.axis.y(), box.axis.x());
  const Eigen::Vector2d h = 0.5 * box.width_m * n, e = box.length_m * box.axis;
  Eigen::Vector2d lo = box.start - h, hi = lo;
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(box.start + h), Eigen::Vector2d(box.start + e - h),
        Eigen::Vector2d(box.start + e + h)}) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Eigen::Vector2d blo = b.centre.head<2>() - b.half.head<2>();
  const Eigen::Vector2d bhi = b.centre.head<2>() + b.half.head<2>();
  return lo.x() <= bhi.x() && blo.x() <= hi.x() && lo.y() <= bhi.y() && blo.y() <= hi.y();
}

}  // namespace skinsim::hardware_models::detail
