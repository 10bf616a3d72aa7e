// Check 4: Senscon's volts per code (controller.senscon.adc_volts_per_code, Vs = code x
// this) against the ADC's LSB, vref / 2^bits (hardware.adc; adc.h's quantiser): with any
// other value every reading Vs, and so the following distance Rot = Kp (3 - Vs) keeps,
// is off. Compared to 1e-9 relative (the key is meant to be the same number).
#include <cmath>
#include <cstdio>

#include "skinsim/checks/consistency.h"

namespace skinsim::checks {

std::vector<Finding> check_adc_lsb(const scenario::Scenario& s) {
  const auto& adc = s.hardware.adc;
  const double lsb_v = adc.vref_v / std::ldexp(1.0, adc.bits);
  const double used_v = s.controller.senscon.adc_volts_per_code;
  if (std::fabs(used_v - lsb_v) <= 1e-9 * lsb_v) return {};
  Finding f;
  f.id = "adc.lsb-mismatch";
  f.component = "controller.senscon.adc_volts_per_code";
  f.values = {{"adc_volts_per_code", used_v, "V"},
              {"adc_lsb", lsb_v, "V"},
              {"vref", adc.vref_v, "V"},
              {"bits", static_cast<double>(adc.bits), ""}};
  char b[240];
  std::snprintf(b, sizeof b,
                "Senscon converts a code with %.6g V per code but the ADC's LSB is %.6g V / 2^%d "
                "= %.6g V: every reading is scaled by %.4g (analog out 3 V is read as %.3f V)",
                used_v, adc.vref_v, adc.bits, lsb_v, used_v / lsb_v, 3.0 * used_v / lsb_v);
  f.message = b;
  return {f};
}

}  // namespace skinsim::checks
