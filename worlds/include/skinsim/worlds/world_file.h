// A generated world as a scenario file and as a row of the set's table (docs/worlds.md).
// The file carries only what the world decides (name, description, world.obstacles, host
// start and target, expect) under a comment header saying seed, index, label and why;
// every other key takes the defaults, or a study's base scenario. Numbers are written in
// shortest round-trip form, so the file reads back as exactly the generated world.
#pragma once

#include <string>

#include "skinsim/worlds/generate.h"

namespace skinsim::worlds {

// The scenario file's text.
std::string world_scenario_yaml(const GeneratedWorld& w);

// worlds.csv: the header line and one row (file = the scenario file's name in the set).
// Columns: id, file, label, obstacles, shapes ('+'-joined), placements, start_theta1_deg,
// start_theta2_deg, target_theta1_deg, target_theta2_deg, mline_blocked (0/1),
// distance_rad, bound_rad, start_clearance_m, target_clearance_m, attempts.
std::string worlds_csv_header();
std::string worlds_csv_row(const GeneratedWorld& w, const std::string& file);

}  // namespace skinsim::worlds
