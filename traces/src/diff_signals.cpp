// Tolerance-tube comparison of signal columns (rules in diff.h).
#include "skinsim/traces/diff.h"

#include <cmath>
#include <limits>
#include <set>

#include "skinsim/core/error.h"

namespace skinsim::traces {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// One side of a column comparison.
struct Side {
  const SignalTrace* trace;
  const SignalColumn* col;
  bool ns = false;  // both traces have integer time: times and tolerance in exact ns
  double time(std::size_t i) const {
    return ns ? static_cast<double>(trace->columns[0].ints[i]) : trace->time_s(i);
  }
  std::size_t size() const { return col->size(); }
  std::optional<std::int64_t> time_ns(std::size_t i) const {
    const auto& t = trace->columns[0];
    if (t.type == ColumnType::kInt) return t.ints[i];
    return std::nullopt;
  }
};

// The comparison rule of one column (continuous tube or discrete equality).
struct Rule {
  bool continuous;
  SignalTolerance tol;
  // Does golden sample gi match run sample ri in value?
  bool value_match(const Side& g, std::size_t gi, const Side& r, std::size_t ri) const {
    if (!continuous) {
      if (g.col->type == ColumnType::kInt && r.col->type == ColumnType::kInt) {
        return g.col->ints[gi] == r.col->ints[ri];
      }
      return g.col->text(gi) == r.col->text(ri);
    }
    const double vg = g.col->number(gi), vr = r.col->number(ri);
    if (std::isnan(vg) || std::isnan(vr)) return std::isnan(vg) && std::isnan(vr);
    if (std::isinf(vg) || std::isinf(vr)) return vg == vr;
    return std::fabs(vr - vg) <= tol.abs + tol.rel * std::fabs(vg);
  }
  // run - golden, when both are numbers.
  std::optional<double> delta(const Side& g, std::size_t gi, const Side& r, std::size_t ri) const {
    if (g.col->type == ColumnType::kText || r.col->type == ColumnType::kText) return std::nullopt;
    return r.col->number(ri) - g.col->number(gi);
  }
};

// Rank for "worst": |delta|, infinite when there is no candidate or delta is not a number.
double rank_of(const SampleDiff& d) {
  if (!d.golden || !d.run || !d.only_in.empty()) return kInf;
  if (!d.delta) return 0;
  return std::isnan(*d.delta) ? kInf : std::fabs(*d.delta);
}

// Unmatched samples of `self` against `other`, in time order. `self_is_golden` orients the
// match rule (the tube is always built on the golden value).
std::vector<SampleDiff> unmatched(const Side& self, const Side& other, bool self_is_golden,
                                  const Rule& rule) {
  std::vector<SampleDiff> out;
  // In ns (exact integers in a double) when both times are integer, else in seconds.
  const double dt = self.ns ? std::round(rule.tol.time_s * 1e9) : rule.tol.time_s;
  std::size_t lo = 0, hi = 0;
  const std::size_t n = other.size();
  for (std::size_t i = 0; i < self.size(); ++i) {
    const double t = self.time(i);
    while (lo < n && t - other.time(lo) > dt) ++lo;
    if (hi < lo) hi = lo;
    while (hi < n && other.time(hi) - t <= dt) ++hi;
    auto matches = [&](std::size_t j) {
      return self_is_golden ? rule.value_match(self, i, other, j)
                            : rule.value_match(other, j, self, i);
    };
    auto delta = [&](std::size_t j) {
      return self_is_golden ? rule.delta(self, i, other, j) : rule.delta(other, j, self, i);
    };
    bool found = false;
    for (std::size_t j = lo; j < hi && !found; ++j) found = matches(j);
    if (found) continue;
    // Closest candidate: in the window the one nearest in value, else nearest in time.
    std::optional<std::size_t> cand;
    if (hi > lo) {
      double best = kInf;
      for (std::size_t j = lo; j < hi; ++j) {
        const auto d = delta(j);
        const double a = d && !std::isnan(*d) ? std::fabs(*d) : kInf;
        if (!cand || a < best) {
          best = a;
          cand = j;
        }
      }
    } else if (n > 0) {
      if (lo == 0)
        cand = 0;
      else if (lo >= n)
        cand = n - 1;
      else
        cand = (t - other.time(lo - 1) <= other.time(lo) - t) ? lo - 1 : lo;
    }
    SampleDiff d;
    d.time_s = self.trace->time_s(i);
    d.time_ns = self.time_ns(i);
    d.side = self_is_golden ? "golden" : "run";
    const std::string mine = self.col->text(i);
    std::optional<std::string> theirs;
    if (cand) theirs = other.col->text(*cand);
    d.golden = self_is_golden ? std::optional<std::string>(mine) : theirs;
    d.run = self_is_golden ? theirs : std::optional<std::string>(mine);
    if (cand) {
      d.other_time_s = other.trace->time_s(*cand);
      d.other_time_ns = other.time_ns(*cand);
    }
    // No sample of the other side in the window: a row of one side, not a value to compare.
    if (hi > lo)
      d.delta = delta(*cand);
    else
      d.only_in = d.side;
    out.push_back(std::move(d));
  }
  return out;
}

// Fills first, worst and the counts from both unmatched lists.
void summarise(SignalDiff& s, const std::vector<SampleDiff>& g, const std::vector<SampleDiff>& r) {
  s.golden_unmatched = g.size();
  s.run_unmatched = r.size();
  std::vector<const SampleDiff*> all;  // merged by time, golden first at equal times
  std::size_t i = 0, j = 0;
  while (i < g.size() || j < r.size()) {
    if (j >= r.size() || (i < g.size() && g[i].time_s <= r[j].time_s))
      all.push_back(&g[i++]);
    else
      all.push_back(&r[j++]);
  }
  std::set<double> times;
  for (const auto* d : all) times.insert(d->time_s);
  s.differing_samples = times.size();
  if (all.empty()) return;
  s.status = DiffStatus::kDifferent;
  s.first = *all.front();
  const SampleDiff* worst = all.front();
  for (const auto* d : all) {
    if (rank_of(*d) > rank_of(*worst)) worst = d;
  }
  s.worst = *worst;
}
}  // namespace

SignalDiff diff_column(const SignalTrace& golden, int golden_col, const SignalTrace& run,
                       int run_col, const SignalTolerance& tol) {
  const bool ns =
      golden.columns.at(0).type == ColumnType::kInt && run.columns.at(0).type == ColumnType::kInt;
  const Side g{&golden, &golden.columns.at(static_cast<std::size_t>(golden_col)), ns};
  const Side r{&run, &run.columns.at(static_cast<std::size_t>(run_col)), ns};
  const bool any_real = g.col->type == ColumnType::kReal || r.col->type == ColumnType::kReal;
  const bool any_text = g.col->type == ColumnType::kText || r.col->type == ColumnType::kText;
  const Rule rule{any_real && !any_text, tol};
  SignalDiff s;
  s.name = g.col->name;
  s.kind = rule.continuous ? "continuous" : "discrete";
  s.tolerance = tol;
  s.golden_samples = g.size();
  s.run_samples = r.size();
  summarise(s, unmatched(g, r, true, rule), unmatched(r, g, false, rule));
  return s;
}

std::vector<SignalDiff> diff_signal_traces(const std::string& file, const SignalTrace& golden,
                                           const SignalTrace& run, const Tolerances& tol) {
  std::vector<SignalDiff> out;
  auto kind_of = [](ColumnType t) { return t == ColumnType::kReal ? "continuous" : "discrete"; };
  for (std::size_t c = 1; c < golden.columns.size(); ++c) {
    const auto& name = golden.columns[c].name;
    std::string key;
    const SignalTolerance t = tol.for_signal(file, name, &key);
    const int rc = run.find(name);
    if (rc < 1) {
      SignalDiff s{.name = name,
                   .kind = kind_of(golden.columns[c].type),
                   .status = DiffStatus::kMissingInRun};
      s.tolerance_key = key;
      s.tolerance = t;
      s.golden_samples = golden.columns[c].size();
      out.push_back(std::move(s));
      continue;
    }
    SignalDiff s = diff_column(golden, static_cast<int>(c), run, rc, t);
    s.tolerance_key = key;
    out.push_back(std::move(s));
  }
  for (std::size_t c = 1; c < run.columns.size(); ++c) {
    if (golden.find(run.columns[c].name) >= 1) continue;
    SignalDiff s{.name = run.columns[c].name,
                 .kind = kind_of(run.columns[c].type),
                 .status = DiffStatus::kMissingInGolden};
    s.run_samples = run.columns[c].size();
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace skinsim::traces
