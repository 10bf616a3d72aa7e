// Optics of the sensor pairs (SYSTEM.md section 4, paper 2.1-2.2, Fig. 5, Appendix).
//
// Model. An LED emits into a cone of half-angle beam_half_angle_deg with a Gaussian
// intensity profile exp(-theta^2 / 2 sigma^2) (sigma = beam_profile_sigma_deg), normalised
// to unit total power. The cone is sampled by rays_per_beam rays whose density follows the
// profile (the profile spiral: a spherical-cap Fibonacci spiral with ray i at the
// cos(theta) where the profile's cumulative power is (i + 1/2)/N, azimuth 2 pi (i phi + r),
// phi the golden-ratio fraction and r one number drawn from skinsim::Rng(seed, "optics"));
// every ray carries the fraction w_i = 1/N of the LED's power. (A caller may give its own
// bundle instead, RayBundle: the tests compare other quadratures with this one.) A ray that
// meets a matte surface of albedo rho sends to a detector at distance r from the hit
//     rho w_i cos(gamma) cos(beta) / (pi r^2)
// (Lambertian radiance; gamma = emission angle at the surface towards the detector, which
// for a pair equals the incidence angle alpha up to the 6 mm LED-detector gap; beta = angle
// at the detector), counted only if beta is inside the detector's acceptance cone
// (detector_half_angle_deg) and a shadow ray from the hit to the detector is free.
// "Coupling" is the sum: the fraction of the LED's power reaching a unit detector area,
// in 1/m^2. Photocurrent during the pulse = responsivity (A m^2) x coupling.
// A specular surface (RayHit::specular) returns light only where its normal is within
// specular_tolerance_deg of the bisector of the reversed LED and detector axes (for a
// pair: the mirror faces the pair); there it counts like a matte surface of its albedo.
// Direct light from an LED to another module's phototransistor (facing modules): the LED's
// intensity I(theta_a) (W/sr per W) times cos(beta_b) / r^2, if theta_a and beta_b are in
// their cones and the line of sight is free of arm links and obstacles.
// Ambient light passes to the receiver input as DC plus a ripple (ambient_ripple_hz).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"

namespace skinsim::hardware_models {

// Seed of the optics ray bundle when a caller has none (the scenario's run seed otherwise).
inline constexpr std::uint64_t kDefaultOpticsSeed = 1989;
// A bundle's rays start this far ahead of the LED along its axis (and shadow rays this far
// off the surface they leave), so they do not meet the surface they leave.
inline constexpr double kRayStartOffset_m = 1e-5;
// The bundle's frame about an LED axis a (unit): its ray (x, y, z) points along
// x e1 + y e2 + z a, e1 = bundle_e1(a), e2 = a x e1.
Eigen::Vector3d bundle_e1(const Eigen::Vector3d& a);

// Light from one LED towards one detector, split by path.
struct Coupling {
  double reflected_per_m2 = 0.0;  // via surfaces (ray bundle)
  double direct_per_m2 = 0.0;     // line of sight LED -> detector
  int rays_hit = 0;               // rays of the bundle that met a surface
  int rays_counted = 0;           // rays that reached the detector
  double total() const { return reflected_per_m2 + direct_per_m2; }
};

// A ray bundle in the LED's frame (axis +z): unit directions inside the beam's cone and the
// fraction of the LED's power each carries (sum 1).
struct RayBundle {
  std::vector<Eigen::Vector3d> dirs;
  std::vector<double> weights;
};

// The product's bundle (the model above): optics.rays_per_beam rays of the profile spiral
// for the layout's beam half-angle and the profile's sigma, turned by one number drawn from
// Rng(seed, "optics").
RayBundle profile_spiral_bundle(const OpticsParams& optics, const SkinLayoutParams& layout,
                                std::uint64_t seed = kDefaultOpticsSeed);

namespace detail {
// A padded bounding box, oriented: points x with |axes.row(k) (x - centre)| <= half(k)
// (the culling's internal data).
struct OpticsAabb {
  Eigen::Vector3d centre, half;
  Eigen::Matrix3d axes;
};
}  // namespace detail

// What the optics' culling knows of one world, fixed by its obstacles and the arm's link
// sizes (not by the arm's pose): each obstacle part's prism and padded bounds, each link's
// prism in its own frame. Immutable once built; built once per world and shared (also
// between threads) by every evaluation in a world with the same obstacles and arm.
class OpticsScene {
 public:
  explicit OpticsScene(const models::World& world);
  ~OpticsScene();
  OpticsScene(OpticsScene&&) noexcept;
  OpticsScene& operator=(OpticsScene&&) noexcept;
  // True when `world` has exactly the obstacle parts, depths and link sizes it was built
  // from (an evaluation's precondition).
  bool matches(const models::World& world) const;

 private:
  friend class Optics;
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

// The scratch of coupling evaluations: per-ray buffers that keep their capacity between
// calls (no allocation per call). Mutable data owned by the caller, one per thread of
// evaluation; an evaluation's result never depends on what the workspace held before.
class OpticsWorkspace {
 public:
  OpticsWorkspace();
  ~OpticsWorkspace();
  OpticsWorkspace(OpticsWorkspace&&) noexcept;
  OpticsWorkspace& operator=(OpticsWorkspace&&) noexcept;

 private:
  friend class Optics;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The optics model: parameters and the ray bundle, immutable after construction (shared
// read-only); the world's culling data and the scratch are passed in (OpticsScene,
// OpticsWorkspace).
class Optics {
 public:
  // Asserts what it needs of the parameters (the schema checked them) and builds the
  // product's ray bundle, profile_spiral_bundle(optics, layout, seed).
  Optics(const OpticsParams& optics, const SkinLayoutParams& layout,
         std::uint64_t seed = kDefaultOpticsSeed);
  // The same optics with a bundle of the caller's (optics.rays_per_beam is not used): the
  // tests' reference quadratures. Its directions must lie in the cone, its weights sum to 1.
  Optics(const OpticsParams& optics, const SkinLayoutParams& layout, RayBundle bundle);

  // Light from `led` reaching `detector` via the surfaces the rays of `targets` see
  // (obstacles and, with kRayArm bits, the links at world.arm_pose()), plus the direct
  // line of sight when `direct` is true. Shadow and line-of-sight rays see everything.
  // `scene` must match `world` (OpticsScene::matches); `workspace` is scratch.
  Coupling coupling(const models::World& world, const OpticsScene& scene,
                    OpticsWorkspace& workspace, const OrientedPoint& led,
                    const OrientedPoint& detector, std::uint8_t targets = models::kRayAll,
                    bool direct = true) const;
  // The same for one evaluation: builds the world's scene and a workspace for this call.
  Coupling coupling(const models::World& world, const OrientedPoint& led,
                    const OrientedPoint& detector, std::uint8_t targets = models::kRayAll,
                    bool direct = true) const;
  // Direct LED -> detector coupling only (1/m^2).
  double direct_coupling(const models::World& world, const OrientedPoint& led,
                         const OrientedPoint& detector) const;

  // Normalised radiant intensity (1/sr) at `off_axis_rad` (0 outside the cone).
  double intensity_per_sr(double off_axis_rad) const;
  // The ray bundle in the LED's frame (axis +z) and its power fractions.
  const std::vector<Eigen::Vector3d>& bundle_dirs() const { return dirs_; }
  const std::vector<double>& bundle_weights() const { return weights_; }
  const OpticsParams& params() const { return p_; }
  // Cone culling (default on, exact): before casting the bundle, each obstacle part and
  // each link is tested against the bundle's cone (apex, half-angle, 2 m range) with a few
  // separating planes; what the cone certainly misses is left out of the ray casts, and
  // with nothing left no ray is cast. With it, too, a bundle whose origin and detector lie
  // deep inside one link (the overlapping links at the elbow) is known to count no ray
  // (buried) and casts none. Off only to test that both change nothing.
  void set_cone_culling(bool on) { cone_culling_ = on; }
  bool cone_culling() const { return cone_culling_; }
  double beam_half_angle_rad() const { return half_angle_; }
  double detector_half_angle_rad() const { return det_half_angle_; }

 private:
  double reflected(const models::World& world, const OpticsScene& scene, OpticsWorkspace& workspace,
                   const OrientedPoint& led, const OrientedPoint& det, std::uint8_t targets,
                   int& hit, int& counted) const;
  // The targets the bundle's cone may reach, their padded bounding boxes, and the boxes of
  // the links among `targets` at the world's arm pose.
  std::uint8_t reachable_targets(const models::World& world, const OpticsScene& scene,
                                 const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                                 std::uint8_t targets, std::vector<detail::OpticsAabb>& boxes,
                                 std::array<models::LinkBox, 2>& links) const;
  // True when the rays' origin and the detector lie deep inside one link the rays see, no
  // obstacle reaches into it and the cone misses the other link: no ray can then count
  // (optics.cpp says why).
  bool buried(const OpticsScene& scene, const Eigen::Vector3d& origin,
              const Eigen::Vector3d& detector, std::uint8_t targets,
              const std::array<models::LinkBox, 2>& links) const;

  OpticsParams p_;
  double half_angle_, det_half_angle_, sigma_, norm_;
  // Cosines and sine of the fixed angles, computed once (the same expressions as before).
  double cos_half_, sin_half_, cos_det_, cos_spec_;
  std::vector<Eigen::Vector3d> dirs_;
  std::vector<double> weights_;
  // dirs_ by component, zero-padded to a multiple of 4 (for the four-lane rotation).
  std::vector<double> bundle_x_, bundle_y_, bundle_z_;
  bool cone_culling_ = true;
};

// The receiver input for a pulse photocurrent: the ambient DC and ripple of `optics`.
ReceiverInput receiver_input(const OpticsParams& optics, double pulse_photocurrent_a);

// Own-pair couplings (LED -> its own detector) of all pairs at pose q; sets the world's arm
// pose to q. Index order of the layout.
std::vector<Coupling> pair_couplings(const Optics& optics, const SkinLayout& layout,
                                     models::World& world, const models::JointAngles& q);

// Pulse photocurrents (A) of all pairs: responsivity x own coupling.
std::vector<double> pulse_photocurrents(const Optics& optics, const SkinLayout& layout,
                                        models::World& world, const models::JointAngles& q,
                                        double responsivity_a);

// Light from another module's lit LED into a detector (what makes facing modules
// interfere): for detector `det_index` and the lit pair of every other module
// (lit_pair[m], -1 = none), the coupling. Sets the world's arm pose to q. Entry m of the
// result is module m's contribution (0 for the detector's own module).
std::vector<Coupling> foreign_couplings(const Optics& optics, const SkinLayout& layout,
                                        models::World& world, const models::JointAngles& q,
                                        int det_index, const std::vector<int>& lit_pair);

}  // namespace skinsim::hardware_models
