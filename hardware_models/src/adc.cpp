// The ADC's quantiser and sample records (see adc.h for the transfer function).
#include "skinsim/hardware_models/adc.h"

#include <cmath>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"

namespace skinsim::hardware_models {

Adc::Adc(const AdcParams& p) {
  // What the schema guarantees (keys_hardware.cpp).
  SKINSIM_INVARIANT(p.bits >= 1 && p.bits <= kMaxAdcBits, "adc.bits in [1, kMaxAdcBits]");
  SKINSIM_INVARIANT(p.vref_v > 0.0 && std::isfinite(p.vref_v), "adc.vref_v > 0");
  SKINSIM_INVARIANT(p.conversion_s >= 1e-9 && std::isfinite(p.conversion_s),
                    "adc.conversion_s >= 1 ns");
  max_code_ = (1 << p.bits) - 1;
  lsb_v_ = p.vref_v / static_cast<double>(1 << p.bits);
  conversion_ = SimTime::from_seconds(p.conversion_s);
}

int Adc::code(double v) const {
  if (std::isnan(v)) throw InputError("ADC input is NaN");
  const double k = std::floor(v / lsb_v_ + 0.5);
  if (k <= 0.0) return 0;
  if (k >= max_code_) return max_code_;
  return static_cast<int>(k);
}

AdcSample Adc::sample(SimTime t, int module, int pair, double voltage_v, double settled_v) const {
  AdcSample s;
  s.time = t;
  s.ready = t + conversion_;
  s.module = module;
  s.pair = pair;
  s.voltage_v = voltage_v;
  s.settled_v = settled_v;
  s.code = code(voltage_v);
  s.settled_code = code(settled_v);
  s.error_counts = (voltage_v - settled_v) / lsb_v_;
  return s;
}

}  // namespace skinsim::hardware_models
