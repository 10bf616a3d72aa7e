// Receiver speed: circuit and envelope against real time, and ngspice on the same bench
// (same stimulus and duration, the deck's 10 ns maximum step that keeps it within 10 mV
// of circuit).
// Counters: sim_s_per_wall_s = simulated seconds per wall-clock second (real-time factor).
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/spice_deck.h"
#include "skinsim/numerics/cvode.h"

namespace hm = skinsim::hardware_models;

namespace {

// Calibrated reference parameters and the nominal input (4x lock threshold, 2 uA ambient).
struct Setup {
  hm::ModuleParams module;
  hm::ReceiverParams params;
  hm::ReceiverInput input;
  Setup() {
    params = hm::with_calibrated_gain(hm::ReceiverParams{}, module);
    input.pulse_photocurrent_a = hm::nominal_photocurrent_a(params, module);
    input.ambient_a = params.calibration_ambient_a;
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}

constexpr double kDwellS = 1.25e-3;

// Circuit, one module: 20 ms per iteration (16 reference dwells), sampled at each dwell
// end, with the reference 120 Hz ripple. Args: rel_tol exponent, abs_tol exponent
// (0 = the ReceiverParams defaults), integrator (0 Rosenbrock, the default; 1 CVODE), pulse
// photocurrent in lock thresholds (0 = the nominal). Counters: real-time factor, steps and
// right-hand-side and root-function evaluations and restarts (light edges) per VCO cycle.
void BM_CircuitOneModule(benchmark::State& state) {
  const Setup& s = setup();
  hm::ReceiverParams p = s.params;
  p.circuit_solver =
      state.range(2) == 0 ? hm::CircuitSolver::kRosenbrock : hm::CircuitSolver::kCvode;
  if (state.range(0) != 0) p.rel_tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  if (state.range(1) != 0) p.abs_tol = std::pow(10.0, -static_cast<double>(state.range(1)));
  hm::ReceiverInput in = s.input;
  in.ambient_ripple_a = hm::OpticsParams{}.ambient_ripple_a;
  if (state.range(3) != 0)
    in.pulse_photocurrent_a =
        static_cast<double>(state.range(3)) * hm::lock_threshold_photocurrent_a(s.params, s.module);
  // Accuracy: analog out at the dwell ends against a CVODE run 1000x tighter in rel_tol
  // (rel 1e-8, abs 1e-11) than the defaults.
  const std::vector<double> reference = [&] {
    hm::ReceiverParams tight = s.params;
    tight.rel_tol = 1e-8;
    tight.abs_tol = 1e-11;
    tight.circuit_solver = hm::CircuitSolver::kCvode;
    hm::CircuitReceiver rx(tight, s.module, in);
    std::vector<double> out;
    for (int k = 1; k <= 16; ++k) {
      rx.advance_to(kDwellS * k);
      out.push_back(rx.analog_out_v());
    }
    return out;
  }();
  double sim_s = 0.0, cycles = 0.0, steps = 0.0, rhs = 0.0, roots = 0.0, restarts = 0.0,
         worst_v = 0.0;
  for (auto _ : state) {
    hm::CircuitReceiver rx(p, s.module, in);
    for (int k = 1; k <= 16; ++k) {
      rx.advance_to(kDwellS * k);
      worst_v = std::max(worst_v, std::abs(rx.analog_out_v() - reference[k - 1]));
    }
    benchmark::DoNotOptimize(rx.analog_out_v());
    sim_s += 16 * kDwellS;
    cycles += static_cast<double>(rx.pulses_fired());
    steps += static_cast<double>(rx.stats().steps);
    rhs += static_cast<double>(rx.stats().rhs_evals);
    roots += static_cast<double>(rx.stats().root_evals);
    restarts += static_cast<double>(rx.restarts());
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["steps_per_cycle"] = steps / cycles;
  state.counters["rhs_per_cycle"] = rhs / cycles;
  state.counters["root_evals_per_cycle"] = roots / cycles;  // edge functions (receiver's own)
  state.counters["restarts_per_cycle"] = restarts / cycles;
  state.counters["max_err_mv"] = 1e3 * worst_v;
}
BENCHMARK(BM_CircuitOneModule)
    ->Args({0, 0, 0, 0})
    ->Args({0, 0, 0, 1})
    ->Args({0, 0, 0, 16})
    ->Args({0, 0, 1, 0})
    ->Args({0, 0, 1, 1})
    ->Args({0, 0, 1, 16})
    ->Args({6, 8, 0, 0})
    ->Args({4, 6, 0, 0})
    ->Args({4, 6, 0, 1})
    ->Args({4, 6, 0, 16})
    ->Args({3, 5, 0, 0})
    ->Args({3, 5, 0, 1})
    ->Args({3, 5, 0, 16})
    ->Args({4, 6, 1, 0})
    ->Args({3, 5, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

// The floor of a CVODE step: a 10-state linear chain as stiff as the circuit (time
// constants 0.16 us ... 100 us, a 10 kHz sine drive), BDF with an analytic Jacobian, the
// circuit's tolerances, stepped one internal step at a time with numerics::Cvode (its
// compiled vector, LU and Newton operations). The right-hand side costs a few ns, so
// ns_per_step is what CVODE itself (and the operations it calls) costs per step.
class StiffChain final : public skinsim::numerics::OdeSystem {
 public:
  static constexpr std::size_t kN = 10;
  StiffChain() {
    for (std::size_t i = 0; i < kN; ++i) rate_[i] = 1.0 / (1.6e-7 * std::pow(625.0, i / 9.0));
  }
  std::size_t size() const override { return kN; }
  bool has_jacobian() const override { return true; }
  void rhs(double t, std::span<const double> y, std::span<double> dy) override {
    dy[0] = rate_[0] * (std::sin(kW * t) - y[0]);
    for (std::size_t i = 1; i < kN; ++i) dy[i] = rate_[i] * (y[i - 1] - y[i]);
  }
  bool jacobian(double, std::span<const double>, std::span<double> jac) override {
    for (std::size_t i = 0; i < kN; ++i) {
      jac[i * kN + i] = -rate_[i];
      if (i > 0) jac[(i - 1) * kN + i] = rate_[i];
    }
    return true;
  }

 private:
  static constexpr double kW = 2.0 * std::numbers::pi * 1e4;
  double rate_[kN] = {};
};

void BM_CvodeStepFloor(benchmark::State& state) {
  StiffChain sys;
  skinsim::numerics::CvodeOptions o;
  o.rel_tol = 1e-5;
  o.abs_tol = 1e-7;
  double steps = 0.0, rhs = 0.0;
  for (auto _ : state) {
    const std::array<double, StiffChain::kN> y0{};
    skinsim::numerics::Cvode cv(sys, 0.0, y0, o);
    while (cv.time() < 20e-3) cv.step(20e-3);
    steps += static_cast<double>(cv.stats().steps);
    rhs += static_cast<double>(cv.stats().rhs_evals);
  }
  state.counters["ns_per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_run"] = steps / static_cast<double>(state.iterations());
  state.counters["rhs_per_step"] = rhs / steps;
}
BENCHMARK(BM_CvodeStepFloor)->Unit(benchmark::kMillisecond);

// ngspice -b on the same 20 ms bench (process start included, as a user would run it);
// wall-clock time, since the work is done in a child process.
void BM_NgspiceOneModule(benchmark::State& state) {
  if (std::system("command -v ngspice > /dev/null 2>&1") != 0) {
    state.SkipWithError("ngspice not on PATH");
    return;
  }
  const Setup& s = setup();
  const auto dir = std::filesystem::temp_directory_path() / "skinsim_receiver_bench";
  std::filesystem::create_directories(dir);
  hm::SpiceBench bench;
  bench.input = s.input;
  bench.input.ambient_ripple_a = hm::OpticsParams{}.ambient_ripple_a;
  bench.duration_s = 16 * kDwellS;
  bench.output_file = (dir / "out.txt").string();
  {
    std::ofstream deck(dir / "bench.cir");
    deck << hm::spice_deck(s.params, s.module, bench);
  }
  const std::string cmd = "ngspice -b " + (dir / "bench.cir").string() + " > /dev/null 2>&1";
  double sim_s = 0.0;
  for (auto _ : state) {
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("ngspice failed");
    sim_s += bench.duration_s;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_NgspiceOneModule)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// Envelope, one module: a pair switch and one sample per 1.25 ms dwell (the reference poll).
void BM_EnvelopeOneModule(benchmark::State& state) {
  const Setup& s = setup();
  auto rx = hm::make_receiver(s.params, s.module, hm::Fidelity::kEnvelope, s.input);
  hm::ReceiverInput a = s.input, b = s.input;
  a.ambient_ripple_a = b.ambient_ripple_a = hm::OpticsParams{}.ambient_ripple_a;
  b.pulse_photocurrent_a *= 0.5;
  double t = 0.0;
  long k = 0;
  for (auto _ : state) {
    rx->set_input((++k & 1) ? a : b);
    t += kDwellS;
    rx->advance_to(t);
    benchmark::DoNotOptimize(rx->analog_out_v());
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(t, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EnvelopeOneModule);

}  // namespace
