// The cone culling's geometry and the data behind OpticsScene and OpticsWorkspace
// (optics.h). Internal to hardware_models (optics*.cpp).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "optics_ray_filter.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/models/world.h"

namespace skinsim::hardware_models::detail {

// A convex prism through the arm's plane as its corners (for the cone tests below).
struct Prism {
  std::vector<Eigen::Vector3d> corners;
  std::vector<Eigen::Vector3d> normals;  // candidate separating directions (face normals)
  std::vector<double> normal_support;    // max over the corners of normal . corner (convex)
  std::vector<Eigen::Vector2d> outline;  // the planar outline (every corner's x, y)
  Eigen::Vector3d ball_centre = Eigen::Vector3d::Zero();  // a ball holding every corner
  double ball_radius_m = 0.0;
  bool is_box = false;  // the corners are every combination of lo and hi per axis
  double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.0, 0.0, 0.0};
};

using Aabb = OpticsAabb;

// A box with the segment origin already in its frame (the same for every ray of a bundle).
struct PlacedBox {
  const Aabb* box;
  Eigen::Vector3d origin_local;
};

// Max over the prism's corners of n . corner.
double support(const Prism& p, const Eigen::Vector3d& n);
// The prism over a planar convex outline (ccw), z in [-half_depth, half_depth].
void prism_from_outline(std::span<const Eigen::Vector2d> outline, double half_depth, Prism& p);
// Cone {o + t u : angle(u, a) <= theta, 0 <= t <= range} against prism p, each test exact
// (true only when the cone certainly misses p by more than margin); optics_culling.cpp.
bool ball_misses(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                 double sin_theta, double range, const Prism& p, double margin);
bool wedge_misses(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                  double sin_theta, const Prism& p, double margin);
bool cone_misses(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                 double sin_theta, double range, const Prism& p, double margin,
                 bool apex_plane = true);
bool behind_apex(const Eigen::Vector3d& o, const Eigen::Vector3d& a, double cos_theta,
                 double sin_theta, double range, const Prism& p, double margin);
// The prism's axis-aligned bounding box, grown by pad on every side.
Aabb bounds(const Prism& p, double pad);
// A link's box in its own frame, grown by pad.
Aabb link_bounds(const models::LinkBox& box, double pad);
// Places origin o in box b's frame (once per bundle, for the ray filter).
PlacedBox place(const Aabb& b, const Eigen::Vector3d& o);
// True when p lies inside the link's box by at least margin on every side.
bool deep_inside(const models::LinkBox& box, const Eigen::Vector3d& p, double margin);
// How far the link's box reaches in front of the plane through p with unit normal n.
double link_front_m(const models::LinkBox& box, const Eigen::Vector3d& p, const Eigen::Vector3d& n);
// True when the link box (planar rectangle) and the axis-aligned box b overlap in the plane.
bool overlaps(const models::LinkBox& box, const Aabb& b);

// The margin of every culling test: far beyond rounding of the ray casts.
inline constexpr double kCullMargin_m = 1e-6;

}  // namespace skinsim::hardware_models::detail

namespace skinsim::hardware_models {

// The culling data of one world (immutable once built).
struct OpticsScene::Impl {
  std::vector<models::WorldPart> parts;  // what it was built from (for matches())
  std::vector<double> depths_m;
  // Per obstacle part: its prism (a circle: the circumscribed square) and padded bounds.
  std::vector<detail::Prism> prisms;
  std::vector<detail::Aabb> bounds;
  // Per link (upper arm, forearm): its size and its prism in its own frame (x along the
  // axis from the start, y across, z up), which depends only on the size.
  std::array<double, 2> link_length_m{}, link_width_m{};
  std::array<detail::Prism, 2> link_prisms;
};

// Scratch of Optics::reflected: the culling's boxes and, per bundle ray, one slot of each
// array (never shrunk, filled by counters); nothing in it outlives one call's use.
struct OpticsWorkspace::Impl {
  std::vector<detail::Aabb> boxes;
  std::vector<detail::PlacedBox> placed;
  std::array<models::LinkBox, 2> links;
  struct PerRay {
    std::vector<Eigen::Vector3d> ray_dirs;
    std::vector<std::size_t> ray_index;
    std::vector<std::optional<models::RayHit>> hits;
    std::vector<double> dx, dy, dz;
    std::vector<std::uint8_t> may_meet;
    std::vector<detail::FilterBox> filter_boxes;
    std::vector<double> light;
    std::vector<int> shadow_of;  // per light: its shadow ray, or -1 (none needed)
    std::vector<Eigen::Vector3d> shadow_from, shadow_dir;
    std::vector<double> shadow_len;
    std::vector<std::uint8_t> blocked;
  } per_ray;
  models::RayWorkspace rays;  // the world's batched ray casts
};

}  // namespace skinsim::hardware_models
