// The circuit fidelity's two integrators: the Rosenbrock method (default) against CVODE (the
// reference) and against CVODE 1000x tighter, for weak, nominal and strong signals with the
// lamp ripple, at the dim ambient of `skinsim receiver`'s example, with foreign light; and
// the Rosenbrock runs' determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"

namespace hm = skinsim::hardware_models;

namespace {

struct Case {
  const char* name;
  double pulse_x_lock;  // pulse photocurrent in lock thresholds
  double ambient_a;
  double ripple_a;
  bool foreign = false;
};

struct Trace {
  std::vector<double> out, v1, v2;
  std::vector<bool> digital;
  long pulses = 0;
};

// analog out, v1, v2 and digital out every 10 us over 6 ms.
Trace run(hm::ReceiverParams p, const hm::ModuleParams& m, const hm::ReceiverInput& in,
          hm::CircuitSolver solver) {
  p.circuit_solver = solver;
  hm::CircuitReceiver rx(p, m, in);
  Trace r;
  for (int k = 1; k <= 600; ++k) {
    rx.advance_to(10e-6 * k);
    r.out.push_back(rx.analog_out_v());
    r.v1.push_back(rx.v1_v());
    r.v2.push_back(rx.v2_v());
    r.digital.push_back(rx.digital_out());
  }
  r.pulses = rx.pulses_fired();
  return r;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double w = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) w = std::max(w, std::abs(a[i] - b[i]));
  return w;
}

class CircuitSolvers : public ::testing::TestWithParam<Case> {};

TEST_P(CircuitSolvers, RosenbrockAgreesWithCvodeAndItsTightRun) {
  const Case c = GetParam();
  const hm::ModuleParams module;
  const hm::ReceiverParams params = hm::with_calibrated_gain(hm::ReceiverParams{}, module);
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = c.pulse_x_lock * hm::lock_threshold_photocurrent_a(params, module);
  in.ambient_a = c.ambient_a;
  in.ambient_ripple_a = c.ripple_a;
  in.ambient_ripple_hz = 120.0;
  if (c.foreign) {
    // A foreign train at f0 + 300 Hz of the own pulse's amplitude (its edges are restarts).
    for (int k = 0; k < 70; ++k) {
      const double t0 = 30e-6 + k / (module.f0_hz + 300.0);
      in.foreign.push_back({t0, t0 + 5e-6, in.pulse_photocurrent_a});
    }
  }
  const Trace ros = run(params, module, in, hm::CircuitSolver::kRosenbrock);
  const Trace cvode = run(params, module, in, hm::CircuitSolver::kCvode);
  hm::ReceiverParams tight = params;
  tight.rel_tol = 1e-8;
  tight.abs_tol = 1e-11;
  const Trace ref = run(tight, module, in, hm::CircuitSolver::kCvode);
  const double d_cvode = max_diff(ros.out, cvode.out), d_ref = max_diff(ros.out, ref.out);
  const double d_cvode_ref = max_diff(cvode.out, ref.out);
  RecordProperty("rosenbrock_vs_cvode_mv", std::to_string(1e3 * d_cvode));
  RecordProperty("rosenbrock_vs_tight_mv", std::to_string(1e3 * d_ref));
  RecordProperty("cvode_vs_tight_mv", std::to_string(1e3 * d_cvode_ref));
  // The signal is real: analog out moves by far more than the tolerance.
  EXPECT_GT(max_diff(ros.out, std::vector<double>(ros.out.size(), ros.out.front())), 0.05);
  // Within 0.5 mV of the tight run (measured 0.03-0.24 mV; CVODE at its defaults is
  // 0.05-1.7 mV from it) and within 2.5 mV of CVODE (1/8 of an ADC count; the ngspice check
  // allows 10 mV): the difference between the two is mostly CVODE's own error.
  EXPECT_LT(d_ref, 0.5e-3) << c.name;
  EXPECT_LT(d_cvode, 2.5e-3) << c.name;
  EXPECT_LT(d_cvode, d_cvode_ref + 0.5e-3) << c.name;
  EXPECT_LT(max_diff(ros.v1, ref.v1), 2e-5) << c.name;  // 1/5 of a mV at analog out
  EXPECT_LT(max_diff(ros.v2, ref.v2), 2e-5) << c.name;
  EXPECT_EQ(ros.pulses, ref.pulses) << c.name;
  int digital_mismatch = 0;
  for (std::size_t i = 0; i < ros.digital.size(); ++i)
    digital_mismatch += ros.digital[i] != ref.digital[i];
  EXPECT_LE(digital_mismatch, 2) << c.name;  // a comparator edge may move by one sample
}

INSTANTIATE_TEST_SUITE_P(WeakNominalStrong, CircuitSolvers,
                         ::testing::Values(Case{"weak", 1.0, 2e-6, 4e-8},
                                           Case{"nominal", 4.0, 2e-6, 4e-8},
                                           Case{"strong", 16.0, 2e-6, 4e-8},
                                           Case{"saturating", 64.0, 2e-6, 4e-8},
                                           Case{"nominal_10pct_ripple", 4.0, 2e-6, 2e-7},
                                           Case{"dim_ambient_strong", 20.0, 0.2e-6, 4e-9},
                                           Case{"foreign_beat", 4.0, 2e-6, 4e-8, true}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CircuitSolvers, RosenbrockRunsAreBitIdentical) {
  const hm::ModuleParams module;
  const hm::ReceiverParams params = hm::with_calibrated_gain(hm::ReceiverParams{}, module);
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = hm::nominal_photocurrent_a(params, module);
  in.ambient_a = 2e-6;
  in.ambient_ripple_a = 4e-8;
  in.ambient_ripple_hz = 120.0;
  const Trace a = run(params, module, in, hm::CircuitSolver::kRosenbrock);
  const Trace b = run(params, module, in, hm::CircuitSolver::kRosenbrock);
  ASSERT_EQ(a.out.size(), b.out.size());
  EXPECT_EQ(std::memcmp(a.out.data(), b.out.data(), a.out.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.v2.data(), b.v2.data(), a.v2.size() * sizeof(double)), 0);
}

}  // namespace
