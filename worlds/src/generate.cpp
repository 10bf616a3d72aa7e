// Generating one world (see generate.h): attempts of (obstacles, map, S and T) from the
// world's own stream until one passes, then its oracle label and Bug2 bound.
#include "skinsim/worlds/generate.h"

#include <cstdio>
#include <optional>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/models/world.h"
#include "skinsim/worlds/obstacle_sampler.h"
#include "start_target.h"

namespace skinsim::worlds {
namespace {

// Shares of the kinds of worlds, drawn once per world before its attempts.
constexpr double kEnclosedFraction = 0.3;  // T outside S's collision-free region
constexpr double kBlockedFraction = 0.9;   // of the others: S-T line through an obstacle

double degrees(double x) { return round_decimal(x, 100.0); }

}  // namespace

std::string world_id(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "world-%04zu", index);
  return buf;
}

GeneratedWorld generate_world(const WorldGenParams& p, const scenario::Scenario& base,
                              std::uint64_t seed, std::size_t index) {
  check_params(p);
  const models::ArmGeometryParams& arm = base.arm.geometry;
  OracleInput in;
  in.following_distance_m = units::in_to_m(base.hardware.optics.nominal_distance_in);
  in.margin_m = oracle_margin_m(arm, p.grid_step_deg);
  in.limit_margin_deg = base.controller.planner.limit_follow_deg;
  const models::CspaceGrid grid = models::joint_range_grid(arm, p.grid_step_deg);

  Rng rng(seed, "worlds.world." + std::to_string(index));
  const bool enclosed = rng.uniform() < kEnclosedFraction;
  const bool want_blocked = enclosed || rng.uniform() < kBlockedFraction;
  for (int attempt = 1; attempt <= p.attempts; ++attempt) {
    const int span = p.max_obstacles - p.min_obstacles + 1;
    const int n = p.min_obstacles + static_cast<int>(rng.below(static_cast<std::uint64_t>(span)));
    const std::vector<SampledObstacle> drawn =
        sample_obstacles(rng, n, arm, base.hardware.optics.calibration_albedo);
    GeneratedWorld w;
    w.world = base.world;
    w.world.obstacles.clear();
    for (const SampledObstacle& o : drawn) {
      w.world.obstacles.push_back(o.params);
      w.shapes.push_back(o.shape);
      w.placements.push_back(o.placement);
    }
    std::optional<models::World> world;
    try {
      world.emplace(w.world, arm);
    } catch (const InputError&) {
      continue;  // an outline the world model refuses (not expected): draw again
    }
    w.map = models::compute_cspace(*world, grid, p.threads);
    w.solid = solid_cells(*world, w.map);
    const auto st = detail::pick_start_target(rng, w.map, w.solid, in, enclosed, want_blocked);
    if (!st) continue;
    w.start_theta1_deg = degrees(w.map.theta1_deg(st->s1));
    w.start_theta2_deg = degrees(w.map.theta2_deg(st->s2));
    w.target_theta1_deg = degrees(w.map.theta1_deg(st->t1));
    w.target_theta2_deg = degrees(w.map.theta2_deg(st->t2));
    const models::JointAngles s = models::from_degrees(w.start_theta1_deg, w.start_theta2_deg);
    const models::JointAngles t = models::from_degrees(w.target_theta1_deg, w.target_theta2_deg);
    const OracleLabel label = label_world(w.map, w.solid, s, t, in);
    const Label expected = enclosed ? Label::kUnreachable : Label::kReached;
    if (label.label != expected) continue;  // not expected either: S, T were drawn to fit
    w.seed = seed;
    w.index = index;
    w.id = world_id(index);
    w.attempts = attempt;
    w.enclosed = enclosed;
    w.label = label.label;
    w.why = label.why;
    w.start_clearance_m = world->clearance_m(s);
    w.target_clearance_m = world->clearance_m(t);
    w.bound = bug2_bound(w.map, s, t, in.following_distance_m, in.limit_margin_deg);
    w.following_distance_m = in.following_distance_m;
    w.margin_m = in.margin_m;
    w.limit_margin_deg = in.limit_margin_deg;
    w.grid_step_deg = p.grid_step_deg;
    return w;
  }
  throw InputError(world_id(index) + " (seed " + std::to_string(seed) +
                   "): no valid world within " + std::to_string(p.attempts) +
                   " attempts (obstacles " + std::to_string(p.min_obstacles) + ".." +
                   std::to_string(p.max_obstacles) + ", " +
                   (enclosed       ? "T enclosed"
                    : want_blocked ? "S-T line blocked"
                                   : "S-T line free") +
                   "); the arm's free space may be too small for S and T at the following "
                   "distance + margin");
}

void apply_world(const GeneratedWorld& w, scenario::Scenario& s) {
  s.name = w.id;
  s.description = "generated world: seed " + std::to_string(w.seed) + ", index " +
                  std::to_string(w.index) + ", expected " + label_name(w.label);
  s.world.obstacles = w.world.obstacles;
  s.host.start_theta1_deg = w.start_theta1_deg;
  s.host.start_theta2_deg = w.start_theta2_deg;
  s.host.targets = {scenario::TargetParams{w.target_theta1_deg, w.target_theta2_deg, 0.0}};
  s.expect.leg_results = {leg_outcome_of(w.label)};
  s.expect.min_clearance_m = 0.0;
}

}  // namespace skinsim::worlds
