// Detection and following distances from the calibrated response (timing_sensing.h).
#include "skinsim/scheduler/timing_sensing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "skinsim/core/units.h"
#include "skinsim/scheduler/range_calibration.h"

namespace skinsim::scheduler::timing {
namespace hw = hardware_models;

std::vector<hw::ResponseRow> monotone_response(const std::vector<hw::ResponseRow>& table) {
  // Close in the signal falls again (the spot leaves the detector's cone): only the part
  // beyond the strongest response is a range, as for Senscon's table (range_calibration.h).
  std::size_t strongest = 0;
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].photocurrent_a > table[strongest].photocurrent_a) strongest = i;
  std::vector<hw::ResponseRow> rows;
  for (std::size_t i = strongest; i < table.size(); ++i) {
    const auto& r = table[i];
    if (!(r.photocurrent_a > 0)) break;  // no light beyond: the table's range ends
    if (!rows.empty() && !(r.photocurrent_a < rows.back().photocurrent_a)) continue;
    rows.push_back(r);
  }
  return rows;
}

double photocurrent_at_vout(const std::vector<hw::ResponseRow>& rows, double v) {
  if (rows.empty()) return 0;
  if (v <= rows.front().vout_v) return std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto &a = rows[i - 1], &b = rows[i];
    if (v > b.vout_v) continue;
    if (!(b.vout_v > a.vout_v)) return b.photocurrent_a;
    const double f = (v - a.vout_v) / (b.vout_v - a.vout_v);
    return std::exp(std::log(a.photocurrent_a) + f * std::log(b.photocurrent_a / a.photocurrent_a));
  }
  return 0;  // beyond the farthest row the output does not reach v: any light does
}

double distance_at_photocurrent(const std::vector<hw::ResponseRow>& rows, double i_a) {
  if (rows.empty() || !(i_a <= rows.front().photocurrent_a)) return 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto &a = rows[i - 1], &b = rows[i];
    if (i_a < b.photocurrent_a) continue;
    const double f =
        std::log(i_a / a.photocurrent_a) / std::log(b.photocurrent_a / a.photocurrent_a);
    return std::exp(std::log(a.distance_m) + f * std::log(b.distance_m / a.distance_m));
  }
  return rows.back().distance_m;
}

SensingDistances sensing_distances(const scenario::Scenario& sc, const hw::OpticsCalibration& cal) {
  SensingDistances s;
  const auto& sp = sc.controller.senscon;
  // The threshold exactly as the run's Senscon derives it (or the scenario gives it).
  s.threshold_code = cosim::range_calibration_from(
                         cal, sp, units::in_to_m(sc.hardware.optics.detection_distance_in))
                         .threshold_code();
  const double lsb_v = sc.hardware.adc.vref_v / static_cast<double>(1 << sc.hardware.adc.bits);
  // code = floor(v / LSB + 1/2) <= threshold  <=>  v < (threshold + 1/2) LSB.
  s.threshold_v = (s.threshold_code + 0.5) * lsb_v;
  // The planner follows where Vs = code x Senscon's volts per code = reference_v.
  s.reference_adc_v = sc.controller.planner.reference_v / sp.adc_volts_per_code * lsb_v;
  const auto rows = monotone_response(cal.range_table);
  s.threshold_photocurrent_a = photocurrent_at_vout(rows, s.threshold_v);
  s.reference_photocurrent_a = photocurrent_at_vout(rows, s.reference_adc_v);
  s.calibration_albedo = sc.hardware.optics.calibration_albedo;
  double lo = s.calibration_albedo, hi = s.calibration_albedo;
  for (const auto& o : sc.world.obstacles) {
    if (!s.albedo_from_obstacles) lo = hi = o.albedo;
    s.albedo_from_obstacles = true;
    lo = std::min(lo, o.albedo);
    hi = std::max(hi, o.albedo);
  }
  // Light is proportional to albedo: an obstacle of albedo a gives the calibration target's
  // photocurrent x a / calibration albedo at every distance.
  auto end = [&](double a) {
    SensingEnd e;
    e.albedo = a;
    const double k = a > 0 ? s.calibration_albedo / a : std::numeric_limits<double>::infinity();
    e.detection_m = distance_at_photocurrent(rows, s.threshold_photocurrent_a * k);
    e.following_m = distance_at_photocurrent(rows, s.reference_photocurrent_a * k);
    return e;
  };
  s.dark = end(lo);
  s.bright = end(hi);
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "Senscon threshold code %d: analog out < %.4f V, pulse photocurrent >= %.4g nA of "
      "the calibration target (%.3g albedo, on axis); reference %.3g V (Vs = code x "
      "%.4g V): analog out %.4f V, photocurrent %.4g nA\n"
      "albedo %.3g..%.3g (%s): detection %.2f..%.2f mm, following %.2f..%.2f mm "
      "(light proportional to albedo; distances interpolated log-log in the range table)",
      s.threshold_code, s.threshold_v, s.threshold_photocurrent_a * 1e9, s.calibration_albedo,
      sc.controller.planner.reference_v, sp.adc_volts_per_code, s.reference_adc_v,
      s.reference_photocurrent_a * 1e9, lo, hi,
      s.albedo_from_obstacles ? "the scenario's obstacles" : "no obstacles: the calibration albedo",
      s.dark.detection_m * 1e3, s.bright.detection_m * 1e3, s.dark.following_m * 1e3,
      s.bright.following_m * 1e3);
  s.derivation = buf;
  return s;
}

SensingDistances sensing_distances(const scenario::Scenario& sc) {
  return sensing_distances(sc, hw::calibrate_optics(sc.hardware, 0, sc.sim.fidelity, sc.sim.seed));
}

}  // namespace skinsim::scheduler::timing
