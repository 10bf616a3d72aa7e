// Consistency checks of a scenario (issue 16 part 2, docs/verification.md): parameters
// that each load fine but do not fit together. Each check lives in its own file
// (checks/src/check_*.cpp) and states its limit and where the limit comes from.
//
//   poll.unpolled-pair        a pair of the skin layout missing from Senscon's poll table
//   coverage.dead-zone        a dead zone at the following distance wider than the
//                             smallest target the design must see (the calibration square)
//   vco.rates-too-close       two modules whose light reaches each other, with VCO rates
//                             within the capture range the interference study measured
//   adc.lsb-mismatch          Senscon's volts per code is not the ADC's LSB
//   planner.geometry-mismatch the planner's assumed arm (lengths, widths, limits, beam) is
//                             not the arm's
//   planner.velocity-scale-mismatch  the planner's velocity per count is not the servo's
//
// A finding is a fact about the scenario, not a run: check_consistency() runs no
// co-simulation (the VCO check scans the arm's own light over the elbow range, and only
// for modules whose rates are close).
#pragma once

#include <string>
#include <vector>

#include "skinsim/scenario/scenario.h"

namespace skinsim::checks {

// One number of a finding, with its unit ("" for a ratio or a count).
struct FindingValue {
  std::string name;
  double value = 0;
  std::string unit;
};

struct Finding {
  std::string id;         // stable: "poll.unpolled-pair", ...
  std::string component;  // where: "controller.senscon", "hardware.modules[3]", ...
  std::vector<FindingValue> values;
  std::string message;  // one sentence a designer understands
};

// Every finding of `s`, in check order (poll, coverage, vco, adc, planner).
std::vector<Finding> check_consistency(const scenario::Scenario& s);

// The individual checks (the same order), for tests and for callers that want one.
std::vector<Finding> check_poll_table(const scenario::Scenario& s);
std::vector<Finding> check_coverage(const scenario::Scenario& s);
std::vector<Finding> check_vco_rates(const scenario::Scenario& s);
std::vector<Finding> check_adc_lsb(const scenario::Scenario& s);
std::vector<Finding> check_planner_model(const scenario::Scenario& s);

// World check (not a parameter check, so not part of check_consistency nor of `skinsim
// timing`; `skinsim check` runs it): world.sharp-corner, an obstacle corner sharper than
// the skin's rows protect at the run verdict's required clearance (check_corners.cpp).
std::vector<Finding> check_corners(const scenario::Scenario& s);
// The corners of an obstacle's outline that point out (deg, inner angle): 4 x 90 for a
// box, the convex vertices of a polygon, none for a cylinder.
std::vector<double> convex_corner_angles_deg(const models::ObstacleParams& ob);
// The clearance the run verdict requires (m): expect.min_clearance_fraction of the
// following distance, or expect.min_clearance_m if larger.
double required_clearance_m(const scenario::Scenario& s);

// "ID component: message (name = value unit, ...)", one line.
std::string format(const Finding& f);

// The limits the checks use, with their sources (docs/verification.md).
// Capture range of a victim's PLL on foreign light: the interference strength study
// (docs/interference.md, "Lock (capture)") measured locking up to 150 Hz at 18x the lock
// threshold (100 Hz at 181x); two modules within this of each other are "equal rates".
inline constexpr double kVcoCaptureRangeHz = 150.0;
// Foreign light that matters: below the lock threshold the error at equal rates is about
// 30 counts per lock threshold (0.5, 1.6, 5.4, 16.0 counts at 0.018, 0.054, 0.18, 0.54x,
// docs/interference.md): light of 1/30 of the lock threshold costs 1 count.
inline constexpr double kCountsPerLockThreshold = 30.0;
inline constexpr double kForeignLightFloor = 1.0 / kCountsPerLockThreshold;
// Light from which the study saw the victim's PLL pulled or locked (nothing below 0.5x).
inline constexpr double kLockingLight = 0.5;
// Elbow step of the scan for foreign light (the interference docs' pair search used 1 deg).
inline constexpr double kVcoScanStepDeg = 1.0;

}  // namespace skinsim::checks
