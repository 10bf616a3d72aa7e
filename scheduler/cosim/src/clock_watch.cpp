// A computer's activations against its nominal clock (cosim.h, ClockWatch): what a logic
// analyser on the bus would measure, for the run verdict's clock check.
#include <algorithm>
#include <cmath>

#include "skinsim/scheduler/cosim.h"

namespace skinsim::scheduler {

void ClockWatch::note(SimTime t, double nominal) {
  if (last >= SimTime::ns(0) && nominal > 0 && t > last) {
    const double interval = (t - last).seconds();
    // A task stopped and started again (between legs) skips whole periods.
    const double n = std::max(1.0, std::round(interval / nominal));
    const double deviation_ppm = std::abs(interval / (n * nominal) - 1.0) * 1e6;
    ++intervals;
    if (deviation_ppm > max_deviation_ppm) {
      max_deviation_ppm = deviation_ppm;
      worst_at = t;
      worst_interval_s = interval / n;
      nominal_s = nominal;
    }
  }
  last = t;
}

}  // namespace skinsim::scheduler
