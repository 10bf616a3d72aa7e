// The distances the safety budget is made of, from what is configured (issue 16 part 1):
// where the calibrated response of a pair crosses Senscon's detection threshold (the
// detection distance) and where it gives the planner's reference voltage (the following
// distance), for each end of the albedo range the scenario's obstacles span.
#pragma once

#include <string>
#include <vector>

#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::scheduler::timing {

// One end of the albedo range.
struct SensingEnd {
  double albedo = 0;
  double detection_m = 0;  // 0: never detected (the response never reaches the threshold)
  double following_m = 0;  // 0: the reference voltage is never reached
};

struct SensingDistances {
  int threshold_code = 0;      // Senscon's (given, or derived as the run derives it)
  double threshold_v = 0;      // analog out below which the ADC gives <= threshold_code
  double reference_adc_v = 0;  // analog out at which Senscon's Vs equals reference_v
  double threshold_photocurrent_a = 0, reference_photocurrent_a = 0;
  double calibration_albedo = 0;
  bool albedo_from_obstacles = false;  // else the stated default: the calibration albedo
  SensingEnd dark, bright;             // the range's two ends (equal without a range)
  std::string derivation;
};

// The response of the calibration target (white paper, on axis) beyond its strongest point,
// by increasing distance: photocurrent falls, analog out rises (the usable range table).
std::vector<hardware_models::ResponseRow> monotone_response(
    const std::vector<hardware_models::ResponseRow>& table);
// Pulse photocurrent at which the settled analog out crosses `v` (log-linear between rows);
// +inf below the strongest row's analog out, 0 above the farthest row's.
double photocurrent_at_vout(const std::vector<hardware_models::ResponseRow>& rows, double v);
// Largest distance at which the calibration target gives at least `i_a` (log-log between
// rows); 0 when even the strongest row gives less, the last distance when the farthest
// gives more.
double distance_at_photocurrent(const std::vector<hardware_models::ResponseRow>& rows, double i_a);

// From the scenario's own calibration (module 0 at sim.fidelity, seed sim.seed, as a run).
SensingDistances sensing_distances(const scenario::Scenario& sc);
// The same from a given calibration (tests).
SensingDistances sensing_distances(const scenario::Scenario& sc,
                                   const hardware_models::OpticsCalibration& cal);

}  // namespace skinsim::scheduler::timing
