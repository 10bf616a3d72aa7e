// Outside reference: the ngspice deck of the bench against the circuit model, analog out
// compared at the sample instants for a weak, a nominal and a strong signal.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/spice_deck.h"
#include "spice_run.h"

namespace hm = skinsim::hardware_models;

namespace {

class SpiceReference : public ::testing::TestWithParam<double> {};

TEST_P(SpiceReference, AnalogOutWithin10mVAtSampleInstants) {
  if (!spice_test::ngspice_on_path()) GTEST_SKIP() << "ngspice is not on PATH";
  const hm::ModuleParams module;
  const hm::ReceiverParams params = hm::with_calibrated_gain(hm::ReceiverParams{}, module);
  const double lock_a = hm::lock_threshold_photocurrent_a(params, module);
  hm::SpiceBench bench;
  bench.input.pulse_photocurrent_a = GetParam() * lock_a;
  bench.input.ambient_a = params.calibration_ambient_a;
  bench.duration_s = 2e-3;
  const auto dir = spice_test::scratch_dir(std::to_string(static_cast<int>(GetParam() * 100)));
  spice_test::Wave spice;
  ASSERT_EQ(spice_test::run_ngspice(params, module, bench, dir, spice), 0)
      << "ngspice failed, see " << dir / "ngspice.log";
  ASSERT_GT(spice.t.size(), 1000u);
  ASSERT_NEAR(spice.t.back(), bench.duration_s, 1e-7);

  // Both integrators: the default (Rosenbrock) and the reference (CVODE).
  for (const hm::CircuitSolver solver :
       {hm::CircuitSolver::kRosenbrock, hm::CircuitSolver::kCvode}) {
    hm::ReceiverParams p = params;
    p.circuit_solver = solver;
    const std::string name(skinsim::name_of(hm::kCircuitSolverNames, solver));
    hm::CircuitReceiver rx(p, module, bench.input);
    double worst = 0.0, worst_t = 0.0;
    // Both start in the same DC operating point (the deck's .ic, with linear junction
    // capacitors): compare the whole run, every 50 us, start-up transient included.
    for (int k = 1; k <= 40; ++k) {
      const double t = 50e-6 * k;
      rx.advance_to(t);
      const double d = rx.analog_out_v() - spice.at(t);
      if (std::abs(d) > worst) {
        worst = std::abs(d);
        worst_t = t;
      }
      EXPECT_NEAR(rx.analog_out_v(), spice.at(t), 0.010) << name << ", t = " << t;
    }
    RecordProperty(name + "_worst_abs_diff_v", std::to_string(worst));
    RecordProperty(name + "_worst_at_s", std::to_string(worst_t));
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);  // kept for inspection otherwise
}

INSTANTIATE_TEST_SUITE_P(WeakNominalStrong, SpiceReference, ::testing::Values(1.0, 4.0, 16.0));

}  // namespace
