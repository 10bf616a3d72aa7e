// Cross-section checks of the host's poses against the arm and the world: the start and
// every target must lie inside the joint limits and must not touch an obstacle. Such a
// pose is bad input (the run would start in contact, or ask for a pose the arm cannot
// take), so it is a scenario error at the pose's key, not a run.
#include "pose_checks.h"

#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "skinsim/core/units.h"
#include "skinsim/models/world.h"
#include "text_util.h"

namespace skinsim::scenario {
namespace {

// Polygon vertices in reach beyond which the loader skips the obstacle check.
constexpr std::size_t kMaxCheckedVertices = 512;

// A radius about the origin outside which no part of the arm ever is (m): both links'
// lengths, the elbow tail and both widths, with a metre to spare.
double arm_reach_m(const models::ArmGeometryParams& a) {
  return std::abs(a.l1_m) + std::abs(a.l2_m) + std::abs(a.elbow_tail_m) +
         std::abs(a.upper_width_m) + std::abs(a.fore_width_m) + 1.0;
}

// Whether an obstacle's points all lie farther than `reach_m` from the origin (it cannot
// touch the arm) or are not finite (its own keys report that). Such obstacles are left out
// of the check's world, so huge coordinates cannot slow the geometry down.
bool out_of_reach(const models::ObstacleParams& o, double reach_m) {
  auto far = [&](double x, double y) {
    return !std::isfinite(x) || !std::isfinite(y) || std::hypot(x, y) > reach_m;
  };
  if (o.shape == models::ObstacleShape::kPolygon) {
    for (std::size_t i = 0; i + 1 < o.points_m.size(); i += 2)
      if (!far(o.x_m + o.points_m[i], o.y_m + o.points_m[i + 1])) return false;
    return true;
  }
  const double r = o.shape == models::ObstacleShape::kCylinder
                       ? o.radius_m
                       : 0.5 * std::hypot(o.size_x_m, o.size_y_m);
  if (!std::isfinite(r)) return true;
  return far(o.x_m, o.y_m) || std::hypot(o.x_m, o.y_m) - std::abs(r) > reach_m;
}

// The pose's problem, or "" when it is inside the limits and touches nothing.
std::string pose_problem(const models::ArmGeometryParams& arm, const models::World* world,
                         bool limited, double t1_deg, double t2_deg) {
  if (limited && (t1_deg < arm.theta1_min_deg || t1_deg > arm.theta1_max_deg ||
                  t2_deg < arm.theta2_min_deg || t2_deg > arm.theta2_max_deg))
    return "outside the joint limits (theta1 in [" + detail::format_number(arm.theta1_min_deg) +
           ", " + detail::format_number(arm.theta1_max_deg) + "], theta2 in [" +
           detail::format_number(arm.theta2_min_deg) + ", " +
           detail::format_number(arm.theta2_max_deg) + "] deg)";
  if (!world) return "";
  const models::JointAngles q{units::deg_to_rad(t1_deg), units::deg_to_rad(t2_deg)};
  if (!world->in_collision(q)) return "";
  const models::Clearance c = world->clearance(q);
  std::string who = "an obstacle";
  if (c.obstacle_index >= 0 && std::size_t(c.obstacle_index) < world->params().obstacles.size())
    who = "obstacle '" + world->params().obstacles[std::size_t(c.obstacle_index)].name + "'";
  return "the arm touches " + who + " at this pose";
}

}  // namespace

void check_host_poses(ParamVisitor& v, const Scenario& s) {
  const models::ArmGeometryParams& arm = s.arm.geometry;
  models::WorldParams near = s.world;
  near.obstacles.clear();
  const double reach = arm_reach_m(arm);
  for (const auto& o : s.world.obstacles)
    if (!out_of_reach(o, reach)) near.obstacles.push_back(o);
  // Splitting a polygon of very many vertices into convex parts grows steeply (3000
  // vertices: 14 s); the loader does not pay that: such worlds get no obstacle check here
  // (the run's watchdog still reports a start in contact at once).
  std::size_t vertices = 0;
  for (const auto& o : near.obstacles) vertices += o.points_m.size() / 2;
  std::unique_ptr<models::World> world;
  if (!near.obstacles.empty() && vertices <= kMaxCheckedVertices) {
    try {
      world = std::make_unique<models::World>(near, arm);
    } catch (const std::exception&) {
      // An obstacle the world model refuses; its own error is reported where it is built.
    }
  }
  const bool limited = !s.controller.planner.torus;
  auto check = [&](const std::string& key, double t1, double t2, const std::string& what,
                   bool obstacles) {
    if (!std::isfinite(t1) || !std::isfinite(t2)) return;
    const std::string problem =
        pose_problem(arm, obstacles ? world.get() : nullptr, limited, t1, t2);
    if (problem.empty()) return;
    const bool touch = problem.rfind("the arm touches", 0) == 0;
    v.error(key, what + " (" + detail::format_number(t1) + ", " + detail::format_number(t2) +
                     ") deg: " + problem +
                     (touch && what != "start pose"
                          ? " (set host.allow_target_in_obstacle: true to ask for it on purpose)"
                          : ""));
  };
  check("host.start_theta1_deg", s.host.start_theta1_deg, s.host.start_theta2_deg, "start pose",
        true);
  for (std::size_t i = 0; i < s.host.targets.size(); ++i)
    check("host.targets[" + std::to_string(i) + "].theta1_deg", s.host.targets[i].theta1_deg,
          s.host.targets[i].theta2_deg, "target " + std::to_string(i),
          !s.host.allow_target_in_obstacle);
}

}  // namespace skinsim::scenario
