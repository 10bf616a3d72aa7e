// The ripple bound of analog out (SYSTEM.md section 5, docs/timing.md "Ripple"): how far a
// receiver's output in periodic steady state can be from its ripple-free settled value,
// whatever the phase of the lamp ripple at the sample, across the levels the planner acts
// on. Measured on the circuit model at the scenario's ambient (DC and 120 Hz ripple), for
// every module, whatever the run's fidelity: the envelope model carries the ripple's mean
// shift but not its swing, which grows as the high-pass corner falls towards 120 Hz.
//   levels: the detection threshold's pulse photocurrent, then 2^(1/3) apart up to 2 x the
//     planner reference's: the readings from "just seen" to 0.7 of the following distance,
//     the band the follower regulates in ("near 3 V", SYSTEM.md section 5; closer in, the
//     pulses' own ripple grows and the follower is already turning away at its limit);
//   each level: settle (the circuit chain's settling time, at least 2 ms), then sample
//     every <= 5 us over one ripple period (20 VCO periods without ripple); deviation =
//     max |analog out - settled without ripple|;
//   bound = worst deviation + grid margin (half the largest step between neighbouring
//     levels) + sampling margin ((1 - cos(pi f_max dt)) x peak-to-peak).
#pragma once

#include <string>
#include <vector>

namespace skinsim::scenario {
struct Scenario;
}

namespace skinsim::scheduler::timing {

struct RippleLevel {
  double pulse_a = 0;
  double deviation_counts = 0;     // max |analog out - ripple-free settled|
  double peak_to_peak_counts = 0;  // of analog out over the window
  double mean_shift_counts = 0;    // mean analog out - ripple-free settled
};

struct RippleBound {
  int worst_module = 0;
  std::vector<RippleLevel> levels;  // the worst module's
  double worst_counts = 0, grid_margin = 0, sampling_margin = 0;
  double bound_counts = 0;  // worst + grid margin + sampling margin
  std::string derivation;
};

// The bound for the scenario (circuit models of its modules, on up to `threads` threads,
// one module each; the result does not depend on them). Polls for an interrupt per level.
RippleBound ripple_bound(const scenario::Scenario& sc, int threads = 1);

}  // namespace skinsim::scheduler::timing
