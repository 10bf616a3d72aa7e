// Timing verification: the sweep of co-simulation runs, the monitors and the verdicts
// (timing_verify.h).
#include "skinsim/scheduler/timing_verify.h"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "skinsim/controller/poll_schedule.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/core/rng.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/stall_stop.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::scheduler::timing {
namespace {

namespace fs = std::filesystem;

SimTime uniform_time(Rng& rng, SimTime span) {
  if (span <= SimTime::ns(0)) return SimTime::ns(0);
  return SimTime::ns(
      static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(span.count_ns()))));
}

// The options of every run: the shuffle seed of its setup, the held-input reference.
CosimOptions run_options(const RunSetup& setup) {
  CosimOptions o;
  o.shuffle_seed = setup.shuffle_seed;
  o.held_reference = true;  // settling after the address step, apart from motion
  return o;
}

// The default runner: the co-simulation writing its traces into `dir`.
std::string cosim_runner(const scenario::Scenario& sc, const RunSetup& setup, const fs::path& dir,
                         double stall_timeout_s) {
  CosimOptions o = run_options(setup);
  auto staging = std::make_shared<fs::path>();
  if (stall_timeout_s > 0) stop_on_stall(o, stall_timeout_s, "skinsim timing", staging);
  traces::OutputDir out(dir);
  *staging = out.staging();
  const CosimResult r = run_cosimulation(sc, o, &out);
  if (r.status.reason == RunStatus::kError)
    return "t=" + std::to_string(r.status.time.seconds()) + " s in " + r.status.component + ": " +
           r.status.message;
  out.commit();
  return "";
}

// The sweep's cost from run 0's estimate (every run has the same length): all runs'
// events, and the traces of one run per thread on disk and in memory at once.
void check_guards(const scenario::Scenario& sc, const std::vector<RunSetup>& setups,
                  const VerifyOptions& o) {
  if ((o.max_output_bytes <= 0 && o.max_events <= 0) || setups.empty()) return;
  const RunEstimate e =
      estimate_run(run_scenario(sc, setups.front(), o.sim_time), run_options(setups.front()), true);
  const double runs = static_cast<double>(setups.size());
  const double at_once = std::min(runs, static_cast<double>(std::max(1, o.threads)));
  auto text = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return std::string(buf);
  };
  if (o.max_events > 0 && e.events * runs > o.max_events)
    throw InputError("the timing runs would dispatch about " + text(e.events * runs) + " events (" +
                     text(runs) + " runs of " + text(e.events) + ": " + e.detail +
                     "), more than the limit of " + text(o.max_events) +
                     ": shorten --sim-time, lower --runs, lengthen the periods, or raise "
                     "--max-events");
  if (o.max_output_bytes > 0 && e.output_bytes * at_once > o.max_output_bytes)
    throw InputError("the timing runs would hold about " + text(e.output_bytes * at_once / 1e9) +
                     " GB of traces at once (" + text(at_once) + " in parallel, each " +
                     text(e.output_bytes / 1e9) + " GB: " + e.detail +
                     "), more than the limit of " + text(o.max_output_bytes / 1e9) +
                     " GB: shorten --sim-time, lower --threads, lengthen sim.trace_signal_period, "
                     "or raise --max-output-gb");
}

int groups_per_poll(const scenario::Scenario& sc) {
  int g = 0;
  for (const auto& e : controller::make_poll_schedule(sc.controller.senscon))
    g += e.address_change ? 1 : 0;
  return std::max(1, g);
}

// The measurement a constraint is checked against, or null when no monitor measures it.
const Measurement* measurement_for(const TimingModel& m, const Constraint& c,
                                   const MonitorResult& r) {
  switch (c.kind) {
    case ConstraintKind::kDeadline: {
      const Task& t = m.task(c.target);
      if (t.activation == Activation::kLoop && t.resource == Resource::kSenscon)
        return &r.poll_duration;
      if (t.start_event == "planner.step" && t.end_event == "planner.write_bytes")
        return &r.planner_response;
      return nullptr;
    }
    case ConstraintKind::kDataAge:
      return c.target == "shm" ? &r.data_age_oldest : nullptr;
    case ConstraintKind::kReaction: {
      const Chain& ch = m.chain(c.target);
      const bool senscon = std::any_of(ch.tasks.begin(), ch.tasks.end(), [&](const std::string& n) {
        return m.task(n).resource == Resource::kSenscon;
      });
      const bool servo =
          std::find(ch.tasks.begin(), ch.tasks.end(), "servo.inner_tick") != ch.tasks.end();
      return senscon && servo ? &r.reaction : nullptr;
    }
    case ConstraintKind::kSettling:
      return &r.settling_error;
    case ConstraintKind::kNoOverrun:
      return m.task(c.target).start_event == "planner.step" ? &r.overruns : nullptr;
    case ConstraintKind::kRipple:
      return nullptr;  // analysis only: the samples' error is the settling monitor's
  }
  return nullptr;
}

}  // namespace

std::string RunSetup::describe() const {
  char buf[320];
  std::snprintf(
      buf, sizeof buf,
      "run %d: phases senscon %.6f ms, planner %.6f ms, puma %.6f ms; drift %.2f / %.2f / "
      "%.2f ppm; shuffle %s; seed %llu",
      index, senscon_phase.seconds() * 1e3, planner_phase.seconds() * 1e3,
      puma_phase.seconds() * 1e3, senscon_drift_ppm, planner_drift_ppm, puma_drift_ppm,
      shuffle_seed ? std::to_string(*shuffle_seed).c_str() : "off",
      static_cast<unsigned long long>(seed));
  return buf;
}

std::vector<RunSetup> sweep_setups(const scenario::Scenario& sc, const VerifyOptions& o) {
  std::vector<RunSetup> out;
  Rng rng(o.seed, "timing-sweep");
  const auto& c = sc.computers;
  for (int i = 0; i < o.runs; ++i) {
    RunSetup s;
    s.index = i;
    s.seed = sc.sim.seed + static_cast<std::uint64_t>(i);
    s.senscon_phase = c.senscon.phase;
    s.planner_phase = c.planner.phase;
    s.puma_phase = c.puma.phase;
    s.senscon_drift_ppm = c.senscon.drift_ppm;
    s.planner_drift_ppm = c.planner.drift_ppm;
    s.puma_drift_ppm = c.puma.drift_ppm;
    if (i > 0) {
      s.senscon_phase = uniform_time(rng, c.puma.period);
      s.planner_phase = uniform_time(rng, c.planner.period);
      s.puma_phase = uniform_time(rng, c.puma.period);
      // Drawn to keep the sequence, not applied: Senscon's loop runs on its operation costs,
      // with no clock to drift (computers.senscon.drift_ppm is 0 only, keys_run.cpp).
      (void)rng.uniform(-o.drift_ppm, o.drift_ppm);
      s.planner_drift_ppm += rng.uniform(-o.drift_ppm, o.drift_ppm);
      s.puma_drift_ppm += rng.uniform(-o.drift_ppm, o.drift_ppm);
      s.shuffle_seed = rng.next_u64() >> 16;
    }
    out.push_back(s);
  }
  return out;
}

scenario::Scenario run_scenario(const scenario::Scenario& sc, const RunSetup& s, SimTime sim_time) {
  scenario::Scenario r = sc;
  r.computers.senscon.phase = s.senscon_phase;
  r.computers.planner.phase = s.planner_phase;
  r.computers.puma.phase = s.puma_phase;
  r.computers.senscon.drift_ppm = s.senscon_drift_ppm;
  r.computers.planner.drift_ppm = s.planner_drift_ppm;
  r.computers.puma.drift_ppm = s.puma_drift_ppm;
  r.sim.seed = s.seed;
  r.sim.max_time = std::min(sim_time, sc.sim.max_time);
  r.sim.event_trace = true;
  return r;
}

std::vector<ConstraintVerdict> judge(const TimingModel& model, const TimingAnalysis& analysis,
                                     const std::vector<RunOutcome>& runs) {
  std::vector<ConstraintVerdict> out;
  for (const auto& cb : analysis.constraints) {
    ConstraintVerdict v;
    v.analysis = cb;
    for (const auto& run : runs) {
      if (!run.ok) continue;
      const Measurement* m = measurement_for(model, cb.constraint, run.measured);
      if (!m) continue;
      v.monitored = true;
      v.occurrences += m->count;
      if (m->count == 0 && cb.constraint.kind != ConstraintKind::kNoOverrun) continue;
      if (v.worst_run < 0 || m->worst > v.observed) {
        v.observed = m->worst;
        v.worst_run = run.setup.index;
        v.worst_at = m->worst_at;
        v.evidence = m->evidence;
      }
    }
    const bool overrun = cb.constraint.kind == ConstraintKind::kNoOverrun;
    const bool settling = cb.constraint.kind == ConstraintKind::kSettling;
    // no_overrun: the limit is "0 events" observed; analytically response < shortest period.
    const double observed_limit = overrun ? 0.0 : cb.limit;
    const bool observed_ok = !v.monitored || v.observed <= observed_limit;
    v.pass = cb.pass && observed_ok;
    if (overrun) {
      v.analysis_error = cb.pass && v.observed > 0;
      v.slack = cb.limit - cb.analytic;
    } else if (settling) {
      // A held error above the analytic bound means the bound is wrong, as for every kind.
      v.analysis_error = v.monitored && v.occurrences > 0 && v.observed > cb.analytic;
      v.slack = cb.limit - std::max(cb.analytic, v.monitored ? v.observed : 0.0);
      bool held = false;
      double tracking = 0;
      int tracking_run = -1;
      for (const auto& run : runs) {
        if (!run.ok) continue;
        held = held || run.measured.settling_on_held_reference;
        const Measurement& t = run.measured.tracking_error;
        if (t.count > 0 && (tracking_run < 0 || t.worst > tracking)) {
          tracking = t.worst;
          tracking_run = run.setup.index;
        }
      }
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.2f counts (run %d)", tracking, tracking_run);
      if (held && v.monitored)
        v.note =
            "measured on the held-input reference: each receiver copied at the address latch, "
            "its input held (the address step alone, ripple included); the samples themselves, "
            "with the optics' change during the dwell, are up to " +
            std::string(buf) + " from their settled values, which no timing constraint bounds";
      else if (v.monitored && v.observed > cb.analytic)
        v.note =
            "measured on the sampled values (no held-input reference): the error includes the "
            "arm's motion during the dwell, which the bound of the address step does not cover";
    } else {
      v.analysis_error = v.monitored && v.occurrences > 0 && v.observed > cb.analytic;
      v.slack = cb.limit - std::max(cb.analytic, v.monitored ? v.observed : 0.0);
    }
    if (v.monitored && v.occurrences == 0 && !overrun)
      v.note = "no occurrence in the runs (e.g. no sensing onset): checked by the analysis only";
    if (!v.monitored) v.note = "no monitor for this constraint: checked by the analysis only";
    out.push_back(std::move(v));
  }
  return out;
}

namespace {
// The Gantt chart's window: run `run`'s events, samples and VCD around measurement `m`.
void focus_on(Verification& v, int run, const Measurement& m,
              const std::vector<traces::EventRecord>& events,
              const std::vector<AdcSampleRow>& samples, const fs::path& dir) {
  v.focus_run = run;
  v.focus_what = m.quantity;
  v.focus_from = m.window_start - SimTime::ms(3);
  v.focus_to = m.window_end + SimTime::ms(3);
  v.focus_events.clear();
  for (const auto& e : events)
    if (e.time_ns >= v.focus_from.count_ns() && e.time_ns <= v.focus_to.count_ns())
      v.focus_events.push_back(e);
  v.focus_samples.clear();
  for (const auto& s : samples)
    if (s.time >= v.focus_from && s.time <= v.focus_to) v.focus_samples.push_back(s);
  v.focus_vcd = traces::read_trace_text(dir / "digital.vcd");  // or .gz: plain text
}
}  // namespace

Verification verify_timing(const scenario::Scenario& sc, const VerifyOptions& o) {
  Verification v;
  v.model = scenario_timing_model(sc);
  AnalysisOptions ao;
  ao.drift_ppm_bound = o.runs > 1 ? o.drift_ppm : 0.0;
  ao.threads = o.threads;
  v.analysis = analyze_timing(sc, v.model, ao);
  const std::vector<RunSetup> setups = sweep_setups(sc, o);
  check_guards(sc, setups, o);
  v.runs.resize(setups.size());
  const fs::path work = o.work_dir.empty() ? fs::temp_directory_path() : o.work_dir;
  const MonitorConfig mc{groups_per_poll(sc), sc.hardware.layout.pairs_per_module};
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  double focus_value = -1;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= setups.size() || interrupt_signal()) return;  // a signal: start no more runs
      RunOutcome out;
      out.setup = setups[i];
      const scenario::Scenario rs = run_scenario(sc, setups[i], o.sim_time);
      const fs::path dir =
          work / ("skinsim-timing-" + std::to_string(::getpid()) + "-run" + std::to_string(i));
      std::vector<traces::EventRecord> events;
      std::vector<AdcSampleRow> samples;
      try {
        out.error = o.runner ? o.runner(rs, setups[i], dir)
                             : cosim_runner(rs, setups[i], dir, o.stall_timeout_s);
        if (out.error.empty()) {
          events = traces::read_event_trace(dir / "trace.events");
          samples = read_adc_samples(dir / "adc_samples.csv");
          out.measured = monitor_trace(events, samples, mc);
          out.ok = true;
        }
      } catch (const std::exception& e) {
        out.error = e.what();
      }
      {
        std::lock_guard<std::mutex> lock(mu);
        if (out.ok) {
          const bool onset = out.measured.reaction.count > 0;
          const Measurement& m = onset ? out.measured.reaction : out.measured.poll_duration;
          // Deterministic choice: largest value, then the lowest run index.
          const double value = (onset ? 1e18 : 0.0) + m.worst;
          if (m.count > 0 && (value > focus_value ||
                              (value == focus_value && static_cast<int>(i) < v.focus_run))) {
            focus_value = value;
            focus_on(v, static_cast<int>(i), m, events, samples, dir);
          }
        }
        if (o.progress)
          o.progress(setups[i].describe() + (out.ok ? ": done" : ": FAILED " + out.error));
        v.runs[i] = std::move(out);
      }
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  const int n = std::max(1, std::min(o.threads, static_cast<int>(setups.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  throw_if_interrupted();  // runs cut short by a signal are no verdict

  for (const auto& r : v.runs) v.failed_runs += r.ok ? 0 : 1;
  v.verdicts = judge(v.model, v.analysis, v.runs);
  // A failing constraint takes the Gantt chart: its worst run again (runs are deterministic),
  // the window around its worst occurrence, not the reaction chain's.
  for (const auto& c : v.verdicts) {
    if (!o.focus_failing) break;
    if (c.pass || !c.monitored || c.worst_run < 0) continue;
    const auto k = static_cast<std::size_t>(c.worst_run);
    const Measurement* m = measurement_for(v.model, c.analysis.constraint, v.runs[k].measured);
    if (!m || m->count == 0) break;
    if (c.worst_run != v.focus_run || m->quantity != v.focus_what) {
      const fs::path dir = work / ("skinsim-timing-" + std::to_string(::getpid()) + "-focus");
      const scenario::Scenario rs = run_scenario(sc, setups[k], o.sim_time);
      const std::string error = o.runner ? o.runner(rs, setups[k], dir)
                                         : cosim_runner(rs, setups[k], dir, o.stall_timeout_s);
      if (error.empty())
        focus_on(v, c.worst_run, *m, traces::read_event_trace(dir / "trace.events"),
                 read_adc_samples(dir / "adc_samples.csv"), dir);
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
    break;
  }
  v.pass = v.failed_runs == 0;
  for (const auto& c : v.verdicts) {
    v.pass = v.pass && c.pass;
    v.any_analysis_error = v.any_analysis_error || c.analysis_error;
  }
  // Safety: worst-case reaction x fastest approach speed against the distance budget.
  SafetyVerdict& s = v.safety;
  s.speed_m_s = v.analysis.speed.speed_m_s;
  s.margin_m = v.analysis.budget.margin_m;
  for (const auto& c : v.verdicts)
    if (c.analysis.constraint.kind == ConstraintKind::kReaction) {
      s.reaction_worst_analytic = std::max(
          s.reaction_worst_analytic, SimTime::ns(static_cast<std::int64_t>(c.analysis.analytic)));
      s.reaction_worst_observed =
          std::max(s.reaction_worst_observed, SimTime::ns(static_cast<std::int64_t>(c.observed)));
    }
  // The arm goes on by the servo's stopping distance after the chain ends.
  const double stop_m = v.analysis.budget.stop.stop_m;
  s.travel_analytic_m = s.reaction_worst_analytic.seconds() * s.speed_m_s + stop_m;
  s.travel_observed_m = s.reaction_worst_observed.seconds() * s.speed_m_s + stop_m;
  s.pass = s.travel_analytic_m < s.margin_m && s.travel_observed_m < s.margin_m;
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "worst-case reaction %s x fastest approach speed %.4f m/s + stopping distance "
                "%.2f mm = %.2f mm (%.3f in)\n"
                "budget: min(detection %.2f - following %.2f, following - clearance %.2f) mm = "
                "%.2f mm (%.3f in)\nmargin left: %.2f mm; measured worst reaction %s -> %.2f mm\n",
                format_time(s.reaction_worst_analytic).c_str(), s.speed_m_s, stop_m * 1e3,
                s.travel_analytic_m * 1e3, s.travel_analytic_m / 0.0254,
                v.analysis.budget.detection_m * 1e3, v.analysis.budget.nominal_m * 1e3,
                v.analysis.budget.clearance_m * 1e3, s.margin_m * 1e3, s.margin_m / 0.0254,
                (s.margin_m - s.travel_analytic_m) * 1e3,
                format_time(s.reaction_worst_observed).c_str(), s.travel_observed_m * 1e3);
  s.derivation = buf + v.analysis.speed.derivation + "\n" + v.analysis.budget.derivation;
  v.pass = v.pass && s.pass;
  // Parameters that do not fit together fail the verification too (issue 16 part 2).
  v.findings = checks::check_consistency(sc);
  v.pass = v.pass && v.findings.empty();
  return v;
}

}  // namespace skinsim::scheduler::timing
