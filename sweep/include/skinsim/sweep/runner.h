// Running a study into an output folder (docs/studies.md):
//   DIR/study.json         the study's hash and size (written first; marks DIR as this study's)
//   DIR/cases/<index>.json one per finished case, written atomically as it finishes
//   DIR/results.csv, DIR/summary.json, DIR/study.yaml, DIR/plots/*.png|svg  at the end
// Cases run on `jobs` local threads and, under MPI, across ranks (rank 0 hands the remaining
// cases out in case order to whichever worker, its own or another rank's, asks first; the
// other ranks send their records to rank 0, which alone writes; the outputs do not depend
// on which rank computed what). Finished cases
// found in DIR are loaded, not recomputed; a case file whose id does not match is
// recomputed; a DIR of another study is an error unless `force`, and so is a folder made by
// another skinsim command; a folder skinsim did not make is refused even with `force`
// (traces/output_dir.h). The final outputs are staged and published in one rename
// (traces::OutputDir): complete or absent. SIGINT/SIGTERM stops the workers after their
// current case: the finished cases stay in DIR/cases, DIR/incomplete.json says where the
// study stopped, and skinsim::Interrupted is thrown.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "skinsim/sweep/case_evaluator.h"
#include "skinsim/sweep/study.h"

namespace skinsim::sweep {

class MpiSession;

struct RunnerOptions {
  std::filesystem::path out_dir;
  unsigned jobs = 0;     // local worker threads; 0 = the machine's hardware threads
  bool resume = false;   // require DIR to hold this study already
  bool force = false;    // discard the cases of a different study found in DIR
  bool quiet = false;    // no progress and no notes on stderr
  bool progress = true;  // the "N/M cases" line (rewritten with carriage returns)
  bool plots = true;
  std::string software_version = "unknown";
  const MpiSession* mpi = nullptr;  // null: this process alone
  // Guards of the co-simulating kinds (run, worlds, timing; docs/cli.md), 0 = none: refuse
  // the study (InputError) before any case runs when a case is estimated to dispatch more
  // kernel events, or (timing) to write more bytes of traces; stop it (exit 3, finished
  // cases kept) when a case's simulated time stands still this many seconds of wall time.
  double max_case_events = 0, max_case_output_bytes = 0, stall_timeout_s = 0;
  // Internal hooks (tests): an evaluator instead of evaluator_for(study.kind), and an
  // interruption after this many newly computed cases (nothing final is written then).
  CaseEvaluator evaluator;
  std::optional<std::size_t> stop_after;
};

struct StudyRunResult {
  std::size_t cases = 0;                       // in the study
  std::size_t computed = 0;                    // evaluated by this invocation (all ranks)
  std::vector<std::size_t> computed_per_rank;  // rank 0, under MPI: how many each rank did
  std::size_t resumed = 0;                     // loaded from DIR/cases
  std::size_t recomputed_stale = 0;            // case files present but not matching, so recomputed
  bool interrupted = false;                    // stop_after hit: outputs not written
  bool rank0 = true;  // false on MPI ranks other than 0 (they write nothing)
  std::string study_hash;
  std::string results_sha256;  // of results.csv
};

// Runs every case not finished yet and writes the outputs. Throws skinsim::InputError for a
// bad output folder or a case scenario that does not load, and rethrows the first error of
// an evaluator (after the other running cases finished and were saved).
StudyRunResult run_study(const Study& study, const RunnerOptions& options);

}  // namespace skinsim::sweep
