// Circuit receivers lighting each other (receiver_lockstep.h), against independent
// references: one-way light must give what the interference bench's own implementation
// gives (the aggressor run alone, its firing times located from its phase, then the victim
// run with that train); the group's module order must not matter; no light must change
// nothing; the lockstep's look-ahead must be a true lower bound of the next firing; a VCO
// offset must be a receiver built at that rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/receiver_lockstep.h"

namespace hm = skinsim::hardware_models;

namespace {

constexpr double kLsbV = 5.0 / 256.0;

// Reference parameters with a fixed IC4 gain (no calibration runs needed).
hm::ReceiverParams params() {
  hm::ReceiverParams p;
  p.out_gain = 114.0;
  return p;
}

hm::ReceiverInput lit(double pulse_a) {
  hm::ReceiverInput in;
  in.pulse_photocurrent_a = pulse_a;
  in.ambient_a = params().calibration_ambient_a;
  return in;
}

hm::ModuleParams module(double f0_hz, double phase0) {
  hm::ModuleParams m;
  m.f0_hz = f0_hz;
  m.phase0 = phase0;
  return m;
}

std::vector<double> instants(double from_s, double to_s, double step_s) {
  std::vector<double> t;
  for (int k = 0; from_s + k * step_s <= to_s + 1e-12; ++k) t.push_back(from_s + k * step_s);
  return t;
}

// Two receivers (victim 0, aggressor 1) advanced together, victim's analog out at `t_s`.
std::vector<double> lockstep_victim(const hm::ModuleParams& mv, const hm::ReceiverInput& iv,
                                    const hm::ModuleParams& ma, const hm::ReceiverInput& ia,
                                    double a_to_v, double v_to_a, const std::vector<double>& t_s) {
  hm::CircuitReceiver v(params(), mv, iv), a(params(), ma, ia);
  v.set_pulse_log(true);
  a.set_pulse_log(true);
  const hm::LitGroup g{{&v, &a}, {{0.0, a_to_v}, {v_to_a, 0.0}}, {iv, ia}};
  std::vector<double> out;
  for (double t : t_s) {
    hm::advance_lit_together(g, t);
    out.push_back(v.analog_out_v());
  }
  return out;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// The bench's implementation: the aggressor alone, its train, then the victim with it.
std::vector<double> bench_victim(const hm::ModuleParams& mv, hm::ReceiverInput iv,
                                 const hm::ModuleParams& ma, const hm::ReceiverInput& ia,
                                 double a_to_v, const std::vector<double>& t_s) {
  for (double t : hm::circuit_pulse_times_s(params(), ma, ia, t_s.back()))
    iv.foreign.push_back({t, t + params().pulse_width_s, a_to_v});
  return hm::circuit_victim_trace(params(), mv, iv, t_s).analog_out_v;
}

}  // namespace

// One-way light at rates inside the capture range (50 Hz apart) and 1.2 kHz apart: the
// lockstep's victim follows the bench's within 0.05 count (1 mV) at every 50 us sample over
// 8 ms (measured 0.0014 and 0.0054), while the light itself moves it by more than 10 counts
// (59 and 42).
TEST(ReceiverLockstep, OneWayLightMatchesTheBenchTrain) {
  const hm::ReceiverInput iv = lit(2.0e-7), ia = lit(1.0e-7);
  const std::vector<double> t_s = instants(0.5e-3, 8e-3, 50e-6);
  for (double df : {50.0, 1200.0}) {
    const hm::ModuleParams mv = module(9000.0, 0.0), ma = module(9000.0 + df, 0.37);
    const double foreign_a = 1.0e-7;  // about twice the lock threshold
    const std::vector<double> step = lockstep_victim(mv, iv, ma, ia, foreign_a, 0.0, t_s);
    const std::vector<double> bench = bench_victim(mv, iv, ma, ia, foreign_a, t_s);
    const std::vector<double> dark = bench_victim(mv, iv, ma, ia, 0.0, t_s);
    EXPECT_LT(max_diff(step, bench) / kLsbV, 0.05) << "df " << df;
    EXPECT_GT(max_diff(bench, dark) / kLsbV, 10.0) << "df " << df;
  }
}

// Light both ways: the result does not depend on which receiver the group lists first
// (within the solver's tolerance: 0.05 count, measured 0.0012), and differs from one-way
// light (the victim's light does pull the aggressor: 6.3 counts measured).
TEST(ReceiverLockstep, MutualLightDoesNotDependOnTheOrder) {
  const hm::ReceiverInput iv = lit(2.0e-7), ia = lit(1.0e-7);
  const hm::ModuleParams mv = module(9000.0, 0.0), ma = module(9040.0, 0.6);
  const std::vector<double> t_s = instants(0.5e-3, 6e-3, 50e-6);
  const double amp = 1.5e-7;
  const std::vector<double> vfirst = lockstep_victim(mv, iv, ma, ia, amp, amp, t_s);
  // The same pair listed the other way round: the victim second.
  hm::CircuitReceiver v(params(), mv, iv), a(params(), ma, ia);
  v.set_pulse_log(true);
  a.set_pulse_log(true);
  const hm::LitGroup g{{&a, &v}, {{0.0, amp}, {amp, 0.0}}, {ia, iv}};
  std::vector<double> vsecond;
  for (double t : t_s) {
    hm::advance_lit_together(g, t);
    vsecond.push_back(v.analog_out_v());
  }
  EXPECT_LT(max_diff(vfirst, vsecond) / kLsbV, 0.05);
  const std::vector<double> one_way = lockstep_victim(mv, iv, ma, ia, amp, 0.0, t_s);
  EXPECT_GT(max_diff(vfirst, one_way) / kLsbV, 2.0);
}

// No light between them: each receiver is advanced exactly as alone (bit for bit).
TEST(ReceiverLockstep, NoLightChangesNothing) {
  const hm::ReceiverInput iv = lit(2.0e-7), ia = lit(1.0e-7);
  const hm::ModuleParams mv = module(9000.0, 0.0), ma = module(9000.0, 0.5);
  const std::vector<double> t_s = instants(0.1e-3, 3e-3, 0.1e-3);
  const std::vector<double> step = lockstep_victim(mv, iv, ma, ia, 0.0, 0.0, t_s);
  hm::CircuitReceiver alone(params(), mv, iv);
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    alone.advance_to(t_s[i]);
    EXPECT_EQ(step[i], alone.analog_out_v());
  }
}

// The look-ahead is a lower bound of the next firing, also with the VCO pulled hard
// (strong light at the clamp's rate) and after a rate change.
TEST(ReceiverLockstep, EarliestNextFireIsALowerBound) {
  hm::ReceiverParams p = params();
  hm::CircuitReceiver rx(p, module(9000.0, 0.2), lit(3e-6));
  double bound = rx.earliest_next_fire_s();
  long fired = rx.pulses_fired();
  int checked = 0;
  for (int k = 1; k <= 4000; ++k) {
    if (k == 2000) rx.set_vco_offset_hz(1500.0);
    rx.advance_to(k * 1e-6);
    if (rx.pulses_fired() > fired) {
      EXPECT_GE(rx.last_pulse_start_s(), bound - 1e-12) << "pulse " << rx.pulses_fired();
      ++checked;
      fired = rx.pulses_fired();
    }
    bound = rx.earliest_next_fire_s();
    EXPECT_GT(bound, rx.time_s());
  }
  EXPECT_GT(checked, 30);
}

// A VCO offset set at t = 0 is a receiver built at f0 + offset (to round-off); set later,
// the pulse rate changes from then on (no own light: the VCO runs free).
TEST(ReceiverLockstep, VcoOffsetIsTheRateFromThenOn) {
  hm::CircuitReceiver shifted(params(), module(9000.0, 0.0), lit(2e-7));
  shifted.set_vco_offset_hz(700.0);
  hm::CircuitReceiver built(params(), module(9700.0, 0.0), lit(2e-7));
  for (int k = 1; k <= 30; ++k) {
    shifted.advance_to(k * 1e-4);
    built.advance_to(k * 1e-4);
    EXPECT_NEAR(shifted.analog_out_v(), built.analog_out_v(), 1e-6);
  }
  hm::CircuitReceiver free_run(params(), module(9000.0, 0.0), lit(0.0));
  free_run.advance_to(10e-3);
  const long before = free_run.pulses_fired();
  free_run.set_vco_offset_hz(-1000.0);
  free_run.advance_to(30e-3);
  EXPECT_NEAR(before, 90, 1);                             // 9 kHz for 10 ms
  EXPECT_NEAR(free_run.pulses_fired() - before, 160, 1);  // 8 kHz for 20 ms
}
