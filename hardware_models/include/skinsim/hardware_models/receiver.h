// One sensor module's receive chain (SYSTEM.md section 5): phototransistor, load,
// high-pass, amplifier, limiter, PLL (VCO, one-shot, loop filter), quadrature detector,
// output stage IC4 and the digital comparator. Two fidelities behind one interface:
//   "circuit"  - the waveform-resolving ODE model integrated by CVODE;
//   "envelope" - settled output and settling dynamics calibrated from circuit runs.
// Inputs are piecewise constant between set_input() calls (the 120 Hz ripple is a known
// smooth function of time). Times are seconds from the start of the run.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"

namespace skinsim::hardware_models {

// Light from another module's LED: photocurrent amplitude_a flows in [start_s, end_s).
struct ForeignPulse {
  double start_s = 0.0, end_s = 0.0;
  double amplitude_a = 0.0;
};

// What the phototransistor sees.
struct ReceiverInput {
  double pulse_photocurrent_a = 0.0;  // added while this module's own LED is on
  double ambient_a = 0.0;             // DC ambient photocurrent
  double ambient_ripple_a = 0.0;      // amplitude of the ambient ripple, sin(2 pi f t)
  double ambient_ripple_hz = 120.0;
  std::vector<ForeignPulse> foreign;  // by start_s; overlapping pulses add (circuit only)
};

// Parses "circuit" / "envelope" (a command-line option); throws InputError otherwise.
Fidelity parse_fidelity(const std::string& name);
const char* fidelity_name(Fidelity f);

class Receiver {
 public:
  virtual ~Receiver() = default;
  // New input from the current time on (a pair switch, an ambient change, ...).
  virtual void set_input(const ReceiverInput& input) = 0;
  // Advances the model to exactly t_s (>= time()).
  virtual void advance_to(double t_s) = 0;
  virtual double time_s() const = 0;
  virtual double analog_out_v() const = 0;
  virtual bool digital_out() const = 0;
  virtual double vco_hz() const = 0;
  virtual double v1_v() const = 0;
  virtual double v2_v() const = 0;
  // The value analog out would settle to if the present input stayed (no ripple).
  virtual double settled_analog_out_v() const = 0;
  // The VCO's free-running rate from now on: the module's f0 plus `offset_hz` (a drifting
  // VCO, docs/faults.md). The envelope model has no VCO and ignores it.
  virtual void set_vco_offset_hz(double offset_hz) { (void)offset_hz; }
  // An independent copy of this receiver in its present state and input (the co-simulation's
  // held-input reference, docs/timing.md).
  virtual std::unique_ptr<Receiver> clone() const = 0;
};

// Builds a receiver at t = 0 with `initial` as its input: the circuit starts in the DC
// operating point of the initial ambient with v1, v2 at their quiescent levels, the
// envelope settled for no signal (its tables reach the initial input's light, so a later
// input beyond it is refused). params.out_gain == 0 is calibrated first
// (with_calibrated_gain). Asserts validate_receiver_params.
std::unique_ptr<Receiver> make_receiver(const ReceiverParams& params, const ModuleParams& module,
                                        Fidelity fidelity, const ReceiverInput& initial = {});

// Asserts what the schema guarantees of the receiver and module parameters (InternalError
// naming the first that breaks it).
void validate_receiver_params(const ReceiverParams& params, const ModuleParams& module);

// The comparator threshold on v1 - v1_quiescent: the v1 rise an in-phase sine of
// lock_input_vrms at the detector input gives (R3 gm 2 sqrt2/pi Vrms).
double digital_threshold_v(const ReceiverParams& params);

// Smallest pulse photocurrent whose settled v1 reaches the comparator threshold under
// params.calibration_ambient_a, found by bisection over circuit runs (nothing is kept: a
// caller needing it again keeps the value, see calibrate_receiver in receiver_model.h).
double lock_threshold_photocurrent_a(const ReceiverParams& params, const ModuleParams& module = {});

// The IC4 gain for which the settled analog out is 3 V at nominal_photocurrent_a (under
// params.calibration_ambient_a); params.out_gain is ignored.
double calibrate_output_gain(const ReceiverParams& params, double nominal_photocurrent_a,
                             const ModuleParams& module = {});

// The nominal photocurrent used when out_gain == 0: params.nominal_photocurrent_a, or
// 4x the lock threshold (1/d^2 from 5 in to 2.5 in) when that is 0.
double nominal_photocurrent_a(const ReceiverParams& params, const ModuleParams& module = {});

// params with out_gain filled in (unchanged when already non-zero).
ReceiverParams with_calibrated_gain(const ReceiverParams& params, const ModuleParams& module = {});

}  // namespace skinsim::hardware_models
