// Periodic activations computed directly from their index k, in integers: no accumulation,
// so activation 10^9 is exactly where the closed form puts it.
//
// A computer whose clock drifts by `drift_ppb` parts per billion (positive = its clock runs
// fast, as in the scenario's drift_ppm) has, by definition, periods of
//   period * (10^9 - drift_ppb) / 10^9
// simulated nanoseconds. Its k-th activation (k >= 0) is
//   t_k = offset + round(k * period * (10^9 - drift_ppb) / 10^9)
// evaluated with a 128-bit intermediate, where round() is to the nearest nanosecond with
// ties toward +infinity:  round(a / b) = floor((2a + b) / 2b).  The offset (the phase
// against simulated time zero) is not scaled by the drift. Without drift t_k is exactly
// offset + k * period.
#pragma once

#include <cstdint>

#include "skinsim/core/sim_time.h"

namespace skinsim::scheduler {

class PeriodicClock {
 public:
  // Throws InputError unless period > 0 and |drift_ppb| < 10^9.
  PeriodicClock(SimTime offset, SimTime period, std::int64_t drift_ppb = 0);
  // A clock from the scenario's drift in parts per million (rounded to the nearest ppb).
  static PeriodicClock from_drift_ppm(SimTime offset, SimTime period, double drift_ppm);

  // The k-th activation time, k >= 0. Throws InputError if it does not fit in SimTime.
  SimTime activation(std::int64_t k) const;
  // The smallest k >= 0 whose activation is at or after t.
  std::int64_t first_index_at_or_after(SimTime t) const;
  // The activation time of first_index_at_or_after(t).
  SimTime first_activation_at_or_after(SimTime t) const {
    return activation(first_index_at_or_after(t));
  }

  SimTime offset() const { return offset_; }
  SimTime period() const { return period_; }
  std::int64_t drift_ppb() const { return drift_ppb_; }

 private:
  SimTime offset_;
  SimTime period_;
  std::int64_t drift_ppb_;
};

}  // namespace skinsim::scheduler
