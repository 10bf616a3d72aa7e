// The run's cost estimate and the guards that refuse a run beyond its limits (cosim.h).
#include <algorithm>
#include <cstdio>
#include <string>

#include "run.h"
#include "skinsim/core/error.h"

namespace skinsim::scheduler {
namespace {
// Bytes of one row, measured on the paper runs (17-digit reals) and rounded up.
constexpr double kSignalRowBytes = 260;   // signals.csv
constexpr double kSampleRowBytes = 120;   // adc_samples.csv
constexpr double kPlannerRowBytes = 200;  // planner.csv
constexpr double kEventBytes = 80;        // trace.events, one dispatched event
constexpr double kVcdChangeBytes = 24;    // digital.vcd, one value change
// What the compressed form (the default, not --full-traces) keeps of each, measured on the
// rectangle (docs/traces.md) and rounded up: events v2 2.9 of 25.9 MB, samples 1.29 of
// 7.6 MB, VCD 1.89 of 6.79 MB.
constexpr double kEventsKept = 0.15, kSamplesKept = 0.2, kVcdKept = 0.3;

double per_second(SimTime period) { return period > SimTime::ns(0) ? 1.0 / period.seconds() : 0.0; }

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}
}  // namespace

RunEstimate estimate_run(const scenario::Scenario& sc, const CosimOptions& options,
                         bool with_output) {
  RunEstimate e;
  // The host ends the run after its last leg: every leg lasts at most its timeout.
  double t = sc.sim.max_time.seconds();
  const double legs = static_cast<double>(sc.host.targets.size()) *
                      (sc.host.leg_timeout.seconds() + sc.sim.leg_settle.seconds());
  t = std::min(t, legs + 1.0);
  if (sc.host.abort_at > SimTime::ns(0)) t = std::min(t, sc.host.abort_at.seconds() + 1.0);
  e.sim_seconds = t;

  const double modules = sc.hardware.layout.modules;
  const double dwell_hz = 1.0 / sc.controller.senscon.dwell_s;  // pair addresses per second
  const double planner_hz = per_second(sc.computers.planner.period);
  const double trace_hz = per_second(sc.sim.trace_signal_period);
  // Per pair address: select, commit, and per module start, conversion and read.
  const double events_hz = sc.arm.servo.inner_rate_hz + per_second(sc.computers.puma.period) +
                           2.0 * planner_hz + per_second(sc.sim.watchdog_period) + trace_hz +
                           dwell_hz * (2.0 + 3.0 * modules);
  e.events = events_hz * t;
  double bytes_hz = 0;
  if (with_output) {
    const bool full = options.full_traces;
    bytes_hz = kSignalRowBytes * trace_hz + kPlannerRowBytes * planner_hz +
               (full ? 1 : kSamplesKept) * kSampleRowBytes * modules * dwell_hz +
               (full ? 1 : kVcdKept) * kVcdChangeBytes * dwell_hz * (2.0 + 3.0 * modules);
    if (sc.sim.event_trace) bytes_hz += (full ? 1 : kEventsKept) * kEventBytes * events_hz;
  }
  e.output_bytes = bytes_hz * t;
  e.detail = short_number(t) + " s simulated x " + short_number(events_hz) + " events/s" +
             (with_output ? " and " + short_number(bytes_hz / 1e6) + " MB/s of traces" : "");
  return e;
}

void refuse_beyond_limits(const scenario::Scenario& sc, const CosimOptions& options,
                          bool with_output) {
  if (options.max_output_bytes <= 0 && options.max_events <= 0) return;
  const RunEstimate e = estimate_run(sc, options, with_output);
  if (options.max_output_bytes > 0 && e.output_bytes > options.max_output_bytes)
    throw InputError("the run would write about " + short_number(e.output_bytes / 1e9) +
                     " GB of traces (" + e.detail + "), more than the limit of " +
                     short_number(options.max_output_bytes / 1e9) +
                     " GB: shorten sim.max_time or host.leg_timeout, lengthen "
                     "sim.trace_signal_period, set sim.event_trace: false, or raise "
                     "--max-output-gb");
  if (options.max_events > 0 && e.events > options.max_events)
    throw InputError("the run would dispatch about " + short_number(e.events) + " events (" +
                     e.detail + "), more than the limit of " + short_number(options.max_events) +
                     ": shorten sim.max_time or host.leg_timeout, lengthen the periods, or "
                     "raise --max-events");
}

}  // namespace skinsim::scheduler
