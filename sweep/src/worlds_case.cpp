// Judging a world's run and recording its path (see worlds_case.h).
#include "worlds_case.h"

#include <cmath>

#include "skinsim/core/units.h"

namespace skinsim::sweep::detail {
namespace {

double mode_code(const std::string& mode) {
  if (mode == "follow") return 1;
  if (mode == "reached") return 2;
  if (mode == "unreachable") return 3;
  return 0;
}

double rounded(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }

}  // namespace

scenario::LegOutcome world_got(const scheduler::CosimResult& r) {
  return r.legs.empty() ? r.result : r.legs.back().result;
}

std::string world_outcome(scenario::LegOutcome expected, const scheduler::CosimResult& r) {
  using scenario::LegOutcome;
  const LegOutcome got = world_got(r);
  if (r.contact_count > 0 || got == LegOutcome::kCollision || r.min_clearance_m <= 0)
    return "contact";
  if (got == LegOutcome::kTimeout) return "timeout";
  if (!r.status.ok() || got == LegOutcome::kAborted || got == LegOutcome::kNone) return "error";
  return got == expected ? "correct" : "wrong";
}

// Thins the per-cycle record to what a plot needs.
std::vector<std::pair<std::string, std::vector<double>>> path_series(
    const scheduler::CosimResult& r) {
  using units::rad_to_deg;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const auto& p = r.path[i];
    if (!keep.empty() && i + 1 < r.path.size()) {
      const auto& q = r.path[keep.back()];
      const double moved =
          rad_to_deg(std::hypot(p.theta1_rad - q.theta1_rad, p.theta2_rad - q.theta2_rad));
      if (moved < 0.2 && p.mode == q.mode) continue;
    }
    keep.push_back(i);
  }
  constexpr std::size_t kMax = 6000;
  if (keep.size() > kMax) {  // evenly thinned, the last kept
    std::vector<std::size_t> thin;
    for (std::size_t k = 0; k < kMax; ++k) thin.push_back(keep[k * (keep.size() - 1) / (kMax - 1)]);
    keep = std::move(thin);
  }
  std::vector<double> t, a, b, m, h1, h2, l1, l2;
  for (std::size_t i : keep) {
    const auto& p = r.path[i];
    t.push_back(rounded(p.t.seconds(), 1e3));
    a.push_back(rounded(rad_to_deg(p.theta1_rad), 1e3));
    b.push_back(rounded(rad_to_deg(p.theta2_rad), 1e3));
    m.push_back(mode_code(p.mode));
  }
  for (const auto& e : r.path_events) {
    (e.hit ? h1 : l1).push_back(rounded(rad_to_deg(e.theta1_rad), 1e3));
    (e.hit ? h2 : l2).push_back(rounded(rad_to_deg(e.theta2_rad), 1e3));
  }
  return {{kPathT, t},      {kPathTheta1, a}, {kPathTheta2, b},   {kPathMode, m},
          {kHitTheta1, h1}, {kHitTheta2, h2}, {kLeaveTheta1, l1}, {kLeaveTheta2, l2}};
}

const std::vector<double>& series_of(const CaseMetrics& m, const std::string& name) {
  static const std::vector<double> none;
  for (const auto& [k, v] : m.series)
    if (k == name) return v;
  return none;
}

std::string label_of(const CaseMetrics& m, const std::string& name) {
  for (const auto& [k, v] : m.labels)
    if (k == name) return v;
  return "";
}

double value_of(const CaseMetrics& m, const std::string& name) {
  for (const auto& [k, v] : m.values)
    if (k == name) return v;
  return std::nan("");
}

}  // namespace skinsim::sweep::detail
