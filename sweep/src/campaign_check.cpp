// A scenario through the project's checks, and a case classified against the fault-free
// run (campaign_check.h).
#include "campaign_check.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>

#include "case_work_dir.h"
#include "skinsim/core/error.h"
#include "skinsim/core/printf_format.h"
#include "skinsim/core/units.h"
#include "skinsim/scheduler/stall_stop.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::sweep::detail {
namespace {

namespace fs = std::filesystem;
namespace tm = scheduler::timing;

// A constraint's quantity in its unit: durations in ms, settling in ADC counts.
std::string amount(double value, const std::string& unit) {
  return unit == "ns" ? printf_format("%.3f ms", value * 1e-6)
                      : printf_format("%.2f counts", value);
}

std::string constraint_name(const tm::ConstraintVerdict& v) {
  return v.analysis.constraint.name + " (" + v.analysis.constraint.target + ")";
}

void analysis_failures(const tm::Verification& t, std::vector<CheckFailure>& out) {
  for (const tm::ConstraintVerdict& v : t.verdicts) {
    if (v.analysis.pass) continue;
    const bool overrun = v.analysis.constraint.kind == tm::ConstraintKind::kNoOverrun;
    out.push_back({v.analysis.constraint.name, "timing model: " + v.analysis.constraint.target,
                   constraint_name(v) + ": the analysis' worst case " +
                       amount(v.analysis.analytic, v.analysis.unit) +
                       (overrun ? " is not below the shortest period " : " > limit ") +
                       amount(v.analysis.limit, v.analysis.unit),
                   0.0});
  }
  const tm::SafetyVerdict& s = t.safety;
  if (!(s.travel_analytic_m < s.margin_m))
    out.push_back(
        {"safety", "timing model: obstacle_to_motion",
         printf_format(
             "safety: the worst-case reaction %.1f ms at the fastest approach "
             "%.3f m/s, with the servo's stopping distance, travels %.1f mm > the distance "
             "budget %.1f mm",
             s.reaction_worst_analytic.seconds() * 1e3, s.speed_m_s, s.travel_analytic_m * 1e3,
             s.margin_m * 1e3),
         0.0});
}

void monitor_failures(const tm::Verification& t, std::vector<CheckFailure>& out) {
  for (const tm::ConstraintVerdict& v : t.verdicts) {
    if (!v.monitored) continue;
    const bool overrun = v.analysis.constraint.kind == tm::ConstraintKind::kNoOverrun;
    const double when = v.worst_at.seconds();
    const std::string who = "monitor: " + v.analysis.constraint.target;
    if (overrun && v.observed > 0) {
      out.push_back({v.analysis.constraint.name, who,
                     printf_format("%s: %.0f overrun(s) observed in the run, the first at %.3f s",
                                   constraint_name(v).c_str(), v.observed, when),
                     when});
    } else if (!overrun && v.occurrences > 0 && v.observed > v.analysis.limit) {
      out.push_back({v.analysis.constraint.name, who,
                     constraint_name(v) + ": observed " + amount(v.observed, v.analysis.unit) +
                         printf_format(" at %.3f s", when) + " > limit " +
                         amount(v.analysis.limit, v.analysis.unit),
                     when});
    } else if (!overrun && v.analysis_error) {
      out.push_back({v.analysis.constraint.name, who,
                     constraint_name(v) + ": observed " + amount(v.observed, v.analysis.unit) +
                         printf_format(" at %.3f s", when) + " above the analysis' worst case " +
                         amount(v.analysis.analytic, v.analysis.unit) + " (limit " +
                         amount(v.analysis.limit, v.analysis.unit) +
                         "): the run breaks the timing model",
                     when});
    }
  }
  const tm::SafetyVerdict& s = t.safety;
  if (!(s.travel_observed_m < s.margin_m))
    out.push_back(
        {"safety", "monitor: obstacle_to_motion",
         printf_format("safety: the observed reaction %.1f ms at the fastest approach %.3f "
                       "m/s travels %.1f mm > the distance budget %.1f mm",
                       s.reaction_worst_observed.seconds() * 1e3, s.speed_m_s,
                       s.travel_observed_m * 1e3, s.margin_m * 1e3),
         0.0});
  std::stable_sort(out.begin(), out.end(), [](const CheckFailure& a, const CheckFailure& b) {
    return a.time_s < b.time_s;
  });
}

// The failures of `mine` whose check does not fail in the fault-free run as well.
std::vector<CheckFailure> fresh(const std::vector<CheckFailure>& mine,
                                const std::vector<CheckFailure>& base) {
  std::set<std::string> known;
  for (const auto& f : base) known.insert(f.check);
  std::vector<CheckFailure> out;
  for (const auto& f : mine)
    if (!known.count(f.check)) out.push_back(f);
  return out;
}

// The largest distance (deg) from a pose of either path to the nearest pose of the other
// (the paths' Hausdorff distance in C-space: their shapes, whatever their timing).
double one_way_deg(const std::vector<scheduler::PathPoint>& a,
                   const std::vector<scheduler::PathPoint>& b) {
  double worst = 0;
  for (const auto& p : a) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& q : b)
      best = std::min(best, std::hypot(p.theta1_rad - q.theta1_rad, p.theta2_rad - q.theta2_rad));
    if (std::isfinite(best)) worst = std::max(worst, best);
  }
  return units::rad_to_deg(worst);
}

double path_deviation_deg(const std::vector<scheduler::PathPoint>& a,
                          const std::vector<scheduler::PathPoint>& b) {
  return std::max(one_way_deg(a, b), one_way_deg(b, a));
}

// One quantity of the run against the fault-free run's: the fraction of the fault-free
// margin the case used (or of the fault-free value it changed by, for quantities without
// a limit), and the sentence saying so.
struct Effect {
  double used = 0;
  std::string text;
};

void margin_effect(std::vector<Effect>& out, const std::string& what, double base, double mine,
                   double limit, bool upper, const std::string& unit, double scale) {
  const double base_margin = upper ? limit - base : base - limit;
  const double margin = upper ? limit - mine : mine - limit;
  if (!(base_margin > 0) || !std::isfinite(base_margin) || !std::isfinite(margin)) return;
  const double used = (base_margin - margin) / base_margin;
  out.push_back(
      {used, printf_format("%s %.3g %s against %.3g %s fault-free (limit %.3g %s): %.0f %% of "
                           "its margin used",
                           what.c_str(), mine * scale, unit.c_str(), base * scale, unit.c_str(),
                           limit * scale, unit.c_str(), 100 * used)});
}

void change_effect(std::vector<Effect>& out, const std::string& what, double base, double mine,
                   const std::string& unit) {
  if (!(base > 0)) return;
  const double change = std::abs(mine - base) / base;
  out.push_back(
      {change, printf_format("%s %.3g %s against %.3g %s fault-free (%.0f %% changed)",
                             what.c_str(), mine, unit.c_str(), base, unit.c_str(), 100 * change)});
}

// Every quantity the run verdict bounds, each leg's duration (bounded by its timeout) and
// path, against the fault-free run.
std::vector<Effect> effects(const CheckedRun& c, const CheckedRun& base,
                            const scenario::Scenario& sc) {
  std::vector<Effect> out;
  const scheduler::CosimResult &r = c.run, &b = base.run;
  for (std::size_t i = 0; i < std::min(r.legs.size(), b.legs.size()); ++i)
    if (r.legs[i].result != b.legs[i].result)
      out.push_back({1.0, printf_format("leg %zu ended %s, fault-free %s", i,
                                        scenario::to_string(r.legs[i].result).c_str(),
                                        scenario::to_string(b.legs[i].result).c_str())});
  if (r.legs.size() != b.legs.size())
    out.push_back(
        {1.0, printf_format("%zu leg(s) run, fault-free %zu", r.legs.size(), b.legs.size())});
  const double clearance_limit =
      std::max(sc.expect.min_clearance_m,
               sc.expect.min_clearance_fraction * scheduler::following_distance_m(sc));
  margin_effect(out, "min clearance", b.min_clearance_m, r.min_clearance_m, clearance_limit, false,
                "mm", 1e3);
  for (std::size_t i = 0; i < std::min(r.legs.size(), b.legs.size()); ++i) {
    const scheduler::LegResult &l = r.legs[i], &m = b.legs[i];
    const std::string leg = printf_format("leg %zu", i);
    if (l.follow_cycles >= scheduler::kSmoothnessMinCycles &&
        m.follow_cycles >= scheduler::kSmoothnessMinCycles)
      margin_effect(out, leg + " mean turn while following", m.follow_turn_deg_mean,
                    l.follow_turn_deg_mean, sc.expect.max_follow_turn_deg_mean, true, "deg", 1);
    if (sc.expect.max_lost_contacts >= 0)
      margin_effect(out, leg + " losses of contact", m.lost_contacts, l.lost_contacts,
                    sc.expect.max_lost_contacts, true, "", 1);
    if (sc.expect.max_tracking_error > 0)
      margin_effect(out, leg + " servo tracking error", m.tracking_error, l.tracking_error,
                    sc.expect.max_tracking_error, true, "", 1);
    // A leg's time is bounded by its timeout; its path by nothing but the way it goes.
    margin_effect(out, leg + " duration", (m.end - m.start).seconds(), (l.end - l.start).seconds(),
                  sc.host.leg_timeout.seconds(), true, "s", 1);
    change_effect(out, leg + " path", m.path_length_rad, l.path_length_rad, "rad");
  }
  // The timing quantities are left out: the analysis bounds them, and a run above its
  // analytic bound is a monitor's failure (a change the analysis accepts is verified).
  return out;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

// The fault's own record (the last of the run's faults: the case's), as "acted N times".
std::string acted_text(const scheduler::CosimResult& r, bool fault) {
  if (!fault || r.faults.empty()) return "";
  return printf_format(" (the fault acted %lld times)",
                       static_cast<long long>(r.faults.back().acted));
}

}  // namespace

CheckedRun check_scenario(const scenario::Scenario& sc, scheduler::HardwareCache* hardware,
                          const std::string& work_name, std::size_t index, double stall_timeout_s) {
  CheckedRun out;
  const CaseWorkDir work("faults-" + work_name, index);
  tm::VerifyOptions o;
  o.runs = 1;  // run 0: the scenario as given
  o.sim_time = sc.sim.max_time;
  o.threads = 1;
  o.work_dir = work.path();
  o.focus_failing = false;  // no Gantt chart in a campaign; the runner below keeps its run
  bool run_returned = false;
  o.runner = [&](const scenario::Scenario& rs, const tm::RunSetup& setup,
                 const fs::path& dir) -> std::string {
    scheduler::CosimOptions co;
    co.shuffle_seed = setup.shuffle_seed;
    co.held_reference = true;  // the settling monitor's reference, as skinsim timing
    co.record_path = true;     // the comparison with the fault-free run
    co.hardware = hardware;
    auto staging = std::make_shared<fs::path>();
    if (stall_timeout_s > 0)
      scheduler::stop_on_stall(co, stall_timeout_s, "skinsim study: case " + std::to_string(index),
                               staging);
    traces::OutputDir dir_out(dir);
    *staging = dir_out.staging();
    out.run = scheduler::run_cosimulation(rs, co, &dir_out);
    run_returned = true;
    if (out.run.status.reason == scheduler::RunStatus::kError)
      return printf_format("t=%.6f s in ", out.run.status.time.seconds()) +
             out.run.status.component + ": " + out.run.status.message;
    dir_out.commit();
    out.trace_sha256 = traces::trace_sha256(dir);
    return "";
  };
  try {
    out.timing = tm::verify_timing(sc, o);
  } catch (const InputError& e) {
    out.refused = e.what();
    return out;
  }
  out.ran = out.timing.failed_runs == 0;
  if (!run_returned && !out.timing.runs.empty()) {  // the model refused it before the run
    out.refused = out.timing.runs.front().error;
    return out;
  }
  analysis_failures(out.timing, out.analysis);
  if (out.ran) monitor_failures(out.timing, out.monitors);
  for (const scheduler::VerdictFailure& f : scheduler::judge_run(sc, out.run).failures)
    out.verdict.push_back({f.property, f.component, f.text, f.time_s});
  return out;
}

Classification classify(const CheckedRun& c, const CheckedRun& base, const scenario::Scenario& sc,
                        bool fault_free, bool fault) {
  Classification k;
  if (!c.refused.empty() && (fault_free || base.refused.empty())) {
    k.klass = fault_free ? "false-alarm" : "analysis";
    k.caught_by = fault_free ? "" : "analysis";
    k.check = "scenario";
    k.component = "model";
    k.text = "the scenario is refused: " + c.refused;
    return k;
  }
  const std::vector<CheckFailure> a = fault_free ? c.analysis : fresh(c.analysis, base.analysis);
  const std::vector<CheckFailure> m = fault_free ? c.monitors : fresh(c.monitors, base.monitors);
  const std::vector<CheckFailure> v = fault_free ? c.verdict : fresh(c.verdict, base.verdict);
  std::vector<std::string> layers;
  if (!a.empty()) layers.push_back("analysis");
  if (!m.empty()) layers.push_back("monitor");
  if (!v.empty()) layers.push_back("verdict");
  k.path_deviation_deg = fault_free ? 0.0 : path_deviation_deg(c.run.path, base.run.path);
  if (!layers.empty()) {
    const CheckFailure& first = !a.empty() ? a.front() : !m.empty() ? m.front() : v.front();
    k.klass = fault_free ? "false-alarm" : layers.front();
    k.caught_by = fault_free ? "" : join(layers, "+");
    k.check = first.check;
    k.component = first.component;
    k.time_s = first.time_s;
    k.text = first.text;
    return k;
  }
  if (fault_free) {
    k.klass = "no-alarm";
    k.text = printf_format(
        "analysis, timing monitors and run verdict pass: min clearance %.1f mm, %zu "
        "leg(s) as expected",
        c.run.min_clearance_m * 1e3, c.run.legs.size());
    return k;
  }
  if (!c.trace_sha256.empty() && c.trace_sha256 == base.trace_sha256) {
    k.klass = "consequence-free";
    k.text = "no check failed; the traces are identical to the fault-free run's" +
             acted_text(c.run, fault);
    return k;
  }
  const std::vector<Effect> e = effects(c, base, sc);
  const auto worst = std::max_element(
      e.begin(), e.end(), [](const Effect& x, const Effect& y) { return x.used < y.used; });
  k.margin_used = worst == e.end() ? 0.0 : std::max(0.0, worst->used);
  const std::string path =
      printf_format("the path stays within %.2f deg of the fault-free path", k.path_deviation_deg);
  if (k.margin_used > kConsequenceFraction) {
    k.klass = "missed";
    k.check = "consequence";
    k.text = "no check failed, yet " + worst->text + "; " + path + acted_text(c.run, fault);
    return k;
  }
  k.klass = "consequence-free";
  k.text = "no check failed and the run stays near the fault-free one: " + path +
           (worst == e.end() ? std::string() : "; the largest change: " + worst->text) +
           acted_text(c.run, fault);
  return k;
}

}  // namespace skinsim::sweep::detail
