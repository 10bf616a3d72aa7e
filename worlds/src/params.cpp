// Checking a generator request (see params.h).
#include "skinsim/worlds/params.h"

#include <charconv>
#include <cmath>
#include <string>

#include "skinsim/core/error.h"

namespace skinsim::worlds {
namespace {

// A whole non-negative decimal integer, or false.
bool parse_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

void check_params(const WorldGenParams& p) {
  if (p.count == 0) throw InputError("worlds: count must be >= 1 (asked for 0 worlds)");
  if (p.count > kMaxCount)
    throw InputError("worlds: count " + std::to_string(p.count) + " is above the cap of " +
                     std::to_string(kMaxCount));
  if (p.first > kMaxCount * 100)
    throw InputError("worlds: first index " + std::to_string(p.first) + " is implausibly large");
  if (p.min_obstacles < 1)
    throw InputError("worlds: obstacles " + std::to_string(p.min_obstacles) + ".." +
                     std::to_string(p.max_obstacles) +
                     ": every world needs at least 1 obstacle (MIN >= 1)");
  if (p.min_obstacles > p.max_obstacles)
    throw InputError("worlds: obstacles " + std::to_string(p.min_obstacles) + ".." +
                     std::to_string(p.max_obstacles) + ": MIN is greater than MAX");
  if (p.max_obstacles > kMaxObstacles)
    throw InputError("worlds: obstacles " + std::to_string(p.min_obstacles) + ".." +
                     std::to_string(p.max_obstacles) + ": MAX is above the cap of " +
                     std::to_string(kMaxObstacles) + " obstacles per world");
  if (!(p.grid_step_deg >= kMinStepDeg && p.grid_step_deg <= kMaxStepDeg))
    throw InputError("worlds: grid step " + std::to_string(p.grid_step_deg) +
                     " deg is outside [0.1, 2] deg");
  if (p.attempts < 1 || p.attempts > kMaxAttempts)
    throw InputError("worlds: attempts " + std::to_string(p.attempts) + " is outside [1, " +
                     std::to_string(kMaxAttempts) + "]");
  if (p.threads < 1) throw InputError("worlds: threads must be >= 1");
}

std::pair<int, int> parse_obstacle_range(std::string_view text) {
  const auto dots = text.find("..");
  int lo = 0, hi = 0;
  const bool ok = dots == std::string_view::npos
                      ? parse_int(text, lo) && (hi = lo, true)
                      : parse_int(text.substr(0, dots), lo) && parse_int(text.substr(dots + 2), hi);
  if (!ok)
    throw InputError("worlds: obstacles: expected MIN..MAX or N (whole numbers), got '" +
                     std::string(text) + "'");
  return {lo, hi};
}

}  // namespace skinsim::worlds
