// The world's contact geometry on ODE (SYSTEM.md sections 2 and 4, issue 3): obstacles as
// prisms through the arm's plane z = 0, the two arm links as boxes, and three queries built
// on ODE's dCollide: collision, clearance (smallest arm-obstacle distance) and ray casts.
// See docs/world.md for the geometry, the clearance method and measured speeds.
//
// Threads: a World object owns its ODE geoms and reuses scratch geoms inside its const
// queries, so ONE World is used by ONE thread at a time. For several threads, give each
// its own copy (the copy constructor rebuilds the geoms; tens of microseconds). Every
// entry point initialises ODE for the calling thread itself (ensure_ode_thread()).
//
// Results never depend on ODE's internal order: obstacles are tested in index order
// without ODE spaces, and contacts are reduced by (distance or depth, then obstacle index,
// then convex part, then link).
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/arm_params.h"
#include "skinsim/models/world_params.h"
#include "skinsim/models/world_polygon.h"

namespace skinsim::models {

// Initialises ODE once per process (dInitODE2) and its per-thread data once per calling
// thread (dAllocateODEDataForThread, released at thread exit). Cheap after the first call.
void ensure_ode_thread();

// Link thickness along z (m) of the ODE link boxes. The links and all obstacles are
// centred on z = 0, so any arm-obstacle overlap in 3D is an overlap in the plane; the
// thickness only matters for rays leaving the plane (a PUMA link is about 0.12 m thick).
inline constexpr double kLinkThickness_m = 0.12;

enum class ArmLink : int { kUpperArm = 0, kForearm = 1 };

// What a ray may hit: a bit set (obstacles, upper arm, forearm).
enum RayTargets : std::uint8_t {
  kRayObstacles = 1,
  kRayUpperArm = 2,
  kRayForearm = 4,
  kRayArm = kRayUpperArm | kRayForearm,
  kRayAll = kRayObstacles | kRayArm,
};

// The smallest arm-obstacle distance and where it is.
struct Clearance {
  // Distance (m) between the arm links and the nearest obstacle, within 0.5 mm; <= 0 when
  // they touch: then minus the deepest ODE contact depth (an approximate penetration).
  // +infinity when the world has no obstacles.
  double clearance_m = 0.0;
  int obstacle_index = -1;  // the nearest (or most deeply penetrated) obstacle, -1 if none
  int part_index = -1;      // its convex part (0 for boxes and cylinders)
  ArmLink link = ArmLink::kUpperArm;
};

// The first surface a ray meets.
struct RayHit {
  double distance_m = 0.0;      // along the (unit) direction from the origin
  Eigen::Vector3d point_m;      // origin + distance * direction
  Eigen::Vector3d normal;       // unit outward normal of the surface at the point
  int obstacle_index = -1;      // obstacle hit, or -1 when an arm link was hit
  std::optional<ArmLink> link;  // the arm link hit, if any
  double albedo = 0.0;          // Lambertian reflectance of the surface
  bool specular = false;        // mirror-like surface
};

// One convex piece of an obstacle in the plane, for plots and tests.
struct WorldPart {
  int obstacle_index = -1;
  int part_index = 0;
  bool is_circle = false;  // cylinder: centre + radius; otherwise `outline`
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  Polygon2d outline;  // counter-clockwise convex outline (boxes, polygon parts)
};

// A polygon obstacle's outline in the world frame (points_m rotated by angle_deg, moved to
// (x_m, y_m)): what World splits into convex parts, and what the scenario loader checks
// with polygon_problem(), so the two cannot disagree.
Polygon2d polygon_outline(const ObstacleParams& o);

// Scratch of World::cast_rays and World::rays_blocked: the rays' lanes and box lists, kept
// by the caller (one per thread) so a batch allocates nothing; no answer depends on what it
// held before.
class RayWorkspace {
 public:
  RayWorkspace();
  ~RayWorkspace();
  RayWorkspace(RayWorkspace&&) noexcept;
  RayWorkspace& operator=(RayWorkspace&&) noexcept;

 private:
  friend class World;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class World {
 public:
  // Builds the ODE geoms. Throws skinsim::InputError for non-positive sizes or a polygon
  // that is not a simple outline.
  World(const WorldParams& world, const ArmGeometryParams& arm);
  World(const World& other);
  World& operator=(const World& other);
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  ~World();

  // True when any arm link touches any obstacle (ODE dCollide on the link boxes).
  bool in_collision(const JointAngles& q) const;
  // Smallest arm-obstacle distance (m): see Clearance::clearance_m.
  double clearance_m(const JointAngles& q) const { return clearance(q).clearance_m; }
  // Clearance with the nearest obstacle, convex part and link.
  Clearance clearance(const JointAngles& q) const;

  // First hit of the ray origin + s dir, 0 <= s <= max_length_m (dir need not be unit; it
  // must be non-zero). Arm links are seen at the pose given to set_arm_pose(). A ray that
  // starts inside an obstacle reports where it leaves it (for a polygon: where it leaves the
  // convex part it starts in). No heap allocation.
  std::optional<RayHit> cast_ray(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                 double max_length_m, std::uint8_t targets = kRayObstacles) const;
  // The same for a bundle of directions from one origin; hits[i] answers dirs[i]
  // (hits.size() must equal dirs.size()).
  // When everything among `targets` is a box (box obstacles, the links) the rays are cast
  // four at a time with the same arithmetic, so the answers are cast_ray's, bit for bit.
  // `workspace` is the batch's scratch (kept by the caller to save allocations).
  void cast_rays(const Eigen::Vector3d& origin_m, std::span<const Eigen::Vector3d> dirs,
                 double max_length_m, std::span<std::optional<RayHit>> hits, std::uint8_t targets,
                 RayWorkspace& workspace) const;
  void cast_rays(const Eigen::Vector3d& origin_m, std::span<const Eigen::Vector3d> dirs,
                 double max_length_m, std::span<std::optional<RayHit>> hits,
                 std::uint8_t targets = kRayObstacles) const;
  // blocked[i] = 1 when cast_ray(origins[i], dirs[i], lengths_m[i], targets) meets
  // anything (all spans of one size); batched like cast_rays.
  void rays_blocked(std::span<const Eigen::Vector3d> origins, std::span<const Eigen::Vector3d> dirs,
                    std::span<const double> lengths_m, std::span<std::uint8_t> blocked,
                    std::uint8_t targets, RayWorkspace& workspace) const;
  void rays_blocked(std::span<const Eigen::Vector3d> origins, std::span<const Eigen::Vector3d> dirs,
                    std::span<const double> lengths_m, std::span<std::uint8_t> blocked,
                    std::uint8_t targets = kRayAll) const;

  // Places the link geoms that rays with kRayUpperArm / kRayForearm see (default: zero pose).
  // Collision and clearance queries take their own pose and ignore this one.
  void set_arm_pose(const JointAngles& q);
  const JointAngles& arm_pose() const;
  // The link's box at arm_pose() (ArmKinematics::upper_arm / forearm, computed once per pose).
  const LinkBox& arm_link(ArmLink link) const;

  const ArmKinematics& kinematics() const;
  const WorldParams& params() const;
  std::size_t obstacle_count() const;
  // All convex parts, ordered by obstacle then part.
  const std::vector<WorldPart>& parts() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace skinsim::models
