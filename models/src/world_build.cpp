// World construction: ODE initialisation per thread, obstacle and link geoms.
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/core/units.h"
#include "world_internal.h"

namespace skinsim::models {

namespace {

// Per-thread ODE data, allocated on first use and released when the thread ends.
struct OdeThreadData {
  OdeThreadData() {
    if (dAllocateODEDataForThread(dAllocateMaskAll) == 0)
      throw NumericalError("world", 0.0, "dAllocateODEDataForThread failed");
  }
  ~OdeThreadData() { dCleanupODEAllDataForThread(); }
};

// Throws InputError naming the obstacle.
[[noreturn]] void bad_obstacle(std::size_t index, const ObstacleParams& o, const std::string& why) {
  throw InputError("world.obstacles[" + std::to_string(index) + "] '" + o.name + "': " + why);
}

// Unit vector at `angle_rad` from the x axis.
Eigen::Vector2d unit(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

// Planar bounding box and interior point (vertex mean) of a convex outline.
void bound_outline(detail::PartGeom& part, const Polygon2d& outline) {
  part.lo2 = outline[0];
  part.hi2 = outline[0];
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : outline) {
    part.lo2 = part.lo2.cwiseMin(p);
    part.hi2 = part.hi2.cwiseMax(p);
    sum += p;
  }
  part.interior_point = sum / static_cast<double>(outline.size());
}

// A dConvex prism for a convex CCW outline, centred on its vertex mean.
void make_convex_prism(detail::PartGeom& part, const Polygon2d& outline, double depth_m) {
  const std::size_t n = outline.size();
  const double h = 0.5 * depth_m;
  const Eigen::Vector2d c = part.interior_point;
  auto data = std::make_unique<detail::ConvexData>();
  for (std::size_t k = 0; k < 2; ++k) {  // bottom ring 0..n-1, top ring n..2n-1
    for (const auto& p : outline) {
      data->points.insert(data->points.end(), {p.x() - c.x(), p.y() - c.y(), k == 0 ? -h : h});
    }
  }
  for (std::size_t i = 0; i < n; ++i) {  // side faces, outward normals
    const std::size_t j = (i + 1) % n;
    const Eigen::Vector2d e = outline[j] - outline[i];
    const Eigen::Vector2d nrm = Eigen::Vector2d(e.y(), -e.x()).normalized();
    const double d = nrm.dot(outline[i] - c);
    data->planes.insert(data->planes.end(), {nrm.x(), nrm.y(), 0.0, d});
    data->polygons.insert(data->polygons.end(),
                          {4u, unsigned(i), unsigned(j), unsigned(n + j), unsigned(n + i)});
  }
  data->planes.insert(data->planes.end(), {0.0, 0.0, 1.0, h, 0.0, 0.0, -1.0, h});
  data->polygons.push_back(unsigned(n));
  for (std::size_t i = 0; i < n; ++i) data->polygons.push_back(unsigned(n + i));
  data->polygons.push_back(unsigned(n));
  for (std::size_t i = n; i-- > 0;) data->polygons.push_back(unsigned(i));
  part.geom.reset(dCreateConvex(nullptr, data->planes.data(), unsigned(n + 2), data->points.data(),
                                unsigned(2 * n), data->polygons.data()));
  dGeomSetData(part.geom.get(), data.get());  // read by collide_ray_convex
  dGeomSetPosition(part.geom.get(), c.x(), c.y(), 0.0);
  part.convex = std::move(data);
}

// Checks the fields every shape shares.
void check_common(std::size_t index, const ObstacleParams& o) {
  if (!std::isfinite(o.x_m) || !std::isfinite(o.y_m) || !std::isfinite(o.angle_deg))
    bad_obstacle(index, o, "position and angle must be finite");
  if (!(o.depth_m > 0.0) || !std::isfinite(o.depth_m))
    bad_obstacle(index, o, "depth_m must be > 0");
  if (!(o.albedo >= 0.0 && o.albedo <= 1.0)) bad_obstacle(index, o, "albedo must be in [0, 1]");
}

}  // namespace

Polygon2d polygon_outline(const ObstacleParams& o) {
  const Eigen::Vector2d centre(o.x_m, o.y_m);
  const Eigen::Vector2d axis = unit(units::deg_to_rad(o.angle_deg));
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  Polygon2d outline;
  for (std::size_t k = 0; k + 1 < o.points_m.size(); k += 2)
    outline.push_back(centre + o.points_m[k] * axis + o.points_m[k + 1] * normal);
  return outline;
}

void ensure_ode_thread() {
  thread_local bool ready = false;  // fast path: every ray cast calls this
  if (ready) return;
  static std::once_flag once;
  std::call_once(once, [] {
    if (dInitODE2(0) == 0) throw NumericalError("world", 0.0, "dInitODE2 failed");
    dSetColliderOverride(dRayClass, dConvexClass, &detail::collide_ray_convex);
  });
  thread_local OdeThreadData data;
  (void)data;
  ready = true;
}

namespace detail {

PlacedLink place_link(const LinkBox& box) {
  PlacedLink l;
  l.axis = box.axis;
  l.normal = {-box.axis.y(), box.axis.x()};
  l.half_length = 0.5 * box.length_m;
  l.half_width = 0.5 * box.width_m;
  l.centre = box.start + l.half_length * box.axis;
  const Eigen::Vector2d a = l.half_length * l.axis, w = l.half_width * l.normal;
  l.corners = {l.centre - a - w, l.centre + a - w, l.centre + a + w, l.centre - a + w};
  l.lo = l.corners[0];
  l.hi = l.corners[0];
  for (const auto& c : l.corners) {
    l.lo = l.lo.cwiseMin(c);
    l.hi = l.hi.cwiseMax(c);
  }
  return l;
}

void set_planar_pose(dGeomID g, const Eigen::Vector2d& centre, const Eigen::Vector2d& axis) {
  dGeomSetPosition(g, centre.x(), centre.y(), 0.0);
  const dMatrix3 r = {axis.x(), -axis.y(), 0, 0, axis.y(), axis.x(), 0, 0, 0, 0, 1, 0};
  dGeomSetRotation(g, r);
}

}  // namespace detail

World::Impl::Impl(const WorldParams& world, const ArmGeometryParams& arm)
    : params(world), kin(arm) {
  ensure_ode_thread();
  SKINSIM_INVARIANT(world.arm_albedo >= 0.0 && world.arm_albedo <= 1.0,
                    "world.arm_albedo in [0, 1]");
  const double t = kLinkThickness_m;
  double max_depth_m = t;
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const ObstacleParams& o = world.obstacles[i];
    check_common(i, o);
    max_depth_m = std::max(max_depth_m, o.depth_m);
    const Eigen::Vector2d centre(o.x_m, o.y_m);
    const Eigen::Vector2d axis = unit(units::deg_to_rad(o.angle_deg));
    const Eigen::Vector2d normal(-axis.y(), axis.x());
    auto add_part = [&](int part_index) -> detail::PartGeom& {
      auto& p = parts.emplace_back();
      p.obstacle_index = static_cast<int>(i);
      p.part_index = part_index;
      p.depth_m = o.depth_m;
      p.albedo = o.albedo;
      p.specular = o.specular;
      return p;
    };
    switch (o.shape) {
      case ObstacleShape::kBox: {
        if (!(o.size_x_m > 0.0) || !(o.size_y_m > 0.0) || !std::isfinite(o.size_x_m * o.size_y_m))
          bad_obstacle(i, o, "box sizes must be > 0");
        const Eigen::Vector2d a = 0.5 * o.size_x_m * axis, b = 0.5 * o.size_y_m * normal;
        const Polygon2d outline = {centre - a - b, centre + a - b, centre + a + b, centre - a + b};
        auto& p = add_part(0);
        bound_outline(p, outline);
        p.interior_point = centre;
        p.geom.reset(dCreateBox(nullptr, o.size_x_m, o.size_y_m, o.depth_m));
        detail::set_planar_pose(p.geom.get(), centre, axis);
        p.is_box = true;
        p.box_centre = centre;
        p.box_axis = axis;
        p.box_half_x_m = 0.5 * o.size_x_m;
        p.box_half_y_m = 0.5 * o.size_y_m;
        p.ray_geom = p.geom.get();
        part_info.push_back({p.obstacle_index, 0, false, centre, 0.0, outline});
        break;
      }
      case ObstacleShape::kCylinder: {
        if (!(o.radius_m > 0.0) || !std::isfinite(o.radius_m))
          bad_obstacle(i, o, "cylinder radius_m must be > 0");
        auto& p = add_part(0);
        p.lo2 = centre.array() - o.radius_m;
        p.hi2 = centre.array() + o.radius_m;
        p.interior_point = centre;
        // Capsule stand-in for collisions: straight part covers the links' z range.
        p.geom.reset(dCreateCapsule(nullptr, o.radius_m, std::max(o.depth_m, t) + t));
        dGeomSetPosition(p.geom.get(), centre.x(), centre.y(), 0.0);
        p.own_ray_geom.reset(dCreateCylinder(nullptr, o.radius_m, o.depth_m));  // axis along z
        dGeomSetPosition(p.own_ray_geom.get(), centre.x(), centre.y(), 0.0);
        p.ray_geom = p.own_ray_geom.get();
        part_info.push_back({p.obstacle_index, 0, true, centre, o.radius_m, {}});
        break;
      }
      case ObstacleShape::kPolygon: {
        if (o.points_m.size() < 6 || o.points_m.size() % 2 != 0)
          bad_obstacle(i, o, "polygon needs points_m as >= 3 flattened x,y pairs");
        const Polygon2d outline = polygon_outline(o);
        std::vector<Polygon2d> convex;
        try {
          convex = convex_decomposition(outline);
        } catch (const InputError& e) {
          bad_obstacle(i, o, e.what());
        }
        for (std::size_t k = 0; k < convex.size(); ++k) {
          auto& p = add_part(static_cast<int>(k));
          bound_outline(p, convex[k]);
          make_convex_prism(p, convex[k], o.depth_m);
          p.ray_geom = p.geom.get();
          part_info.push_back(
              {p.obstacle_index, p.part_index, false, p.interior_point, 0.0, convex[k]});
        }
        break;
      }
    }
  }
  for (auto& p : parts) {
    p.lo3 = {p.lo2.x(), p.lo2.y(), -0.5 * p.depth_m};
    p.hi3 = {p.hi2.x(), p.hi2.y(), 0.5 * p.depth_m};
    p.ray_is_box = dGeomGetClass(p.ray_geom) == dBoxClass;
    if (p.ray_is_box) p.ray_box = detail::ray_box_of(p.ray_geom);
  }
  corner_length_m = max_depth_m + 2.0 * t;
  for (auto& probe : probes) {
    probe.box.reset(dCreateBox(nullptr, 1.0, 1.0, t));
    probe.box_long.reset(dCreateBox(nullptr, 1.0, 1.0, t));
    probe.box_wide.reset(dCreateBox(nullptr, 1.0, 1.0, t));
    for (auto& c : probe.corners) c.reset(dCreateCapsule(nullptr, 0.01, corner_length_m));
  }
  for (auto& b : arm_boxes) b.reset(dCreateBox(nullptr, 1.0, 1.0, t));
  ray.reset(dCreateRay(nullptr, 1.0));
}

World::World(const WorldParams& world, const ArmGeometryParams& arm)
    : impl_(std::make_unique<Impl>(world, arm)) {
  set_arm_pose(JointAngles{});
}

World::World(const World& other)
    : impl_(std::make_unique<Impl>(other.impl_->params, other.impl_->kin.params())) {
  set_arm_pose(other.impl_->arm_pose);
}

World& World::operator=(const World& other) {
  if (this != &other) *this = World(other);
  return *this;
}

World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::~World() = default;

void World::set_arm_pose(const JointAngles& q) {
  ensure_ode_thread();
  Impl& m = *impl_;
  m.arm_pose = q;
  m.arm_links = {m.kin.upper_arm(q), m.kin.forearm(q)};
  for (int l = 0; l < 2; ++l) {
    m.arm_placed[l] = detail::place_link(m.arm_links[static_cast<std::size_t>(l)]);
    const auto& pl = m.arm_placed[l];
    dGeomBoxSetLengths(m.arm_boxes[l].get(), 2.0 * pl.half_length, 2.0 * pl.half_width,
                       kLinkThickness_m);
    detail::set_planar_pose(m.arm_boxes[l].get(), pl.centre, pl.axis);
    m.arm_ray_boxes[l] = detail::ray_box_of(m.arm_boxes[l].get());
  }
}

const JointAngles& World::arm_pose() const { return impl_->arm_pose; }
const LinkBox& World::arm_link(ArmLink link) const {
  return impl_->arm_links[link == ArmLink::kUpperArm ? 0 : 1];
}
const ArmKinematics& World::kinematics() const { return impl_->kin; }
const WorldParams& World::params() const { return impl_->params; }
std::size_t World::obstacle_count() const { return impl_->params.obstacles.size(); }
const std::vector<WorldPart>& World::parts() const { return impl_->part_info; }

}  // namespace skinsim::models
