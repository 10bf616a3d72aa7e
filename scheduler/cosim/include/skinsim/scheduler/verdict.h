// The run verdict (issue 16, part 5; docs/verification.md "Run verdict"): a run's result
// against the scenario's expect: block. Each unmet expectation is one failure naming the
// property (the expect key), the component it points at, the simulated time and the
// numbers, e.g. "min clearance 3.1 mm at 12.3 s (box 'b1', forearm; pair 46 ...) < 0.25 x
// following distance 63.5 mm = 15.9 mm". Failures are in order of time: the first is the
// first violated property.
#pragma once

#include <string>
#include <vector>

#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/cosim.h"

namespace skinsim::scheduler {

struct VerdictFailure {
  // The expect key: leg_results, min_clearance_m, min_clearance_fraction,
  // max_follow_turn_deg_mean, max_lost_contacts, max_tracking_error; or "contact" (the arm
  // touched an obstacle), "adc_reads" (stale ADC bytes read), "adc_codes",
  // "select_bus", "command_latches" (the bus checks of CosimResult), "clock_drift" (a computer's
  // clock off its stated drift) and "run_error" (the run ended in an error).
  std::string property;
  // Where the cause points: "skin pair 46 (module 2 pair 14)", "skin layout (dead zone)",
  // "planner", "planner (contour following)", "PUMA servo", or the failing component of a
  // run error.
  std::string component;
  double time_s = 0;  // simulated time of the violation
  // The measured value and its bound, in `unit` (NaN when the property has no number: a
  // leg's result).
  double value = 0, limit = 0;
  std::string unit;  // "m", "deg", "count", ""
  std::string text;  // the whole sentence
};

struct RunVerdict {
  std::vector<VerdictFailure> failures;  // by time, then in expect-key order
  bool met() const { return failures.empty(); }
};

// The smoothness bound judges legs that followed at least this many PUMA command cycles
// (1.8 s at 36 ms): the mean turn of fewer is one corner's turn, not a jerky follower.
inline constexpr int kSmoothnessMinCycles = 50;

// How far (ppm) a computer's activation intervals may stray from its period at its stated
// drift (computers.*.drift_ppm) before the verdict names its clock: a quartz oscillator's
// usual tolerance (SYSTEM.md gives none); the rounding to whole ns costs under 1 ppm.
inline constexpr double kClockToleranceppm = 100.0;

// The following distance the clearance fraction refers to: the skin's nominal distance
// (hardware.optics.nominal_distance_in), in m.
double following_distance_m(const scenario::Scenario& s);

RunVerdict judge_run(const scenario::Scenario& s, const CosimResult& r);

}  // namespace skinsim::scheduler
