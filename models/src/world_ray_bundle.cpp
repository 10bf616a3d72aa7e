// Batched ray casts (World::cast_rays, World::rays_blocked): when every surface the rays
// may meet is a box (box obstacles, the links), the rays go through ODE 0.16's
// dCollideRayBox arithmetic four at a time (GCC vector extensions, an AVX2 clone where the
// CPU has it): the same operations in the same order as ray_box_contact, lane by lane, so
// each ray gets exactly cast_ray's answer. Otherwise each ray goes through cast_ray's path.
#include <cstring>
#include <limits>
#include <vector>

#include "skinsim/core/error.h"
#include "world_internal.h"

// AVX2 without FMA: the same IEEE operations lane by lane as the SSE2 / scalar code.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SKINSIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SKINSIM_CLONES
#endif

namespace skinsim::models {
namespace {

using v4d = double __attribute__((vector_size(32)));
using v4m = decltype(v4d{} < v4d{});  // lane masks: all bits set where true
constexpr std::size_t kLanes = 4;

// Loads and stores by reference (vector arguments by value would change the ABI by ISA).
void load(v4d& v, const double* p) { std::memcpy(&v, p, sizeof v); }
void store(double* p, const v4d& v) { std::memcpy(p, &v, sizeof v); }
void load(v4m& v, const long* p) { std::memcpy(&v, p, sizeof v); }
void store(long* p, const v4m& v) { std::memcpy(p, &v, sizeof v); }

// Rays in structure-of-arrays form, padded to whole groups of kLanes: starts, directions as
// dGeomRaySet normalises them, lengths; and per ray the nearest box contact so far.
struct RayLanes {
  std::vector<double> sx, sy, sz, ux, uy, uz, length;
  std::vector<double> best_t, best_sign;
  std::vector<long> best_box, best_axis;
  void resize(std::size_t n) {
    for (auto* v : {&sx, &sy, &sz, &ux, &uy, &uz, &length, &best_t, &best_sign}) v->assign(n, 0.0);
    best_box.assign(n, -1);
    best_axis.assign(n, 0);
    std::fill(best_t.begin(), best_t.end(), std::numeric_limits<double>::infinity());
  }
};

// For every group of rays and every box in order: ray_box_contact's answer, and the contact
// kept when t <= length and t < the best so far (cast_one's rule: earlier boxes win ties).
SKINSIM_CLONES void nearest_box_contacts(const detail::RayBox* const* boxes, std::size_t n_boxes,
                                         RayLanes& r, std::size_t n_rays) {
  const v4d inf = v4d{} + std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < n_rays; g += kLanes) {
    v4d sx, sy, sz, ux, uy, uz, length, best_t, best_sign;
    v4m best_box, best_axis;
    load(sx, &r.sx[g]);
    load(sy, &r.sy[g]);
    load(sz, &r.sz[g]);
    load(ux, &r.ux[g]);
    load(uy, &r.uy[g]);
    load(uz, &r.uz[g]);
    load(length, &r.length[g]);
    load(best_t, &r.best_t[g]);
    load(best_sign, &r.best_sign[g]);
    load(best_box, &r.best_box[g]);
    load(best_axis, &r.best_axis[g]);
    for (std::size_t j = 0; j < n_boxes; ++j) {
      const detail::RayBox& b = *boxes[j];
      const double* rot = b.r;
      const double* h = b.half;
      // Start and direction in the box's frame (dMultiply1_331), mirrored to v >= 0.
      const v4d t0 = sx - b.pos[0], t1 = sy - b.pos[1], t2 = sz - b.pos[2];
      v4d s[3], v[3], sign[3];
      for (int i = 0; i < 3; ++i) {
        s[i] = rot[i] * t0 + rot[4 + i] * t1 + rot[8 + i] * t2;
        v[i] = rot[i] * ux + rot[4 + i] * uy + rot[8 + i] * uz;
        const v4m neg = v[i] < 0;
        s[i] = neg ? -s[i] : s[i];
        v[i] = neg ? -v[i] : v[i];
        sign[i] = neg ? v4d{} + 1.0 : v4d{} - 1.0;
      }
      v4m reject = ((s[0] < -h[0]) & (v[0] <= 0)) | (s[0] > h[0]) | ((s[1] < -h[1]) & (v[1] <= 0)) |
                   (s[1] > h[1]) | ((s[2] < -h[2]) & (v[2] <= 0)) | (s[2] > h[2]) |
                   ((v[0] == 0) & (v[1] == 0) & (v[2] == 0));
      v4d lo = -inf, hi = inf;
      v4m nlo = v4m{}, nhi = v4m{};
      for (int i = 0; i < 3; ++i) {
        const v4m moving = v[i] != 0;
        const v4d k_lo = (-h[i] - s[i]) / v[i];
        const v4m up = moving & (k_lo > lo);
        lo = up ? k_lo : lo;
        nlo = up ? v4m{} + i : nlo;
        const v4d k_hi = (h[i] - s[i]) / v[i];
        const v4m down = moving & (k_hi < hi);
        hi = down ? k_hi : hi;
        nhi = down ? v4m{} + i : nhi;
      }
      reject |= lo > hi;
      const v4m entering = lo >= 0;
      const v4d alpha = entering ? lo : hi;
      const v4m axis = entering ? nlo : nhi;
      reject |= (alpha < 0) | (alpha > length);
      const v4d sign_n = axis == 0 ? sign[0] : (axis == 1 ? sign[1] : sign[2]);
      const v4m take = ~reject & (alpha <= length) & (alpha < best_t);
      best_t = take ? alpha : best_t;
      best_sign = take ? sign_n : best_sign;
      best_box = take ? v4m{} + static_cast<long>(j) : best_box;
      best_axis = take ? axis : best_axis;
    }
    store(&r.best_t[g], best_t);
    store(&r.best_sign[g], best_sign);
    store(&r.best_box[g], best_box);
    store(&r.best_axis[g], best_axis);
  }
}

// A box the rays may meet: its ray-box data and what it is (part index or link).
struct BoxTarget {
  const detail::RayBox* box;
  int part, link;
};

// The boxes among `targets`, in cast_one's order (parts, then links); false when some
// obstacle part among them is not a box (then the batched path does not apply).
bool box_targets(const World::Impl& m, std::uint8_t targets, std::vector<BoxTarget>& out) {
  out.clear();
  if (targets & kRayObstacles)
    for (std::size_t i = 0; i < m.parts.size(); ++i) {
      if (!m.parts[i].ray_is_box) return false;
      out.push_back({&m.parts[i].ray_box, static_cast<int>(i), -1});
    }
  const std::uint8_t bits[2] = {kRayUpperArm, kRayForearm};
  for (int l = 0; l < 2; ++l)
    if (targets & bits[l]) out.push_back({&m.arm_ray_boxes[static_cast<std::size_t>(l)], -1, l});
  return true;
}

// Fills lane i with a ray from o along unit u (check_ray's), direction normalised as
// dGeomRaySet does.
void set_lane(RayLanes& r, std::size_t i, const Eigen::Vector3d& o, const Eigen::Vector3d& u,
              double length) {
  dReal unit[3] = {u.x(), u.y(), u.z()};
  detail::safe_normalize3(unit);
  r.sx[i] = o.x();
  r.sy[i] = o.y();
  r.sz[i] = o.z();
  r.ux[i] = unit[0];
  r.uy[i] = unit[1];
  r.uz[i] = unit[2];
  r.length[i] = length;
}

// Runs the kernel on the first n lanes (padding lanes: a harmless ray of length 0).
void run_lanes(RayLanes& r, std::size_t n, const std::vector<BoxTarget>& targets,
               std::vector<const detail::RayBox*>& boxes) {
  for (std::size_t i = n; i < r.sx.size(); ++i) r.ux[i] = 1.0;
  boxes.clear();
  for (const BoxTarget& t : targets) boxes.push_back(t.box);
  nearest_box_contacts(boxes.data(), boxes.size(), r, n);
}

std::size_t padded(std::size_t n) { return (n + kLanes - 1) / kLanes * kLanes; }

}  // namespace

void World::cast_rays(const Eigen::Vector3d& origin_m, std::span<const Eigen::Vector3d> dirs,
                      double max_length_m, std::span<std::optional<RayHit>> hits,
                      std::uint8_t targets) const {
  ensure_ode_thread();
  if (hits.size() != dirs.size()) throw InputError("cast_rays: hits.size() != dirs.size()");
  thread_local std::vector<BoxTarget> box_list;
  thread_local std::vector<const detail::RayBox*> boxes;
  thread_local RayLanes lanes;
  thread_local std::vector<Eigen::Vector3d> units;
  if (!box_targets(*impl_, targets, box_list)) {
    for (std::size_t i = 0; i < dirs.size(); ++i)
      hits[i] = cast_ray(origin_m, dirs[i], max_length_m, targets);
    return;
  }
  const std::size_t n = dirs.size();
  lanes.resize(padded(n));
  units.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    units[i] = detail::check_ray(origin_m, dirs[i], max_length_m);
    set_lane(lanes, i, origin_m, units[i], max_length_m);
  }
  run_lanes(lanes, n, box_list, boxes);
  for (std::size_t i = 0; i < n; ++i) {
    if (lanes.best_box[i] < 0) {
      hits[i].reset();
      continue;
    }
    const BoxTarget& t = box_list[static_cast<std::size_t>(lanes.best_box[i])];
    const long axis = lanes.best_axis[i];
    dReal normal[3];
    for (int k = 0; k < 3; ++k) normal[k] = t.box->r[k * 4 + axis] * lanes.best_sign[i];
    hits[i] =
        detail::finish_hit(*impl_, origin_m, units[i], lanes.best_t[i], t.part, t.link, normal);
  }
}

void World::rays_blocked(std::span<const Eigen::Vector3d> origins,
                         std::span<const Eigen::Vector3d> dirs, std::span<const double> lengths_m,
                         std::span<std::uint8_t> blocked, std::uint8_t targets) const {
  ensure_ode_thread();
  const std::size_t n = origins.size();
  if (dirs.size() != n || lengths_m.size() != n || blocked.size() != n)
    throw InputError("rays_blocked: origins, dirs, lengths_m and blocked differ in size");
  thread_local std::vector<BoxTarget> box_list;
  thread_local std::vector<const detail::RayBox*> boxes;
  thread_local RayLanes lanes;
  if (!box_targets(*impl_, targets, box_list)) {
    for (std::size_t i = 0; i < n; ++i)
      blocked[i] = cast_ray(origins[i], dirs[i], lengths_m[i], targets).has_value() ? 1 : 0;
    return;
  }
  lanes.resize(padded(n));
  for (std::size_t i = 0; i < n; ++i)
    set_lane(lanes, i, origins[i], detail::check_ray(origins[i], dirs[i], lengths_m[i]),
             lengths_m[i]);
  run_lanes(lanes, n, box_list, boxes);
  for (std::size_t i = 0; i < n; ++i) blocked[i] = lanes.best_box[i] >= 0 ? 1 : 0;
}

}  // namespace skinsim::models
