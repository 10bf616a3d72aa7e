// ADC code -> distance by the calibration table.
#include "skinsim/controller/range_conversion.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"

namespace skinsim::controller {

// Validates the table and fixes the detection threshold.
RangeCalibration::RangeCalibration(std::vector<double> codes, std::vector<double> distances_m,
                                   int threshold_code, double detect_distance_m)
    : codes_(std::move(codes)), distances_(std::move(distances_m)) {
  // A given table is checked by the schema (keys_controller.cpp), a measured one is made so.
  SKINSIM_INVARIANT(!codes_.empty() && codes_.size() == distances_.size(),
                    "range calibration: equally long, non-empty code and distance tables");
  for (std::size_t i = 0; i < codes_.size(); ++i) {
    SKINSIM_INVARIANT(
        std::isfinite(codes_[i]) && std::isfinite(distances_[i]) && distances_[i] >= 0,
        "range calibration: finite entries, distances >= 0");
    SKINSIM_INVARIANT(i == 0 || (codes_[i] > codes_[i - 1] && distances_[i] > distances_[i - 1]),
                      "range calibration: a strictly increasing table");
  }
  if (threshold_code > 0) {
    threshold_ = threshold_code;
  } else {
    if (!std::isfinite(detect_distance_m) || detect_distance_m < distances_.front())
      throw InputError("range calibration: detection distance below the table");
    // Largest integer code whose table distance is <= the detection distance.
    const double c_max = codes_.back();
    int c = static_cast<int>(std::floor(codes_.front()));
    while (c + 1 <= c_max && table_distance_m(c + 1) <= detect_distance_m) ++c;
    threshold_ = c;
  }
  if (threshold_ < codes_.front())
    throw InputError("range calibration: threshold code " + std::to_string(threshold_) +
                     " below the table's first code");
}

RangeCalibration::RangeCalibration(const SensconParams& p)
    : RangeCalibration(p.calibration_code, p.calibration_distance_m, p.detect_code_threshold,
                       p.detect_distance_m) {}

// Piecewise linear in code, clamped to the table's ends.
double RangeCalibration::table_distance_m(double code) const {
  if (code <= codes_.front()) return distances_.front();
  if (code >= codes_.back()) return distances_.back();
  const auto it = std::upper_bound(codes_.begin(), codes_.end(), code);
  const std::size_t i = static_cast<std::size_t>(it - codes_.begin());
  const double f = (code - codes_[i - 1]) / (codes_[i] - codes_[i - 1]);
  return distances_[i - 1] + f * (distances_[i] - distances_[i - 1]);
}

// Above the threshold there is no obstacle.
std::optional<double> RangeCalibration::distance_m(int code) const {
  if (code > threshold_) return std::nullopt;
  return table_distance_m(code);
}

}  // namespace skinsim::controller
