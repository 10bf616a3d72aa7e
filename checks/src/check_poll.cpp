// Check 1: every pair of the skin layout is read in each poll cycle of Senscon's poll
// table. A pair missing from the table is never sensed: an obstacle in its beam only is
// invisible to the planner (timing passes: the poll is shorter).
#include <string>

#include "skinsim/checks/consistency.h"
#include "skinsim/controller/poll_schedule.h"

namespace skinsim::checks {

std::vector<Finding> check_poll_table(const scenario::Scenario& s) {
  const auto& layout = s.hardware.layout;
  const std::vector<controller::PollEntry> table =
      controller::make_poll_schedule(s.controller.senscon);
  std::vector<int> reads(static_cast<std::size_t>(layout.modules * layout.pairs_per_module), 0);
  for (const auto& e : table)
    if (e.module < layout.modules && e.pair < layout.pairs_per_module)
      ++reads[static_cast<std::size_t>(e.module * layout.pairs_per_module + e.pair)];
  std::vector<Finding> out;
  for (int m = 0; m < layout.modules; ++m) {
    std::string missing;
    int count = 0;
    for (int p = 0; p < layout.pairs_per_module; ++p) {
      if (reads[static_cast<std::size_t>(m * layout.pairs_per_module + p)] > 0) continue;
      missing += (count++ ? ", " : "") + std::to_string(p);
    }
    if (count == 0) continue;
    Finding f;
    f.id = "poll.unpolled-pair";
    f.component = "controller.senscon.custom_order";
    f.values = {{"module", static_cast<double>(m), ""},
                {"unpolled_pairs", static_cast<double>(count), ""},
                {"poll_entries", static_cast<double>(table.size()), ""}};
    f.message = "module " + std::to_string(m) + ": pair" + (count > 1 ? "s " : " ") + missing +
                " (pair index " + std::to_string(m * layout.pairs_per_module) + " + pair) " +
                (count > 1 ? "are" : "is") +
                " never read in a poll cycle, so an obstacle seen only by " +
                (count > 1 ? "them" : "it") + " is invisible to the planner";
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace skinsim::checks
