// Collision and clearance of the arm links against the obstacles, on ODE's dCollide.
//
// Clearance: ODE has no distance query, so the distance between a link rectangle R and an
// obstacle part P is found by bisection on d with the predicate "R inflated by d touches
// P", where R inflated by d (the Minkowski sum of R and a disk of radius d) is built from
// ODE geoms exactly: two boxes (length + 2d by width, length by width + 2d) and four
// disks of radius d at the corners (ODE capsules along z, longer than every obstacle is
// deep). Everything is a prism through z = 0, so this 3D test is the planar one. Branch and bound
// over (part, link) pairs keeps it cheap: pairs are visited in order of a bounding-box lower bound
// and abandoned once they cannot beat the best distance found so far.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "world_internal.h"

namespace skinsim::models {

namespace detail {

// True when a box at the link's pose with half sizes (half_length_m, half_width_m) certainly
// misses the part: it is separated from the part's planar bounding box by more than
// kBoundsMargin_m along a world axis or along one of the link's own axes.
bool box_bounds_miss(const PlacedLink& l, double half_length_m, double half_width_m,
                     const PartGeom& part) {
  const Eigen::Vector2d part_centre = 0.5 * (part.lo2 + part.hi2);
  const Eigen::Vector2d part_half = 0.5 * (part.hi2 - part.lo2);
  const Eigen::Vector2d gap = l.centre - part_centre;
  const double ax = std::abs(l.axis.x()), ay = std::abs(l.axis.y());
  // World axes: the box's extent there against the part's half sizes.
  if (std::abs(gap.x()) > ax * half_length_m + ay * half_width_m + part_half.x() + kBoundsMargin_m)
    return true;
  if (std::abs(gap.y()) > ay * half_length_m + ax * half_width_m + part_half.y() + kBoundsMargin_m)
    return true;
  // The link's axes (normal = axis turned +90 degrees): the part's extent there.
  const double along = std::abs(gap.dot(l.axis)), across = std::abs(gap.dot(l.normal));
  if (along > half_length_m + ax * part_half.x() + ay * part_half.y() + kBoundsMargin_m)
    return true;
  return across > half_width_m + ay * part_half.x() + ax * part_half.y() + kBoundsMargin_m;
}

// The planar separating-axis gaps of two rectangles along the four face normals decide
// dBoxBox (whose 2D-relevant axes are these normals, the others coincide with them or with
// z, where the prisms always overlap) unless the largest gap is within the margin of 0.
int box_box_known(const PlacedLink& l, double half_length_m, double half_width_m,
                  const PartGeom& part) {
  if (!part.is_box) return -1;
  const Eigen::Vector2d& ua = l.axis;
  const Eigen::Vector2d& na = l.normal;
  const Eigen::Vector2d ub = part.box_axis;
  const Eigen::Vector2d nb(-ub.y(), ub.x());
  const Eigen::Vector2d gap = l.centre - part.box_centre;
  const double c_uu = std::abs(ua.dot(ub)), c_un = std::abs(ua.dot(nb));
  const double c_nu = std::abs(na.dot(ub)), c_nn = std::abs(na.dot(nb));
  const double hb_x = part.box_half_x_m, hb_y = part.box_half_y_m;
  // Gap along each normal: |centre offset| minus both half extents there.
  const double g_ua = std::abs(gap.dot(ua)) - (half_length_m + hb_x * c_uu + hb_y * c_un);
  const double g_na = std::abs(gap.dot(na)) - (half_width_m + hb_x * c_nu + hb_y * c_nn);
  const double g_ub = std::abs(gap.dot(ub)) - (hb_x + half_length_m * c_uu + half_width_m * c_nu);
  const double g_nb = std::abs(gap.dot(nb)) - (hb_y + half_length_m * c_un + half_width_m * c_nn);
  const double g = std::max({g_ua, g_na, g_ub, g_nb});
  if (g > kBoxBoxMargin_m) return 0;
  if (g < -kBoxBoxMargin_m) return 1;
  return -1;
}

// The distance from the corner to the rectangle in the box's own frame decides the disk the
// capsule is in the plane unless it is within the margin of the radius.
int corner_box_known(const Eigen::Vector2d& p, double radius_m, const PartGeom& part) {
  if (!part.is_box) return -1;
  const Eigen::Vector2d r = p - part.box_centre;
  const Eigen::Vector2d ub = part.box_axis;
  const double along = r.dot(ub), across = r.x() * -ub.y() + r.y() * ub.x();
  const double dx = std::max(std::abs(along) - part.box_half_x_m, 0.0);
  const double dy = std::max(std::abs(across) - part.box_half_y_m, 0.0);
  const double dist = std::sqrt(dx * dx + dy * dy);
  if (dist > radius_m + kBoxBoxMargin_m) return 0;
  if (dist < radius_m - kBoxBoxMargin_m) return 1;
  return -1;
}

}  // namespace detail

namespace {

constexpr int kMaxContacts = 8;
// Width of the final bisection interval (m): the reported distance is within half of it.
constexpr double kClearanceTolerance_m = 0.5e-3;
// Bisection steps of one pair: 2^-200 of any finite interval is below the tolerance.
constexpr int kMaxBisections = 200;

// A pose with a non-finite angle has no geometry: an error, not a wrong distance.
void require_finite(const JointAngles& q, const char* query) {
  if (!std::isfinite(q.theta1_rad) || !std::isfinite(q.theta2_rad))
    throw std::runtime_error(std::string("world: ") + query + " at non-finite joint angles (" +
                             std::to_string(q.theta1_rad) + ", " + std::to_string(q.theta2_rad) +
                             ") rad");
}

using detail::box_bounds_miss;
using detail::GeomPtr;
using detail::LinkProbe;
using detail::PartGeom;
using detail::PlacedLink;

// Euclidean gap between two planar boxes (0 when they overlap): a distance lower bound.
double box_gap(const Eigen::Vector2d& lo_a, const Eigen::Vector2d& hi_a,
               const Eigen::Vector2d& lo_b, const Eigen::Vector2d& hi_b) {
  const double gx = std::max({0.0, lo_b.x() - hi_a.x(), lo_a.x() - hi_b.x()});
  const double gy = std::max({0.0, lo_b.y() - hi_a.y(), lo_a.y() - hi_b.y()});
  return std::hypot(gx, gy);
}

// Marks all of a link probe's geoms as not yet at the link's new pose.
void place_probe(LinkProbe& probe) { probe.unplaced = (1u << 7) - 1; }

// The probe's plain box, at the link's pose and size.
dGeomID placed_box(LinkProbe& probe, const PlacedLink& l) {
  if (probe.unplaced & 1u) {
    dGeomBoxSetLengths(probe.box.get(), 2.0 * l.half_length, 2.0 * l.half_width, kLinkThickness_m);
    detail::set_planar_pose(probe.box.get(), l.centre, l.axis);
    probe.unplaced &= ~1u;
  }
  return probe.box.get();
}
// The probe's box `which` (1 long, 2 wide) at the link's pose (its size is set by the caller).
dGeomID placed_inflated(LinkProbe& probe, const PlacedLink& l, int which) {
  GeomPtr& g = which == 1 ? probe.box_long : probe.box_wide;
  if (probe.unplaced & (1u << which)) {
    detail::set_planar_pose(g.get(), l.centre, l.axis);
    probe.unplaced &= ~(1u << which);
  }
  return g.get();
}
// The probe's corner capsule k at the link's corner k.
dGeomID placed_corner(LinkProbe& probe, const PlacedLink& l, int k) {
  if (probe.unplaced & (1u << (3 + k))) {
    dGeomSetPosition(probe.corners[k].get(), l.corners[k].x(), l.corners[k].y(), 0.0);
    probe.unplaced &= ~(1u << (3 + k));
  }
  return probe.corners[k].get();
}

// Number of contacts between two geoms (at most `n` written to `out`).
int collide(dGeomID a, dGeomID b, dContactGeom* out, int n) {
  return dCollide(a, b, n, out, static_cast<int>(sizeof(dContactGeom)));
}

// True when the link inflated by d_m (> 0) touches the part.
bool inflated_touches(LinkProbe& probe, const PlacedLink& l, const PartGeom& part, double d_m,
                      double corner_length_m) {
  dContactGeom c;
  // The two boxes: a box part's answer from the planar test when it is clear, else dCollide.
  if (!box_bounds_miss(l, l.half_length + d_m, l.half_width, part)) {
    const int known = detail::box_box_known(l, l.half_length + d_m, l.half_width, part);
    if (known == 1) return true;
    if (known < 0) {
      dGeomID g = placed_inflated(probe, l, 1);
      dGeomBoxSetLengths(g, 2.0 * (l.half_length + d_m), 2.0 * l.half_width, kLinkThickness_m);
      if (collide(g, part.geom.get(), &c, 1) > 0) return true;
    }
  }
  if (!box_bounds_miss(l, l.half_length, l.half_width + d_m, part)) {
    const int known = detail::box_box_known(l, l.half_length, l.half_width + d_m, part);
    if (known == 1) return true;
    if (known < 0) {
      dGeomID g = placed_inflated(probe, l, 2);
      dGeomBoxSetLengths(g, 2.0 * l.half_length, 2.0 * (l.half_width + d_m), kLinkThickness_m);
      if (collide(g, part.geom.get(), &c, 1) > 0) return true;
    }
  }
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& p = l.corners[k];
    if (p.x() + d_m < part.lo2.x() || p.x() - d_m > part.hi2.x() || p.y() + d_m < part.lo2.y() ||
        p.y() - d_m > part.hi2.y())
      continue;
    const int known = detail::corner_box_known(p, d_m, part);
    if (known == 1) return true;
    if (known == 0) continue;
    dGeomID g = placed_corner(probe, l, k);
    dGeomCapsuleSetParams(g, d_m, corner_length_m);
    if (collide(g, part.geom.get(), &c, 1) > 0) return true;
  }
  return false;
}

// Both links placed at q, and the probes set to them.
std::array<PlacedLink, 2> place_arm(World::Impl& m, const JointAngles& q) {
  std::array<PlacedLink, 2> links = {detail::place_link(m.kin.upper_arm(q)),
                                     detail::place_link(m.kin.forearm(q))};
  for (int l = 0; l < 2; ++l) place_probe(m.probes[l]);
  return links;
}

// True when the two planar boxes overlap (closed).
bool boxes_overlap(const PlacedLink& l, const PartGeom& p) {
  return l.lo.x() <= p.hi2.x() && p.lo2.x() <= l.hi.x() && l.lo.y() <= p.hi2.y() &&
         p.lo2.y() <= l.hi.y();
}

}  // namespace

bool World::in_collision(const JointAngles& q) const {
  require_finite(q, "collision test");
  ensure_ode_thread();
  Impl& m = *impl_;
  const auto links = place_arm(m, q);
  dContactGeom c;
  for (const PartGeom& part : m.parts) {
    for (int l = 0; l < 2; ++l) {
      if (!boxes_overlap(links[l], part)) continue;
      if (collide(placed_box(m.probes[l], links[l]), part.geom.get(), &c, 1) > 0) return true;
    }
  }
  return false;
}

Clearance World::clearance(const JointAngles& q) const {
  require_finite(q, "clearance");
  ensure_ode_thread();
  Impl& m = *impl_;
  Clearance result;
  result.clearance_m = std::numeric_limits<double>::infinity();
  if (m.parts.empty()) return result;
  const auto links = place_arm(m, q);

  // Contact at d = 0: report the deepest contact (first in part, link order on ties).
  double deepest_m = -1.0;
  dContactGeom contacts[kMaxContacts];
  for (const PartGeom& part : m.parts) {
    for (int l = 0; l < 2; ++l) {
      if (!boxes_overlap(links[l], part)) continue;
      const int n =
          collide(placed_box(m.probes[l], links[l]), part.geom.get(), contacts, kMaxContacts);
      if (n == 0) continue;
      double depth_m = 0.0;
      for (int k = 0; k < n; ++k)
        depth_m = std::max(depth_m, static_cast<double>(contacts[k].depth));
      if (depth_m > deepest_m) {
        deepest_m = depth_m;
        result = {-depth_m, part.obstacle_index, part.part_index, static_cast<ArmLink>(l)};
      }
    }
  }
  if (deepest_m >= 0.0) {
    if (result.clearance_m == 0.0) result.clearance_m = 0.0;  // no "-0" in outputs
    return result;
  }

  // No contact: branch and bound over (part, link) pairs with bisection on the inflation.
  struct Pair {
    double lo_m, hi_m;
    int part, link;
  };
  const std::size_t n_pairs = 2 * m.parts.size();
  Pair stack_pairs[16];
  std::vector<Pair> heap_pairs;
  Pair* pairs = stack_pairs;
  if (n_pairs > std::size(stack_pairs)) {
    heap_pairs.resize(n_pairs);
    pairs = heap_pairs.data();
  }
  for (std::size_t i = 0; i < m.parts.size(); ++i) {
    const PartGeom& part = m.parts[i];
    for (int l = 0; l < 2; ++l) {
      const double lo = box_gap(links[l].lo, links[l].hi, part.lo2, part.hi2);
      const Eigen::Vector2d gap = links[l].centre - part.interior_point;
      double hi = gap.norm();
      if (!std::isfinite(hi)) hi = std::hypot(gap.x(), gap.y());  // norm()'s square overflowed
      hi += 1e-6;
      pairs[2 * i + l] = {lo, std::max(hi, lo + 1e-6), static_cast<int>(i), l};
    }
  }
  std::sort(pairs, pairs + n_pairs, [](const Pair& a, const Pair& b) {
    if (a.lo_m != b.lo_m) return a.lo_m < b.lo_m;
    if (a.part != b.part) return a.part < b.part;
    return a.link < b.link;
  });
  double best_hi_m = std::numeric_limits<double>::infinity();
  const Pair* best = nullptr;
  for (std::size_t k = 0; k < n_pairs; ++k) {
    const Pair& pr = pairs[k];
    if (pr.lo_m >= best_hi_m) break;  // sorted by lo: no later pair can be closer
    const PartGeom& part = m.parts[pr.part];
    LinkProbe& probe = m.probes[pr.link];
    double lo = pr.lo_m, hi = pr.hi_m;
    if (hi > best_hi_m) {
      if (!inflated_touches(probe, links[pr.link], part, best_hi_m, m.corner_length_m))
        continue;  // farther
      hi = best_hi_m;
    }
    // At most kMaxBisections halvings, and none once the midpoint is no longer strictly
    // inside (far from the origin the tolerance is below the doubles' spacing).
    for (int it = 0; hi - lo > kClearanceTolerance_m && it < kMaxBisections; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) break;
      if (mid > 0.0 && inflated_touches(probe, links[pr.link], part, mid, m.corner_length_m))
        hi = mid;
      else
        lo = mid;
    }
    if (hi < best_hi_m) {
      best_hi_m = hi;
      best = &pr;
    }
  }
  if (!best) throw std::runtime_error("world: clearance undefined at this pose (no finite bound)");
  // The true minimum lies in [best_hi - tol, best_hi]; report the middle (always > 0).
  const PartGeom& part = m.parts[best->part];
  double estimate_m = best_hi_m - 0.5 * kClearanceTolerance_m;
  if (estimate_m <= 0.0) estimate_m = 0.5 * best_hi_m;
  return {estimate_m, part.obstacle_index, part.part_index, static_cast<ArmLink>(best->link)};
}

}  // namespace skinsim::models
