// The receiver bench as an ngspice netlist: the same blocks as the circuit model, with
// the phototransistor as ngspice's own BJT (Ebers-Moll: Gummel-Poon with no high-level
// effects) with its constant junction capacitances as linear capacitors, the other
// blocks as behavioural B-sources, the VCO as an integrator of its frequency with
// sgn(sin), sgn(cos) references, and the one-shot as "a whole-cycle phase crossing within
// the last pulse_width", the phase pulse_width ago coming from a matched delay line. Both
// simulators start from the same DC operating point (.ic with UIC). A small maximum time
// step keeps every pulse resolved.
// Foreign light (another module's LED) is a current source in parallel with the
// photocurrent injection: a PULSE source for a periodic train, a PWL source for an
// arbitrary ForeignPulse list; their corners are ngspice breakpoints.
#pragma once

#include <string>
#include <vector>

#include "skinsim/hardware_models/receiver.h"

namespace skinsim::hardware_models {

// A periodic foreign pulse train: amplitude_a flows in [delay_s + k / frequency_hz,
// delay_s + k / frequency_hz + width_s) for k = 0, 1, ... (amplitude 0: no train).
struct ForeignTrain {
  double amplitude_a = 0.0;
  double frequency_hz = 0.0;
  double delay_s = 0.0;
  double width_s = 5e-6;
};

struct SpiceBench {
  // Constant over the run; input.foreign is written as a PWL source.
  ReceiverInput input;
  // Written as a PULSE source, in addition to input.foreign (do not give the same light
  // in both). The circuit model sees it as foreign_train_pulses(train, duration_s).
  ForeignTrain foreign_train;
  double duration_s = 2e-3;
  double max_step_s = 10e-9;  // ngspice's maximum internal step
  std::string output_file;    // wrdata target: columns time, analog out, v1, v2
};

// Rise and fall time of the foreign-light sources in the deck: each ramp starts at the
// edge, so a pulse carries exactly amplitude * width of charge, 0.5 ns late.
inline constexpr double kSpiceForeignEdgeS = 1e-9;

// Throws InputError unless the train is physical: amplitude >= 0, and when it is > 0
// frequency > 0, delay >= 0, and kSpiceForeignEdgeS < width < period - kSpiceForeignEdgeS.
void validate_foreign_train(const ForeignTrain& train);

// The train's pulses that start before end_s, as the circuit model's ForeignPulse list
// (empty for amplitude 0). Validates the train.
std::vector<ForeignPulse> foreign_train_pulses(const ForeignTrain& train, double end_s);

// The netlist text; params must have out_gain set (see with_calibrated_gain).
std::string spice_deck(const ReceiverParams& params, const ModuleParams& module,
                       const SpiceBench& bench);

}  // namespace skinsim::hardware_models
