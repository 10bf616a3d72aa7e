// Comparison of a run's traces with golden traces.
//
// Signal columns (CSV). A golden sample g = (t_g, v_g) and a run sample r = (t_r, v_r) of
// the same column MATCH when
//     |t_r - t_g| <= time_s   and   |v_r - v_g| <= abs + rel * |v_g|        (continuous)
//     |t_r - t_g| <= time_s   and   v_r == v_g (same text)                 (discrete)
// with the column's tolerance (tolerances.h; exact by default). NaN matches only NaN, an
// infinity only the same infinity. A golden sample with no matching run sample, or a run
// sample with no matching golden sample, is UNMATCHED. The column differs if any sample
// is unmatched; `differing_samples` counts the distinct times with an unmatched sample.
// A column is continuous if either side declares it `real`, else discrete.
//
// Events (.events) and digital lines (.vcd) are streams of discrete occurrences: the k-th
// event of (owner, name) in the golden trace is paired with the k-th in the run, the k-th
// value change of a VCD variable with the k-th. A pair matches when everything but the
// times is equal and both times differ by at most events.time_ns (vcd.time_ns); with a
// zero tolerance the sequence number must match too. An occurrence without a partner is a
// difference.
//
// For each unmatched sample the report gives its time, its value and the value of the
// closest candidate of the other trace (the in-window sample nearest in value, else the
// sample nearest in time), delta = run - golden. A sample with no sample of the other
// trace within the time tolerance (an event or VCD change without a k-th partner) is a
// row of one side only: `only_in` names that side, the candidate is the nearest sample in
// time (`other_time_s`) and there is no delta. `first` is the earliest unmatched sample,
// `worst` the one with the largest |delta| (a row of one side only, or no candidate at
// all, counts as infinite).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinsim/traces/event_trace.h"
#include "skinsim/traces/signal_trace.h"
#include "skinsim/traces/tolerances.h"
#include "skinsim/traces/vcd.h"

namespace skinsim::traces {

enum class DiffStatus { kSame, kDifferent, kMissingInRun, kMissingInGolden };
std::string_view diff_status_name(DiffStatus s);  // "same", "different", ...

// One unmatched sample. Values are the traces' own text (numbers shortest round-trip).
struct SampleDiff {
  double time_s = 0;
  std::optional<std::int64_t> time_ns;        // for integer-time traces, events and VCD
  std::string side;                           // "golden" or "run": whose sample is unmatched
  std::optional<std::string> golden;          // golden value (absent: no golden candidate)
  std::optional<std::string> run;             // run value (absent: no run candidate)
  std::optional<double> delta;                // run - golden (numeric values only); for events
                                              // and VCD: run time - golden time, in ns
  std::string only_in;                        // "golden" or "run": the other side has no sample
                                              // within the time tolerance; "" otherwise
  std::optional<double> other_time_s;         // time of the other side's candidate
  std::optional<std::int64_t> other_time_ns;  // the same, for integer-time traces
};

struct SignalDiff {
  std::string name;  // column, "owner/name" of an event stream, or a VCD variable
  std::string kind;  // "continuous", "discrete", "event", "vcd"
  DiffStatus status = DiffStatus::kSame;
  std::string tolerance_key;  // the tolerance entry used ("" = exact)
  SignalTolerance tolerance;  // for events/VCD only time_s is used (ns / 1e9)
  std::size_t golden_samples = 0, run_samples = 0;
  std::size_t golden_unmatched = 0, run_unmatched = 0;
  std::size_t differing_samples = 0;
  std::optional<SampleDiff> first, worst;
};

struct FileDiff {
  std::string file;  // relative path
  std::string kind;  // "signals", "events", "vcd"
  DiffStatus status = DiffStatus::kSame;
  std::vector<SignalDiff> signals;  // only those compared (all of them, same or not)
};

struct DiffReport {
  std::string golden_dir, run_dir;
  std::vector<FileDiff> files;
  std::vector<std::string> warnings;  // e.g. a tolerance entry that matched no column
  std::vector<std::string> ignored;   // the run's trace files the golden lacks, not compared
  bool same() const;
  // Number of differing signals plus missing files.
  std::size_t differences() const;
  nlohmann::json to_json() const;
  std::string to_text() const;
};

// Compares one column of two traces (both time-sorted; see the rules above).
SignalDiff diff_column(const SignalTrace& golden, int golden_col, const SignalTrace& run,
                       int run_col, const SignalTolerance& tol);
// Compares every column of two signal traces; `file` selects "FILE:COLUMN" tolerances.
std::vector<SignalDiff> diff_signal_traces(const std::string& file, const SignalTrace& golden,
                                           const SignalTrace& run, const Tolerances& tol);
// Compares two event traces stream by stream.
std::vector<SignalDiff> diff_event_traces(const std::vector<EventRecord>& golden,
                                          const std::vector<EventRecord>& run,
                                          std::int64_t time_tol_ns);
// Compares two VCDs variable by variable.
std::vector<SignalDiff> diff_vcd(const VcdTrace& golden, const VcdTrace& run,
                                 std::int64_t time_tol_ns);

// Compares every trace file (hash.h: trace_files) of two run folders; with
// `only_golden_files`, a trace file of the run that the golden lacks is listed in
// `ignored` rather than counted as a difference (a golden keeps some files only). Throws
// skinsim::InputError if a folder is missing or a trace file cannot be parsed.
DiffReport diff_dirs(const std::filesystem::path& golden_dir, const std::filesystem::path& run_dir,
                     const Tolerances& tol, bool only_golden_files = false);

}  // namespace skinsim::traces
