// One generated world (docs/worlds.md): 1-8 random obstacles (box, rotated box, convex
// and non-convex polygon, cylinder) within and around the arm's reach, a start S and a
// target T in free space, the oracle's label and Bug2's bound. World `index` of a set
// depends only on (seed, index) and the base scenario's arm, following distance and
// joint-limit following distance, so a study can make world i alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "skinsim/models/cspace.h"
#include "skinsim/models/world_params.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/worlds/bug2_bound.h"
#include "skinsim/worlds/oracle.h"
#include "skinsim/worlds/params.h"

namespace skinsim::worlds {

struct GeneratedWorld {
  std::uint64_t seed = 0;
  std::size_t index = 0;
  std::string id;             // "world-0007" (index, at least 4 digits)
  int attempts = 0;           // obstacle sets drawn until this one was accepted (>= 1)
  models::WorldParams world;  // the obstacles (coordinates rounded to 0.1 mm, 0.01 deg)
  // Per obstacle: its shape ("box", "rotated-box", "convex-polygon", "star-polygon",
  // "u-polygon", "l-polygon", "cylinder") and where it was put ("reach", "base", "limits",
  // "passage").
  std::vector<std::string> shapes, placements;
  double start_theta1_deg = 0, start_theta2_deg = 0;
  double target_theta1_deg = 0, target_theta2_deg = 0;
  bool enclosed = false;            // T was drawn outside S's collision-free region
  Label label = Label::kAmbiguous;  // kReached or kUnreachable
  std::string why;                  // the oracle's sentence
  double start_clearance_m = 0, target_clearance_m = 0;
  Bug2Bound bound;  // at the following distance; bound.mline_blocked = S-T blocked
  // The oracle's settings as used.
  double following_distance_m = 0, margin_m = 0, limit_margin_deg = 0, grid_step_deg = 0;
  models::CspaceMap map;  // the true C-space map over the joint limits (the oracle's grid)
  std::vector<std::uint8_t> solid;  // solid_cells(world, map)
};

// Makes world `index` of the set (seed, p) for the base scenario's arm. Throws InputError
// when p is impossible (check_params) or no world passes within p.attempts attempts.
GeneratedWorld generate_world(const WorldGenParams& p, const scenario::Scenario& base,
                              std::uint64_t seed, std::size_t index);

// The world id of an index: "world-" + the index with at least 4 digits.
std::string world_id(std::size_t index);

// Puts the world into a scenario: name, description, world.obstacles, host start and
// its one target (the planner's Kp), expect.leg_results = {leg_outcome_of(label)},
// expect.min_clearance_m = 0.
void apply_world(const GeneratedWorld& w, scenario::Scenario& s);

}  // namespace skinsim::worlds
