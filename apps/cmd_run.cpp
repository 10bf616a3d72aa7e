// `skinsim run SCENARIO -o DIR [--fidelity circuit|envelope] [--shuffle SEED] [--no-plot]
// [--full-traces] [--force]`: the whole system in co-simulation (issue 6). Writes into DIR
// (the output folder rule of traces/output_dir.h), completely or not at all:
// the traces (signals.csv, planner.csv, and adc_samples.csv, trace.events, digital.vcd
// gzip-compressed, or plain with digital.fst with --full-traces: docs/traces.md), the
// effective scenario (scenario.yaml), summary.json, the plots (cspace_path.png/.svg,
// workspace.png) and the run viewer (viewer.html, docs/viewer.md; not with --no-viewer).
// Progress on stderr only when it is a terminal, or with --progress (docs/cli.md).
// Exit status: 0 the run met the scenario's expect block, 1 it did not,
// 2 bad input (also a run estimated beyond --max-output-gb / --max-events), 3 a numerical
// or internal failure (also simulated time stalled for --stall-timeout seconds: stopped
// like a signal, nothing written), 130/143 stopped by SIGINT/SIGTERM (nothing written, DIR
// as it was).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cache_option.h"
#include "command.h"
#include "number_checks.h"
#include "progress.h"
#include "scenario_options.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/stall_stop.h"
#include "skinsim/simulation/simulation.h"

namespace skinsim::apps {
namespace {

struct RunOptions {
  ScenarioOptions scenario;
  std::string out_dir;
  std::string fidelity;
  std::int64_t shuffle = -1;
  bool no_plot = false;
  bool no_viewer = false;
  bool quiet = false;
  bool progress = false;
  bool held_reference = false;
  bool full_traces = false;
  bool force = false;
  double max_output_gb = 2.0;
  double max_events = 1e9;
  double stall_timeout_s = 60.0;
  bool no_cache = false;  // --no-cache
};

int run_run(const RunOptions& o) {
  // --fidelity X is --set sim.fidelity=X after the others: one channel, one error message.
  ScenarioOptions so = o.scenario;
  if (!o.fidelity.empty()) so.sets.push_back("sim.fidelity=" + o.fidelity);
  std::vector<std::string> sets = so.sets;
  const auto& forced = cli_limits().scenario_sets;  // cli.h: after the user's
  sets.insert(sets.end(), forced.begin(), forced.end());
  SimulationOptions opts;
  opts.out = o.out_dir;
  opts.force = o.force;
  opts.plots = !o.no_plot;
  opts.viewer = !o.no_viewer;
  scheduler::CosimOptions& co = opts.cosim;
  if (o.shuffle >= 0) co.shuffle_seed = static_cast<std::uint64_t>(o.shuffle);
  co.held_reference = o.held_reference;
  co.full_traces = o.full_traces;
  co.max_output_bytes = o.max_output_gb * 1e9;
  co.max_events = o.max_events;
  // A stall stops the run as a signal would (exit 3); one stuck inside an event is ended.
  opts.staging_note = std::make_shared<std::filesystem::path>();
  scheduler::stop_on_stall(co, o.stall_timeout_s, "skinsim run", opts.staging_note);
  const bool progress = show_progress(o.quiet, o.progress);
  if (progress) {
    co.progress = [](SimTime t, SimTime max) {
      std::fprintf(stderr, "\rskinsim run: simulated %.1f s (limit %.0f s)", t.seconds(),
                   max.seconds());
      std::fflush(stderr);
    };
  }
  Simulation sim(so.file, sets, std::move(opts));
  const SimulationResult* result = nullptr;
  try {
    result = &sim.run();
  } catch (const Interrupted& e) {
    if (progress) std::fprintf(stderr, "\n");
    throw Interrupted(e.signal_number(), "nothing written to " + o.out_dir +
                                             " (staging folder removed, earlier contents intact)");
  }
  const scheduler::CosimResult& r = result->run;
  if (progress) std::fprintf(stderr, "\n");
  if (result->failed()) {
    std::cerr << "skinsim run: the run failed at t=" << r.status.time.seconds() << " s in "
              << r.status.component << ": " << r.status.message << "\nnothing written to "
              << o.out_dir << "\n";
    return r.status.error_kind == scheduler::RunStatus::kInputError ? kBadInput : kInternal;
  }
  const report::Expectation& e = result->expectation;
  const scenario::Scenario& s = sim.initial_scenario();
  std::cout << s.name << ": " << scenario::to_string(r.result) << " (";
  for (std::size_t i = 0; i < r.legs.size(); ++i)
    std::cout << (i ? ", " : "") << "leg " << i << " " << scenario::to_string(r.legs[i].result);
  std::cout << "), ";
  if (std::isfinite(r.min_clearance_m))
    std::cout << "min clearance " << r.min_clearance_m * 1000 << " mm, ";
  else
    std::cout << "no obstacle, ";
  std::cout << r.sim_time.seconds() << " s simulated in " << result->wall_time_s
            << " s; outputs in " << o.out_dir << "\n";
  for (const auto& f : e.failures) std::cout << "  expectation not met: " << f << "\n";
  return e.met ? kOk : kFailed;
}

void setup_run(CLI::App& sub, CommandContext& ctx) {
  auto o = std::make_shared<RunOptions>();
  add_scenario_options(sub, o->scenario);
  sub.add_option("-o,--out", o->out_dir, "Output folder")->required();
  sub.add_option("--fidelity", o->fidelity,
                 "Receiver fidelity, circuit or envelope: the same as --set sim.fidelity=X");
  sub.add_option("--shuffle", o->shuffle,
                 "Permute simultaneous equal-priority events with this seed")
      ->check(non_negative_number());
  sub.add_flag("--no-plot", o->no_plot, "Do not draw the plots");
  sub.add_flag("--no-viewer", o->no_viewer, "Do not write viewer.html (docs/viewer.md)");
  sub.add_flag("--held-reference", o->held_reference,
               "Also record each ADC sample's held-input reference (settling after the address "
               "step alone)");
  sub.add_flag("--full-traces", o->full_traces,
               "Write trace.events, adc_samples.csv and digital.vcd uncompressed (event trace "
               "v1) and digital.fst beside the VCD (docs/traces.md); default: compressed .gz");
  sub.add_option("--max-output-gb", o->max_output_gb,
                 "Refuse a run whose traces are estimated above this many GB (default 2)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--max-events", o->max_events,
                 "Refuse a run estimated to dispatch more kernel events (default 1e9)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--stall-timeout", o->stall_timeout_s,
                 "Give up (exit 3) when simulated time stands still this many seconds of wall "
                 "time (default 60)")
      ->check(CLI::PositiveNumber);
  sub.add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  sub.add_flag("--progress", o->progress,
               "Progress on stderr even when it is not a terminal (default: only on a terminal)");
  sub.add_flag("--force", o->force,
               "Also replace an output folder made by another skinsim command");
  add_no_cache_option(sub, o->no_cache);
  sub.callback([&ctx, o] {
    const NoCacheScope cache(!o->no_cache);
    ctx.exit_code = run_run(*o);
  });
}

const bool registered = register_command(
    {"run", "Co-simulate a scenario: traces, summary and plots (the paper's experiments)",
     &setup_run});

}  // namespace
}  // namespace skinsim::apps
