// GTKWave's companions of a VCD: a save file (.gtkw) that opens with the traces in groups,
// a translate filter (value -> name) and the FST form written by GTKWave's own vcd2fst.
//
//   std::vector<GtkwGroup> g{{"bus", {{"skinsim.senscon.mux_addr", gtkw::kHex}}}};
//   write_file_atomic(dir / "digital.gtkw", gtkw_text("digital.vcd", g, end_ns));
//   write_fst(dir / "digital.vcd", dir / "digital.fst");  // false: vcd2fst not on PATH
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace skinsim::traces {

// Trace flags of the save file (GTKWave's TR_* bits, analyzer.h), as written after '@'.
namespace gtkw {
inline constexpr std::uint32_t kHex = 0x2, kDec = 0x4, kBin = 0x8, kRjustify = 0x20, kBlank = 0x200,
                               kSigned = 0x400, kTranslated = 0x2000, kAnalogStep = 0x8000,
                               kGroupBegin = 0x800000, kGroupEnd = 0x1000000;
}  // namespace gtkw

struct GtkwTrace {
  std::string name;            // full dotted VCD name, e.g. "skinsim.module0.analog_out_V"
  std::uint32_t flags = 0;     // gtkw:: bits (kRjustify is added)
  std::string translate_file;  // a filter file for kTranslated, relative to the save file
};
struct GtkwGroup {
  std::string title;
  std::vector<GtkwTrace> traces;
};

// The save file's text: the dump file name, the whole run in view, one open group each.
std::string gtkw_text(std::string_view dumpfile, const std::vector<GtkwGroup>& groups,
                      std::int64_t end_ns);
// A translate filter file: one "value name" line per entry, values in decimal.
std::string gtkw_filter_text(const std::vector<std::pair<std::int64_t, std::string>>& names);

// The first executable `name` in $PATH, or empty.
std::filesystem::path find_on_path(std::string_view name);
// Converts `vcd` to `fst` with vcd2fst (through a temporary, renamed when complete);
// false when vcd2fst is not on PATH; InputError when it fails.
bool write_fst(const std::filesystem::path& vcd, const std::filesystem::path& fst);

}  // namespace skinsim::traces
