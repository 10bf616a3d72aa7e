// Signal traces: CSV files of sampled signals, one row per sample time.
//
//   # skinsim signal trace v1
//   # types: int,real,real,text
//   time_ns,theta1_rad,theta2_rad,mode
//   0,0,0.5,free
//   1600000,1.2e-05,0.5,free
//
// Line 1 names the format, line 2 the type of each column (`int`: signed 64-bit
// integer, `real`: double, `text`: a token without ',', '"', '#' or white space; `int`
// and `text` columns are discrete, `real` continuous). Line 3 is the header: each column
// name ends in its unit (`_s`, `_ns`, `_rad`, `_m`, `_V`, `_count`, ...). The first column
// is the time, `time_ns` (int) or `time_s` (real), non-decreasing. Reals are written in
// the shortest text that reads back to the same double (std::to_chars), so a trace is
// bit-identical whenever the values are. Lines end in '\n'; no quoting, no spaces.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/traces/atomic_file.h"

namespace skinsim::traces {

enum class ColumnType { kInt, kReal, kText };

// "int", "real", "text".
std::string_view column_type_name(ColumnType t);

struct ColumnSpec {
  std::string name;  // with its unit suffix, e.g. "theta1_rad"
  ColumnType type = ColumnType::kReal;
};

class AtomicFile;
class BackgroundWriter;

// Streams rows to a CSV file (atomically: the file appears at finish()). Cells are added
// left to right and must match the column types; throws skinsim::InputError on misuse.
// With a writer thread (FileOptions::writer) the cells are checked here and formatted
// there from binary records (the same bytes).
class SignalTraceWriter {
 public:
  SignalTraceWriter(const std::filesystem::path& file, std::vector<ColumnSpec> columns,
                    FileOptions options = {});
  ~SignalTraceWriter();  // without finish() the file is discarded

  SignalTraceWriter& add_int(std::int64_t v);
  SignalTraceWriter& add_real(double v);
  SignalTraceWriter& add_text(std::string_view v);
  // First cell of a `time_ns` column, from a SimTime.
  SignalTraceWriter& add_time(SimTime t) { return add_int(t.count_ns()); }
  // Ends the row; throws if cells are missing or the time went backwards.
  void end_row();
  // Flushes and renames the file into place.
  void finish();
  std::size_t rows() const { return rows_; }
  const std::vector<ColumnSpec>& columns() const { return columns_; }

 private:
  struct Formatter;
  void begin_cell(ColumnType t);
  void post_rows();  // the pending rows to the writer thread, formatted there
  std::vector<ColumnSpec> columns_;
  std::unique_ptr<AtomicFile> file_;
  std::string line_;
  // With a writer thread: the rows as binary records, batched.
  BackgroundWriter* writer_ = nullptr;
  std::string records_;
  std::unique_ptr<Formatter> formatter_;
  std::size_t cell_ = 0;
  std::size_t rows_ = 0;
  double last_time_ = 0;
  bool has_time_ = false;
};

// One column of a trace read back. Exactly one of the value vectors is filled.
struct SignalColumn {
  std::string name;
  ColumnType type = ColumnType::kReal;
  std::vector<std::int64_t> ints;
  std::vector<double> reals;
  std::vector<std::string> texts;
  std::size_t size() const;
  // Value at row i as a double (int and real columns).
  double number(std::size_t i) const;
  // Value at row i as the text the writer would produce.
  std::string text(std::size_t i) const;
};

struct SignalTrace {
  std::vector<SignalColumn> columns;  // columns[0] is the time
  bool types_declared = true;         // false: no "# types:" line, types were inferred
  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  // Time of row i in seconds (time_ns converted, time_s as is).
  double time_s(std::size_t i) const;
  // Index of the column called `name`, or -1.
  int find(std::string_view name) const;
};

// Parses CSV text; `origin` names the source in errors ("FILE:LINE:COL: message").
// A file without the "# types:" line is accepted: each column is int if every value is an
// integer, real if every value is a number, text otherwise.
SignalTrace parse_signal_trace(std::string_view text, const std::string& origin);
// Reads and parses a file (gzip content inflated, FILE.gz read when only that exists,
// gzip.h); throws skinsim::InputError.
SignalTrace read_signal_trace(const std::filesystem::path& file);
// The exact bytes SignalTraceWriter would produce for `trace` (used to check round trips).
std::string format_signal_trace(const SignalTrace& trace);

}  // namespace skinsim::traces
