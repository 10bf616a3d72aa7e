// Cost table lookup and the poll budget (see cpu_cost.h for the rounding rule).
#include "skinsim/hardware_models/cpu_cost.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"

namespace skinsim::hardware_models {

SimTime cost_seconds_to_time(double seconds, bool round_up) {
  if (!std::isfinite(seconds) || seconds < 0.0)
    throw InputError("cost must be finite and non-negative, got " + std::to_string(seconds) + " s");
  const double ns = seconds * 1e9;
  const double nearest = std::round(ns);
  if (std::fabs(ns - nearest) < 1e-6) return SimTime::ns(static_cast<std::int64_t>(nearest));
  return SimTime::ns(static_cast<std::int64_t>(round_up ? std::ceil(ns) : std::floor(ns)));
}

CostModel::CostModel(const std::vector<CostEntry>& table) {
  for (const auto& e : table) {
    // What the schema guarantees (keys_hardware.cpp).
    SKINSIM_INVARIANT(!e.op.empty(), "hardware.costs: every entry names its op");
    SKINSIM_INVARIANT(std::isfinite(e.best_s) && std::isfinite(e.worst_s) && e.best_s >= 0.0 &&
                          e.worst_s >= e.best_s,
                      "hardware.costs: 0 <= best_s <= worst_s");
    table_.emplace_back(
        e.op, OpCost{cost_seconds_to_time(e.best_s, false), cost_seconds_to_time(e.worst_s, true)});
  }
  std::sort(table_.begin(), table_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < table_.size(); ++i)
    SKINSIM_INVARIANT(table_[i].first != table_[i - 1].first,
                      "hardware.costs: each op listed once");
}

bool CostModel::has(std::string_view op) const {
  return std::any_of(table_.begin(), table_.end(), [op](const auto& e) { return e.first == op; });
}

OpCost CostModel::cost(std::string_view op) const {
  for (const auto& [name, c] : table_)
    if (name == op) return c;
  std::string known;
  for (const auto& [name, c] : table_) known += (known.empty() ? "" : ", ") + name;
  throw InputError("cost table has no op '" + std::string(op) + "' (known: " + known + ")");
}

OpCost CostModel::cost_of(const std::vector<std::string>& ops) const {
  OpCost total;
  for (const auto& item : ops) {
    std::string_view name = item;
    long long count = 1;
    if (const auto star = item.find('*'); star != std::string::npos) {
      name = std::string_view(item).substr(0, star);
      const std::string_view digits = std::string_view(item).substr(star + 1);
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), count);
      if (ec != std::errc() || ptr != digits.data() + digits.size() || count < 0 || digits.empty())
        throw InputError("cost item '" + item + "': expected op*count with count >= 0");
    }
    const OpCost c = cost(name);
    total += OpCost{c.best * count, c.worst * count};
  }
  return total;
}

std::vector<std::string> CostModel::op_names() const {
  std::vector<std::string> names;
  for (const auto& [name, c] : table_) names.push_back(name);
  return names;
}

PollBudget poll_budget(const CostModel& costs, int pairs, int modules, double dwell_s,
                       double conversion_s, bool overlap_tangents) {
  if (pairs <= 0 || modules <= 0) throw InputError("poll budget: pairs and modules must be > 0");
  const SimTime dwell = cost_seconds_to_time(dwell_s, false);
  const SimTime conv = cost_seconds_to_time(conversion_s, true);
  const OpCost write = costs.cost("port_write"), read = costs.cost("port_read");
  const OpCost lookup = costs.cost("table_lookup"), tangent = costs.cost("tangent");
  const OpCost shm = costs.cost("shm_write");
  const std::int64_t m = modules;
  // One module's sample: start byte, conversion wait, read, look-up, record.
  const OpCost sample{write.best + conv + read.best + lookup.best + shm.best,
                      write.worst + conv + read.worst + lookup.worst + shm.worst};
  const OpCost tangents{tangent.best * m, tangent.worst * m};
  PollBudget b;
  b.addresses = pairs;
  b.samples = pairs * modules;
  if (overlap_tangents) {
    b.per_address = {write.best + std::max(dwell, tangents.best) + sample.best * m,
                     write.worst + std::max(dwell, tangents.worst) + sample.worst * m};
  } else {
    b.per_address = {write.best + dwell + sample.best * m + tangents.best,
                     write.worst + dwell + sample.worst * m + tangents.worst};
  }
  b.poll = {b.per_address.best * pairs, b.per_address.worst * pairs};
  const OpCost cpu{write.best + (sample.best - conv) * m + tangents.best,
                   write.worst + (sample.worst - conv) * m + tangents.worst};
  b.cpu_busy = {cpu.best * pairs, cpu.worst * pairs};
  return b;
}

}  // namespace skinsim::hardware_models
