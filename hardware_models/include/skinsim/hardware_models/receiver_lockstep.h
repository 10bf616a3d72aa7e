// Circuit receivers whose LEDs light each other's detectors (modules facing each other, or
// one obstacle in front of two of them), advanced to a common time so that each sees the
// others' pulses at their actual firing times (docs/interference.md, "In the
// co-simulation").
//
// Light travels instantly, so a module's one-shot depends on the others' and theirs on it.
// The lockstep breaks the cycle without approximation: a VCO runs at most at f0 (1 +
// vco_clamp), so from its phase now a module cannot fire before
// CircuitReceiver::earliest_next_fire_s(), and until then its light is known (its logged
// pulses). Each receiver is advanced to the earliest such instant of the modules lighting
// it, in module order, until all reach the end. A receiver lit by nobody goes to the end in
// one step. The only inexactness: the earliest instant is never less than 1 ns ahead, so a
// pulse fired within 1 ns of a module's last step reaches the others up to 1 ns late.
#pragma once

#include <vector>

#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"

namespace skinsim::hardware_models {

struct LitGroup {
  std::vector<CircuitReceiver*> receivers;  // pulse logs on
  // foreign_a[v][a]: the photocurrent in v's detector while a's LED is on (0: none).
  std::vector<std::vector<double>> foreign_a;
  std::vector<ReceiverInput> base;  // each receiver's input without foreign light
};

// Receiver v's input at its present time: its base input and every logged pulse of the
// others that lights it and has not ended (module order, then firing order).
ReceiverInput lit_input(const LitGroup& g, std::size_t v);

// Advances every receiver of the group to t_end_s (see the file comment), then drops the
// logged pulses that ended by then.
void advance_lit_together(const LitGroup& g, double t_end_s);

}  // namespace skinsim::hardware_models
