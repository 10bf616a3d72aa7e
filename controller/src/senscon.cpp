// Senscon: one ADC byte -> one shared-memory record.
#include "skinsim/controller/senscon.h"

#include <string>

#include "skinsim/controller/self_view.h"
#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"

namespace skinsim::controller {

Senscon::Senscon(const SensconParams& p, const PlannerParams& arm, SensorMap map,
                 RangeCalibration calibration)
    : p_(p), arm_(arm), map_(std::move(map)), cal_(std::move(calibration)) {
  validate_sensor_map(map_, arm_);
  SKINSIM_INVARIANT(p_.adc_volts_per_code > 0, "senscon.adc_volts_per_code > 0");
}

// Range, type and tangent of one pair.
PairRecord Senscon::process(const PollEntry& entry, int code,
                            const Eigen::Vector2d& theta_rad) const {
  if (code < 0 || code > 255) throw InputError("senscon: ADC code " + std::to_string(code));
  if (entry.module < 0 || entry.module >= kModules || entry.pair < 0 ||
      entry.pair >= kPairsPerModule)
    throw InputError("senscon: poll entry out of range");
  const SensorSite& site = map_[static_cast<std::size_t>(pair_index(entry.module, entry.pair))];
  PairRecord r;
  r.module = entry.module;
  r.pair = entry.pair;
  r.code = code;
  r.vs_v = code * p_.adc_volts_per_code;
  r.theta_rad = theta_rad;
  const auto d = cal_.distance_m(code);
  r.sensing = d.has_value();
  if (!r.sensing) return r;
  if (sees_own_arm(site, theta_rad, arm_)) {  // the arm itself, not an obstacle
    r.sensing = false;
    r.self_view = true;
    return r;
  }
  r.distance_m = *d;
  r.type = contact_type_of(site.link);
  r.tangent = contact_tangent(site, theta_rad, arm_);
  return r;
}

void Senscon::process_and_write(const PollEntry& entry, int code, const Eigen::Vector2d& theta_rad,
                                SimTime t, SharedMemory& mem) const {
  mem.write(pair_index(entry.module, entry.pair), process(entry, code, theta_rad), t);
}

}  // namespace skinsim::controller
