// `skinsim trace diff GOLDEN_DIR RUN_DIR [--tolerances FILE] [-o REPORT.json] [--quiet]
// [--only-golden-files]`:
// compares a run's traces with golden ones (traces/diff.h) and exits 0 same, 1 different,
// 2 bad input. `skinsim trace hash DIR`: the trace files of a run folder and their
// trace_sha256 (what summary.json records). A folder without any trace file (*.csv,
// *.events, *.vcd) is bad input for both (exit 2): nothing to compare or hash.
#include <iostream>
#include <memory>

#include "command.h"
#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/diff.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/json_io.h"

namespace {
namespace tr = skinsim::traces;

struct DiffOptions {
  std::string golden_dir, run_dir, tolerances_file, report_file;
  bool quiet = false;
  bool only_golden_files = false;
};

// Throws unless `dir` is a folder holding at least one trace file.
void require_traces(const std::string& dir, const char* role) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw skinsim::InputError(std::string(role) + " folder " + dir +
                              " does not exist or is not a folder");
  if (tr::trace_files(dir).empty())
    throw skinsim::InputError(std::string(role) + " folder " + dir +
                              " holds no trace file (*.csv, *.events, *.vcd)");
}

// Runs the comparison; prints the text report, writes the JSON one; returns the exit code.
int run_diff(const DiffOptions& o) {
  if (!o.report_file.empty()) tr::check_output_file(o.report_file);
  require_traces(o.golden_dir, "golden");
  require_traces(o.run_dir, "run");
  const tr::Tolerances tol =
      o.tolerances_file.empty() ? tr::Tolerances{} : tr::read_tolerances(o.tolerances_file);
  const tr::DiffReport report = tr::diff_dirs(o.golden_dir, o.run_dir, tol, o.only_golden_files);
  if (!o.report_file.empty()) tr::write_json_file(o.report_file, report.to_json());
  if (!o.quiet) std::cout << report.to_text();
  return report.same() ? skinsim::apps::kOk : skinsim::apps::kFailed;
}

// Prints "<sha256>  <file>" per trace file and the combined trace_sha256.
int run_hash(const std::string& dir) {
  require_traces(dir, "run");
  for (const auto& f : tr::trace_files(dir))
    std::cout << tr::sha256_file(std::filesystem::path(dir) / f) << "  " << f << "\n";
  std::cout << "trace_sha256 " << tr::trace_sha256(dir) << "\n";
  return skinsim::apps::kOk;
}

void setup_trace(CLI::App& sub, skinsim::apps::CommandContext& ctx) {
  sub.require_subcommand(1);
  static DiffOptions diff_opts;  // lives as long as the CLI::App that refers to it
  static std::string hash_dir;
  auto* diff = sub.add_subcommand(
      "diff", "Compare a run's traces with golden traces (exit 0 same, 1 different, 2 bad input)");
  diff->add_option("GOLDEN_DIR", diff_opts.golden_dir, "Folder of the golden traces")->required();
  diff->add_option("RUN_DIR", diff_opts.run_dir, "Folder of the run to check")->required();
  diff->add_option("--tolerances", diff_opts.tolerances_file,
                   "YAML tolerance file (docs/traces.md)");
  diff->add_option("-o,--report", diff_opts.report_file,
                   "Write the machine-readable report (JSON) here");
  diff->add_flag("-q,--quiet", diff_opts.quiet, "Do not print the text report");
  diff->add_flag("--only-golden-files", diff_opts.only_golden_files,
                 "Compare only the trace files the golden has (the run's others are listed, "
                 "not differences)");
  diff->callback([&ctx] { ctx.exit_code = run_diff(diff_opts); });
  auto* hash = sub.add_subcommand(
      "hash", "Print the SHA-256 of each trace file of a run folder and trace_sha256");
  hash->add_option("DIR", hash_dir, "Run folder")->required();
  hash->callback([&ctx] { ctx.exit_code = run_hash(hash_dir); });
}

const bool registered = skinsim::apps::register_command(
    {"trace", "Trace tools: diff against golden traces, hash", &setup_trace});
}  // namespace
