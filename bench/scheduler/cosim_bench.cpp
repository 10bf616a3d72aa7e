// Real-time factor of the co-simulation on the paper's rectangle experiment: simulated
// seconds per wall-clock second and per CPU second, at envelope and at circuit fidelity,
// one core, no output files. A warm-up run builds the envelope tables and the receiver
// calibration first (set SKINSIM_CACHE_DIR to keep them on disk); every timed run still
// compiles its hardware (with a warm cache: the tables and the calibration read from disk,
// the optics, the range table), except in BM_RectangleCircuitCompiled. The *Reference benchmarks
// run without the speed approximations of sim.* (sim.arm_rk4_substeps=0: CVODE arm;
// sim.optics_reuse_below_m=0: optics at every servo tick), for comparison. Environment, for
// measurements: COSIM_BENCH_SIM_S overrides the simulated time of the envelope runs (s);
// COSIM_BENCH_REUSE_M sets sim.optics_reuse_below_m of the default runs; COSIM_BENCH_CHECK (any
// value) turns on the optics check mode and reports its errors; COSIM_BENCH_SUBSTEPS sets
// sim.arm_rk4_substeps of the default runs; COSIM_BENCH_SET adds scenario overrides (key=value,
// separated by spaces) to every run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/compiled_model.h"
#include "skinsim/scheduler/cosim.h"

namespace {

// CPU time of this process, s.
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The approximations of sim.* at their defaults (fast) or off (the reference).
enum class Mode { kFast, kReference };

// With `reuse_hardware`, the warm-up's compiled hardware (optical scale, lock threshold and
// IC4 gain, the range table) is reused by the timed runs, as a
// study's cases reuse it: the figure is then the run alone, without the compile.
void run_rectangle(benchmark::State& state, const char* fidelity, double sim_s, Mode mode,
                   bool reuse_hardware = false) {
  if (const char* e = std::getenv("COSIM_BENCH_SIM_S"); e && std::string(fidelity) == "envelope")
    sim_s = std::atof(e);
  const std::string file = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml";
  std::vector<std::string> sets = {"sim.max_time=" + std::to_string(sim_s),
                                   std::string("sim.fidelity=") + fidelity};
  skinsim::scheduler::CosimOptions o;
  if (mode == Mode::kReference) {
    sets.insert(sets.end(), {"sim.arm_rk4_substeps=0", "sim.optics_reuse_below_m=0"});
  } else {
    if (const char* e = std::getenv("COSIM_BENCH_REUSE_M"))
      sets.push_back(std::string("sim.optics_reuse_below_m=") + e);
    if (const char* e = std::getenv("COSIM_BENCH_SUBSTEPS"))
      sets.push_back(std::string("sim.arm_rk4_substeps=") + e);
    if (std::getenv("COSIM_BENCH_CHECK")) o.optics_check = true;
  }
  if (const char* e = std::getenv("COSIM_BENCH_SET")) {
    std::istringstream words(e);
    for (std::string w; words >> w;) sets.push_back(w);
  }
  const skinsim::scenario::Scenario s = skinsim::scenario::load_scenario_or_throw(file, sets);
  skinsim::scheduler::HardwareCache hardware;
  if (reuse_hardware) o.hardware = &hardware;
  {  // warm-up: calibration and envelope tables
    skinsim::scenario::Scenario warm = s;
    warm.sim.max_time = skinsim::SimTime::ms(10);
    skinsim::scheduler::run_cosimulation(warm, o, nullptr);
  }
  double simulated = 0, wall = 0, cpu = 0;
  skinsim::scheduler::CosimResult last;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_s();
    last = skinsim::scheduler::run_cosimulation(s, o, nullptr);
    cpu += cpu_s() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated += last.sim_time.seconds();
    benchmark::DoNotOptimize(last.min_clearance_m);
  }
  state.counters["sim_s_per_wall_s"] = simulated / wall;
  state.counters["sim_s_per_cpu_s"] = simulated / cpu;
  state.counters["optics_evals"] = static_cast<double>(last.samples.optics_evaluations);
  state.counters["optics_reuses"] = static_cast<double>(last.samples.optics_reuses);
  if (o.optics_check) {
    state.counters["optics_max_err_counts"] = last.samples.optics_max_error_counts;
    state.counters["optics_mean_err_counts"] = last.samples.optics_mean_error_counts;
  }
}

void BM_RectangleEnvelope(benchmark::State& state) {
  run_rectangle(state, "envelope", 10.0, Mode::kFast);
}
void BM_RectangleCircuit(benchmark::State& state) {
  run_rectangle(state, "circuit", 0.05, Mode::kFast);
}
// The same with the compiled hardware reused: the run alone, without the compile (before
// the calibration cache, every run calibrated the receiver again on CVODE circuit runs:
// most of BM_RectangleCircuit).
void BM_RectangleCircuitCompiled(benchmark::State& state) {
  run_rectangle(state, "circuit", 0.05, Mode::kFast, true);
}
void BM_RectangleEnvelopeReference(benchmark::State& state) {
  run_rectangle(state, "envelope", 10.0, Mode::kReference);
}
void BM_RectangleCircuitReference(benchmark::State& state) {
  run_rectangle(state, "circuit", 0.05, Mode::kReference);
}

BENCHMARK(BM_RectangleEnvelope)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RectangleCircuit)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RectangleCircuitCompiled)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RectangleEnvelopeReference)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RectangleCircuitReference)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
