// The receiver used from several threads at once on different instances (as a study
// runner does): calibrations and circuit runs in parallel must give bit-identical results
// to the same runs made one after another (nothing is shared between them).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "skinsim/hardware_models/receiver.h"

namespace hm = skinsim::hardware_models;

namespace {

// One case: calibrate, run 1 ms of circuit, report analog out
// every 100 us and the IC4 gain.
struct CaseResult {
  double gain = 0.0;
  std::vector<double> out_v;
};
CaseResult run_case(double f0_hz, double pulse_factor) {
  hm::ModuleParams m;
  m.f0_hz = f0_hz;
  const hm::ReceiverParams p = hm::with_calibrated_gain(hm::ReceiverParams{}, m);
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = pulse_factor * hm::lock_threshold_photocurrent_a(p, m);
  in.ambient_a = p.calibration_ambient_a;
  auto rx = hm::make_receiver(p, m, hm::Fidelity::kCircuit, in);
  CaseResult r;
  r.gain = p.out_gain;
  for (int k = 1; k <= 10; ++k) {
    rx->advance_to(1e-4 * k);
    r.out_v.push_back(rx->analog_out_v());
  }
  return r;
}

}  // namespace

TEST(ReceiverThreads, ParallelCasesMatchSequentialRunsBitForBit) {
  // Two parameter sets shared by four threads: two threads calibrate each set at once.
  const std::vector<double> f0 = {9.6e3, 10.8e3, 9.6e3, 10.8e3};
  const std::vector<double> factor = {2.0, 3.0, 5.0, 1.5};
  std::vector<CaseResult> parallel(f0.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < f0.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = run_case(f0[i], factor[i]); });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < f0.size(); ++i) {
    const CaseResult sequential = run_case(f0[i], factor[i]);
    EXPECT_EQ(parallel[i].gain, sequential.gain) << "case " << i;
    ASSERT_EQ(parallel[i].out_v.size(), sequential.out_v.size());
    for (std::size_t k = 0; k < sequential.out_v.size(); ++k)
      EXPECT_EQ(parallel[i].out_v[k], sequential.out_v[k]) << "case " << i << " sample " << k;
  }
  EXPECT_EQ(parallel[0].gain, parallel[2].gain);  // same parameters, same calibration
}
