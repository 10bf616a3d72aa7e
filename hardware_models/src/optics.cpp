// Ray-bundle optics of the sensor pairs (see optics.h for the model).
#include "skinsim/hardware_models/optics.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "optics_culling.h"
#include "optics_ray_filter.h"
#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/core/rng.h"
#include "skinsim/core/units.h"

namespace skinsim::hardware_models {
namespace {

// Rays start this far off a surface so they do not meet the surface they leave.
constexpr double kSurfaceEps_m = kRayStartOffset_m;
constexpr double kMaxRange_m = 2.0;  // farther surfaces send nothing measurable

// A unit vector perpendicular to unit `a` (optics.h: bundle_e1).
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& a) {
  const Eigen::Vector3d t =
      std::fabs(a.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return a.cross(t).normalized();
}

// True if nothing (obstacle or link) lies on the segment from a to b (ends excluded).
bool line_of_sight(const models::World& world, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d v = b - a;
  const double len = v.norm();
  if (len <= 2.0 * kSurfaceEps_m) return true;
  const Eigen::Vector3d u = v / len;
  return !world.cast_ray(a + kSurfaceEps_m * u, u, len - 2.0 * kSurfaceEps_m, models::kRayAll);
}

}  // namespace

Eigen::Vector3d bundle_e1(const Eigen::Vector3d& a) { return any_perpendicular(a); }

// The profile spiral: the golden spiral with ray i at the cos(theta) where the profile's
// cumulative power (from the axis) is (i + 1/2) / N (table of 4000 trapezoids in u,
// inverted linearly), all weights 1/N: the rays' density follows the profile.
RayBundle profile_spiral_bundle(const OpticsParams& optics, const SkinLayoutParams& layout,
                                std::uint64_t seed) {
  const int m = 4000, N = optics.rays_per_beam;
  SKINSIM_INVARIANT(N >= 1 && N <= kMaxRaysPerBeam, "optics.rays_per_beam in [1, kMaxRaysPerBeam]");
  Rng rng(seed, "optics");
  const double r0 = rng.uniform();  // the bundle's one seeded rotation
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  const double sigma = units::deg_to_rad(optics.beam_profile_sigma_deg);
  const double u0 = std::cos(units::deg_to_rad(layout.beam_half_angle_deg));
  std::vector<double> u(m + 1), cdf(m + 1, 0.0);
  auto p = [&](double x) {
    const double th = std::acos(std::min(1.0, x));
    return std::exp(-th * th / (2.0 * sigma * sigma));
  };
  for (int k = 0; k <= m; ++k) u[static_cast<std::size_t>(k)] = 1.0 - (1.0 - u0) * k / m;
  for (int k = 1; k <= m; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    cdf[kk] = cdf[kk - 1] + 0.5 * (p(u[kk - 1]) + p(u[kk])) * (u[kk - 1] - u[kk]);
  }
  RayBundle b;
  for (int i = 0; i < N; ++i) {
    const double target = (i + 0.5) / N * cdf.back();
    const std::size_t k =
        static_cast<std::size_t>(std::lower_bound(cdf.begin(), cdf.end(), target) - cdf.begin());
    const std::size_t k1 = std::max<std::size_t>(k, 1);
    const double f = (target - cdf[k1 - 1]) / (cdf[k1] - cdf[k1 - 1]);
    const double ct = u[k1 - 1] + f * (u[k1] - u[k1 - 1]);
    const double st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
    double frac = i * golden + r0;
    frac -= std::floor(frac);
    const double ph = 2.0 * units::kPi * frac;
    b.dirs.emplace_back(st * std::cos(ph), st * std::sin(ph), ct);
    b.weights.push_back(1.0 / N);
  }
  return b;
}

Optics::Optics(const OpticsParams& optics, const SkinLayoutParams& layout, std::uint64_t seed)
    : Optics(optics, layout, profile_spiral_bundle(optics, layout, seed)) {}

Optics::Optics(const OpticsParams& optics, const SkinLayoutParams& layout, RayBundle bundle)
    : p_(optics),
      half_angle_(units::deg_to_rad(layout.beam_half_angle_deg)),
      det_half_angle_(units::deg_to_rad(optics.detector_half_angle_deg)),
      sigma_(units::deg_to_rad(optics.beam_profile_sigma_deg)),
      cos_half_(std::cos(half_angle_)),
      sin_half_(std::sin(half_angle_)),
      cos_det_(std::cos(det_half_angle_)),
      cos_spec_(std::cos(units::deg_to_rad(optics.specular_tolerance_deg))),
      dirs_(std::move(bundle.dirs)),
      weights_(std::move(bundle.weights)) {
  // What the schema guarantees (keys_hardware.cpp) and the bundle and cone maths need.
  SKINSIM_INVARIANT(!dirs_.empty() && dirs_.size() <= static_cast<std::size_t>(kMaxRaysPerBeam) &&
                        weights_.size() == dirs_.size(),
                    "optics: a bundle of 1 to kMaxRaysPerBeam rays, one weight each");
  SKINSIM_INVARIANT(
      layout.beam_half_angle_deg >= kMinConeHalfAngleDeg && layout.beam_half_angle_deg < 90.0,
      "layout.beam_half_angle_deg in [0.1, 90)");
  SKINSIM_INVARIANT(optics.detector_half_angle_deg >= kMinConeHalfAngleDeg &&
                        optics.detector_half_angle_deg < 90.0,
                    "optics.detector_half_angle_deg in [0.1, 90)");
  SKINSIM_INVARIANT(optics.beam_profile_sigma_deg > 0.0, "optics.beam_profile_sigma_deg > 0");
  SKINSIM_INVARIANT(optics.specular_tolerance_deg >= 0.0 && optics.specular_tolerance_deg < 90.0,
                    "optics.specular_tolerance_deg in [0, 90)");
  SKINSIM_INVARIANT(optics.responsivity_a >= 0.0 && optics.ambient_dc_a >= 0.0 &&
                        optics.ambient_ripple_a >= 0.0 && optics.ambient_ripple_hz >= 0.0,
                    "optics responsivity and ambient values >= 0");
  // The cone culling is exact only for rays inside the cone; the coupling's scale needs the
  // power fractions to sum to one.
  double wsum = 0.0;
  for (std::size_t i = 0; i < dirs_.size(); ++i) {
    SKINSIM_INVARIANT(std::fabs(dirs_[i].norm() - 1.0) < 1e-12 && dirs_[i].z() >= cos_half_ - 1e-12,
                      "optics: bundle directions are unit vectors inside the beam's cone");
    wsum += weights_[i];
  }
  SKINSIM_INVARIANT(std::fabs(wsum - 1.0) < 1e-9, "optics: bundle weights sum to 1");

  // Normalisation of the profile: Z = 2 pi int_0^theta_max exp(-t^2/2s^2) sin t dt (Simpson).
  const int n = 2000;
  const double h = half_angle_ / n;
  double z = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double t = k * h;
    const double f = std::exp(-t * t / (2.0 * sigma_ * sigma_)) * std::sin(t);
    z += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * f;
  }
  norm_ = 2.0 * units::kPi * z * h / 3.0;

  // The bundle's components in structure-of-arrays form, zero-padded to whole groups of 4.
  const std::size_t n4 = (dirs_.size() + 3) / 4 * 4;
  for (auto* v : {&bundle_x_, &bundle_y_, &bundle_z_}) v->assign(n4, 0.0);
  for (std::size_t i = 0; i < dirs_.size(); ++i) {
    bundle_x_[i] = dirs_[i].x();
    bundle_y_[i] = dirs_[i].y();
    bundle_z_[i] = dirs_[i].z();
  }
}

double Optics::intensity_per_sr(double off_axis_rad) const {
  if (off_axis_rad < 0.0 || off_axis_rad > half_angle_) return 0.0;
  return std::exp(-off_axis_rad * off_axis_rad / (2.0 * sigma_ * sigma_)) / norm_;
}

// The targets among `targets` that the bundle's cone from `origin` along unit `a` may
// reach (the others are certainly missed by every ray, so leaving them out is exact).
std::uint8_t Optics::reachable_targets(const models::World& world, const OpticsScene& scene,
                                       const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                                       std::uint8_t targets, std::vector<detail::OpticsAabb>& boxes,
                                       std::array<models::LinkBox, 2>& links) const {
  using namespace detail;
  boxes.clear();
  constexpr double kMargin_m = kCullMargin_m;
  const double cos_theta = cos_half_, sin_theta = sin_half_;
  std::uint8_t out = 0;
  if (targets & models::kRayObstacles) {
    const OpticsScene::Impl& statics = *scene.impl_;
    for (std::size_t i = 0; i < statics.prisms.size(); ++i) {
      if (ball_misses(origin, a, cos_theta, sin_theta, kMaxRange_m, statics.prisms[i], kMargin_m) ||
          wedge_misses(origin, a, cos_theta, sin_theta, statics.prisms[i], kMargin_m))
        continue;
      if (!cone_misses(origin, a, cos_theta, sin_theta, kMaxRange_m, statics.prisms[i],
                       kMargin_m)) {
        out |= models::kRayObstacles;
        boxes.push_back(statics.bounds[i]);
      }
    }
  }
  // Links are tested in their own frame (x along the axis from the start, y across, z up),
  // where their prism depends only on their size (the scene's), the apex and axis moved
  // into the frame instead (a rotation: lengths and angles kept to rounding, far inside the
  // margin).
  const std::uint8_t bits[2] = {models::kRayUpperArm, models::kRayForearm};
  const models::ArmLink ids[2] = {models::ArmLink::kUpperArm, models::ArmLink::kForearm};
  for (std::size_t l = 0; l < 2; ++l) {
    if (!(targets & bits[l])) continue;
    const models::LinkBox& box = links[l] = world.arm_link(ids[l]);
    const Prism& prism = scene.impl_->link_prisms[l];
    const Eigen::Vector2d across(-box.axis.y(), box.axis.x()), r = origin.head<2>() - box.start;
    const Eigen::Vector3d o_local(r.dot(box.axis), r.dot(across), origin.z());
    const Eigen::Vector3d a_local(a.x() * box.axis.x() + a.y() * box.axis.y(),
                                  a.x() * across.x() + a.y() * across.y(), a.z());
    // Any of the tests may decide (each alone is exact); the cheapest likely one first.
    if (behind_apex(o_local, a_local, cos_theta, sin_theta, kMaxRange_m, prism, kMargin_m) ||
        ball_misses(o_local, a_local, cos_theta, sin_theta, kMaxRange_m, prism, kMargin_m) ||
        wedge_misses(o_local, a_local, cos_theta, sin_theta, prism, kMargin_m))
      continue;
    if (!cone_misses(o_local, a_local, cos_theta, sin_theta, kMaxRange_m, prism, kMargin_m,
                     false)) {
      out |= bits[l];
      boxes.push_back(link_bounds(box, kMargin_m));
    }
  }
  return out;
}

// True when no ray of the bundle can bring light to the detector because both the rays'
// origin and the detector lie deep inside one arm link the rays see (at the elbow the
// planar links overlap, and the pairs there sit inside the other link), the cone misses the
// other link (`targets` is what the culling left) and no obstacle reaches into the first.
// Then every ray's nearest surface is where it leaves that link (nothing else lies on its
// way), and the detector lies behind that exit face (inside the convex box), so
// cos(gamma) < 0 for every ray: the full bundle gives 0 with every ray hit and none counted.
bool Optics::buried(const OpticsScene& scene, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& detector, std::uint8_t targets,
                    const std::array<models::LinkBox, 2>& links) const {
  using namespace detail;
  constexpr double kMargin_m = kCullMargin_m;  // cos(gamma) <= -1e-6 / r: far beyond rounding
  const std::uint8_t bits[2] = {models::kRayUpperArm, models::kRayForearm};
  for (std::size_t l = 0; l < 2; ++l) {
    if (!(targets & bits[l]) || (targets & bits[1 - l])) continue;
    const models::LinkBox& box = links[l];
    if (!deep_inside(box, origin, kMargin_m) || !deep_inside(box, detector, kMargin_m)) continue;
    if (std::hypot(std::hypot(box.length_m, box.width_m), models::kLinkThickness_m) >= kMaxRange_m)
      continue;  // a ray might not reach the exit
    bool clear = true;
    for (const Aabb& b : scene.impl_->bounds) clear = clear && !overlaps(box, b);
    if (clear) return true;
  }
  return false;
}

double Optics::reflected(const models::World& world, const OpticsScene& scene,
                         OpticsWorkspace& workspace, const OrientedPoint& led,
                         const OrientedPoint& det, std::uint8_t targets, int& hit,
                         int& counted) const {
  using namespace detail;
  OpticsWorkspace::Impl& ws = *workspace.impl_;
  const Eigen::Vector3d a = led.normal.normalized();
  const Eigen::Vector3d e1 = any_perpendicular(a), e2 = a.cross(e1);
  const Eigen::Vector3d origin = led.position + kSurfaceEps_m * a;
  std::vector<PlacedBox>& placed = ws.placed;
  placed.clear();
  if (cone_culling_) {
    targets = reachable_targets(world, scene, origin, a, targets, ws.boxes, ws.links);
    if (targets == 0) return 0.0;  // no ray can meet anything
    if (buried(scene, origin, det.position, targets, ws.links)) {
      hit += static_cast<int>(dirs_.size());
      return 0.0;
    }
    for (const Aabb& b : ws.boxes) placed.push_back(place(b, origin));
  }

  const Eigen::Vector3d dn = det.normal.normalized();
  const double cos_det = cos_det_;
  // Specular surfaces answer only when their normal is near the bisector of the reversed axes.
  Eigen::Vector3d bis = -(a + dn);
  bis = bis.norm() > 1e-12 ? bis.normalized() : Eigen::Vector3d(-a);
  const double cos_spec = cos_spec_;
  // The rays that may meet something (with the culling: those meeting a reachable target's
  // bounding box; the others meet nothing), cast as one batch. The workspace's arrays keep
  // one slot per bundle ray (never shrunk) and are filled by counters.
  auto& [ray_dirs, ray_index, hits, dx, dy, dz, may_meet, filter_boxes, light, shadow_of,
         shadow_from, shadow_dir, shadow_len, blocked] = ws.per_ray;
  const std::size_t n = dirs_.size(), n4 = (n + 3) / 4 * 4;  // the filter takes groups of 4
  if (dx.size() < n4) {
    for (auto* v : {&dx, &dy, &dz}) v->resize(n4);
    may_meet.resize(n4);
    ray_dirs.resize(n4);
    ray_index.resize(n4);
    hits.resize(n4);
    light.resize(n4);
    shadow_of.resize(n4);
    shadow_from.resize(n4);
    shadow_dir.resize(n4);
    shadow_len.resize(n4);
    blocked.resize(n4);
  }
  // dirs_[i].x() e1 + dirs_[i].y() e2 + dirs_[i].z() a (the padding lanes: unused)
  detail::rotate_bundle(bundle_x_.data(), bundle_y_.data(), bundle_z_.data(), n4, e1.data(),
                        e2.data(), a.data(), dx.data(), dy.data(), dz.data());
  if (cone_culling_) {
    filter_boxes.clear();
    for (const PlacedBox& pb : placed) {
      detail::FilterBox f{};
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) f.axes[3 * r + c] = pb.box->axes(r, c);
        f.half[r] = pb.box->half[r];
        f.origin_local[r] = pb.origin_local[r];
      }
      filter_boxes.push_back(f);
    }
    detail::rays_meeting_boxes(filter_boxes.data(), filter_boxes.size(), dx.data(), dy.data(),
                               dz.data(), n4, kMaxRange_m, may_meet.data());
  } else {
    std::fill_n(may_meet.begin(), n, std::uint8_t{1});
  }
  std::size_t n_cast = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!may_meet[i]) continue;
    ray_dirs[n_cast] = Eigen::Vector3d(dx[i], dy[i], dz[i]);
    ray_index[n_cast++] = i;
  }
  world.cast_rays(origin, std::span(ray_dirs.data(), n_cast), kMaxRange_m,
                  std::span(hits.data(), n_cast), targets, ws.rays);

  // Light of each hit towards the detector and the shadow ray it still needs (cast as
  // line_of_sight casts it), all shadow rays as one batch; then the sum in bundle order.
  std::size_t n_light = 0, n_shadow = 0;
  // The largest dn . w of the shadow rays (a segment from `from` towards the detector,
  // started and ended 10 um inside, has both ends at least 10 um (-dn . w) in front of the
  // detector's plane: the start (len - 10 um)(-dn . w), the end 10 um (-dn . w)).
  double shadow_dn_w = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n_cast; ++k) {
    if (!hits[k]) continue;
    ++hit;
    const models::RayHit& h = *hits[k];
    if (h.albedo <= 0.0) continue;
    if (h.specular && h.normal.dot(bis) < cos_spec) continue;
    const Eigen::Vector3d to_det = det.position - h.point_m;
    const double r = to_det.norm();
    if (r <= 0.0) continue;
    const Eigen::Vector3d u = to_det / r;
    const double cos_gamma = h.normal.dot(u);
    const double cos_beta = -dn.dot(u);
    if (cos_gamma <= 0.0 || cos_beta < cos_det) continue;
    light[n_light] =
        h.albedo * weights_[ray_index[k]] * cos_gamma * cos_beta / (units::kPi * r * r);
    const Eigen::Vector3d from = h.point_m + kSurfaceEps_m * h.normal;
    const Eigen::Vector3d v = det.position - from;
    const double len = v.norm();
    if (len <= 2.0 * kSurfaceEps_m) {  // nothing can lie between
      shadow_of[n_light++] = -1;
      continue;
    }
    const Eigen::Vector3d w = v / len;
    shadow_of[n_light++] = static_cast<int>(n_shadow);
    shadow_from[n_shadow] = from + kSurfaceEps_m * w;
    shadow_dir[n_shadow] = w;
    shadow_len[n_shadow++] = len - 2.0 * kSurfaceEps_m;
    shadow_dn_w = std::max(shadow_dn_w, dn.dot(w));
  }
  // A link lying behind the detector's plane cannot meet a segment in front of it: with a
  // gap far beyond rounding (each segment ends 10 um short of the detector, arriving within
  // its cone, so its ends lie at least 10 um cos(beta) in front; the link's box reaches at
  // most 1e-9 m past the plane), the ray-box arithmetic reports no hit on it for any shadow
  // ray, and leaving it out of the shadow casts changes no answer.
  std::uint8_t shadow_targets = models::kRayAll;
  if (cone_culling_ && n_shadow > 0 && -kSurfaceEps_m * shadow_dn_w > 1e-7) {
    const std::uint8_t bits[2] = {models::kRayUpperArm, models::kRayForearm};
    const models::ArmLink ids[2] = {models::ArmLink::kUpperArm, models::ArmLink::kForearm};
    for (std::size_t l = 0; l < 2; ++l)
      if (link_front_m(world.arm_link(ids[l]), det.position, dn) <= 1e-9)
        shadow_targets = static_cast<std::uint8_t>(shadow_targets & ~bits[l]);
  }
  world.rays_blocked(std::span(shadow_from.data(), n_shadow),
                     std::span(shadow_dir.data(), n_shadow), std::span(shadow_len.data(), n_shadow),
                     std::span(blocked.data(), n_shadow), shadow_targets, ws.rays);
  double sum = 0.0;
  for (std::size_t k = 0; k < n_light; ++k) {
    if (shadow_of[k] >= 0 && blocked[static_cast<std::size_t>(shadow_of[k])]) continue;
    ++counted;
    sum += light[k];
  }
  return sum;
}

double Optics::direct_coupling(const models::World& world, const OrientedPoint& led,
                               const OrientedPoint& det) const {
  const Eigen::Vector3d v = det.position - led.position;
  const double r = v.norm();
  if (r <= 0.0) return 0.0;
  const Eigen::Vector3d u = v / r;
  const double cos_a = std::clamp(led.normal.normalized().dot(u), -1.0, 1.0);
  const double cos_b = -det.normal.normalized().dot(u);
  if (cos_a < cos_half_ || cos_b < cos_det_) return 0.0;
  if (!line_of_sight(world, led.position + kSurfaceEps_m * led.normal.normalized(),
                     det.position + kSurfaceEps_m * det.normal.normalized()))
    return 0.0;
  return intensity_per_sr(std::acos(cos_a)) * cos_b / (r * r);
}

Coupling Optics::coupling(const models::World& world, const OpticsScene& scene,
                          OpticsWorkspace& workspace, const OrientedPoint& led,
                          const OrientedPoint& detector, std::uint8_t targets, bool direct) const {
  assert(scene.matches(world));
  Coupling c;
  c.reflected_per_m2 =
      reflected(world, scene, workspace, led, detector, targets, c.rays_hit, c.rays_counted);
  if (direct) c.direct_per_m2 = direct_coupling(world, led, detector);
  return c;
}

Coupling Optics::coupling(const models::World& world, const OrientedPoint& led,
                          const OrientedPoint& detector, std::uint8_t targets, bool direct) const {
  const OpticsScene scene(world);
  OpticsWorkspace workspace;
  return coupling(world, scene, workspace, led, detector, targets, direct);
}

ReceiverInput receiver_input(const OpticsParams& optics, double pulse_photocurrent_a) {
  ReceiverInput in;
  in.pulse_photocurrent_a = pulse_photocurrent_a;
  in.ambient_a = optics.ambient_dc_a;
  in.ambient_ripple_a = optics.ambient_ripple_a;
  in.ambient_ripple_hz = optics.ambient_ripple_hz;
  return in;
}

std::vector<Coupling> pair_couplings(const Optics& optics, const SkinLayout& layout,
                                     models::World& world, const models::JointAngles& q) {
  world.set_arm_pose(q);
  const OpticsScene scene(world);
  OpticsWorkspace workspace;
  std::vector<Coupling> out;
  out.reserve(static_cast<std::size_t>(layout.size()));
  for (const PairPose& p : layout.poses(world.kinematics(), q))
    out.push_back(
        optics.coupling(world, scene, workspace, p.led, p.detector, models::kRayAll, false));
  return out;
}

std::vector<double> pulse_photocurrents(const Optics& optics, const SkinLayout& layout,
                                        models::World& world, const models::JointAngles& q,
                                        double responsivity_a) {
  std::vector<double> out;
  for (const Coupling& c : pair_couplings(optics, layout, world, q))
    out.push_back(responsivity_a * c.total());
  return out;
}

std::vector<Coupling> foreign_couplings(const Optics& optics, const SkinLayout& layout,
                                        models::World& world, const models::JointAngles& q,
                                        int det_index, const std::vector<int>& lit_pair) {
  if (det_index < 0 || det_index >= layout.size())
    throw InputError("no detector index " + std::to_string(det_index));
  if (static_cast<int>(lit_pair.size()) != layout.modules())
    throw InputError("foreign_couplings: lit_pair needs one entry per module");
  world.set_arm_pose(q);
  const models::ArmKinematics& kin = world.kinematics();
  const PairPose det = layout.pose(kin, q, det_index);
  const int det_module = layout.sites()[static_cast<std::size_t>(det_index)].module;
  const OpticsScene scene(world);
  OpticsWorkspace workspace;
  std::vector<Coupling> out(static_cast<std::size_t>(layout.modules()));
  for (int m = 0; m < layout.modules(); ++m) {
    const int p = lit_pair[static_cast<std::size_t>(m)];
    if (m == det_module || p < 0) continue;
    const PairPose led = layout.pose(kin, q, layout.site(m, p).index);
    out[static_cast<std::size_t>(m)] =
        optics.coupling(world, scene, workspace, led.led, det.detector);
  }
  return out;
}

}  // namespace skinsim::hardware_models
