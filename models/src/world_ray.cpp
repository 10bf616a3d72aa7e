// Ray casts on ODE: one reused dRay geom, a slab test against each convex part's bounding box
// before dCollide (boxes: ODE's ray-box arithmetic called directly, ray_box_contact), the
// nearest contact kept (ties: lower obstacle index, then link).
#include <cmath>
#include <limits>

#include "skinsim/core/error.h"
#include "world_internal.h"

namespace skinsim::models {
namespace {

// True when p lies strictly inside the convex part's prism.
bool inside_part(const WorldPart& info, double depth_m, const Eigen::Vector3d& p) {
  if (std::abs(p.z()) >= 0.5 * depth_m) return false;
  const Eigen::Vector2d q = p.head<2>();
  if (info.is_circle) return (q - info.centre_m).norm() < info.radius_m;
  const auto& poly = info.outline;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % n] - poly[i], r = q - poly[i];
    if (e.x() * r.y() - e.y() * r.x() <= 0.0) return false;
  }
  return true;
}

// True when p lies strictly inside a placed link box.
bool inside_link(const detail::PlacedLink& l, const Eigen::Vector3d& p) {
  const Eigen::Vector2d r = p.head<2>() - l.centre;
  return std::abs(r.dot(l.axis)) < l.half_length && std::abs(r.dot(l.normal)) < l.half_width &&
         std::abs(p.z()) < 0.5 * kLinkThickness_m;
}

}  // namespace

namespace detail {

bool starts_inside(const World::Impl& m, int part, int link, const Eigen::Vector3d& o) {
  if (part >= 0) {
    const auto& p = m.parts[static_cast<std::size_t>(part)];
    return inside_part(m.part_info[static_cast<std::size_t>(part)], p.depth_m, o);
  }
  return inside_link(m.arm_placed[static_cast<std::size_t>(link)], o);
}

RayHit finish_hit(const World::Impl& m, const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                  double t, int part, int link, const dReal normal[3], bool inside) {
  RayHit hit;
  fill_hit(m, o, dir, t, part, link, normal, inside, hit);
  return hit;
}

// Checks a ray's arguments; returns the unit direction.
Eigen::Vector3d check_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                          double max_length_m) {
  const double n = dir.norm();
  if (!(n > 0.0) || !std::isfinite(n) || !origin.allFinite())
    throw InputError("cast_ray: origin must be finite and direction non-zero");
  if (!(max_length_m > 0.0) || !std::isfinite(max_length_m))
    throw InputError("cast_ray: max_length_m must be finite and > 0");
  return dir / n;
}

}  // namespace detail

namespace {

constexpr int kMaxRayContacts = 4;

// True when the segment o + t d, t in [0, t_max], meets the closed box [lo, hi].
bool slab_hit(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& o,
              const Eigen::Vector3d& d, const Eigen::Vector3d& inv, double t_max) {
  constexpr double kPad = 1e-9;
  double t0 = 0.0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] - kPad || o[a] > hi[a] + kPad) return false;
      continue;
    }
    double ta = (lo[a] - kPad - o[a]) * inv[a], tb = (hi[a] + kPad - o[a]) * inv[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The nearest hit of one ray; `dir` is a unit vector.
std::optional<RayHit> cast_one(World::Impl& m, const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                               double max_length_m, std::uint8_t targets) {
  dGeomID ray = m.ray.get();
  // Boxes go through ray_box_contact (ODE's ray-box arithmetic on the direction as
  // dGeomRaySet normalises it); the ray geom is placed only for the other geoms.
  const dReal start[3] = {o.x(), o.y(), o.z()};
  dVector3 unit = {dir.x(), dir.y(), dir.z(), 0.0};
  detail::safe_normalize3(unit);  // dSafeNormalize3's bits, without the library call
  bool ray_placed = false;
  const Eigen::Vector3d inv = dir.cwiseInverse();
  double best_t = std::numeric_limits<double>::infinity();
  int best_part = -1, best_link = -1;  // index into parts, or link
  dContactGeom best_contact{};
  dContactGeom contacts[kMaxRayContacts];
  auto consider_box = [&](const detail::RayBox& b, int part, int link) {
    dReal t = 0.0, normal[3];
    if (!detail::ray_box_contact(b, start, unit, max_length_m, t, normal)) return;
    if (t <= max_length_m && t < best_t) {
      best_t = t;
      best_part = part;
      best_link = link;
      for (int k = 0; k < 3; ++k) best_contact.normal[k] = normal[k];
    }
  };
  auto consider = [&](dGeomID g, int part, int link) {
    if (!ray_placed) {
      dGeomRaySet(ray, o.x(), o.y(), o.z(), dir.x(), dir.y(), dir.z());
      dGeomRaySetLength(ray, max_length_m);
      ray_placed = true;
    }
    const int n =
        dCollide(ray, g, kMaxRayContacts, contacts, static_cast<int>(sizeof(dContactGeom)));
    for (int k = 0; k < n; ++k) {
      const double t = contacts[k].depth;
      if (t <= max_length_m && t < best_t) {
        best_t = t;
        best_part = part;
        best_link = link;
        best_contact = contacts[k];
      }
    }
  };
  if (targets & kRayObstacles) {
    for (std::size_t i = 0; i < m.parts.size(); ++i) {
      const auto& p = m.parts[i];
      if (!slab_hit(p.lo3, p.hi3, o, dir, inv, std::min(best_t, max_length_m))) continue;
      if (p.ray_is_box)
        consider_box(p.ray_box, static_cast<int>(i), -1);
      else
        consider(p.ray_geom, static_cast<int>(i), -1);
    }
  }
  const std::uint8_t link_bits[2] = {kRayUpperArm, kRayForearm};
  for (int l = 0; l < 2; ++l) {
    if (!(targets & link_bits[l])) continue;
    const auto& pl = m.arm_placed[l];
    const Eigen::Vector3d lo(pl.lo.x(), pl.lo.y(), -0.5 * kLinkThickness_m);
    const Eigen::Vector3d hi(pl.hi.x(), pl.hi.y(), 0.5 * kLinkThickness_m);
    if (!slab_hit(lo, hi, o, dir, inv, std::min(best_t, max_length_m))) continue;
    consider_box(m.arm_ray_boxes[l], -1, l);
  }
  if (best_part < 0 && best_link < 0) return std::nullopt;
  return detail::finish_hit(m, o, dir, best_t, best_part, best_link, best_contact.normal,
                            detail::starts_inside(m, best_part, best_link, o));
}

}  // namespace

std::optional<RayHit> World::cast_ray(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                      double max_length_m, std::uint8_t targets) const {
  ensure_ode_thread();
  const Eigen::Vector3d u = detail::check_ray(origin_m, dir, max_length_m);
  return cast_one(*impl_, origin_m, u, max_length_m, targets);
}

}  // namespace skinsim::models
