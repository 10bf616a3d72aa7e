// timing.json, timing_report.md, the Gantt chart and the VCD (timing_report.h).
#include "skinsim/scheduler/timing_report.h"

#include <cstdio>
#include <sstream>

#include "skinsim/scenario/load.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/json_io.h"

namespace skinsim::scheduler::timing {
namespace {

std::string value_text(double v, const std::string& unit) {
  if (unit == "ns") return format_time(SimTime::ns(static_cast<std::int64_t>(v)));
  char b[64];
  std::snprintf(b, sizeof b, "%.3f %s", v, unit.c_str());
  return b;
}

std::string unit_of(const ConstraintVerdict& c) {
  return c.analysis.constraint.kind == ConstraintKind::kNoOverrun ? "ns" : c.analysis.unit;
}

}  // namespace

nlohmann::json timing_json(const scenario::Scenario& sc, const Verification& v) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["scenario_sha256"] = scenario::scenario_hash(sc);
  j["model"] =
      v.model.is_default ? "default (scenario timing section empty)" : "scenario timing section";
  j["pass"] = v.pass;
  j["analysis_error"] = v.any_analysis_error;
  j["failed_runs"] = v.failed_runs;
  nlohmann::json cs = nlohmann::json::array();
  for (const auto& c : v.verdicts) {
    nlohmann::json e;
    e["name"] = c.analysis.constraint.name;
    e["kind"] = constraint_kind_name(c.analysis.constraint.kind);
    e["target"] = c.analysis.constraint.target;
    e["unit"] = c.analysis.unit;
    e["limit"] = c.analysis.limit;
    e["bound"] = c.analysis.analytic;
    e["analysis_pass"] = c.analysis.pass;
    e["monitored"] = c.monitored;
    e["occurrences"] = c.occurrences;
    if (c.analysis.constraint.kind == ConstraintKind::kNoOverrun) {
      e["observed_overruns"] = c.observed;
    } else {
      e["worst_observed"] = c.observed;
    }
    e["slack"] = c.slack;
    e["pass"] = c.pass;
    e["analysis_error"] = c.analysis_error;
    if (c.worst_run >= 0) {
      e["worst_run"] = c.worst_run;
      e["worst_run_setup"] = v.runs[static_cast<std::size_t>(c.worst_run)].setup.describe();
      e["counterexample_time_ns"] = c.worst_at.count_ns();
      e["evidence"] = c.evidence;
    }
    if (!c.note.empty()) e["note"] = c.note;
    e["derivation"] = c.analysis.derivation;
    cs.push_back(e);
  }
  j["constraints"] = cs;
  nlohmann::json s;
  s["reaction_worst_analytic_ns"] = v.safety.reaction_worst_analytic.count_ns();
  s["reaction_worst_observed_ns"] = v.safety.reaction_worst_observed.count_ns();
  s["approach_speed_m_s"] = v.safety.speed_m_s;
  s["approach_speed_where"] = v.analysis.speed.where;
  s["travel_analytic_m"] = v.safety.travel_analytic_m;
  s["travel_observed_m"] = v.safety.travel_observed_m;
  s["margin_m"] = v.safety.margin_m;
  const auto& b = v.analysis.budget;
  s["stopping_m"] = b.stop.stop_m;
  s["servo_lag_rad"] = b.stop.lag_rad;
  s["budget_albedo"] = b.albedo;
  s["detection_m"] = b.detection_m;
  s["following_m"] = b.nominal_m;
  s["clearance_m"] = b.clearance_m;
  s["albedo_range"] = {b.sensing.dark.albedo, b.sensing.bright.albedo};
  s["detection_range_m"] = {b.sensing.dark.detection_m, b.sensing.bright.detection_m};
  s["following_range_m"] = {b.sensing.dark.following_m, b.sensing.bright.following_m};
  s["threshold_code"] = b.sensing.threshold_code;
  s["pass"] = v.safety.pass;
  j["safety"] = s;
  nlohmann::json fs = nlohmann::json::array();
  for (const auto& f : v.findings) fs.push_back(checks::format(f));
  j["consistency_findings"] = fs;
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : v.runs) {
    nlohmann::json e;
    e["setup"] = r.setup.describe();
    e["ok"] = r.ok;
    if (!r.ok) e["error"] = r.error;
    runs.push_back(e);
  }
  j["runs"] = runs;
  j["focus_run"] = v.focus_run;
  return j;
}

std::string timing_report_markdown(const scenario::Scenario& sc, const Verification& v) {
  std::ostringstream o;
  o << "# Timing verification: " << sc.name << "\n\n";
  // The counts say what failed: constraints, the safety margin, findings, runs that could not run.
  std::size_t failed_constraints = 0;
  for (const auto& c : v.verdicts) failed_constraints += c.pass ? 0 : 1;
  o << "Result: **" << (v.pass ? "PASS" : "FAIL") << "**"
    << (v.any_analysis_error ? " — **ANALYSIS ERROR** (a measured value exceeds its bound)" : "")
    << "; " << failed_constraints << " of " << v.verdicts.size() << " constraints failed, safety "
    << (v.safety.pass ? "met" : "FAILED") << ", " << v.findings.size()
    << " consistency finding(s); " << v.runs.size() << " runs, " << v.failed_runs
    << " of them could not run.\n\n";
  o << "Model: "
    << (v.model.is_default ? "the default reference model (the scenario's timing section is empty)"
                           : "the scenario's timing section")
    << ".\n\n";
  o << "## Constraints: analysis and simulation side by side\n\n";
  o << "| constraint | kind | limit | analytic bound | worst observed | slack | result |\n";
  o << "|---|---|---|---|---|---|---|\n";
  for (const auto& c : v.verdicts) {
    const std::string u = unit_of(c);
    const bool ov = c.analysis.constraint.kind == ConstraintKind::kNoOverrun;
    o << "| " << c.analysis.constraint.name << " | "
      << constraint_kind_name(c.analysis.constraint.kind) << " | "
      << (ov ? "response < " + value_text(c.analysis.limit, u) : value_text(c.analysis.limit, u))
      << " | " << value_text(c.analysis.analytic, u) << " | "
      << (!c.monitored         ? "not monitored"
          : ov                 ? std::to_string(static_cast<long long>(c.observed)) + " overruns"
          : c.occurrences == 0 ? "no occurrence"
                               : value_text(c.observed, c.analysis.unit))
      << " | " << value_text(c.slack, u) << " | " << (c.pass ? "pass" : "**FAIL**")
      << (c.analysis_error ? " **ANALYSIS ERROR**" : "") << " |\n";
  }
  o << "\n## Consistency checks\n\n";
  if (v.findings.empty())
    o << "No finding (docs/verification.md: poll table, dead zones, VCO rates, ADC LSB, "
         "planner's arm).\n";
  for (const auto& f : v.findings)
    o << "- **" << f.id << "** " << f.component << ": " << f.message << "\n";
  o << "\n## Safety\n\n```\n"
    << v.safety.derivation << "\n```\n\nResult: " << (v.safety.pass ? "pass" : "**FAIL**")
    << "\n\n";
  o << "## Derivations\n\n";
  for (const auto& c : v.verdicts) {
    o << "### " << c.analysis.constraint.name << "\n\n```\n"
      << c.analysis.derivation << "\n```\n\n";
    if (c.worst_run >= 0) {
      o << "Worst observed " << value_text(c.observed, c.analysis.unit)
        << " at t = " << c.worst_at.count_ns() << " ns in "
        << v.runs[static_cast<std::size_t>(c.worst_run)].setup.describe()
        << "; the events that led to it:\n\n```\n";
      for (const auto& e : c.evidence) o << e << "\n";
      o << "```\n\n";
    }
    if (!c.note.empty()) o << "Note: " << c.note << "\n\n";
  }
  o << "## Task bounds\n\n";
  for (const auto& t : v.analysis.tasks) {
    o << "- **" << t.task << "**: response [" << format_time(t.response.best) << ", "
      << format_time(t.response.worst) << "]";
    if (t.interval_known)
      o << ", activation interval [" << format_time(t.interval_min) << ", "
        << format_time(t.interval_max) << "]";
    o << ", latency [" << format_time(t.latency.best) << ", " << format_time(t.latency.worst)
      << "]\n";
  }
  o << "\n## Runs\n\n";
  for (const auto& r : v.runs)
    o << "- " << r.setup.describe() << (r.ok ? "" : " — FAILED: " + r.error) << "\n";
  if (v.focus_run >= 0)
    o << "\nGantt chart (gantt.png) and digital.vcd: run " << v.focus_run << ", around the worst "
      << v.focus_what << " (" << v.focus_from.count_ns() << " to " << v.focus_to.count_ns()
      << " ns).\n";
  return o.str();
}

std::string gantt_script(const Verification& v, const std::string& output_file, bool svg) {
  if (v.focus_run < 0 || v.focus_events.empty()) return "";
  namespace tr = traces;
  std::vector<std::vector<double>> senscon_dwell, senscon_sample, adc, planner, commits, ticks,
      servo, overrun;
  const double t0 = v.focus_from.seconds() * 1e3;
  auto ms = [&](std::int64_t ns) { return static_cast<double>(ns) * 1e-6 - t0; };
  std::int64_t select = -1, start = -1, step = -1;
  const double conv_ms = 0.01;
  for (const auto& e : v.focus_events) {
    const std::string n = e.name.rfind(e.owner + ".", 0) == 0 ? e.name : e.owner + "." + e.name;
    if (n == "senscon.select")
      select = e.time_ns;
    else if (n == "senscon.adc_start") {
      if (select >= 0) senscon_dwell.push_back({ms(select), ms(e.time_ns), 4});
      select = -1;
      start = e.time_ns;
      adc.push_back({ms(e.time_ns), ms(e.time_ns) + conv_ms, 3});
    } else if (n == "senscon.adc_read" && start >= 0) {
      senscon_sample.push_back({ms(start), ms(e.time_ns), 4});
      start = -1;
    } else if (n == "senscon.shm_commit")
      commits.push_back({ms(e.time_ns), 4.35});
    else if (n == "planner.step") {
      if (step < 0) step = e.time_ns;
    } else if (n == "planner.write_bytes" && step >= 0) {
      planner.push_back({ms(step), ms(e.time_ns), 2});
      step = -1;
    } else if (n == "planner.overrun")
      overrun.push_back({ms(e.time_ns), 2.35});
    else if (n == "puma.command_tick")
      ticks.push_back({ms(e.time_ns), 1});
    else if (n == "servo.inner_tick")
      servo.push_back({ms(e.time_ns), 0.7});
  }
  std::string gp = tr::gnuplot_terminal(svg ? tr::PlotFormat::kSvg : tr::PlotFormat::kPng, 1400,
                                        500, output_file);
  gp += tr::gnuplot_datablock("dwell", {"from_ms", "to_ms", "y"}, senscon_dwell);
  gp += tr::gnuplot_datablock("sample", {"from_ms", "to_ms", "y"}, senscon_sample);
  gp += tr::gnuplot_datablock("adc", {"from_ms", "to_ms", "y"}, adc);
  gp += tr::gnuplot_datablock("planner", {"from_ms", "to_ms", "y"}, planner);
  gp += tr::gnuplot_datablock("commits", {"t_ms", "y"}, commits);
  gp += tr::gnuplot_datablock("ticks", {"t_ms", "y"}, ticks);
  gp += tr::gnuplot_datablock("servo", {"t_ms", "y"}, servo);
  gp += tr::gnuplot_datablock(
      "overrun", {"t_ms", "y"},
      overrun.empty() ? std::vector<std::vector<double>>{{-1e9, -1}} : overrun);
  char window[64];
  std::snprintf(window, sizeof window, "%.3f ms", v.focus_from.seconds() * 1e3);
  gp += "set title " +
        tr::gnuplot_quote("run " + std::to_string(v.focus_run) + ": worst " + v.focus_what +
                          " (window from t = " + window + ")") +
        " noenhanced\n";
  gp += "set xlabel 'time from the window start (ms)'\n";
  gp +=
      "set ytics ('PUMA' 1, 'Planner' 2, 'ADC' 3, 'Senscon' 4)\nset yrange [0.3:4.8]\nset grid x\n";
  gp += "set xrange [0:" + std::to_string((v.focus_to - v.focus_from).seconds() * 1e3) + "]\n";
  gp += "set key outside right\n";
  // Viridis colours (readable by colour-blind people, as the other plots); overruns are
  // black crosses, the servo's inner ticks neutral grey.
  gp +=
      "plot $dwell using (($1+$2)/2):3:(($2-$1)/2):(0.25) with boxxyerror fs solid 0.3 lc rgb "
      "'#3b528b' title 'dwell (settling)', \\\n"
      "     $sample using (($1+$2)/2):3:(($2-$1)/2):(0.25) with boxxyerror fs solid 1 lc rgb "
      "'#3b528b' title 'sample+read', \\\n"
      "     $commits using 1:2 with points pt 7 ps 0.4 lc rgb '#440154' title 'shm commit', \\\n"
      "     $adc using (($1+$2)/2):3:(($2-$1)/2):(0.25) with boxxyerror fs solid 1 lc rgb "
      "'#21918c' title 'ADC conversion', \\\n"
      "     $planner using (($1+$2)/2):3:(($2-$1)/2):(0.25) with boxxyerror fs solid 0.8 lc rgb "
      "'#5ec962' title 'planner step', \\\n"
      "     $overrun using 1:2 with points pt 2 ps 1.5 lw 2 lc rgb '#000000' title 'overrun', \\\n"
      "     $ticks using 1:2 with impulses lw 3 lc rgb '#440154' title 'command tick', \\\n"
      "     $servo using 1:2 with impulses lw 1 lc rgb '#999999' title 'servo inner tick'\n";
  return gp;
}

void write_timing_outputs(const scenario::Scenario& sc, const Verification& v,
                          traces::OutputDir& out, bool plots) {
  out.write("timing.json", traces::json_text(timing_json(sc, v)));
  std::string report = timing_report_markdown(sc, v);
  if (!v.focus_vcd.empty()) out.write("digital.vcd", v.focus_vcd);
  if (plots && v.focus_run >= 0) {
    if (traces::gnuplot_available()) {
      traces::run_gnuplot(out.staging(), "gantt_png.gp", gantt_script(v, "gantt.png", false));
      traces::run_gnuplot(out.staging(), "gantt_svg.gp", gantt_script(v, "gantt.svg", true));
    } else {
      report += "\n(gnuplot not found: no Gantt chart)\n";
    }
  }
  out.write("timing_report.md", report);
}

}  // namespace skinsim::scheduler::timing
