// Streaming trace readers for the viewer (viewer_read.h).
#include "skinsim/report/viewer_read.h"

#include <cmath>
#include <map>
#include <set>

#include "skinsim/core/error.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/text_lines.h"

namespace skinsim::report {
namespace {
namespace fs = std::filesystem;

InputError error_at(const fs::path& file, std::size_t line, std::size_t col, const std::string& m) {
  return InputError(file.string() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " +
                    m);
}

// Whitespace-separated words of one line.
std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

}  // namespace

void for_each_row(const fs::path& file, const std::vector<ColumnRequest>& columns,
                  const std::function<void(const std::vector<std::int64_t>&)>& row) {
  traces::TraceLineReader in(file);  // plain or gzip (gzip.h)
  std::string line;
  std::size_t n = 0;
  while (in.getline(line)) {  // comments, then the header
    ++n;
    if (line.empty() || line[0] != '#') break;
  }
  const auto names = traces::split(line, ',');
  std::vector<std::size_t> at;
  for (const auto& c : columns) {
    std::size_t k = 0;
    while (k < names.size() && names[k] != c.name) ++k;
    if (k == names.size())
      throw error_at(file, n, 1, "no column " + c.name + " (not a skinsim run?)");
    at.push_back(k);
  }
  std::vector<std::int64_t> values(columns.size());
  while (in.getline(line)) {
    ++n;
    if (line.empty()) continue;
    const auto cells = traces::split(line, ',');
    if (cells.size() != names.size())
      throw error_at(file, n, 1,
                     "row has " + std::to_string(cells.size()) + " cells, header " +
                         std::to_string(names.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string_view cell = cells[at[c]];
      std::int64_t i = 0;
      double d = 0;
      if (columns[c].scale == 0 ? traces::parse_int(cell, i)
                                : traces::parse_double(cell, d) && std::isfinite(d)) {
        values[c] = columns[c].scale == 0 ? i : std::llround(d * columns[c].scale);
        continue;
      }
      throw error_at(file, n, static_cast<std::size_t>(cell.data() - line.data()) + 1,
                     "bad value '" + std::string(cell) + "' in column " + columns[c].name);
    }
    row(values);
  }
}

std::vector<std::vector<std::int64_t>> read_columns(const fs::path& file,
                                                    const std::vector<ColumnRequest>& columns) {
  std::vector<std::vector<std::int64_t>> out(columns.size());
  for_each_row(file, columns, [&](const std::vector<std::int64_t>& v) {
    for (std::size_t c = 0; c < v.size(); ++c) out[c].push_back(v[c]);
  });
  return out;
}

std::vector<VcdLine> read_vcd_lines(const fs::path& file) {
  std::vector<VcdLine> vars;
  for_each_vcd_change(
      file, [&](const VcdLine& v) { vars.push_back(v); },
      [&](std::size_t k, std::int64_t t, std::int64_t v) {
        vars[k].times_ns.push_back(t);
        vars[k].values.push_back(v);
      });
  return vars;
}

void for_each_vcd_change(
    const fs::path& file, const std::function<void(const VcdLine&)>& var,
    const std::function<void(std::size_t, std::int64_t, std::int64_t)>& on_change) {
  traces::TraceLineReader in(file);
  std::size_t vars = 0;
  std::map<std::string, std::size_t, std::less<>> by_id;
  std::set<std::string, std::less<>> real_ids;  // real variables: the viewer draws lines only
  std::vector<std::string> scopes;
  std::string line;
  std::size_t n = 0;
  bool header = true;
  std::int64_t now = 0;
  auto fail = [&](const std::string& m) { return error_at(file, n, 1, m); };
  auto change = [&](std::string_view digits, std::string_view id) {
    const auto it = by_id.find(id);
    if (it == by_id.end()) throw fail("unknown VCD identifier '" + std::string(id) + "'");
    std::int64_t v = 0;
    for (const char c : digits) v = (c == '0' || c == '1') && v >= 0 ? v * 2 + (c - '0') : -1;
    on_change(it->second, now, v);
  };
  while (in.getline(line)) {
    ++n;
    const auto w = words(line);
    if (w.empty()) continue;
    if (header) {
      if (w[0] == "$scope" && w.size() >= 3) {
        scopes.emplace_back(w[2]);
      } else if (w[0] == "$upscope") {
        if (scopes.empty()) throw fail("$upscope without $scope");
        scopes.pop_back();
      } else if (w[0] == "$var") {
        if (w.size() < 6) throw fail("short $var line");
        if (w[1] == "real") {
          real_ids.emplace(w[3]);
          continue;
        }
        VcdLine v;
        for (std::size_t s = 1; s < scopes.size(); ++s) v.name += scopes[s] + ".";
        v.name += std::string(w[4]);
        std::int64_t width = 0;
        if (!traces::parse_int(w[2], width) || width < 1 || width > 62)
          throw fail("bad $var width");
        v.width = static_cast<int>(width);
        by_id.emplace(std::string(w[3]), vars++);
        var(v);
      } else if (w[0] == "$timescale") {
        const bool ns =
            (w.size() >= 3 && w[1] == "1" && w[2] == "ns") || (w.size() >= 2 && w[1] == "1ns");
        if (!ns) throw fail("only a timescale of 1 ns is read");
      } else if (w[0] == "$enddefinitions") {
        header = false;
      }
      continue;
    }
    const std::string_view s = w[0];
    if (s[0] == '#') {
      if (!traces::parse_int(s.substr(1), now)) throw fail("bad time " + std::string(s));
    } else if (s[0] == 'b' || s[0] == 'B') {
      if (w.size() < 2) throw fail("vector value without identifier");
      change(s.substr(1), w[1]);
    } else if (s[0] == 'r' || s[0] == 'R') {
      if (w.size() < 2 || !real_ids.contains(w[1])) throw fail("real value of no real variable");
    } else if (s[0] == '0' || s[0] == '1' || s[0] == 'x' || s[0] == 'X' || s[0] == 'z' ||
               s[0] == 'Z') {
      change(s.substr(0, 1), s.substr(1));
    } else if (s != "$dumpvars" && s != "$end" && s != "$dumpall" && s != "$dumpon" &&
               s != "$dumpoff") {
      throw fail("unexpected '" + std::string(s) + "'");
    }
  }
  if (header) throw fail("no $enddefinitions");
}

}  // namespace skinsim::report
