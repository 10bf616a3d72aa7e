// The property of the whole pipeline on random scenarios (random_scenario.h): loading and
// a short co-simulation end in a verdict with finite outputs, or in a clean InputError or
// NumericalError; never a crash, a hang (a stall watch aborts) or another exception.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "random_scenario.h"
#include "skinsim/core/error.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"

namespace skinsim::testing {

struct PropertyTally {
  int simulated = 0, invalid = 0, input_errors = 0, numerical_errors = 0;
};

// Runs scenarios first..first+count-1; a violation fails the test and is written to
// SKINSIM_BINARY_DIR/random-scenario-<seed>.yaml for replay.
inline PropertyTally check_random_scenarios(std::uint64_t first, int count) {
  const std::vector<scenario::SchemaKey> schema = scenario::schema_keys(scenario::Scenario{});
  PropertyTally tally;
  std::map<std::string, int> refused_at;  // first diagnostic's key -> scenarios
  for (int i = 0; i < count; ++i) {
    const RandomScenario rs = random_scenario(first + static_cast<std::uint64_t>(i), schema);
    auto fail = [&](const std::string& why) {
      const std::string file =
          std::string(SKINSIM_BINARY_DIR) + "/random-scenario-" + std::to_string(rs.seed) + ".yaml";
      std::ofstream(file) << "# " << why << "\n" << rs.describe();
      ADD_FAILURE() << "seed " << rs.seed << ": " << why << " (saved as " << file << ")\n"
                    << rs.describe();
    };
    if (std::getenv("SKINSIM_RANDOM_PRINT")) std::printf("%s", rs.describe().c_str());
    const scenario::LoadResult loaded =
        scenario::load_scenario_from_string(rs.yaml, "random.yaml", rs.sets);
    if (!loaded.ok()) {
      // The first few refusals in the log: the generator's aim can be judged from them.
      ++refused_at[loaded.diagnostics.front().key_path];
      if (tally.invalid++ < 5)
        std::printf("seed %llu refused: %s\n", static_cast<unsigned long long>(rs.seed),
                    scenario::format(loaded.diagnostics.front()).c_str());
      for (const auto& d : loaded.diagnostics)
        if (d.message.empty()) fail("a diagnostic without a message");
      continue;
    }
    scenario::Scenario s = loaded.scenario;
    s.sim.fidelity = hardware_models::Fidelity::kEnvelope;
    scheduler::CosimOptions co;
    // A short run: at most 5e4 kernel events by the run's own estimate.
    const scheduler::RunEstimate e = scheduler::estimate_run(s, co, false);
    const double rate = e.events / std::max(e.sim_seconds, 1e-9);
    const double t = std::clamp(5e4 / rate, 1e-3, s.sim.max_time.seconds());
    s.sim.max_time = SimTime::from_seconds(t);
    co.stall_timeout_s = 30;
    co.on_stall = [&rs](const std::string& message) {
      std::fprintf(stderr, "seed %llu: %s\n%s", static_cast<unsigned long long>(rs.seed),
                   message.c_str(), rs.describe().c_str());
      std::abort();
    };
    scheduler::CosimResult r;
    const auto wall0 = std::chrono::steady_clock::now();
    struct SlowNote {  // scenarios that take long are named in the log (the suite's budget)
      std::uint64_t seed;
      std::chrono::steady_clock::time_point t0;
      ~SlowNote() {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (s > 1.5)
          std::printf("seed %llu took %.1f s\n", static_cast<unsigned long long>(seed), s);
      }
    } note{rs.seed, wall0};
    try {
      r = scheduler::run_cosimulation(s, co, nullptr);
    } catch (const InputError& ex) {
      if (tally.input_errors++ < 20)
        std::printf("seed %llu: input error at setup: %s\n",
                    static_cast<unsigned long long>(rs.seed), ex.what());
      continue;
    } catch (const NumericalError& ex) {
      if (tally.numerical_errors++ < 20)
        std::printf("seed %llu: numerical error at setup: %s\n",
                    static_cast<unsigned long long>(rs.seed), ex.what());
      continue;
    } catch (const std::exception& ex) {
      fail(std::string("exception out of run_cosimulation: ") + ex.what());
      continue;
    }
    if (r.status.reason == scheduler::RunStatus::kError) {
      const bool input = r.status.error_kind == scheduler::RunStatus::kInputError;
      const bool numerical = r.status.error_kind == scheduler::RunStatus::kNumericalError;
      if ((input && tally.input_errors++ < 20) || (numerical && tally.numerical_errors++ < 20))
        std::printf("seed %llu: %s error in the run: %s: %s\n",
                    static_cast<unsigned long long>(rs.seed), input ? "input" : "numerical",
                    r.status.component.c_str(), r.status.message.c_str());
      if (!input && !numerical)
        fail("run error that is neither input nor numerical: " + r.status.component + ": " +
             r.status.message);
      continue;
    }
    ++tally.simulated;
    if (r.result == scenario::LegOutcome::kNone) fail("no verdict");
    for (const auto& leg : r.legs)
      if (leg.result == scenario::LegOutcome::kNone) fail("leg without a verdict");
    if (std::isnan(r.min_clearance_m) || (!std::isfinite(r.min_clearance_m) && rs.obstacles > 0))
      fail("min clearance not finite: " + std::to_string(r.min_clearance_m));
    if (!std::isfinite(r.path_length_rad)) fail("path length not finite");
    if (!std::isfinite(r.samples.max_error_counts) || !std::isfinite(r.samples.mean_error_counts))
      fail("sample statistics not finite");
    if (r.sim_time > s.sim.max_time) fail("simulated beyond sim.max_time");
  }
  std::string keys;
  for (const auto& [k, n] : refused_at)
    if (n * 50 >= tally.invalid) keys += " " + k + " (" + std::to_string(n) + ")";
  if (!keys.empty()) std::printf("most refused at:%s\n", keys.c_str());
  std::printf(
      "random scenarios %llu..%llu: %d simulated, %d invalid (scenario errors), %d input "
      "errors in the run, %d numerical errors\n",
      static_cast<unsigned long long>(first), static_cast<unsigned long long>(first + count - 1),
      tally.simulated, tally.invalid, tally.input_errors, tally.numerical_errors);
  return tally;
}

}  // namespace skinsim::testing
