// The receiver bench (receiver_bench.h).
#include "skinsim/hardware_models/receiver_bench.h"

#include <cmath>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"

namespace skinsim::hardware_models {

ReceiverBench run_receiver_bench(const HardwareParams& hw, const ReceiverBenchOptions& o,
                                 const std::function<void(const ReceiverBenchRow&)>& row) {
  if (o.module < 0 || o.module >= static_cast<int>(hw.modules.size()))
    throw InputError("receiver: --module must be in [0, " + std::to_string(hw.modules.size()) +
                     ")");
  for (double v : {o.pulse_a, o.ambient_a, o.ripple_a})
    if (!(v >= 0.0) || !std::isfinite(v))
      throw InputError("receiver: photocurrents must be >= 0 and finite");
  if (!(o.duration_s > 0.0) || !(o.sample_period_s > 0.0) || !std::isfinite(o.duration_s))
    throw InputError("receiver: --duration-s and --sample-period-s must be positive");
  const double samples = std::floor(o.duration_s / o.sample_period_s + 1e-9);
  if (samples > 5e7) throw InputError("receiver: more than 5e7 samples requested");
  const auto& module = hw.modules[static_cast<std::size_t>(o.module)];
  validate_receiver_params(hw.receiver, module);
  ReceiverBench bench;
  bench.calibration = calibrate_receiver(hw.receiver, module);
  const ReceiverParams& params = bench.calibration.params;
  ForeignTrain& train = bench.train;
  train.amplitude_a = o.foreign_a;
  train.frequency_hz = o.foreign_hz;
  train.delay_s = o.foreign_delay_s;
  train.width_s = o.foreign_width_s < 0.0 ? params.pulse_width_s : o.foreign_width_s;
  if (train.amplitude_a > 0.0 && o.fidelity != Fidelity::kCircuit)
    throw InputError("receiver: foreign light needs --fidelity circuit");
  const auto foreign = foreign_train_pulses(train, o.duration_s);
  bench.foreign_pulses = foreign.size();

  ReceiverInput& in = bench.input;
  in.pulse_photocurrent_a = o.pulse_a;
  in.ambient_a = o.ambient_a;
  in.ambient_ripple_a = o.ripple_a;
  in.ambient_ripple_hz = hw.optics.ambient_ripple_hz;
  in.foreign = foreign;
  auto rx = make_receiver(params, module, o.fidelity, in);
  const long n = static_cast<long>(samples);
  for (long k = 0; k <= n; ++k) {
    if ((k & 4095) == 0) throw_if_interrupted();
    const double t = static_cast<double>(k) * o.sample_period_s;
    rx->advance_to(t);
    row({t, rx->analog_out_v(), rx->v1_v(), rx->v2_v(), rx->vco_hz(), rx->digital_out()});
  }
  bench.settled_analog_out_v = rx->settled_analog_out_v();
  return bench;
}

}  // namespace skinsim::hardware_models
