// Study kind "timing": the timing verification (scheduler/timing_verify.h) of one case: the
// analysis of the case's timing model and one co-simulation with the case's phases and
// drifts exactly as given (no random phases: the study's parameters are the sweep), its
// trace measured by every monitor. Per constraint: analytic bound, observed worst, limit,
// slack and verdict. Durations are reported in seconds, settling in ADC counts.
#include <string>

#include "case_work_dir.h"
#include "evaluators.h"
#include "skinsim/core/error.h"
#include "skinsim/scheduler/timing_verify.h"

namespace skinsim::sweep {
namespace {

// ns -> s for durations; counts stay counts.
double in_report_unit(double value, const std::string& unit) {
  return unit == "ns" ? value * 1e-9 : value;
}

}  // namespace

CaseMetrics evaluate_timing_case(const CaseInput& input) {
  const scenario::Scenario& sc = input.scenario;
  const detail::CaseWorkDir work("timing", input.index);
  scheduler::timing::VerifyOptions o;
  o.runs = 1;  // run 0 is the scenario as given
  o.sim_time = sc.sim.max_time;
  o.threads = 1;
  o.seed = input.seed;
  o.work_dir = work.path();
  o.stall_timeout_s = input.stall_timeout_s;
  o.focus_failing = false;  // a study draws no Gantt chart
  const scheduler::timing::Verification v = scheduler::timing::verify_timing(sc, o);
  if (v.failed_runs > 0)
    throw NumericalError("study.timing", sc.sim.max_time.seconds(),
                         "the co-simulation of case " + std::to_string(input.index) +
                             " failed: " + v.runs.front().error);
  CaseMetrics m;
  for (const auto& c : v.verdicts) {
    const std::string& unit = c.analysis.unit;
    const std::string suffix = unit == "ns" ? "_s" : "_counts";
    const std::string& name = c.analysis.constraint.name;
    m.values.emplace_back(name + ".analytic" + suffix, in_report_unit(c.analysis.analytic, unit));
    // no_overrun is bounded in time (response < period) but observed as a count of overruns.
    if (c.analysis.constraint.kind == scheduler::timing::ConstraintKind::kNoOverrun)
      m.values.emplace_back(name + ".observed_events", c.observed);
    else
      m.values.emplace_back(name + ".observed" + suffix, in_report_unit(c.observed, unit));
    m.values.emplace_back(name + ".limit" + suffix, in_report_unit(c.analysis.limit, unit));
    m.values.emplace_back(name + ".slack" + suffix, in_report_unit(c.slack, unit));
    m.values.emplace_back(name + ".occurrences", static_cast<double>(c.occurrences));
    m.labels.emplace_back(name + ".verdict", c.analysis_error ? "analysis-error"
                                             : c.pass         ? "pass"
                                                              : "fail");
  }
  m.values.emplace_back("safety.travel_analytic_m", v.safety.travel_analytic_m);
  m.values.emplace_back("safety.travel_observed_m", v.safety.travel_observed_m);
  m.values.emplace_back("safety.margin_m", v.safety.margin_m);
  m.labels.emplace_back("verdict", v.any_analysis_error ? "analysis-error"
                                   : v.pass             ? "pass"
                                                        : "fail");
  return m;
}

}  // namespace skinsim::sweep
