// Timing verification (SYSTEM.md section 10): the analysis and the simulation side by side.
// Runs the co-simulation `runs` times with the computers' phases drawn uniformly (Senscon in
// [0, servo period), Planner in [0, its period), PUMA in [0, its period)), the drifts in
// +-drift_ppm and a --shuffle seed per run (run 0 is the scenario as given), all from
// Rng(seed, "timing-sweep"); measures every constraint on each run's trace; reports per
// constraint the analytic bound, the worst observed value and the run (phases) that found
// it. A measured value above its analytic bound is an ANALYSIS ERROR.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "skinsim/checks/consistency.h"
#include "skinsim/scheduler/timing_analysis.h"
#include "skinsim/scheduler/timing_model.h"
#include "skinsim/scheduler/timing_monitors.h"
#include "skinsim/traces/event_trace.h"

namespace skinsim::scheduler::timing {

struct RunSetup {
  int index = 0;
  SimTime senscon_phase, planner_phase, puma_phase;
  double senscon_drift_ppm = 0, planner_drift_ppm = 0, puma_drift_ppm = 0;
  std::optional<std::uint64_t> shuffle_seed;
  std::uint64_t seed = 1;  // sim.seed of the run (cost draws)
  std::string describe() const;
};

struct RunOutcome {
  RunSetup setup;
  bool ok = false;    // the co-simulation ran (no kError)
  std::string error;  // why not
  MonitorResult measured;
};

struct ConstraintVerdict {
  ConstraintBound analysis;
  bool monitored = false;  // some monitor measures it
  double observed = 0;     // worst over the runs (analysis.unit)
  std::int64_t occurrences = 0;
  int worst_run = -1;
  SimTime worst_at;
  std::vector<std::string> evidence;
  double slack = 0;             // limit - max(analytic, observed)
  bool pass = false;            // analysis passes and nothing observed above the limit
  bool analysis_error = false;  // observed above the analytic bound
  std::string note;
};

struct SafetyVerdict {
  SimTime reaction_worst_analytic, reaction_worst_observed;
  double speed_m_s = 0, margin_m = 0;
  double travel_analytic_m = 0, travel_observed_m = 0;
  bool pass = false;
  std::string derivation;
};

struct VerifyOptions {
  int runs = 8;
  SimTime sim_time = SimTime::s(2);
  double drift_ppm = 100;  // sweep amplitude of each computer's drift
  int threads = 2;
  std::uint64_t seed = 1;
  std::filesystem::path work_dir;  // per-run traces (deleted); empty = the system temp dir
  std::function<void(const std::string&)> progress;
  // Guards (docs/cli.md), 0 = none: refuse (InputError) before any run when the runs would
  // dispatch more kernel events in all, or hold more bytes of traces at once (one run's
  // traces per thread, in work_dir); stop the sweep (Interrupted(kStallStop), exit 3) when
  // a run's simulated time stands still for stall_timeout_s of wall time (stall_stop.h).
  double max_output_bytes = 0, max_events = 0, stall_timeout_s = 0;
  // Centre the Gantt chart's window on the first failing constraint (one more run of its
  // worst setup); callers that draw no chart (studies) turn it off.
  bool focus_failing = true;
  // Runs one co-simulation into `dir` (trace.events, adc_samples.csv, digital.vcd); empty =
  // scheduler::run_cosimulation. Returns "" on success or the failure text. For tests.
  std::function<std::string(const scenario::Scenario&, const RunSetup&,
                            const std::filesystem::path&)>
      runner;
};

struct Verification {
  TimingModel model;
  TimingAnalysis analysis;
  std::vector<RunOutcome> runs;
  std::vector<ConstraintVerdict> verdicts;
  SafetyVerdict safety;
  // The scenario's consistency findings (checks/consistency.h); any of them fails `pass`.
  std::vector<checks::Finding> findings;
  bool pass = false;
  bool any_analysis_error = false;
  int failed_runs = 0;
  // The run with the worst reaction (or the worst poll without onsets): its VCD and the events
  // around the worst case, for the Gantt chart.
  int focus_run = -1;
  std::string focus_what;
  SimTime focus_from, focus_to;
  std::vector<traces::EventRecord> focus_events;
  std::vector<AdcSampleRow> focus_samples;
  std::string focus_vcd;
};

// The setups of a sweep (deterministic in options.seed).
std::vector<RunSetup> sweep_setups(const scenario::Scenario& sc, const VerifyOptions& options);
// The scenario of one run of the sweep.
scenario::Scenario run_scenario(const scenario::Scenario& sc, const RunSetup& setup,
                                SimTime sim_time);

Verification verify_timing(const scenario::Scenario& sc, const VerifyOptions& options);

// Combines the analysis with the runs' measurements (exposed for tests on synthetic traces).
std::vector<ConstraintVerdict> judge(const TimingModel& model, const TimingAnalysis& analysis,
                                     const std::vector<RunOutcome>& runs);

}  // namespace skinsim::scheduler::timing
