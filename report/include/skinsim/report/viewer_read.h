// Streaming readers of a run's two large traces for the viewer, one line at a time and only
// what the page shows: a 600 s run has 2 million ADC samples and 7 million VCD changes,
// which the traces library's readers (every cell kept as parsed, the VCD tokenised whole)
// hold in gigabytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace skinsim::report {

// A column to read from a signal trace: an int column as it is (scale 0), or a real column
// multiplied by `scale` and rounded to an integer (1e6: volts to microvolts).
struct ColumnRequest {
  std::string name;
  double scale = 0;
};

// The requested columns of a signal trace (CSV, traces/signal_trace.h), in request order.
// Throws skinsim::InputError "FILE:LINE:COL: ..." for a missing column or a bad cell.
std::vector<std::vector<std::int64_t>> read_columns(const std::filesystem::path& file,
                                                    const std::vector<ColumnRequest>& columns);

// The same, streamed: `row` gets each row's requested values in request order.
void for_each_row(const std::filesystem::path& file, const std::vector<ColumnRequest>& columns,
                  const std::function<void(const std::vector<std::int64_t>&)>& row);

// One VCD variable: its dotted name below the top scope, width and value changes (x or z
// read as -1), the $dumpvars value first.
struct VcdLine {
  std::string name;
  int width = 1;
  std::vector<std::int64_t> times_ns, values;
};

// Every variable of a VCD as VcdWriter writes it (traces/vcd.h: one statement a line,
// timescale 1 ns), in declaration order. Throws skinsim::InputError "FILE:LINE: ...".
std::vector<VcdLine> read_vcd_lines(const std::filesystem::path& file);
// The same, streamed: `var` for each variable as it is declared (its name and width, no
// changes; the k-th call is variable k), then `change(k, time_ns, value)` for every change.
void for_each_vcd_change(
    const std::filesystem::path& file, const std::function<void(const VcdLine&)>& var,
    const std::function<void(std::size_t, std::int64_t, std::int64_t)>& change);

}  // namespace skinsim::report
