// VCD (IEEE 1364 value change dump) of the digital lines, for GTKWave.
//
//   VcdWriter vcd(dir / "digital.vcd");
//   auto mux = vcd.add_signal("senscon", "mux_addr", 4);      // 4-bit vector
//   auto start = vcd.add_signal("senscon", "adc_start", 1);   // wire
//   auto v = vcd.add_real("module0", "analog_out_V");           // $var real 64
//   vcd.change(SimTime::us(3), mux, 5);
//   vcd.change_real(SimTime::us(3), v, 1.25);                   // r1.25 <id>
//   vcd.finish(end_time);
//
// Header: $version, $timescale 1 ns, one $scope module per scope under the top scope
// "skinsim", $var wire <width> <id> <name> [<msb>:0] for every signal, $enddefinitions,
// then $dumpvars with the initial values at #0. Value changes follow in time order with
// integer ns timestamps. Reals are written with the shortest round-trip text
// (format_double). Several changes of one signal at the same time collapse to the
// last one (VCD cannot show a zero-width pulse); changes at one time are written in
// declaration order; a change to the current value writes nothing. No $date, so the file
// is the same on every run. With a writer thread (FileOptions::writer) the changes are
// checked and collapsed here and their text made there from binary records (the same
// bytes).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/traces/atomic_file.h"

namespace skinsim::traces {

class AtomicFile;
class BackgroundWriter;

struct VcdSignal {
  std::size_t index = 0;
};

// Told what the file says as it is written, as numbers (a reader of the run's records need
// not parse the file back: report::TracedSeries).
class VcdListener {
 public:
  virtual ~VcdListener() = default;
  // Each $var of the header, in the file's order, before any value: its dotted name below
  // the top scope ("senscon.mux_addr"), width and whether it is real.
  virtual void vcd_variable(const std::string& name, int width, bool real) = 0;
  // A value line of a non-real variable (`variable`: its position in the header), at
  // time_ns; the $dumpvars values at 0 come first.
  virtual void vcd_value(std::size_t variable, std::int64_t time_ns, std::uint64_t value) = 0;
};

class VcdWriter {
 public:
  explicit VcdWriter(const std::filesystem::path& file, std::string top_scope = "skinsim",
                     FileOptions options = {});
  ~VcdWriter();  // without finish() the file is discarded

  // Declares a signal before the first change(); `scope` may be "" (top) or dotted
  // ("senscon.module2"). Width 1..64 bits; `initial` is its value at time 0.
  VcdSignal add_signal(std::string_view scope, std::string_view name, int width,
                       std::uint64_t initial = 0);
  // Declares a `real` variable (IEEE 1364 $var real 64), `initial` at time 0; finite only.
  VcdSignal add_real(std::string_view scope, std::string_view name, double initial = 0);
  // Sets a real variable's value at time t (same time rules as change()).
  void change_real(SimTime t, VcdSignal s, double value);
  // Sets a signal's value at time t (non-decreasing across calls; throws
  // skinsim::InputError otherwise, or if value does not fit in the width).
  void change(SimTime t, VcdSignal s, std::uint64_t value);
  // Writes pending changes and a final timestamp `end` (>= the last change), renames the
  // file into place.
  void finish(SimTime end);

  // From now on (before the first change) `listener` hears the header and every value.
  void set_listener(VcdListener* listener) { listener_ = listener; }

  // The identifier code of signal index i ("!", "\"", ..., then two characters).
  static std::string id_code(std::size_t i);

 private:
  struct Signal {
    std::string scope, name, id;
    int width = 1;
    bool real = false;  // a `real` variable: the doubles below hold its value
    double real_value = 0, real_pending = 0;
    std::uint64_t value = 0;    // last written value
    std::uint64_t pending = 0;  // value at current_time_ (if its pending bit is set)
  };
  struct Formatter;
  VcdSignal declare(std::string_view scope, std::string_view name, int width);
  Signal& at_time(SimTime t, VcdSignal sig);  // checks and moves the time; the signal
  void write_header();
  void flush_pending();
  void post_changes();  // the pending instants to the writer thread, formatted there
  std::string value_text(const Signal& s, std::uint64_t v) const;
  void append_value(std::string& out, const Signal& s) const;  // value_text + '\n'

  std::unique_ptr<AtomicFile> file_;
  std::string top_;
  std::vector<Signal> signals_;
  // A bit per signal (by index) with a pending value: flushed in declaration order.
  std::vector<std::uint64_t> pending_bits_;
  bool any_pending_ = false;
  std::string out_;  // one instant's text
  bool header_written_ = false;
  std::int64_t current_time_ns_ = 0;
  std::int64_t last_written_time_ns_ = 0;
  VcdListener* listener_ = nullptr;
  std::vector<std::size_t> header_position_;  // by signal index, set by write_header()
  // With a writer thread: the instants' changes as binary records, batched.
  BackgroundWriter* writer_ = nullptr;
  std::string records_;
  std::unique_ptr<Formatter> formatter_;
};

// A parsed VCD: signals by full dotted name ("skinsim.senscon.mux_addr") with their value
// changes (time_ns, value), the $dumpvars value first at time 0. Used by the trace diff.
struct VcdTrace {
  struct Var {
    int width = 1;
    std::vector<std::pair<std::int64_t, std::string>> changes;  // value as binary digits
    bool real = false;  // a $var real: values are the decimal text as written
  };
  std::map<std::string, Var> vars;
  std::int64_t end_time_ns = 0;
};
// Parses the subset of VCD that VcdWriter writes (and other tools commonly write: scalar
// and vector changes, x/z digits, timescale 1 ns only). Errors "ORIGIN:LINE:COL: ...".
VcdTrace parse_vcd(std::string_view text, const std::string& origin);
VcdTrace read_vcd(const std::filesystem::path& file);

}  // namespace skinsim::traces
