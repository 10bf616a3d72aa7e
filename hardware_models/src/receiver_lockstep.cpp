// The lockstep of circuit receivers lighting each other (receiver_lockstep.h).
#include "skinsim/hardware_models/receiver_lockstep.h"

#include <algorithm>

namespace skinsim::hardware_models {

ReceiverInput lit_input(const LitGroup& g, std::size_t v) {
  ReceiverInput in = g.base[v];
  const double t = g.receivers[v]->time_s();
  for (std::size_t a = 0; a < g.receivers.size(); ++a) {
    const double amp = g.foreign_a[v][a];
    if (a == v || amp == 0.0) continue;
    const double width = g.receivers[a]->params().pulse_width_s;
    for (double start : g.receivers[a]->pulse_log())
      if (start + width > t) in.foreign.push_back({start, start + width, amp});
  }
  return in;
}

void advance_lit_together(const LitGroup& g, double t_end_s) {
  const std::size_t n = g.receivers.size();
  std::vector<double> earliest(n);
  for (std::size_t i = 0; i < n; ++i) earliest[i] = g.receivers[i]->earliest_next_fire_s();
  for (bool done = false; !done;) {
    done = true;
    for (std::size_t v = 0; v < n; ++v) {
      CircuitReceiver& r = *g.receivers[v];
      if (r.time_s() >= t_end_s) continue;
      // The others' light is known up to their earliest next firing.
      double safe = t_end_s;
      bool lit = false;
      for (std::size_t a = 0; a < n; ++a)
        if (a != v && g.foreign_a[v][a] != 0.0) {
          safe = std::min(safe, earliest[a]);
          lit = true;
        }
      if (safe > r.time_s()) {
        if (lit) r.set_input(lit_input(g, v));
        r.advance_to(safe);
        earliest[v] = r.earliest_next_fire_s();
      }
      if (r.time_s() < t_end_s) done = false;
    }
  }
  for (CircuitReceiver* r : g.receivers) r->forget_pulses_before(t_end_s);
}

}  // namespace skinsim::hardware_models
