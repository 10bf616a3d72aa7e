// GTKWave save files, translate filters, and FST through vcd2fst (gtkwave.h).
#include "skinsim/traces/gtkwave.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/spawn.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%x", v);
  return buf;
}
}  // namespace

std::string gtkw_text(std::string_view dumpfile, const std::vector<GtkwGroup>& groups,
                      std::int64_t end_ns) {
  std::string s = "[*] skinsim: the groups of a run's digital.vcd (docs/traces.md)\n";
  s += "[dumpfile] \"" + std::string(dumpfile) + "\"\n";
  s += "[timestart] 0\n[size] 1400 900\n[pos] -1 -1\n";
  // Zoom: log2 of ns per pixel, so the whole run fits about 1000 pixels.
  int zoom = 0;
  for (std::int64_t w = end_ns / 1000; w > 1; w /= 2) ++zoom;
  s += "*-" + std::to_string(zoom) + ".000000 0\n";
  s += "[treeopen] skinsim.\n[sst_width] 240\n[signals_width] 280\n[sst_expanded] 1\n";
  for (const auto& g : groups) {
    s += "@" + hex(gtkw::kGroupBegin | gtkw::kBlank) + "\n-" + g.title + "\n";
    for (const auto& t : g.traces) {
      s += "@" + hex(t.flags | gtkw::kRjustify) + "\n";
      if (!t.translate_file.empty()) s += "^1 " + t.translate_file + "\n";
      s += t.name + "\n";
    }
    s += "@" + hex(gtkw::kGroupEnd | gtkw::kBlank) + "\n-" + g.title + "\n";
  }
  s += "[pattern_trace] 1\n[pattern_trace] 0\n";
  return s;
}

std::string gtkw_filter_text(const std::vector<std::pair<std::int64_t, std::string>>& names) {
  std::string s;
  for (const auto& [v, n] : names) s += std::to_string(v) + " " + n + "\n";
  return s;
}

fs::path find_on_path(std::string_view name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty()) {
      const fs::path p = fs::path(std::string(dir)) / std::string(name);
      std::error_code ec;
      if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p;
    }
    if (colon == std::string_view::npos) return {};
    rest.remove_prefix(colon + 1);
  }
}

bool write_fst(const fs::path& vcd, const fs::path& fst) {
  const fs::path tool = find_on_path("vcd2fst");
  if (tool.empty()) return false;
  const fs::path tmp = unique_temp_sibling(fst);
  const fs::path err = unique_temp_sibling(fst.string() + ".stderr");
  const SpawnResult r = spawn_and_wait({tool.string(), vcd.string(), tmp.string()}, err);
  std::error_code ec;
  if (!r.spawn_error.empty() || r.exit_status != 0 || !fs::is_regular_file(tmp, ec)) {
    fs::remove(tmp, ec);
    throw skinsim::InputError("vcd2fst failed on " + vcd.string() +
                              (r.spawn_error.empty() ? "" : ": " + r.spawn_error) +
                              (r.stderr_text.empty() ? "" : ":\n" + r.stderr_text));
  }
  fs::rename(tmp, fst);
  return true;
}

}  // namespace skinsim::traces
