// settled_analog_out_v(model, input) (receiver_model.h) is what a receiver made from the
// model reports, bit for bit, at both fidelities, across the range table's photocurrents
// and with ambient ripple.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "skinsim/hardware_models/receiver_model.h"

namespace hm = skinsim::hardware_models;

TEST(ReceiverSettled, WithoutAReceiverIsWhatTheReceiverReports) {
  hm::ReceiverParams p;
  // Loose: the test compares two routes to one value, not accuracy (10x the defaults; at
  // 100x CVODE diverges at an ambient the tables' refinement probes).
  p.rel_tol = 1e-4;
  p.abs_tol = 1e-6;
  const hm::ModuleParams m;
  for (hm::Fidelity f : {hm::Fidelity::kCircuit, hm::Fidelity::kEnvelope}) {
    // Tables that reach the brightest input (4 uA: 91x lock, beyond the base 64x).
    const hm::ReceiverModel model = hm::compile_receiver(p, m, f, 0, 4e-6);
    for (double pulse_a : {0.0, 1e-9, 3e-8, 1.2e-7, 5e-7, 4e-6}) {
      for (double ripple_a : {0.0, 0.2e-6}) {
        hm::ReceiverInput in;
        in.pulse_photocurrent_a = pulse_a;
        in.ambient_a = 2e-6;
        in.ambient_ripple_a = ripple_a;
        in.ambient_ripple_hz = 120.0;
        const double direct = hm::settled_analog_out_v(model, in);
        const double made = hm::make_receiver(model, in)->settled_analog_out_v();
        EXPECT_EQ(std::bit_cast<std::uint64_t>(direct), std::bit_cast<std::uint64_t>(made))
            << hm::fidelity_name(f) << " pulse " << pulse_a << " ripple " << ripple_a;
      }
    }
  }
}
