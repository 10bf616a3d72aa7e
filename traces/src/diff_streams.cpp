// Occurrence-by-occurrence comparison of event streams and VCD value changes.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "skinsim/traces/diff.h"

namespace skinsim::traces {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// A discrete occurrence: its time, its text for the report, and whether it equals a
// partner apart from time.
struct Occurrence {
  std::int64_t time_ns;
  std::string text;
};

// Compares two occurrence lists paired by index. `same_but_time(k)` says whether pair k
// agrees in everything except the times.
template <class SameButTime>
SignalDiff diff_occurrences(std::string name, std::string kind, const std::vector<Occurrence>& g,
                            const std::vector<Occurrence>& r, std::int64_t tol_ns,
                            SameButTime same_but_time) {
  SignalDiff s;
  s.name = std::move(name);
  s.kind = std::move(kind);
  s.tolerance.time_s = static_cast<double>(tol_ns) * 1e-9;
  s.golden_samples = g.size();
  s.run_samples = r.size();
  double worst_rank = -1;
  auto note = [&](SampleDiff d, double rank) {
    ++s.differing_samples;
    if (!s.first) s.first = d;
    if (rank > worst_rank) {
      worst_rank = rank;
      s.worst = d;
    }
  };
  const std::size_t n = std::max(g.size(), r.size());
  for (std::size_t k = 0; k < n; ++k) {
    SampleDiff d;
    if (k < g.size() && k < r.size()) {
      const std::int64_t dt = r[k].time_ns - g[k].time_ns;
      const bool same = same_but_time(k);
      if (same && std::llabs(dt) <= tol_ns) continue;
      d.time_ns = g[k].time_ns;
      d.side = "golden";
      d.golden = g[k].text;
      d.run = r[k].text;
      d.delta = static_cast<double>(dt);
      ++s.golden_unmatched;
      ++s.run_unmatched;
      note(std::move(d), same ? std::fabs(static_cast<double>(dt)) : kInf);
    } else if (k < g.size()) {
      d.time_ns = g[k].time_ns;
      d.side = "golden";
      d.only_in = "golden";
      d.golden = g[k].text;
      ++s.golden_unmatched;
      note(std::move(d), kInf);
    } else {
      d.time_ns = r[k].time_ns;
      d.side = "run";
      d.only_in = "run";
      d.run = r[k].text;
      ++s.run_unmatched;
      note(std::move(d), kInf);
    }
  }
  for (auto* d : {&s.first, &s.worst}) {
    if (*d) (*d)->time_s = static_cast<double>(*(*d)->time_ns) * 1e-9;
  }
  // Index order is time order on each side, so the first difference noted is the earliest.
  if (s.differing_samples > 0) s.status = DiffStatus::kDifferent;
  return s;
}
}  // namespace

std::vector<SignalDiff> diff_event_traces(const std::vector<EventRecord>& golden,
                                          const std::vector<EventRecord>& run,
                                          std::int64_t time_tol_ns) {
  // Streams keyed "owner/name", in sorted order for a stable report.
  std::map<std::string, std::pair<std::vector<const EventRecord*>, std::vector<const EventRecord*>>>
      streams;
  for (const auto& e : golden) streams[e.owner + "/" + e.name].first.push_back(&e);
  for (const auto& e : run) streams[e.owner + "/" + e.name].second.push_back(&e);
  std::vector<SignalDiff> out;
  for (const auto& [key, lists] : streams) {
    const auto& g = lists.first;   // references, not a structured binding: clang 14 cannot
    const auto& r = lists.second;  // capture those in the lambda below (the fuzz build)
    std::vector<Occurrence> og, orun;
    for (const auto* e : g) og.push_back({e->time_ns, format_event(*e)});
    for (const auto* e : r) orun.push_back({e->time_ns, format_event(*e)});
    SignalDiff s = diff_occurrences(key, "event", og, orun, time_tol_ns, [&](std::size_t k) {
      const EventRecord& a = *g[k];
      const EventRecord& b = *r[k];
      if (a.priority != b.priority || a.payload != b.payload) return false;
      if (std::llabs(a.scheduled_at_ns - b.scheduled_at_ns) > time_tol_ns) return false;
      return time_tol_ns > 0 || a.sequence == b.sequence;
    });
    if (g.empty()) s.status = DiffStatus::kMissingInGolden;
    if (r.empty()) s.status = DiffStatus::kMissingInRun;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<SignalDiff> diff_vcd(const VcdTrace& golden, const VcdTrace& run,
                                 std::int64_t time_tol_ns) {
  // Changes to the value a line already has are dropped (another writer may emit them).
  auto changes = [](const VcdTrace::Var& v) {
    std::vector<Occurrence> out;
    for (const auto& [t, value] : v.changes) {
      if (out.empty() || out.back().text != value) out.push_back({t, value});
    }
    return out;
  };
  std::vector<SignalDiff> out;
  std::map<std::string, int> names;  // 1 golden, 2 run, 3 both
  for (const auto& [n, v] : golden.vars) names[n] |= 1;
  for (const auto& [n, v] : run.vars) names[n] |= 2;
  for (const auto& [name, where] : names) {
    if (where != 3) {
      SignalDiff s{.name = name,
                   .kind = "vcd",
                   .status = where == 1 ? DiffStatus::kMissingInRun : DiffStatus::kMissingInGolden};
      s.tolerance.time_s = static_cast<double>(time_tol_ns) * 1e-9;
      if (where == 1)
        s.golden_samples = changes(golden.vars.at(name)).size();
      else
        s.run_samples = changes(run.vars.at(name)).size();
      out.push_back(std::move(s));
      continue;
    }
    const auto g = changes(golden.vars.at(name));
    const auto r = changes(run.vars.at(name));
    const bool same_width = golden.vars.at(name).width == run.vars.at(name).width;
    out.push_back(diff_occurrences(name, "vcd", g, r, time_tol_ns, [&](std::size_t k) {
      return same_width && g[k].text == r[k].text;
    }));
  }
  return out;
}

}  // namespace skinsim::traces
