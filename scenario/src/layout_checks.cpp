// Cross-section checks of the skin layout against what the controller assumes, and of the
// cost table against the operations the co-simulation's programs use: each a run-time
// InputError before (the sensor map's validation in Senscon, the cost sampler), now a
// scenario error at the key.
#include "layout_checks.h"

#include <algorithm>
#include <exception>
#include <set>
#include <string>

#include "skinsim/hardware_models/skin_layout.h"
#include "text_util.h"

namespace skinsim::scenario {

void check_sensor_sites(ParamVisitor& v, const Scenario& s) {
  // The tip fans place LED and detector side by side across the forearm's end.
  const double gap = s.hardware.layout.led_detector_gap_m, width = s.arm.geometry.fore_width_m;
  if (!(gap < width)) {
    v.error("hardware.layout.led_detector_gap_m", "expected less than arm.geometry.fore_width_m (" +
                                                      detail::format_number(width) + " m), got " +
                                                      detail::format_number(gap));
    return;
  }
  std::optional<hardware_models::SkinLayout> layout;
  try {
    layout.emplace(s.hardware.layout, s.arm.geometry);
  } catch (const std::exception&) {
    return;  // a layout the model refuses: its own keys report why
  }
  // The farthest site on each part, classified as the co-simulation's sensor map does
  // (scheduler sensor_map_from_layout; the tip fans' faces are not bounded there).
  double upper = 0, fore = 0, tail = 0;
  for (const auto& site : layout->sites()) {
    if (site.face == hardware_models::Face::kWrist || site.face == hardware_models::Face::kTail)
      continue;
    if (site.link == 1)
      upper = std::max(upper, site.s_m);
    else if (site.s_m >= 0)
      fore = std::max(fore, site.s_m);
    else
      tail = std::max(tail, -site.s_m);
  }
  const auto& p = s.controller.planner;
  for (const auto& [key, assumed, needed] :
       {std::tuple{"controller.planner.l1_m", p.l1_m, upper},
        std::tuple{"controller.planner.l2_m", p.l2_m, fore},
        std::tuple{"controller.planner.elbow_tail_m", p.elbow_tail_m, tail}})
    if (needed > assumed * (1 + 1e-12))
      v.error(key, "expected at least " + detail::format_number(needed) +
                       " m, where the skin layout on arm.geometry puts its farthest sensor on "
                       "that part, got " +
                       detail::format_number(assumed));
}

void check_program_costs(ParamVisitor& v, const Scenario& s) {
  std::set<std::string> ops;
  for (const auto& c : s.hardware.costs) ops.insert(c.op);
  for (const char* op :
       {"port_write", "port_read", "table_lookup", "tangent", "shm_write", "planner_step"})
    if (!ops.count(op)) {
      v.error("hardware.costs",
              std::string("expected an entry for every operation of the Senscon and Planner "
                          "programs (port_write, port_read, table_lookup, tangent, shm_write, "
                          "planner_step), missing '") +
                  op + "'");
      return;
    }
}

}  // namespace skinsim::scenario
