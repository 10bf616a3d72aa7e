// Batched ray casts (World::cast_rays, World::rays_blocked): when every surface the rays
// may meet is a box (box obstacles, the links), the rays go through ODE 0.16's
// dCollideRayBox arithmetic four at a time (GCC vector extensions, an AVX2 clone where the
// CPU has it): the same operations in the same order as ray_box_contact, lane by lane, so
// each ray gets exactly cast_ray's answer. Otherwise each ray goes through cast_ray's path.
#include <algorithm>
#include <cmath>
#include <cstdint>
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
using lane_int = std::int64_t;  // the masks' element type, stored in vectors of it
static_assert(sizeof(v4m) == kLanes * sizeof(lane_int) && sizeof(v4d) == sizeof(v4m));

// Loads and stores by reference (vector arguments by value would change the ABI by ISA).
void load(v4d& v, const double* p) { std::memcpy(&v, p, sizeof v); }
void store(double* p, const v4d& v) { std::memcpy(p, &v, sizeof v); }
void store(lane_int* p, const v4m& v) { std::memcpy(p, &v, sizeof v); }

// True when every lane of the mask is set.
bool all_set(const v4m& m) { return (m[0] & m[1] & m[2] & m[3]) != 0; }

// Rays in structure-of-arrays form, padded to whole groups of kLanes: starts, directions as
// dGeomRaySet normalises them, lengths; and per ray the nearest box contact so far.
struct RayLanes {
  std::vector<double> sx, sy, sz, ux, uy, uz, length;
  std::vector<double> cx, cy, cz;         // check_ray's unit direction (dir / |dir|)
  std::vector<double> best_t, best_sign;  // written by nearest_box_contacts
  std::vector<lane_int> best_box, best_axis;
  // Sizes for n rays (padded; capacity kept between batches); the padding lanes hold a
  // harmless ray of length 0, far away.
  void resize(std::size_t n, std::size_t padded_n) {
    if (sx.size() < padded_n) {  // the lanes past padded_n are never read
      for (auto* v : {&sx, &sy, &sz, &ux, &uy, &uz, &length, &cx, &cy, &cz, &best_t, &best_sign})
        v->resize(padded_n);
      best_box.resize(padded_n);
      best_axis.resize(padded_n);
    }
    for (std::size_t i = n; i < padded_n; ++i) {
      sx[i] = sy[i] = sz[i] = 1e9;  // far from everything: rejected at once
      uy[i] = uz[i] = length[i] = 0.0;
      ux[i] = 1.0;
    }
  }
};

// Directions of the lanes from the raw directions in ux, uy, uz (padding lanes: +x):
// check_ray's u = dir / |dir| (|dir| = sqrt((x x + y y) + z z), Eigen's order) into cx, cy,
// cz, and u normalised as dSafeNormalize3 does (safe_normalize3, lane by lane: the largest
// |component| first, the same operations) into ux, uy, uz. Returns false when some lane's
// |dir| is zero or not finite (nothing is then to be trusted: the caller raises the error).
SKINSIM_CLONES bool normalise_lanes(RayLanes& r, std::size_t n_padded) {
  bool ok = true;
  for (std::size_t g = 0; g < n_padded; g += kLanes) {
    v4d x, y, z;
    load(x, &r.ux[g]);
    load(y, &r.uy[g]);
    load(z, &r.uz[g]);
    const v4d n2 = x * x + y * y + z * z;
    v4d n;
    for (std::size_t k = 0; k < kLanes; ++k) n[k] = std::sqrt(n2[k]);
    ok = ok && all_set((n > 0.0) & (n < std::numeric_limits<double>::infinity()));  // finite
    const v4d ux = x / n, uy = y / n, uz = z / n;
    store(&r.cx[g], ux);
    store(&r.cy[g], uy);
    store(&r.cz[g], uz);
    const v4d a0 = ux < 0 ? -ux : ux, a1 = uy < 0 ? -uy : uy, a2 = uz < 0 ? -uz : uz;
    // idx: 2 when a1 > a0 and a2 > a1, 1 when a1 > a0 otherwise; else 2 when a2 > a0, else 0.
    const v4m first = a1 > a0;
    const v4m i2 = first ? (a2 > a1) : (a2 > a0);
    const v4m i1 = first & ~i2;
    const v4m i0 = ~first & ~i2;
    const v4d big = i0 ? a0 : (i1 ? a1 : a2);
    const v4d recip = 1.0 / big;
    const v4d xj = (i0 ? uy : ux) * recip, yk = (i2 ? uy : uz) * recip;
    const v4d q = xj * xj + 1.0 + yk * yk;
    v4d root;
    for (std::size_t k = 0; k < kLanes; ++k) root[k] = std::sqrt(q[k]);
    const v4d l = 1.0 / root;
    const v4d xl = xj * l, yl = yk * l;
    const v4d signed_of = i0 ? ux : (i1 ? uy : uz);
    const v4d cs = signed_of < 0 ? -l : l;
    store(&r.ux[g], i0 ? cs : xl);
    store(&r.uy[g], i1 ? cs : (i0 ? xl : yl));
    store(&r.uz[g], i2 ? cs : yl);
  }
  return ok;
}

// For every group of rays and every box in order: ray_box_contact's answer, and the contact
// kept when t <= length and t < the best so far (cast_one's rule: earlier boxes win ties);
// best_box -1 (best_t infinite) where no box is met.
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
    best_t = inf;
    best_sign = v4d{};
    best_box = v4m{} - 1;
    best_axis = v4m{};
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
      if (all_set(reject)) continue;  // ODE's early exit, for all four rays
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
      best_box = take ? v4m{} + static_cast<lane_int>(j) : best_box;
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

// Runs the kernel on the first n lanes.
void run_lanes(RayLanes& r, std::size_t n, const std::vector<BoxTarget>& targets,
               std::vector<const detail::RayBox*>& boxes) {
  boxes.clear();
  for (const BoxTarget& t : targets) boxes.push_back(t.box);
  nearest_box_contacts(boxes.data(), boxes.size(), r, n);
}

// Leaves out the targets whose bounds (as cast_one's slab test pads them) miss the bounds of
// every segment of the first n lanes: cast_one would skip them for each of these rays.
void drop_boxes_away_from(const World::Impl& m, const RayLanes& r, std::size_t n,
                          std::vector<BoxTarget>& targets) {
  if (n == 0) return;
  constexpr double kPad = 1e-9;  // slab_hit's
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a(r.sx[i], r.sy[i], r.sz[i]);
    const Eigen::Vector3d b = a + r.length[i] * Eigen::Vector3d(r.ux[i], r.uy[i], r.uz[i]);
    lo = lo.cwiseMin(a.cwiseMin(b));
    hi = hi.cwiseMax(a.cwiseMax(b));
  }
  // The ends above carry rounding (and the direction is dGeomRaySet's, not check_ray's):
  // grow the bounds far beyond it.
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(1e-6) + 1e-9 * (hi - lo).cwiseAbs();
  lo -= grow;
  hi += grow;
  auto misses = [&](const Eigen::Vector3d& blo, const Eigen::Vector3d& bhi) {
    for (int k = 0; k < 3; ++k)
      if (bhi[k] + kPad < lo[k] || blo[k] - kPad > hi[k]) return true;
    return false;
  };
  std::erase_if(targets, [&](const BoxTarget& t) {
    if (t.part >= 0) {
      const auto& p = m.parts[static_cast<std::size_t>(t.part)];
      return misses(p.lo3, p.hi3);
    }
    const auto& pl = m.arm_placed[static_cast<std::size_t>(t.link)];
    return misses(Eigen::Vector3d(pl.lo.x(), pl.lo.y(), -0.5 * kLinkThickness_m),
                  Eigen::Vector3d(pl.hi.x(), pl.hi.y(), 0.5 * kLinkThickness_m));
  });
}

std::size_t padded(std::size_t n) { return (n + kLanes - 1) / kLanes * kLanes; }

}  // namespace

// The lanes and box lists of one batch (capacity kept between batches).
struct RayWorkspace::Impl {
  std::vector<BoxTarget> box_list;
  std::vector<const detail::RayBox*> boxes;
  RayLanes lanes;
  std::vector<char> inside;  // per target: the common origin lies inside it
};

RayWorkspace::RayWorkspace() : impl_(std::make_unique<Impl>()) {}
RayWorkspace::~RayWorkspace() = default;
RayWorkspace::RayWorkspace(RayWorkspace&&) noexcept = default;
RayWorkspace& RayWorkspace::operator=(RayWorkspace&&) noexcept = default;

void World::cast_rays(const Eigen::Vector3d& origin_m, std::span<const Eigen::Vector3d> dirs,
                      double max_length_m, std::span<std::optional<RayHit>> hits,
                      std::uint8_t targets) const {
  RayWorkspace workspace;
  cast_rays(origin_m, dirs, max_length_m, hits, targets, workspace);
}

void World::rays_blocked(std::span<const Eigen::Vector3d> origins,
                         std::span<const Eigen::Vector3d> dirs, std::span<const double> lengths_m,
                         std::span<std::uint8_t> blocked, std::uint8_t targets) const {
  RayWorkspace workspace;
  rays_blocked(origins, dirs, lengths_m, blocked, targets, workspace);
}

void World::cast_rays(const Eigen::Vector3d& origin_m, std::span<const Eigen::Vector3d> dirs,
                      double max_length_m, std::span<std::optional<RayHit>> hits,
                      std::uint8_t targets, RayWorkspace& workspace) const {
  ensure_ode_thread();
  if (hits.size() != dirs.size()) throw InputError("cast_rays: hits.size() != dirs.size()");
  auto& [box_list, boxes, lanes, inside] = *workspace.impl_;
  if (!box_targets(*impl_, targets, box_list)) {
    for (std::size_t i = 0; i < dirs.size(); ++i)
      hits[i] = cast_ray(origin_m, dirs[i], max_length_m, targets);
    return;
  }
  const std::size_t n = dirs.size();
  lanes.resize(n, padded(n));
  if (n > 0) detail::check_ray(origin_m, dirs[0], max_length_m);  // origin and length
  std::fill_n(lanes.sx.begin(), n, origin_m.x());
  std::fill_n(lanes.sy.begin(), n, origin_m.y());
  std::fill_n(lanes.sz.begin(), n, origin_m.z());
  std::fill_n(lanes.length.begin(), n, max_length_m);
  for (std::size_t i = 0; i < n; ++i) {
    lanes.ux[i] = dirs[i].x();
    lanes.uy[i] = dirs[i].y();
    lanes.uz[i] = dirs[i].z();
  }
  if (!normalise_lanes(lanes, padded(n)))
    for (std::size_t i = 0; i < n; ++i) detail::check_ray(origin_m, dirs[i], max_length_m);
  run_lanes(lanes, n, box_list, boxes);
  inside.resize(box_list.size());
  for (std::size_t j = 0; j < box_list.size(); ++j)
    inside[j] = detail::starts_inside(*impl_, box_list[j].part, box_list[j].link, origin_m);
  for (std::size_t i = 0; i < n; ++i) {
    if (lanes.best_box[i] < 0) {
      hits[i].reset();
      continue;
    }
    const auto j = static_cast<std::size_t>(lanes.best_box[i]);
    const BoxTarget& t = box_list[j];
    const lane_int axis = lanes.best_axis[i];
    dReal normal[3];
    for (int k = 0; k < 3; ++k) normal[k] = t.box->r[k * 4 + axis] * lanes.best_sign[i];
    const Eigen::Vector3d unit(lanes.cx[i], lanes.cy[i], lanes.cz[i]);
    detail::fill_hit(*impl_, origin_m, unit, lanes.best_t[i], t.part, t.link, normal,
                     inside[j] != 0, hits[i] ? *hits[i] : hits[i].emplace());
  }
}

void World::rays_blocked(std::span<const Eigen::Vector3d> origins,
                         std::span<const Eigen::Vector3d> dirs, std::span<const double> lengths_m,
                         std::span<std::uint8_t> blocked, std::uint8_t targets,
                         RayWorkspace& workspace) const {
  ensure_ode_thread();
  const std::size_t n = origins.size();
  if (dirs.size() != n || lengths_m.size() != n || blocked.size() != n)
    throw InputError("rays_blocked: origins, dirs, lengths_m and blocked differ in size");
  auto& [box_list, boxes, lanes, inside] = *workspace.impl_;
  if (!box_targets(*impl_, targets, box_list)) {
    for (std::size_t i = 0; i < n; ++i)
      blocked[i] = cast_ray(origins[i], dirs[i], lengths_m[i], targets).has_value() ? 1 : 0;
    return;
  }
  lanes.resize(n, padded(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!origins[i].allFinite() || !(lengths_m[i] > 0.0) || !std::isfinite(lengths_m[i]))
      detail::check_ray(origins[i], dirs[i], lengths_m[i]);  // throws its error
    lanes.sx[i] = origins[i].x();
    lanes.sy[i] = origins[i].y();
    lanes.sz[i] = origins[i].z();
    lanes.ux[i] = dirs[i].x();
    lanes.uy[i] = dirs[i].y();
    lanes.uz[i] = dirs[i].z();
    lanes.length[i] = lengths_m[i];
  }
  if (!normalise_lanes(lanes, padded(n)))
    for (std::size_t i = 0; i < n; ++i) detail::check_ray(origins[i], dirs[i], lengths_m[i]);
  drop_boxes_away_from(*impl_, lanes, n, box_list);
  run_lanes(lanes, n, box_list, boxes);
  for (std::size_t i = 0; i < n; ++i) blocked[i] = lanes.best_box[i] >= 0 ? 1 : 0;
}

}  // namespace skinsim::models
