// The shared C-space obstacle map (obstacle_map.h).
#include "skinsim/report/obstacle_map.h"

#include <deque>
#include <future>
#include <mutex>
#include <string>
#include <utility>

#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"

namespace skinsim::report {
namespace {

using Map = std::shared_ptr<const models::CspaceMap>;

struct Memo {
  std::mutex mutex;
  std::deque<std::pair<std::string, std::shared_future<Map>>> entries;  // newest last
};

Memo& memo() {
  static Memo m;
  return m;
}

constexpr std::size_t kKept = 4;  // a study of many worlds keeps only the latest

}  // namespace

Map obstacle_map(const scenario::Scenario& s, int threads) {
  scenario::Scenario only;  // the map depends on these two parts alone
  only.world = s.world;
  only.arm = s.arm;
  std::string key = scenario::to_yaml(only);
  std::promise<Map> mine;
  std::shared_future<Map> result;
  bool compute = false;
  {
    std::lock_guard lock(memo().mutex);
    auto& e = memo().entries;
    for (const auto& [k, f] : e)
      if (k == key) result = f;
    if (!result.valid()) {  // the first caller computes, later ones wait for it
      compute = true;
      result = mine.get_future().share();
      e.emplace_back(std::move(key), result);
      if (e.size() > kKept) e.pop_front();
    }
  }
  if (compute) {
    try {
      const models::World world(s.world, s.arm.geometry);
      mine.set_value(std::make_shared<const models::CspaceMap>(
          models::compute_cspace(world, models::joint_range_grid(s.arm.geometry, 1.0), threads)));
    } catch (...) {
      mine.set_exception(std::current_exception());
    }
  }
  return result.get();
}

}  // namespace skinsim::report
