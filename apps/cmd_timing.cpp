// `skinsim timing SCENARIO -o DIR [--runs N] [--sim-time T] [--drift-ppm D] [--threads K]
// [--force] [--max-output-gb X] [--max-events N] [--stall-timeout S]`:
// the formal timing model's analysis and the co-simulation's monitors side by side
// (SYSTEM.md section 10, docs/timing.md). Writes into DIR, completely or not at all:
// timing.json, timing_report.md, gantt.png/.svg, digital.vcd (the run with the worst case).
// Exit status: 0 every constraint passes and no consistency check finds anything (1 when
// one fails, a check finds something, an analysis error or a failed run; the other way
// round with expect.timing_pass false),
// 2 bad input (also runs estimated beyond the limits), 3 internal failure (also a run whose
// simulated time stalled), 130/143 stopped by SIGINT/SIGTERM (nothing written).
// DIR follows the output folder rule of traces/output_dir.h.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cache_option.h"
#include "command.h"
#include "scenario_options.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/scenario/duration.h"
#include "skinsim/scheduler/timing_report.h"
#include "skinsim/scheduler/timing_verify.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::apps {
namespace {

struct TimingOptions {
  ScenarioOptions scenario;
  std::string out_dir;
  int runs = 8;
  std::string sim_time = "2 s";
  double drift_ppm = 100;
  int threads = 2;
  std::uint64_t seed = 1;
  bool no_plot = false;
  bool quiet = false;
  bool force = false;
  double max_output_gb = 2.0;
  double max_events = 1e9;
  double stall_timeout_s = 60.0;
  bool no_cache = false;  // --no-cache
};

int run_timing(const TimingOptions& o) {
  const scenario::Scenario s = load_from_options(o.scenario);
  scheduler::timing::VerifyOptions vo;
  vo.runs = o.runs;
  std::string why;
  const auto sim_time = scenario::parse_duration(o.sim_time, &why);
  if (!sim_time || *sim_time <= SimTime::ns(0))
    throw InputError("--sim-time: expected a positive duration such as '2 s', got '" + o.sim_time +
                     "'" + (why.empty() ? "" : " (" + why + ")"));
  vo.sim_time = *sim_time;
  vo.drift_ppm = o.drift_ppm;
  vo.threads = o.threads;
  vo.seed = o.seed;
  vo.max_output_bytes = o.max_output_gb * 1e9;
  vo.max_events = o.max_events;
  vo.stall_timeout_s = o.stall_timeout_s;
  if (!o.quiet)
    vo.progress = [](const std::string& line) {
      std::fprintf(stderr, "skinsim timing: %s\n", line.c_str());
    };
  traces::OutputDir out(o.out_dir, traces::timing_output_rule(o.force));
  scheduler::timing::Verification v;
  try {
    v = scheduler::timing::verify_timing(s, vo);
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal_number(), "nothing written to " + o.out_dir +
                                             " (staging folder removed, earlier contents intact)");
  }
  scheduler::timing::write_timing_outputs(s, v, out, !o.no_plot);
  out.commit();
  std::cout << s.name << ": timing " << (v.pass ? "PASS" : "FAIL")
            << (v.any_analysis_error ? " (ANALYSIS ERROR)" : "") << ", " << v.runs.size()
            << " runs; outputs in " << o.out_dir << "\n";
  for (const auto& c : v.verdicts)
    if (!c.pass || c.analysis_error)
      std::cout << "  " << (c.pass ? "analysis error" : "FAILED") << ": "
                << c.analysis.constraint.name << "\n";
  if (!v.safety.pass)
    std::cout << "  FAILED: safety (reaction x approach speed exceeds the budget)\n";
  for (const auto& f : v.findings) std::cout << "  FAILED: " << checks::format(f) << "\n";
  // expect.timing_pass: false for a scenario made to fail (a seeded fault), which then
  // meets its expectation by failing.
  const bool passed = v.pass && !v.any_analysis_error;
  if (passed != s.expect.timing_pass)
    std::cout << "  expectation not met: expect.timing_pass is "
              << (s.expect.timing_pass ? "true" : "false") << "\n";
  return passed == s.expect.timing_pass ? kOk : kFailed;
}

void setup_timing(CLI::App& sub, CommandContext& ctx) {
  auto o = std::make_shared<TimingOptions>();
  add_scenario_options(sub, o->scenario);
  sub.add_option("-o,--out", o->out_dir, "Output folder")->required();
  sub.add_option("--runs", o->runs, "Co-simulation runs (phases, drift, shuffle swept)")
      ->check(CLI::Range(1, 100000));
  sub.add_option("--sim-time", o->sim_time, "Simulated time per run, e.g. '2 s'");
  sub.add_option("--drift-ppm", o->drift_ppm, "Sweep amplitude of each clock's drift")
      ->check(CLI::Range(0.0, 1e5));
  sub.add_option("--threads", o->threads, "Runs in parallel")->check(CLI::Range(1, 64));
  sub.add_option("--seed", o->seed, "Seed of the sweep");
  sub.add_option("--max-output-gb", o->max_output_gb,
                 "Refuse when the runs in parallel would hold more traces than this many GB "
                 "(default 2)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--max-events", o->max_events,
                 "Refuse when all runs together would dispatch more kernel events (default 1e9)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--stall-timeout", o->stall_timeout_s,
                 "Stop (exit 3) when a run's simulated time stands still this many seconds of "
                 "wall time (default 60)")
      ->check(CLI::PositiveNumber);
  sub.add_flag("--no-plot", o->no_plot, "Do not draw the Gantt chart");
  sub.add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  sub.add_flag("--force", o->force,
               "Also replace an output folder made by another skinsim command");
  add_no_cache_option(sub, o->no_cache);
  sub.callback([&ctx, o] {
    const NoCacheScope cache(!o->no_cache);
    ctx.exit_code = run_timing(*o);
  });
}

const bool registered = register_command(
    {"timing", "Timing verification: analytic bounds and monitored co-simulation runs side by side",
     &setup_timing});

}  // namespace
}  // namespace skinsim::apps
