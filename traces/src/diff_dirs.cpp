// Comparison of two run folders and the report in JSON and text.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

#include "skinsim/core/error.h"
#include "skinsim/traces/diff.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/number_format.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string kind_of_file(std::string_view f) {
  if (ends_with(f, ".csv")) return "signals";
  if (ends_with(f, ".events")) return "events";
  return "vcd";
}

void require_dir(const fs::path& d, const char* what) {
  if (!fs::is_directory(d))
    throw skinsim::InputError(std::string(what) + " folder " + d.string() + " does not exist");
}

// A value for JSON: a number if the text is one, else the text.
nlohmann::json value_json(const std::optional<std::string>& v) {
  if (!v) return nullptr;
  double d = 0;
  if (parse_double(*v, d) && std::isfinite(d)) {
    std::int64_t i = 0;
    if (parse_int(*v, i)) return i;
    return d;
  }
  return *v;
}

nlohmann::json sample_json(const std::optional<SampleDiff>& d) {
  if (!d) return nullptr;
  nlohmann::json j;
  j["time_s"] = d->time_s;
  if (d->time_ns) j["time_ns"] = *d->time_ns;
  j["side"] = d->side;
  j["golden"] = value_json(d->golden);
  j["run"] = value_json(d->run);
  j["delta"] =
      d->delta && std::isfinite(*d->delta) ? nlohmann::json(*d->delta) : nlohmann::json(nullptr);
  j["only_in"] = d->only_in.empty() ? nlohmann::json(nullptr) : nlohmann::json(d->only_in);
  j["other_time_s"] = d->other_time_s ? nlohmann::json(*d->other_time_s) : nlohmann::json(nullptr);
  return j;
}

std::string time_text(double time_s, std::optional<std::int64_t> time_ns) {
  return time_ns ? fmt::format("t={} ns", *time_ns) : "t=" + format_double(time_s) + " s";
}

std::string sample_text(const SampleDiff& d, bool time_ns_delta) {
  std::string s = time_text(d.time_s, d.time_ns);
  if (!d.only_in.empty()) {  // a row of one side: its value, and where the other's nearest is
    const bool golden = d.only_in == "golden";
    const std::string other = golden ? "run" : "golden";
    s += " " + d.only_in + "=" + (golden ? d.golden : d.run).value_or("(none)") + ": only in " +
         d.only_in;
    const auto& theirs = golden ? d.run : d.golden;
    if (theirs && d.other_time_s) {
      s += " (nearest " + other + " sample " + time_text(*d.other_time_s, d.other_time_ns) + " " +
           other + "=" + *theirs + ")";
    } else {
      s += " (the " + other + " has no such sample)";
    }
    return s;
  }
  s += " golden=" + d.golden.value_or("(none)") + " run=" + d.run.value_or("(none)");
  if (d.delta) s += " delta=" + format_double(*d.delta) + (time_ns_delta ? " ns" : "");
  s += " (" + d.side + " sample unmatched)";
  return s;
}
}  // namespace

std::string_view diff_status_name(DiffStatus s) {
  switch (s) {
    case DiffStatus::kSame:
      return "same";
    case DiffStatus::kDifferent:
      return "different";
    case DiffStatus::kMissingInRun:
      return "missing_in_run";
    case DiffStatus::kMissingInGolden:
      return "missing_in_golden";
  }
  return "?";
}

bool DiffReport::same() const { return differences() == 0; }

std::size_t DiffReport::differences() const {
  std::size_t n = 0;
  for (const auto& f : files) {
    if (f.status == DiffStatus::kMissingInRun || f.status == DiffStatus::kMissingInGolden) ++n;
    for (const auto& s : f.signals) n += s.status != DiffStatus::kSame;
  }
  return n;
}

DiffReport diff_dirs(const fs::path& golden_dir, const fs::path& run_dir, const Tolerances& tol,
                     bool only_golden_files) {
  require_dir(golden_dir, "golden");
  require_dir(run_dir, "run");
  DiffReport report;
  report.golden_dir = golden_dir.string();
  report.run_dir = run_dir.string();
  // Files pair by their name without ".gz": a compressed trace compares with a plain one.
  const auto by_name = [](const fs::path& dir) {
    std::map<std::string, std::string> m;
    for (const auto& f : trace_files(dir)) m.emplace(std::string(logical_trace_name(f)), f);
    return m;
  };
  const auto in_g = by_name(golden_dir), in_r = by_name(run_dir);
  std::set<std::string> all;
  for (const auto& [name, file] : in_g) all.insert(name);
  for (const auto& [name, file] : in_r) all.insert(name);
  std::set<std::string> used_keys;
  for (const auto& f : all) {
    if (only_golden_files && !in_g.count(f)) {
      report.ignored.push_back(in_r.at(f));
      continue;
    }
    FileDiff fd{.file = f, .kind = kind_of_file(f)};
    if (!in_r.count(f)) {
      fd.status = DiffStatus::kMissingInRun;
    } else if (!in_g.count(f)) {
      fd.status = DiffStatus::kMissingInGolden;
    } else {
      const fs::path g = golden_dir / in_g.at(f), r = run_dir / in_r.at(f);
      if (fd.kind == "signals")
        fd.signals = diff_signal_traces(f, read_signal_trace(g), read_signal_trace(r), tol);
      else if (fd.kind == "events")
        fd.signals = diff_event_traces(read_event_trace(g), read_event_trace(r), tol.event_time_ns);
      else
        fd.signals = diff_vcd(read_vcd(g), read_vcd(r), tol.vcd_time_ns);
    }
    for (const auto& s : fd.signals) {
      if (s.status != DiffStatus::kSame && fd.status == DiffStatus::kSame)
        fd.status = DiffStatus::kDifferent;
      if (!s.tolerance_key.empty()) used_keys.insert(s.tolerance_key);
    }
    report.files.push_back(std::move(fd));
  }
  for (const auto& [key, t] : tol.signals) {
    if (key != "*" && !used_keys.count(key))
      report.warnings.push_back("tolerance for '" + key + "' matched no column");
  }
  return report;
}

nlohmann::json DiffReport::to_json() const {
  nlohmann::json j;
  j["golden_dir"] = golden_dir;
  j["run_dir"] = run_dir;
  j["result"] = same() ? "same" : "different";
  j["differences"] = differences();
  j["warnings"] = warnings;
  j["ignored"] = ignored;
  j["files"] = nlohmann::json::array();
  for (const auto& f : files) {
    nlohmann::json jf;
    jf["file"] = f.file;
    jf["kind"] = f.kind;
    jf["status"] = diff_status_name(f.status);
    jf["signals"] = nlohmann::json::array();
    for (const auto& s : f.signals) {
      nlohmann::json js;
      js["name"] = s.name;
      js["kind"] = s.kind;
      js["status"] = diff_status_name(s.status);
      js["tolerance"] = {{"abs", s.tolerance.abs},
                         {"rel", s.tolerance.rel},
                         {"time_s", s.tolerance.time_s},
                         {"key", s.tolerance_key}};
      js["golden_samples"] = s.golden_samples;
      js["run_samples"] = s.run_samples;
      js["golden_unmatched"] = s.golden_unmatched;
      js["run_unmatched"] = s.run_unmatched;
      js["differing_samples"] = s.differing_samples;
      js["first"] = sample_json(s.first);
      js["worst"] = sample_json(s.worst);
      jf["signals"].push_back(std::move(js));
    }
    j["files"].push_back(std::move(jf));
  }
  return j;
}

std::string DiffReport::to_text() const {
  std::size_t differing_files = 0;
  for (const auto& f : files) differing_files += f.status != DiffStatus::kSame;
  std::string s = fmt::format(
      "trace diff {} (golden) vs {} (run): {}, {} difference(s) in {} of {} file(s)\n", golden_dir,
      run_dir, same() ? "SAME" : "DIFFERENT", differences(), differing_files, files.size());
  for (const auto& w : warnings) s += "warning: " + w + "\n";
  if (!ignored.empty()) {
    s += "not compared (not in the golden):";
    for (const auto& f : ignored) s += " " + f;
    s += "\n";
  }
  for (const auto& f : files) {
    std::size_t same_signals = 0;
    for (const auto& sig : f.signals) same_signals += sig.status == DiffStatus::kSame;
    s += fmt::format("{} ({}): {}", f.file, f.kind, diff_status_name(f.status));
    if (!f.signals.empty())
      s += fmt::format(", {} of {} signal(s) same", same_signals, f.signals.size());
    s += "\n";
    for (const auto& sig : f.signals) {
      if (sig.status == DiffStatus::kSame) continue;
      s += fmt::format("  {} [{}]: {}", sig.name, sig.kind, diff_status_name(sig.status));
      if (sig.status == DiffStatus::kDifferent) {
        s += fmt::format(", {} differing sample time(s) (golden {} of {}, run {} of {} unmatched)",
                         sig.differing_samples, sig.golden_unmatched, sig.golden_samples,
                         sig.run_unmatched, sig.run_samples);
        if (sig.kind == "continuous") {
          s += " tol abs=" + format_double(sig.tolerance.abs) +
               " rel=" + format_double(sig.tolerance.rel) +
               " time_s=" + format_double(sig.tolerance.time_s);
        } else if (sig.tolerance.time_s > 0) {
          s += " tol time_s=" + format_double(sig.tolerance.time_s);
        }
      }
      s += "\n";
      const bool ns = sig.kind == "event" || sig.kind == "vcd";
      if (sig.first) s += "    first: " + sample_text(*sig.first, ns) + "\n";
      if (sig.worst) s += "    worst: " + sample_text(*sig.worst, ns) + "\n";
    }
  }
  return s;
}

}  // namespace skinsim::traces
