// One module's receiver on a bench (`skinsim receiver`, skinsim.receiver in Python): a
// constant pulse photocurrent and ambient light (and optionally another module's pulse
// train) for a duration, the outputs sampled at a fixed period (docs/receiver.md).
#pragma once

#include <cstddef>
#include <functional>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/hardware_models/spice_deck.h"

namespace skinsim::hardware_models {

struct ReceiverBenchOptions {
  int module = 0;
  double pulse_a = 0.0, ambient_a = 0.0, ripple_a = 0.0;
  double duration_s = 0.0, sample_period_s = 0.0;
  double foreign_a = 0.0, foreign_hz = 0.0, foreign_delay_s = 0.0;
  double foreign_width_s = -1.0;  // < 0: the module's own pulse width
  Fidelity fidelity = Fidelity::kCircuit;
};

// One sample of the bench's outputs.
struct ReceiverBenchRow {
  double t_s = 0, vout_v = 0, v1_v = 0, v2_v = 0, vco_hz = 0;
  bool digital = false;
};

// What the bench was, besides its rows.
struct ReceiverBench {
  ReceiverCalibration calibration;  // the module's receiver, IC4's gain calibrated
  ReceiverInput input;              // the light (foreign pulses included)
  ForeignTrain train;
  std::size_t foreign_pulses = 0;
  double settled_analog_out_v = 0;  // the output it settles to
};

// Checks the options (InputError with the command line's messages: module, photocurrents,
// duration, at most 5e7 samples, the receiver's values, foreign light at circuit fidelity
// only), calibrates the module's receiver and runs it, giving each sample to `row` in time
// order (rows 0 .. floor(duration / period), inclusive). Polls for SIGINT/SIGTERM.
ReceiverBench run_receiver_bench(const HardwareParams& hw, const ReceiverBenchOptions& o,
                                 const std::function<void(const ReceiverBenchRow&)>& row);

}  // namespace skinsim::hardware_models
