// The immutable part of one module's receiver (the model of the model/data split,
// docs/architecture.md): what a run's receivers share read-only, and the calibration that
// fills it in.
#pragma once

#include <memory>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/receiver.h"

namespace skinsim::hardware_models {

namespace envelope {
struct EnvelopeTables;
}

// The parameters with IC4's gain filled in, the module, the fidelity and the envelope
// calibration tables (the envelope's dynamics and both fidelities' settled output). Built
// once by compile_receiver and shared by every receiver made from it; a receiver's state
// is its own.
struct ReceiverModel {
  ReceiverParams params;
  ModuleParams module;
  Fidelity fidelity = Fidelity::kEnvelope;
  std::shared_ptr<const envelope::EnvelopeTables> tables;
};

// Validates the parameters (InputError), calibrates out_gain == 0 (with_calibrated_gain)
// and loads or builds the tables (envelope::load_tables), their ambient grid reaching
// max_ambient_a, their pulse grid max_pulse_a.
ReceiverModel compile_receiver(const ReceiverParams& params, const ModuleParams& module,
                               Fidelity fidelity, double max_ambient_a = 0, double max_pulse_a = 0);

// A receiver of `model` at t = 0 with `initial` as its input (see make_receiver).
std::unique_ptr<Receiver> make_receiver(const ReceiverModel& model,
                                        const ReceiverInput& initial = {});

// What make_receiver(model, input)->settled_analog_out_v() returns, bit for bit, without
// making the receiver (a circuit receiver's DC operating point alone is about 1 M
// instructions; the range table needs 63 of them per compile).
double settled_analog_out_v(const ReceiverModel& model, const ReceiverInput& input);

// lock_threshold_photocurrent_a, nominal_photocurrent_a and with_calibrated_gain from one
// lock-threshold bisection (the functions keep nothing: a caller needing a value again
// keeps it).
struct ReceiverCalibration {
  double lock_threshold_a = 0.0;
  double nominal_photocurrent_a = 0.0;
  ReceiverParams params;  // out_gain filled in
};
ReceiverCalibration calibrate_receiver(const ReceiverParams& params,
                                       const ModuleParams& module = {});

}  // namespace skinsim::hardware_models
