// The out-of-range cases of the schema, generated from scenario::schema_keys(): for each
// numeric key (number, integer, duration) and each end of its declared range, the value
// just beyond that end, written into a scenario file at a known line and column. Then the
// skinsim command's four loaders of a scenario (validate, run, timing, a study's base
// scenario) must each refuse it with the same FILE:LINE:COL error at that key and exit 2.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skinsim/scenario/duration.h"
#include "skinsim/scenario/number_text.h"
#include "skinsim/scenario/schema.h"

namespace skinsim::apps::test {

struct RangeCase {
  std::string key;        // "arm.dynamics.gravity_m_s2", "hardware.modules[2].f0_hz"
  std::string value;      // the scenario text of the value just beyond one end
  std::string yaml;       // the scenario file
  int line = 0, col = 0;  // where the value stands in it (1-based)
};

// The text of the value just beyond `end` (below the minimum if `below`), or nullopt when
// the key's type cannot spell it (an integer beyond int64).
inline std::optional<std::string> beyond(const scenario::SchemaKey& k, double end, bool exclusive,
                                         bool below) {
  const double dir =
      below ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (k.type == "integer") {
    const double x = exclusive ? end : end + (below ? -1 : 1);
    if (!(std::abs(x) < 9e18)) return std::nullopt;
    return std::to_string(static_cast<std::int64_t>(x));
  }
  if (k.type == "duration") {
    const double ns = std::round(end * 1e9) + (exclusive ? 0 : (below ? -1 : 1));
    if (ns < 0) return std::to_string(static_cast<std::int64_t>(ns)) + " ns";
    return scenario::format_duration(SimTime::ns(static_cast<std::int64_t>(ns)));
  }
  return scenario::format_number(exclusive ? end : std::nextafter(end, dir));
}

// A flow-map element of a list, every leaf of `element` from the schema's values, the key
// `leaf` replaced by `value`; `col` gets the value's column offset within the element.
inline std::optional<std::string> element_text(const std::vector<scenario::SchemaKey>& element,
                                               const std::string& prefix, const std::string& leaf,
                                               const std::string& value, std::size_t& col) {
  std::string out = "{";
  for (const scenario::SchemaKey& e : element) {
    const std::string name = e.path.substr(prefix.size());
    if (name.find_first_of(".[") != std::string::npos) return std::nullopt;  // nested: not flat
    std::string v;
    if (e.type == "number")
      v = scenario::format_number(e.number);
    else if (e.type == "integer")
      v = std::to_string(static_cast<std::int64_t>(e.number));
    else if (e.type == "boolean")
      v = e.number != 0 ? "true" : "false";
    else if (e.type == "duration")
      v = scenario::format_duration(SimTime::ns(std::llround(e.number * 1e9)));
    else if (e.type == "text")
      v = "\"" + e.text + "\"";
    else
      return std::nullopt;
    if (out.size() > 1) out += ", ";
    out += name + ": ";
    if (name == leaf) {
      col = out.size();
      v = value;
    }
    out += v;
  }
  return out + "}";
}

// Every case of the default scenario's schema, in schema order.
inline std::vector<RangeCase> range_cases() {
  const std::vector<scenario::SchemaKey> keys = scenario::schema_keys(scenario::Scenario{});
  std::vector<RangeCase> out;
  for (const scenario::SchemaKey& k : keys) {
    if (k.type != "number" && k.type != "integer" && k.type != "duration") continue;
    for (const bool below : {true, false}) {
      const std::optional<double> end = below ? k.range.min : k.range.max;
      if (!end) continue;
      const auto value =
          beyond(k, *end, below ? k.range.min_exclusive : k.range.max_exclusive, below);
      if (!value) continue;
      RangeCase c{k.path, *value, "", 0, 0};
      // Sections down to the key (or to its list), one per line, two spaces deeper each.
      const std::size_t bracket = k.path.find('[');
      const std::string head = k.path.substr(0, bracket);
      std::vector<std::string> parts;
      for (std::size_t at = 0, dot; at <= head.size(); at = dot + 1) {
        dot = head.find('.', at);
        if (dot == std::string::npos) dot = head.size();
        parts.push_back(head.substr(at, dot - at));
      }
      std::string yaml;
      for (std::size_t i = 0; i + 1 < parts.size(); ++i)
        yaml += std::string(2 * i, ' ') + parts[i] + ":\n";
      const std::string indent(2 * (parts.size() - 1), ' ');
      if (bracket == std::string::npos) {
        yaml += indent + parts.back() + ": " + *value + "\n";
        c.line = static_cast<int>(parts.size());
        c.col = static_cast<int>(indent.size() + parts.back().size() + 3);
      } else {
        // A key of a list element: the whole list as the schema has it, flow maps.
        const std::size_t close = k.path.find(']', bracket);
        const std::string list = k.path.substr(0, bracket);
        const std::string leaf = k.path.substr(close + 2);
        const std::size_t index = std::stoul(k.path.substr(bracket + 1, close - bracket - 1));
        yaml += indent + parts.back() + ":\n";
        bool flat = true;
        for (std::size_t i = 0;; ++i) {
          const std::string prefix = list + "[" + std::to_string(i) + "].";
          std::vector<scenario::SchemaKey> element;
          for (const auto& e : keys)
            if (e.path.rfind(prefix, 0) == 0) element.push_back(e);
          if (element.empty()) break;
          std::size_t col = 0;
          const auto text = element_text(element, prefix, i == index ? leaf : "", *value, col);
          if (!text) {
            flat = false;
            break;
          }
          yaml += indent + "  - " + *text + "\n";
          if (i == index) {
            c.line = static_cast<int>(parts.size() + 1 + i);
            c.col = static_cast<int>(indent.size() + 4 + col + 1);
          }
        }
        if (!flat) continue;
      }
      c.yaml = yaml;
      out.push_back(std::move(c));
    }
  }
  return out;
}

// Exit status and stderr of `command` (stdout discarded).
struct Outcome {
  int status = -1;
  std::string err;
};

inline Outcome run_command(const std::string& command, const std::filesystem::path& err_file) {
  const std::string full = command + " >/dev/null 2>'" + err_file.string() + "'";
  const int raw = std::system(full.c_str());
  Outcome o;
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err_file);
  o.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return o;
}

// The first line of `text` that reports an error at `where` (FILE:LINE:COL: error: KEY:).
inline std::string error_line(const std::string& text, const std::string& where) {
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    if (line.rfind(where, 0) == 0) return line;
    at = end + 1;
  }
  return "";
}

// Checks one case with the skinsim command `exe` in the folder `dir`.
inline void check_case(const std::string& exe, const std::filesystem::path& dir,
                       const RangeCase& c) {
  namespace fs = std::filesystem;
  const fs::path scenario = dir / "scenario.yaml", study = dir / "study.yaml";
  const fs::path err = dir / "stderr.txt";
  std::ofstream(scenario) << c.yaml;
  std::ofstream(study) << "study: {name: s, kind: selftest, base_scenario: scenario.yaml}\n"
                          "parameters: [{key: sim.seed, values: [1]}]\n";
  const std::string where = scenario.string() + ":" + std::to_string(c.line) + ":" +
                            std::to_string(c.col) + ": error: " + c.key + ": ";
  const std::string q = "'" + exe + "' ";
  const std::array<std::pair<const char*, std::string>, 4> commands = {{
      {"validate", q + "validate '" + scenario.string() + "'"},
      {"run",
       q + "run '" + scenario.string() + "' -o '" + (dir / "run").string() + "' -q --no-plot"},
      {"timing", q + "timing '" + scenario.string() + "' -o '" + (dir / "timing").string() +
                     "' -q --no-plot"},
      {"study", q + "study '" + study.string() + "' -o '" + (dir / "study").string() + "' -q"},
  }};
  std::string first;
  for (const auto& [name, command] : commands) {
    const Outcome o = run_command(command, err);
    const std::string line = error_line(o.err, where);
    EXPECT_EQ(o.status, 2) << name << " " << c.key << "=" << c.value << "\n" << o.err;
    EXPECT_FALSE(line.empty()) << name << " " << c.key << "=" << c.value << ": no error at "
                               << where << "\n"
                               << o.err;
    if (first.empty()) first = line;
    EXPECT_EQ(line, first) << name << " " << c.key << "=" << c.value;
  }
  for (const char* out : {"run", "timing", "study"})
    EXPECT_FALSE(fs::exists(dir / out)) << c.key << "=" << c.value << ": " << out << " wrote";
}

}  // namespace skinsim::apps::test
