// Interference bench: the victim's reading with the aggressor against its baseline, sample
// by sample (see interference.h).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "skinsim/core/error.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/interference.h"

namespace skinsim::hardware_models {

InterferenceMetrics interference_metrics(const InterferenceResult& r, const AdcParams& adc_params) {
  const VictimTrace& b = r.baseline;
  const VictimTrace& w = r.with_aggressor;
  if (b.t_s.size() != w.t_s.size() || b.t_s.empty())
    throw InputError("interference_metrics: traces of different length");
  const Adc adc(adc_params);
  const double lsb_v = adc.lsb_v();
  InterferenceMetrics m;
  m.samples = static_cast<int>(b.t_s.size());
  double sum_abs = 0.0, sum = 0.0, code_sum = 0.0;
  for (std::size_t i = 0; i < b.t_s.size(); ++i) {
    const double e = (w.analog_out_v[i] - b.analog_out_v[i]) / lsb_v;
    m.error_counts_max = std::max(m.error_counts_max, std::fabs(e));
    sum_abs += std::fabs(e);
    sum += e;
    const int cb = adc.code(b.analog_out_v[i]), cw = adc.code(w.analog_out_v[i]);
    m.code_error_max = std::max(m.code_error_max, std::abs(cw - cb));
    code_sum += cb;
    if (w.digital_out[i] && !b.digital_out[i]) ++m.false_digital;
    if (!w.digital_out[i] && b.digital_out[i]) ++m.missed_digital;
    const bool det_b = b.analog_out_v[i] < r.analog_threshold_v;
    const bool det_w = w.analog_out_v[i] < r.analog_threshold_v;
    if (det_w && !det_b) ++m.false_analog;
    if (!det_w && det_b) ++m.missed_analog;
    m.vco_dev_max_hz = std::max(m.vco_dev_max_hz, std::fabs(w.vco_hz[i] - b.vco_hz[i]));
  }
  m.error_counts_mean_abs = sum_abs / m.samples;
  m.error_counts_mean = sum / m.samples;
  m.baseline_code_mean = code_sum / m.samples;
  m.vco_pull_hz = w.mean_vco_hz - b.mean_vco_hz;
  return m;
}

}  // namespace skinsim::hardware_models
