// A continuous model the kernel advances between events (joint dynamics, receiver chains).
// The kernel owns the clock: a model is only ever moved forward to a time the kernel names,
// the time of the next event (see the step pseudocode in event_kernel.h).
#pragma once

#include <string>

#include "skinsim/core/sim_time.h"

namespace skinsim::scheduler {

class ContinuousModel {
 public:
  virtual ~ContinuousModel() = default;
  // Names the model in traces and error statuses.
  virtual std::string name() const = 0;
  // The simulated time the model's state belongs to.
  virtual SimTime time() const = 0;
  // Integrates (or, for a lazy model, notes the time) from time() to exactly t >= time();
  // afterwards time() == t.
  virtual void advance_to(SimTime t) = 0;
};

}  // namespace skinsim::scheduler
