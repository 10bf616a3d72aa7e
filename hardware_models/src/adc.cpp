// The ADC's quantiser and sample records (see adc.h for the transfer function).
#include "skinsim/hardware_models/adc.h"

#include <cmath>
#include <string>

#include "skinsim/core/error.h"

namespace skinsim::hardware_models {

Adc::Adc(const AdcParams& p) {
  // The scenario key has this range (keys_hardware.cpp); this guards other callers.
  if (p.bits < 1 || p.bits > kMaxAdcBits)
    throw InputError("adc.bits must be in [1, " + std::to_string(kMaxAdcBits) + "], got " +
                     std::to_string(p.bits));
  if (!(p.vref_v > 0.0) || !std::isfinite(p.vref_v))
    throw InputError("adc.vref_v must be > 0, got " + std::to_string(p.vref_v));
  if (!(p.conversion_s > 0.0) || !std::isfinite(p.conversion_s))
    throw InputError("adc.conversion_s must be > 0, got " + std::to_string(p.conversion_s));
  max_code_ = (1 << p.bits) - 1;
  lsb_v_ = p.vref_v / static_cast<double>(1 << p.bits);
  conversion_ = SimTime::from_seconds(p.conversion_s);
  if (conversion_ <= SimTime::ns(0)) throw InputError("adc.conversion_s is below 1 ns");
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
