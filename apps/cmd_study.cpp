// `skinsim study STUDY.yaml -o DIR [-j N] [--resume] [--force] [--no-plot] [-q]
// [--max-events N] [--max-output-gb X] [--stall-timeout S]`: runs a
// parameter study (docs/studies.md). Under `mpirun -n N skinsim study ...` the cases are
// split across the ranks and rank 0 writes DIR. Exit status: 0 done, 2 bad study or
// output folder, 3 a case failed numerically or internally (finished cases are kept in
// DIR/cases; run again to resume; also a case whose simulated time stalled for
// --stall-timeout s), 130/143 stopped by SIGINT/SIGTERM (the finished cases kept,
// DIR/incomplete.json says where it stopped). --max-events / --max-output-gb: a case
// estimated beyond them refuses the study before anything runs (exit 2). DIR follows the output
// folder rule of traces/output_dir.h.
#include <iostream>
#include <memory>

#include "cache_option.h"
#include "command.h"
#include "progress.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/sweep/mpi.h"
#include "skinsim/sweep/runner.h"
#include "skinsim/sweep/study.h"

namespace skinsim::apps {
namespace {

struct StudyOptions {
  std::string file, out_dir;
  unsigned jobs = 0;
  bool resume = false, force = false, no_plot = false, quiet = false, progress = false;
  double max_output_gb = 2.0, max_events = 1e9, stall_timeout_s = 60.0;
  bool no_cache = false;  // --no-cache
};

// Runs the study on this rank; InputError/NumericalError propagate to main() on rank 0.
int run_study_command(const StudyOptions& o, const sweep::MpiSession& mpi) {
  const sweep::Study study = sweep::load_study_or_throw(o.file);
  sweep::RunnerOptions ro;
  ro.out_dir = o.out_dir;
  ro.jobs = o.jobs;
  ro.resume = o.resume;
  ro.force = o.force;
  ro.quiet = o.quiet || mpi.rank() != 0;
  ro.progress = show_progress(o.quiet, o.progress);
  ro.plots = !o.no_plot;
  ro.software_version = SKINSIM_VERSION;
  ro.mpi = &mpi;
  ro.max_case_events = o.max_events;
  ro.max_case_output_bytes = o.max_output_gb * 1e9;
  ro.stall_timeout_s = o.stall_timeout_s;
  const sweep::StudyRunResult r = sweep::run_study(study, ro);
  if (!r.rank0) return kOk;
  std::cout << study.name << ": " << r.cases << " cases (" << r.computed << " computed, "
            << r.resumed << " resumed";
  if (mpi.size() > 1) {
    std::cout << ", " << mpi.size() << " MPI processes";
    // Who computed how many (rank 0 hands cases out as the ranks ask for them).
    for (std::size_t k = 0; k < r.computed_per_rank.size(); ++k)
      std::cout << (k == 0 ? ": " : " / ") << r.computed_per_rank[k];
  }
  std::cout << "); results sha256 " << r.results_sha256 << "; outputs in " << o.out_dir << "\n";
  return kOk;
}

int run_study_main(const StudyOptions& o) {
  sweep::MpiSession mpi(sweep::mpi_launch_detected());
  if (mpi.rank() == 0) return run_study_command(o, mpi);
  // Other ranks: rank 0 reports every problem; these only return the same exit status.
  try {
    return run_study_command(o, mpi);
  } catch (const InputError&) {
    return kBadInput;
  } catch (const Interrupted& e) {
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "skinsim study (rank " << mpi.rank() << "): " << e.what() << "\n";
    return kInternal;
  }
}

void setup_study(CLI::App& sub, CommandContext& ctx) {
  auto o = std::make_shared<StudyOptions>();
  sub.add_option("file", o->file, "Study YAML file")->required();
  sub.add_option("-o,--out", o->out_dir, "Output folder")->required();
  sub.add_option("-j,--jobs", o->jobs, "Worker threads per process (default: hardware threads)")
      ->check(CLI::Range(1u, 1024u));  // thread creation fails long before 10^6
  sub.add_flag("--resume", o->resume, "Require the output folder to hold this study already");
  sub.add_flag("--force", o->force, "Discard a different study's results in the output folder");
  sub.add_option("--max-events", o->max_events,
                 "Refuse a study with a case estimated to dispatch more kernel events "
                 "(default 1e9)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--max-output-gb", o->max_output_gb,
                 "Refuse a timing study with a case estimated to write more GB of traces "
                 "(default 2)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--stall-timeout", o->stall_timeout_s,
                 "Stop (exit 3, finished cases kept) when a case's simulated time stands still "
                 "this many seconds of wall time (default 60)")
      ->check(CLI::PositiveNumber);
  sub.add_flag("--no-plot", o->no_plot, "Do not draw the plots");
  sub.add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  sub.add_flag("--progress", o->progress,
               "Progress on stderr even when it is not a terminal (default: only on a terminal)");
  add_no_cache_option(sub, o->no_cache);
  sub.callback([&ctx, o] {
    const NoCacheScope cache(!o->no_cache);
    ctx.exit_code = run_study_main(*o);
  });
}

const bool registered = register_command(
    {"study", "Run a parameter study: cases on threads and MPI ranks, resumable; CSV, JSON, plots",
     &setup_study});

}  // namespace
}  // namespace skinsim::apps
