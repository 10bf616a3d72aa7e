// Private parts of World: the ODE geoms and the scratch geoms its queries reuse.
#pragma once

#include <ode/ode.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "skinsim/models/world.h"

namespace skinsim::models::detail {

// Destroys an ODE geom.
struct GeomDeleter {
  void operator()(dxGeom* g) const {
    if (g != nullptr) dGeomDestroy(g);
  }
};
using GeomPtr = std::unique_ptr<dxGeom, GeomDeleter>;

// Arrays a dConvex geom points into (ODE does not copy them); must outlive the geom.
struct ConvexData {
  std::vector<dReal> planes;
  std::vector<dReal> points;
  std::vector<unsigned int> polygons;
};

// A dBox as ODE's ray-box collider reads it: rotation (3x4 row-major), position, half sides
// (0.5 x the side lengths, as dCollideRayBox computes them). Copied when the box is placed.
struct RayBox {
  dReal r[12] = {};
  dReal pos[3] = {};
  dReal half[3] = {};
};

// One convex obstacle part, with what the queries need to cull it cheaply.
// Collision geom: a dBox (box obstacles), a dConvex prism (polygon parts) or a dCapsule
// standing in for a cylinder: ODE 0.16's cylinder-box collider misses about 6 % of
// overlaps (measured, docs/world.md) while capsule-box is exact, and a capsule whose
// straight part covers the links' z range has the cylinder's planar cross-section there.
// Ray geom: the true surface, the same geom except for cylinders (a dCylinder).
struct PartGeom {
  int obstacle_index = 0;
  int part_index = 0;
  GeomPtr geom;
  GeomPtr own_ray_geom;        // cylinders only
  dGeomID ray_geom = nullptr;  // geom or own_ray_geom
  bool ray_is_box = false;     // ray_geom is a dBox: rays use ray_box below
  RayBox ray_box;
  std::unique_ptr<ConvexData> convex;
  Eigen::Vector2d lo2, hi2;        // planar bounding box
  Eigen::Vector3d lo3, hi3;        // 3D bounding box (rays)
  Eigen::Vector2d interior_point;  // a point inside the part (upper bound of distances)
  // Box parts only (is_box): the planar rectangle the dBox is, for box_box_known.
  bool is_box = false;
  Eigen::Vector2d box_centre = Eigen::Vector2d::Zero(), box_axis = Eigen::Vector2d::UnitX();
  double box_half_x_m = 0.0, box_half_y_m = 0.0;
  double depth_m = 0.0;
  double albedo = 0.0;
  bool specular = false;
};

// ODE collider for (dRay, dConvex) replacing ODE 0.16's, which places the hit as if the
// ray met every face at normal incidence and ignores the convex geom's pose (measured:
// oblique rays miss). Exact Cyrus-Beck clipping against the planes of the ConvexData
// attached to the geom with dGeomSetData. Installed once per process by ensure_ode_thread().
int collide_ray_convex(dGeomID ray, dGeomID convex, int flags, dContactGeom* contact, int skip);

// Checks a ray's arguments (InputError); returns the unit direction dir / |dir|.
Eigen::Vector3d check_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                          double max_length_m);

// The ray-box data of a placed dBox.
RayBox ray_box_of(dGeomID box);
// What ODE 0.16's dCollideRayBox answers for a dRay at `start` with unit direction `dir` (as
// dGeomRaySet normalises it: dSafeNormalize3) and `length`: the same arithmetic in the same
// order, so the same bits (tested against dCollide), without the dispatch and without
// placing the shared ray geom. True on a contact, with its depth and normal (facing the ray).
bool ray_box_contact(const RayBox& b, const dReal* start, const dReal* dir, dReal length,
                     dReal& depth, dReal normal[3]);

// ODE 0.16's dSafeNormalize3 (as dGeomRaySet applies it), inline: the same operations in
// the same order as the library's compiled code (largest |component| first: divide by it,
// 1 / sqrt(1 + the other two squared), sign copied), so the same bits (tested against
// dSafeNormalize3). A zero vector is left unchanged, as ODE does; true if normalised.
inline bool safe_normalize3(dReal a[3]) {
  const dReal a0 = std::fabs(a[0]), a1 = std::fabs(a[1]), a2 = std::fabs(a[2]);
  int idx;
  if (a1 > a0)
    idx = a2 > a1 ? 2 : 1;
  else if (a2 > a0)
    idx = 2;
  else if (!(a0 > 0.0))
    return false;
  else
    idx = 0;
  const int j = idx == 0 ? 1 : 0, k = idx == 2 ? 1 : 2;  // the other two, in order
  const dReal recip = 1.0 / (idx == 0 ? a0 : idx == 1 ? a1 : a2);
  const dReal x = a[j] * recip, y = a[k] * recip;
  const dReal l = 1.0 / std::sqrt(x * x + 1.0 + y * y);
  a[j] = x * l;
  a[k] = y * l;
  a[idx] = std::copysign(l, a[idx]);
  return true;
}

// The geoms of one link for distance queries: the box itself and its inflation by d
// (Minkowski sum with a disk: two boxes and four corner cylinders).
// The corners are capsules along z (radius d) long enough to cover every obstacle's z
// range, so within it they are exact disks (ODE's cylinder colliders are not reliable).
struct LinkProbe {
  GeomPtr box;
  GeomPtr box_long;  // (length + 2d) x width
  GeomPtr box_wide;  // length x (width + 2d)
  std::array<GeomPtr, 4> corners;
  // The geoms above not yet put at the current query's link pose (each is placed when first
  // collided: a query places only the ones it uses). Bits: 0 box, 1 long, 2 wide, 3.. corners.
  unsigned unplaced = 0;
};

// A link placed in the plane: centre, axis, half sizes, bounding box.
struct PlacedLink {
  Eigen::Vector2d centre, axis, normal;
  double half_length = 0.0, half_width = 0.0;
  Eigen::Vector2d lo, hi;
  std::array<Eigen::Vector2d, 4> corners;
};

// Margin of box_bounds_miss (m): far above ODE's rounding at these sizes, so a box separated
// from a part's bounding box by more cannot touch the part in dCollide either.
constexpr double kBoundsMargin_m = 1e-4;
// True when a box at the link's pose (centre, axis) with half sizes (half_length_m,
// half_width_m) certainly misses the part (world_collision.cpp; tested against dCollide).
bool box_bounds_miss(const PlacedLink& l, double half_length_m, double half_width_m,
                     const PartGeom& part);

// Margin of box_box_known (m): far above the rounding of a planar separating-axis test at
// these sizes (~1e-15 m), far below the clearance's bisection tolerance.
constexpr double kBoxBoxMargin_m = 1e-9;
// dCollide's answer for a box at the link's pose with half sizes (half_length_m,
// half_width_m) against a box part, when the planar separating-axis gap proves it: 0 when
// the boxes are separated by more than kBoxBoxMargin_m along a face normal (no contact), 1
// when they overlap by more than it along every face normal (contact), -1 otherwise or for
// a part that is not a box (ask dCollide). Tested against dCollide.
int box_box_known(const PlacedLink& l, double half_length_m, double half_width_m,
                  const PartGeom& part);

// dCollide's answer for a corner capsule (radius radius_m, axis z through p, longer than the
// part is deep) against a box part when the planar point-rectangle distance proves it: 0
// when the distance exceeds the radius by more than kBoxBoxMargin_m, 1 when it is below the
// radius by more, -1 otherwise or for a part that is not a box. Tested against dCollide.
int corner_box_known(const Eigen::Vector2d& p, double radius_m, const PartGeom& part);

// Places a LinkBox: centre, corners and bounding box.
PlacedLink place_link(const LinkBox& box);
// Sets an ODE geom's pose: planar position (z = 0) and rotation about z with unit axis a.
void set_planar_pose(dGeomID g, const Eigen::Vector2d& centre, const Eigen::Vector2d& axis);

}  // namespace skinsim::models::detail

namespace skinsim::models {

namespace detail {
// True when o lies strictly inside part `part` (index into parts) or link `link` (the
// other -1).
bool starts_inside(const World::Impl& m, int part, int link, const Eigen::Vector3d& o);
// The RayHit of a ray from o along unit dir (check_ray's) whose nearest contact is at t on
// part `part` or link `link` (the other -1), with the contact normal facing the ray as the
// colliders report it: flipped to the outward normal (`inside`: starts_inside of o).
RayHit finish_hit(const World::Impl& m, const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                  double t, int part, int link, const dReal normal[3], bool inside);
}  // namespace detail

struct World::Impl {
  WorldParams params;
  ArmKinematics kin;
  std::vector<detail::PartGeom> parts;
  std::vector<WorldPart> part_info;
  double corner_length_m = 1.0;                 // length of the corner capsules
  std::array<detail::LinkProbe, 2> probes;      // scratch for collision and clearance
  std::array<detail::GeomPtr, 2> arm_boxes;     // at arm_pose, for rays
  std::array<detail::RayBox, 2> arm_ray_boxes;  // their ray-box data, set with them
  std::array<detail::PlacedLink, 2> arm_placed;
  std::array<LinkBox, 2> arm_links{};  // the links' boxes at arm_pose
  detail::GeomPtr ray;                 // reused by every ray cast
  JointAngles arm_pose;

  Impl(const WorldParams& world, const ArmGeometryParams& arm);
};

namespace detail {
// finish_hit's answer written into `hit` (every field set; inline so the batched casts
// fill their hits in place instead of copying a returned one).
inline void fill_hit(const World::Impl& m, const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                     double t, int part, int link, const dReal normal[3], bool inside,
                     RayHit& hit) {
  hit.distance_m = t;
  hit.point_m = o + t * dir;
  hit.normal = Eigen::Vector3d(normal[0], normal[1], normal[2]);
  if (part >= 0) {
    const auto& p = m.parts[static_cast<std::size_t>(part)];
    hit.obstacle_index = p.obstacle_index;
    hit.link.reset();
    hit.albedo = p.albedo;
    hit.specular = p.specular;
  } else {
    hit.obstacle_index = -1;
    hit.link = static_cast<ArmLink>(link);
    hit.albedo = m.params.arm_albedo;
    hit.specular = m.params.arm_specular;
  }
  // Outward normal: against the ray where it enters a solid, along it where it leaves
  // (ODE's ray colliders report the normal facing the ray).
  if ((hit.normal.dot(dir) > 0.0) != inside) hit.normal = -hit.normal;
}
}  // namespace detail

}  // namespace skinsim::models
