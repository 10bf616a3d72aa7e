// The `envelope` fidelity and the circuit calibration it is built from.
#pragma once

#include <memory>
#include <vector>

#include "skinsim/hardware_models/receiver.h"

namespace skinsim::hardware_models::envelope {

struct EnvelopeTables;

// Periodic steady state of the circuit for constant inputs (no ripple), averaged over
// whole VCO cycles after settling.
struct CircuitSteadyState {
  double v1_mean_v = 0.0, v2_mean_v = 0.0, vco_hz = 0.0;
  double analog_out_v = 0.0;  // the clamped IC4 output of the mean v1
};
CircuitSteadyState circuit_steady_state(const ReceiverParams& params, const ModuleParams& module,
                                        double pulse_photocurrent_a, double ambient_a);

// Settled analog out of a receiver with `params` from its calibrated envelope tables.
double settled_analog_out_v(const EnvelopeTables& tables, const ReceiverParams& params,
                            double pulse_photocurrent_a, double ambient_a);

// An envelope receiver driven by `tables` (those of params and module).
std::unique_ptr<Receiver> make_envelope_receiver(const ReceiverParams& params,
                                                 const ModuleParams& module,
                                                 std::shared_ptr<const EnvelopeTables> tables);

}  // namespace skinsim::hardware_models::envelope
