// All consistency checks in order, and a finding as one line (consistency.h).
#include "skinsim/checks/consistency.h"

#include <cstdio>

namespace skinsim::checks {

std::vector<Finding> check_consistency(const scenario::Scenario& s) {
  std::vector<Finding> out;
  for (auto check :
       {check_poll_table, check_coverage, check_vco_rates, check_adc_lsb, check_planner_model}) {
    std::vector<Finding> f = check(s);
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}

std::string format(const Finding& f) {
  std::string line = f.id + " " + f.component + ": " + f.message;
  if (f.values.empty()) return line;
  line += " (";
  for (std::size_t i = 0; i < f.values.size(); ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", f.values[i].value);
    line += (i ? ", " : "") + f.values[i].name + " = " + b;
    if (!f.values[i].unit.empty()) line += " " + f.values[i].unit;
  }
  return line + ")";
}

}  // namespace skinsim::checks
