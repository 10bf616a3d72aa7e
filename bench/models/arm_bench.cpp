// Real-time factor of the arm dynamics + PUMA servo (simulated seconds per CPU second on
// one core): 1 kHz inner loop, 36 ms command cycles, CVODE restarted at every inner tick.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "skinsim/models/arm_ode.h"
#include "skinsim/models/servo_simulate.h"

namespace {

using skinsim::SimTime;
using skinsim::numerics::CvodeOptions;
using namespace skinsim::models;

constexpr std::int64_t kSimMs = 10'000;  // simulated time per iteration

// A command pattern that keeps both joints moving: +/-15 and +/-20 deg/s ramps, reversing
// about once a second.
CommandBytes moving(std::int64_t k, const JointAngles&) {
  const int phase = static_cast<int>((k / 28) % 4);
  return {static_cast<std::int8_t>(phase < 2 ? 60 : -60),
          static_cast<std::int8_t>((phase % 2) ? 80 : -80)};
}

// The arm holding still.
CommandBytes hold(std::int64_t, const JointAngles&) { return {0, 0}; }

// Runs kSimMs per iteration; the counter "rtf" is simulated s per CPU s.
void run(benchmark::State& state, const ArmParams& p, const CvodeOptions& o,
         const CommandSource& cmd) {
  const PumaServo servo(p, o);
  for (auto _ : state) {
    const ServoRun r = simulate(servo, from_degrees(0, 30), SimTime::ms(kSimMs), cmd, false);
    benchmark::DoNotOptimize(r.final_q);
  }
  state.counters["rtf"] = benchmark::Counter(
      static_cast<double>(kSimMs) * 1e-3 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

// Default settings (Adams, rel 1e-8, abs 1e-10), reference rotor set, moving.
void BM_ServoDefault(benchmark::State& state) {
  run(state, ArmParams{}, PumaServo::default_cvode_options(), moving);
}
BENCHMARK(BM_ServoDefault)->Unit(benchmark::kMillisecond);

// Default settings, holding still (Coulomb friction at its steepest).
void BM_ServoHold(benchmark::State& state) {
  run(state, ArmParams{}, PumaServo::default_cvode_options(), hold);
}
BENCHMARK(BM_ServoHold)->Unit(benchmark::kMillisecond);

// Sensitivity rotor set (Armstrong 1986), moving.
void BM_ServoArmstrong(benchmark::State& state) {
  ArmParams p;
  p.dynamics.rotor_set = RotorSet::kArmstrong1986;
  run(state, p, PumaServo::default_cvode_options(), moving);
}
BENCHMARK(BM_ServoArmstrong)->Unit(benchmark::kMillisecond);

// BDF with dense Newton, same tolerances, moving.
void BM_ServoBdf(benchmark::State& state) {
  CvodeOptions o = PumaServo::default_cvode_options();
  o.method = CvodeOptions::Method::kBdf;
  run(state, ArmParams{}, o, moving);
}
BENCHMARK(BM_ServoBdf)->Unit(benchmark::kMillisecond);

// Looser tolerances (rel 1e-6, abs 1e-8), moving.
void BM_ServoLoose(benchmark::State& state) {
  CvodeOptions o = PumaServo::default_cvode_options();
  o.rel_tol = 1e-6;
  o.abs_tol = 1e-8;
  run(state, ArmParams{}, o, moving);
}
BENCHMARK(BM_ServoLoose)->Unit(benchmark::kMillisecond);

// The dynamics alone: an unforced swing with friction that comes to rest hanging, one
// integration without restarts. Arg 0 = Adams, 1 = BDF (rel 1e-8, abs 1e-10).
void BM_DynamicsFreeSwing(benchmark::State& state) {
  const ArmDynamics d(ArmDynamicsParams{}, ArmGeometryParams{});
  CvodeOptions o = PumaServo::default_cvode_options();
  if (state.range(0) == 1) o.method = CvodeOptions::Method::kBdf;
  for (auto _ : state) {
    ArmOde ode(d);
    const double y0[4] = {0.5, 0.5, 0.0, 0.0};
    skinsim::numerics::Cvode cv(ode, 0.0, y0, o);
    cv.advance_to(static_cast<double>(kSimMs) * 1e-3);
    benchmark::DoNotOptimize(cv.state()[0]);
  }
  state.counters["rtf"] = benchmark::Counter(
      static_cast<double>(kSimMs) * 1e-3 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DynamicsFreeSwing)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
