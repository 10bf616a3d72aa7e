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
constexpr double kSurfaceEps_m = 1e-5;
constexpr double kMaxRange_m = 2.0;  // farther surfaces send nothing measurable

// A unit vector perpendicular to unit `a`.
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

Optics::Optics(const OpticsParams& optics, const SkinLayoutParams& layout, std::uint64_t seed)
    : p_(optics),
      half_angle_(units::deg_to_rad(layout.beam_half_angle_deg)),
      det_half_angle_(units::deg_to_rad(optics.detector_half_angle_deg)),
      sigma_(units::deg_to_rad(optics.beam_profile_sigma_deg)),
      cos_half_(std::cos(half_angle_)),
      sin_half_(std::sin(half_angle_)),
      cos_det_(std::cos(det_half_angle_)),
      cos_spec_(std::cos(units::deg_to_rad(optics.specular_tolerance_deg))) {
  // What the schema guarantees (keys_hardware.cpp) and the bundle and cone maths need.
  SKINSIM_INVARIANT(p_.rays_per_beam >= 1 && p_.rays_per_beam <= kMaxRaysPerBeam,
                    "optics.rays_per_beam in [1, kMaxRaysPerBeam]");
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

  // The bundle: equal solid-angle spiral over the cap, one seeded rotation.
  Rng rng(seed, "optics");
  const double r0 = rng.uniform();
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  switch (p_.bundle) {
    case Bundle::kRings:
      build_rings(r0, golden);
      break;
    case Bundle::kProfileSpiral:
      build_profile_spiral(r0, golden);
      break;
    case Bundle::kSpiral:
      build_spiral(r0, golden);
      break;
  }
  // The bundle's components in structure-of-arrays form, zero-padded to whole groups of 4.
  const std::size_t n4 = (dirs_.size() + 3) / 4 * 4;
  for (auto* v : {&bundle_x_, &bundle_y_, &bundle_z_}) v->assign(n4, 0.0);
  for (std::size_t i = 0; i < dirs_.size(); ++i) {
    bundle_x_[i] = dirs_[i].x();
    bundle_y_[i] = dirs_[i].y();
    bundle_z_[i] = dirs_[i].z();
  }
}

// The equal solid-angle spiral over the cap (optics.bundle = spiral).
void Optics::build_spiral(double r0, double golden) {
  const int N = p_.rays_per_beam;
  const double one_minus_cos = 1.0 - std::cos(half_angle_);
  double wsum = 0.0;
  for (int i = 0; i < N; ++i) {
    const double ct = 1.0 - (i + 0.5) / N * one_minus_cos;
    const double st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
    double frac = i * golden + r0;
    frac -= std::floor(frac);
    const double ph = 2.0 * units::kPi * frac;
    dirs_.emplace_back(st * std::cos(ph), st * std::sin(ph), ct);
    const double t = std::acos(ct);
    weights_.push_back(std::exp(-t * t / (2.0 * sigma_ * sigma_)));
    wsum += weights_.back();
  }
  for (auto& w : weights_) w /= wsum;
}

// Gauss quadrature for the profile-weighted measure on the cap in u = cos(theta): n nodes
// u_j and weights W_j (sum 1) with sum W_j g(u_j) = int g(u) p(u) du / int p(u) du exactly
// for polynomials g of degree < 2n. Recurrence coefficients by the discretised Stieltjes
// procedure (composite Simpson, 4000 intervals, in t = (u - u0) / (1 - u0)), nodes and
// weights from the Jacobi matrix (Golub-Welsch).
namespace {
std::vector<std::pair<double, double>> profile_gauss_nodes(int n, double half_angle_rad,
                                                           double sigma_rad) {
  const int m = 4000;
  const double u0 = std::cos(half_angle_rad);
  std::vector<double> t(m + 1), w(m + 1);
  for (int k = 0; k <= m; ++k) {
    t[static_cast<std::size_t>(k)] = static_cast<double>(k) / m;
    const double u = u0 + t[static_cast<std::size_t>(k)] * (1.0 - u0);
    const double th = std::acos(std::min(1.0, u));
    w[static_cast<std::size_t>(k)] = (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0)) *
                                     std::exp(-th * th / (2.0 * sigma_rad * sigma_rad));
  }
  std::vector<double> alpha(static_cast<std::size_t>(n)), beta(static_cast<std::size_t>(n));
  std::vector<double> prev(m + 1, 0.0), cur(m + 1, 1.0), next(m + 1);
  double norm_prev = 1.0;
  for (int j = 0; j < n; ++j) {
    double nrm = 0.0, xm = 0.0;
    for (int k = 0; k <= m; ++k) {
      const double c2 = w[static_cast<std::size_t>(k)] * cur[static_cast<std::size_t>(k)] *
                        cur[static_cast<std::size_t>(k)];
      nrm += c2;
      xm += c2 * t[static_cast<std::size_t>(k)];
    }
    alpha[static_cast<std::size_t>(j)] = xm / nrm;
    beta[static_cast<std::size_t>(j)] = j == 0 ? nrm : nrm / norm_prev;
    for (int k = 0; k <= m; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      next[kk] = (t[kk] - alpha[static_cast<std::size_t>(j)]) * cur[kk] -
                 (j == 0 ? 0.0 : beta[static_cast<std::size_t>(j)]) * prev[kk];
    }
    prev.swap(cur);
    cur.swap(next);
    norm_prev = nrm;
  }
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    jac(j, j) = alpha[static_cast<std::size_t>(j)];
    if (j + 1 < n) jac(j, j + 1) = jac(j + 1, j) = std::sqrt(beta[static_cast<std::size_t>(j + 1)]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jac);
  std::vector<std::pair<double, double>> out;
  for (int j = 0; j < n; ++j) {
    const double v0 = eig.eigenvectors()(0, j);
    out.emplace_back(u0 + eig.eigenvalues()(j) * (1.0 - u0), v0 * v0);
  }
  return out;
}
}  // namespace

// The rings bundle: bundle_rings rings at the Gauss nodes of profile_gauss_nodes, ring j
// with n_j rays at evenly spaced azimuths (n_j proportional to sin(theta_j), at least 3,
// sum rays_per_beam; largest remainders), each ring turned by its own golden-ratio offset
// from the seeded r0; ray weight W_j / n_j.
void Optics::build_rings(double r0, double golden) {
  const int rings = p_.bundle_rings, total = p_.rays_per_beam;
  SKINSIM_INVARIANT(rings >= 1 && total >= 3 * rings,
                    "optics: the rings bundle has bundle_rings >= 1 and rays_per_beam >= 3 x "
                    "bundle_rings");
  const auto nodes = profile_gauss_nodes(rings, half_angle_, sigma_);
  std::vector<double> sines;
  double sum_s = 0.0;
  for (const auto& [u, w] : nodes) {
    sines.push_back(std::sqrt(std::max(0.0, 1.0 - u * u)));
    sum_s += sines.back();
  }
  // Rays per ring: 3 each, the rest shared in proportion to sin(theta_j).
  const int spare = total - 3 * rings;
  std::vector<int> count(static_cast<std::size_t>(rings), 3);
  std::vector<std::pair<double, int>> remainders;
  int given = 0;
  for (int j = 0; j < rings; ++j) {
    const double share = spare * sines[static_cast<std::size_t>(j)] / sum_s;
    const int whole = static_cast<int>(std::floor(share));
    count[static_cast<std::size_t>(j)] += whole;
    given += whole;
    remainders.emplace_back(-(share - whole), j);
  }
  std::sort(remainders.begin(), remainders.end());
  for (int k = 0; k < spare - given; ++k)
    ++count[static_cast<std::size_t>(remainders[static_cast<std::size_t>(k)].second)];
  for (int j = 0; j < rings; ++j) {
    const auto [u, w] = nodes[static_cast<std::size_t>(j)];
    const double st = sines[static_cast<std::size_t>(j)];
    const int n = count[static_cast<std::size_t>(j)];
    double offset = r0 + j * golden;
    offset -= std::floor(offset);
    for (int k = 0; k < n; ++k) {
      const double ph = 2.0 * units::kPi * (k + offset) / n;
      dirs_.emplace_back(st * std::cos(ph), st * std::sin(ph), u);
      weights_.push_back(w / n);
    }
  }
  double wsum = 0.0;
  for (double w : weights_) wsum += w;
  for (auto& w : weights_) w /= wsum;
}

// The profile spiral: the golden spiral with ray i at the cos(theta) where the profile's
// cumulative power (from the axis) is (i + 1/2) / N (table of 4000 trapezoids in u,
// inverted linearly), all weights 1/N: the rays' density follows the profile.
void Optics::build_profile_spiral(double r0, double golden) {
  const int m = 4000, N = p_.rays_per_beam;
  const double u0 = std::cos(half_angle_);
  std::vector<double> u(m + 1), cdf(m + 1, 0.0);
  auto p = [&](double x) {
    const double th = std::acos(std::min(1.0, x));
    return std::exp(-th * th / (2.0 * sigma_ * sigma_));
  };
  for (int k = 0; k <= m; ++k) u[static_cast<std::size_t>(k)] = 1.0 - (1.0 - u0) * k / m;
  for (int k = 1; k <= m; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    cdf[kk] = cdf[kk - 1] + 0.5 * (p(u[kk - 1]) + p(u[kk])) * (u[kk - 1] - u[kk]);
  }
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
    dirs_.emplace_back(st * std::cos(ph), st * std::sin(ph), ct);
    weights_.push_back(1.0 / N);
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
