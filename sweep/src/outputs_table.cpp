// results.csv and summary.json (see outputs.h).
#include <cctype>
#include <cmath>
#include <map>

#include "outputs.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/scenario/duration.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/number_format.h"

namespace skinsim::sweep::detail {
namespace {

// A CSV field, quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The CSV style of every skinsim table (docs/traces.md): name_unit, the unit appended only
// when the name does not already end in it ("settle" s -> "settle_s"; "df_hz" Hz stays).
std::string with_unit(const std::string& name, const std::string& unit) {
  if (unit.empty()) return name;
  std::string u;
  for (const char c : unit) {
    if (c == '/')
      u += "_per_";
    else if (c != ' ')
      u += c;
  }
  auto lower = [](std::string t) {
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  const std::string tail = "_" + lower(u);
  if (name.size() > tail.size() && lower(name).ends_with(tail)) return name;
  return name + "_" + u;
}

struct Columns {
  std::vector<std::string> values, labels;  // metric names, first-seen order over the cases
};

Columns columns_of(const std::vector<CaseRecord>& records) {
  Columns c;
  auto add = [](std::vector<std::string>& to, const std::string& name) {
    for (const auto& n : to)
      if (n == name) return;
    to.push_back(name);
  };
  for (const auto& r : records) {
    for (const auto& [k, v] : r.metrics.values) add(c.values, k);
    for (const auto& [k, v] : r.metrics.labels) add(c.labels, k);
  }
  return c;
}

// Exact decimal seconds of an integer number of nanoseconds ("0.018", "-1.5", "0").
std::string seconds_text(std::int64_t ns) {
  const bool negative = ns < 0;
  const std::uint64_t a =
      negative ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
  std::string frac = std::to_string(a % 1000000000u);
  frac = std::string(9 - frac.size(), '0') + frac;
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  return (negative ? "-" : "") + std::to_string(a / 1000000000u) + (frac.empty() ? "" : "." + frac);
}

// The table text of one parameter value: numbers in shortest form, durations in exact
// decimal seconds, anything else as given.
std::string parameter_cell(const Parameter& p, const std::string& value) {
  if (p.type == "duration") {
    if (const auto t = scenario::parse_duration(value)) return seconds_text(t->count_ns());
    return value;
  }
  double x = 0;
  if ((p.type == "number" || p.type == "integer") && numeric_value(p, value, x))
    return p.type == "integer" ? traces::format_int(std::llround(x)) : traces::format_double(x);
  return value;
}

}  // namespace

std::string unit_of_metric(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"_m", "m"},     {"_rad", "rad"}, {"_s", "s"}, {"_counts", "counts"}, {"_hz", "Hz"},
      {"_deg", "deg"}, {"_v", "V"},     {"_a", "A"}, {"_ppm", "ppm"},       {"_mm", "mm"}};
  for (const auto& [suffix, unit] : suffixes)
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return unit;
  return "";
}

std::string results_csv(const Study& study, const std::vector<CaseRecord>& records) {
  const Columns cols = columns_of(records);
  std::string out = "index";
  if (study.worlds) out += ",world";
  for (const Parameter& p : study.parameters) out += "," + csv_field(with_unit(p.key, p.unit));
  for (const auto& n : cols.values) out += "," + csv_field(with_unit(n, unit_of_metric(n)));
  for (const auto& n : cols.labels) out += "," + csv_field(n);
  out += "\n";
  for (const CaseRecord& r : records) {
    out += std::to_string(r.c.index);
    if (study.worlds) out += "," + (r.c.world ? std::to_string(*r.c.world) : std::string());
    for (std::size_t k = 0; k < study.parameters.size(); ++k)
      out += "," + csv_field(parameter_cell(study.parameters[k], r.c.sets[k].second));
    for (const auto& n : cols.values) {
      out += ",";
      for (const auto& [k, v] : r.metrics.values)
        if (k == n) {
          traces::append_double(out, v);
          break;
        }
    }
    for (const auto& n : cols.labels) {
      out += ",";
      for (const auto& [k, v] : r.metrics.labels)
        if (k == n) {
          out += csv_field(v);
          break;
        }
    }
    out += "\n";
  }
  return out;
}

nlohmann::json summary_json(const Study& study, const std::string& study_hash,
                            const std::vector<CaseRecord>& records, const std::string& csv,
                            const std::string& software_version) {
  nlohmann::json j;
  j["format_version"] = 1;  // the study summary's layout (docs/studies.md)
  j["study"] = study.name;
  j["study_hash"] = study_hash;
  j["kind"] = study.kind;
  j["fidelity"] = study.fidelity ? hardware_models::fidelity_name(*study.fidelity) : "scenario";
  j["seed"] = study.seed;
  j["shuffle"] = study.shuffle;
  j["samples"] = study.samples;
  j["base_scenario"] = study.base_scenario_as_written;
  j["base_scenario_hash"] = study.base_scenario_hash;
  j["case_count"] = records.size();
  j["software_version"] = software_version;
  j["results_sha256"] = traces::sha256_hex(csv);
  j["parameters"] = nlohmann::json::array();
  for (const Parameter& p : study.parameters) {
    nlohmann::json q;
    q["key"] = p.key;
    q["unit"] = p.unit;
    q["mode"] = p.mode == Parameter::Mode::kValues  ? "values"
                : p.mode == Parameter::Mode::kRange ? "range"
                                                    : "random";
    if (p.mode == Parameter::Mode::kRandom) {
      q["min"] = p.min;
      q["max"] = p.max;
    } else {
      q["values"] = p.values;
    }
    j["parameters"].push_back(q);
  }
  const Columns cols = columns_of(records);
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& n : cols.values) {
    double lo = 0, hi = 0, sum = 0;
    std::size_t count = 0, non_finite = 0;
    for (const auto& r : records)
      for (const auto& [k, v] : r.metrics.values) {
        if (k != n) continue;
        if (!std::isfinite(v)) {
          ++non_finite;
          continue;
        }
        lo = count ? std::min(lo, v) : v;
        hi = count ? std::max(hi, v) : v;
        sum += v;
        ++count;
      }
    nlohmann::json m;
    m["unit"] = unit_of_metric(n);
    m["count"] = count;
    m["non_finite"] = non_finite;
    if (count) {
      m["min"] = lo;
      m["max"] = hi;
      m["mean"] = sum / static_cast<double>(count);
    }
    metrics[n] = m;
  }
  j["metrics"] = metrics;
  nlohmann::json labels = nlohmann::json::object();
  for (const auto& n : cols.labels) {
    std::map<std::string, std::size_t> counts;
    for (const auto& r : records)
      for (const auto& [k, v] : r.metrics.labels)
        if (k == n) ++counts[v];
    labels[n] = counts;
  }
  j["labels"] = labels;
  if (study.worlds) {
    const worlds::WorldGenParams& w = study.worlds->params;
    j["worlds"] = {
        {"seed", study.worlds->seed},
        {"count", w.count},
        {"first", w.first},
        {"obstacles", std::to_string(w.min_obstacles) + ".." + std::to_string(w.max_obstacles)},
        {"step_deg", w.grid_step_deg},
        {"attempts", w.attempts}};
    j["tally"] = worlds_tally(records);
  }
  if (study.kind == "faults") j["campaign"] = campaign_tally(records);
  return j;
}

}  // namespace skinsim::sweep::detail
