// What a set of generated worlds is asked to be (docs/worlds.md): how many worlds, how many
// obstacles each, the oracle's grid and the attempt budget per world. The fractions of the
// kinds of worlds (T enclosed, S-T line blocked) are fixed constants of the generator, so a
// (seed, index) pair names one world for good.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>

namespace skinsim::worlds {

// Most obstacles one world may have (--obstacles MIN..MAX with MAX above this is refused).
inline constexpr int kMaxObstacles = 8;
// Most worlds one request may ask for.
inline constexpr std::size_t kMaxCount = 100000;
// Default and largest number of attempts (obstacle sets drawn and labelled) per world.
inline constexpr int kDefaultAttempts = 200;
inline constexpr int kMaxAttempts = 100000;
// Oracle grid steps accepted (deg): coarser grids make the margin useless, finer ones slow.
inline constexpr double kMinStepDeg = 0.1, kMaxStepDeg = 2.0;

struct WorldGenParams {
  std::size_t count = 1;  // worlds in a set (generate_world itself makes one)
  std::size_t first = 0;  // index of the set's first world
  int min_obstacles = 1, max_obstacles = 4;
  double grid_step_deg = 1.0;       // the oracle's C-space grid (both joints)
  int attempts = kDefaultAttempts;  // obstacle sets tried per world before giving up
  int threads = 1;                  // threads of compute_cspace; the worlds do not depend on it
};

// Throws skinsim::InputError naming the first impossible request: count 0 or above
// kMaxCount, min_obstacles < 1, min > max, max > kMaxObstacles, a grid step outside
// [kMinStepDeg, kMaxStepDeg], attempts outside [1, kMaxAttempts], threads < 1.
void check_params(const WorldGenParams& p);

// "MIN..MAX" or "N" (= N..N) -> (MIN, MAX); throws InputError for anything else (the
// values themselves are checked by check_params).
std::pair<int, int> parse_obstacle_range(std::string_view text);

}  // namespace skinsim::worlds
