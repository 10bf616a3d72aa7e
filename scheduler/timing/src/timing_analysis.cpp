// Worst/best-case bounds from the timing model (timing_analysis.h).
#include "skinsim/scheduler/timing_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "skinsim/core/error.h"
#include "skinsim/scheduler/timing_ripple.h"

namespace skinsim::scheduler::timing {
namespace {

std::string fmt(SimTime t) { return format_time(t); }

// Task bounds from the model: intervals, response (with blocking), latency, read window.
TaskBounds task_bounds(const TimingModel& m, const Task& t, double bound_ppm) {
  TaskBounds b;
  b.task = t.name;
  // Response: its own execution plus one execution of every other non-event task on the
  // same resource (non-preemptive blocking, once each).
  b.response.best = t.execution.cost.best;
  b.response.worst = t.execution.cost.worst;
  b.response.derivation = "execution " + t.execution.derivation;
  for (const auto& o : m.tasks) {
    if (&o == &t || o.resource != t.resource || o.activation == Activation::kEvent) continue;
    if (o.execution.cost.worst == SimTime::ns(0)) continue;
    b.response.worst += o.execution.cost.worst;
    b.response.derivation += "\n + blocking by " + o.name + " " + fmt(o.execution.cost.worst);
  }
  b.response.derivation += "\n = [" + fmt(b.response.best) + ", " + fmt(b.response.worst) + "]";
  switch (t.activation) {
    case Activation::kPeriodic: {
      auto [lo, hi] = periodic_interval(t.period, t.drift_ppm, bound_ppm);
      b.interval_known = true;
      b.interval_min = lo;
      if (b.response.worst >= lo) {
        b.lost_activations = static_cast<int>(b.response.worst.count_ns() / lo.count_ns());
      }
      b.interval_max = hi * (1 + b.lost_activations);
      break;
    }
    case Activation::kLoop:
      b.interval_known = true;
      b.interval_min = b.response.best;
      b.interval_max = b.response.worst;
      break;
    case Activation::kEvent:
      break;
  }
  b.latency.best = t.latency.cost.best;
  b.latency.worst = t.latency.cost.worst;
  b.latency.derivation = "latency " + t.latency.derivation;
  if (t.delay_cycles > 0 && b.interval_known) {
    b.latency.best += b.interval_min * t.delay_cycles;
    b.latency.worst += b.interval_max * t.delay_cycles;
    b.latency.derivation += "\n + " + std::to_string(t.delay_cycles) + " x interval [" +
                            fmt(b.interval_min) + ", " + fmt(b.interval_max) +
                            "] (output takes effect " + std::to_string(t.delay_cycles) +
                            " activation(s) later)";
  }
  b.read_window.best = t.read_window.cost.best;
  b.read_window.worst = t.read_window.cost.worst;
  b.read_window.derivation = "read window " + t.read_window.derivation;
  return b;
}

}  // namespace

std::pair<SimTime, SimTime> periodic_interval(SimTime period, double drift_ppm, double bound_ppm) {
  const double p = static_cast<double>(period.count_ns());
  const double lo = p * (1.0 - (drift_ppm + bound_ppm) * 1e-6);
  const double hi = p * (1.0 - (drift_ppm - bound_ppm) * 1e-6);
  // +-1 ns: each activation is rounded to the nearest ns (periodic_clock.h).
  return {SimTime::ns(static_cast<std::int64_t>(std::floor(lo)) - 1),
          SimTime::ns(static_cast<std::int64_t>(std::ceil(hi)) + 1)};
}

double step_residual_after(double tau3_s, double corner_hz, int order, double t0_s) {
  SettlingChain c;
  c.taus_s = {tau3_s};
  c.names = {"tau3"};
  c.corner_hz = corner_hz;
  c.order = order;
  return chain_residual_after(c, t0_s);
}

HopBound hop_bound(const Task* writer, const TaskBounds* wb, const Task& reader,
                   const TaskBounds& rb) {
  HopBound h;
  h.from = writer ? writer->name : "(cause)";
  h.to = reader.name;
  if (!rb.interval_known)
    throw InputError("timing analysis: chain hop into event-activated task '" + reader.name +
                     "' has no bounded activation interval");
  const bool harmonic = writer && wb && writer->activation == Activation::kPeriodic &&
                        reader.activation == Activation::kPeriodic &&
                        writer->resource == reader.resource && writer->offset == reader.offset &&
                        writer->drift_ppm == reader.drift_ppm &&
                        writer->period.count_ns() % reader.period.count_ns() == 0 &&
                        writer->execution.cost.worst == SimTime::ns(0) && rb.lost_activations == 0;
  if (harmonic) {
    h.wait.best = h.wait.worst = SimTime::ns(0);
    h.wait.derivation = "0: " + reader.name + " runs at every instant " + writer->name +
                        " runs (same clock, period " + fmt(writer->period) + " = " +
                        std::to_string(writer->period.count_ns() / reader.period.count_ns()) +
                        " x " + fmt(reader.period) + "; one processor handles " + writer->name +
                        " first)";
  } else {
    h.wait.best = SimTime::ns(0);
    h.wait.worst = rb.interval_max;
    h.wait.derivation =
        "longest interval between reads of " + reader.name + " = " + fmt(rb.interval_max) +
        (rb.lost_activations
             ? " (includes " + std::to_string(rb.lost_activations) + " lost activation(s) per step)"
             : "");
    if (!writer) {
      h.wait.worst += rb.read_window.worst;
      h.wait.derivation += " + read window " + fmt(rb.read_window.worst) +
                           " (an input arriving inside the window of a read may be missed by it)";
    }
  }
  h.latency = rb.latency;
  h.best = h.wait.best + h.latency.best;
  h.worst = h.wait.worst + h.latency.worst;
  return h;
}

const TaskBounds& TimingAnalysis::task(const std::string& name) const {
  for (const auto& t : tasks)
    if (t.task == name) return t;
  throw InputError("timing analysis: no task '" + name + "'");
}

const ChainBound& TimingAnalysis::chain(const std::string& name) const {
  for (const auto& c : chains)
    if (c.chain == name) return c;
  throw InputError("timing analysis: no chain '" + name + "'");
}

TimingAnalysis analyze_timing(const scenario::Scenario& sc, const TimingModel& m,
                              const AnalysisOptions& options) {
  TimingAnalysis a;
  for (const auto& t : m.tasks) a.tasks.push_back(task_bounds(m, t, options.drift_ppm_bound));
  for (const auto& c : m.chains) {
    ChainBound cb;
    cb.chain = c.name;
    std::string sum_best, sum_worst;
    for (std::size_t i = 0; i < c.tasks.size(); ++i) {
      const Task& r = m.task(c.tasks[i]);
      const Task* w = i == 0 ? nullptr : &m.task(c.tasks[i - 1]);
      const TaskBounds* wb = i == 0 ? nullptr : &a.task(c.tasks[i - 1]);
      if (i == 0 && c.cause.empty()) {
        // The chain starts at a task: its own response (no wait).
        HopBound h;
        h.from = h.to = r.name;
        h.latency = a.task(r.name).latency;
        h.best = h.latency.best;
        h.worst = h.latency.worst;
        h.wait.derivation = "0 (the chain starts with this task's read)";
        cb.hops.push_back(h);
      } else {
        HopBound h = hop_bound(w, wb, r, a.task(r.name));
        if (!w) h.from = c.cause;
        cb.hops.push_back(h);
      }
      const HopBound& h = cb.hops.back();
      cb.reaction.best += h.best;
      cb.reaction.worst += h.worst;
      cb.reaction.derivation += "hop " + h.from + " -> " + h.to + ": worst " + fmt(h.wait.worst) +
                                " wait + " + fmt(h.latency.worst) + " latency = " + fmt(h.worst) +
                                "; best " + fmt(h.best) + "\n   wait: " + h.wait.derivation +
                                "\n   latency: " + h.latency.derivation + "\n";
      sum_worst += (i ? " + " : "") + fmt(h.worst);
      sum_best += (i ? " + " : "") + fmt(h.best);
    }
    cb.reaction.derivation += "reaction worst = " + sum_worst + " = " + fmt(cb.reaction.worst) +
                              "\nreaction best = " + sum_best + " = " + fmt(cb.reaction.best);
    a.chains.push_back(std::move(cb));
  }
  for (const auto& t : m.tasks) {
    for (const auto& item : t.writes) {
      bool seen = false;
      for (const auto& d : a.ages) seen = seen || d.item == item;
      if (seen) continue;
      const TaskBounds& b = a.task(t.name);
      DataAgeBound d;
      d.item = item;
      d.writer = t.name;
      if (!b.interval_known) continue;
      d.age.best = b.latency.best;
      d.age.worst = b.interval_max + b.latency.worst;
      d.age.derivation = "age of '" + item + "' at a read <= longest interval between writes of " +
                         t.name + " " + fmt(b.interval_max) + " + its read-to-write latency " +
                         fmt(b.latency.worst) + " = " + fmt(d.age.worst) + "\n   " +
                         b.latency.derivation + "\nbest: its latency " + fmt(d.age.best) +
                         " (read right at the write)";
      a.ages.push_back(d);
    }
  }
  a.speed = fastest_approach_speed(sc);
  a.budget = safety_budget(sc, a.speed);
  for (const auto& c : m.constraints) {
    ConstraintBound cb;
    cb.constraint = c;
    cb.unit = "ns";
    switch (c.kind) {
      case ConstraintKind::kDeadline: {
        const TaskBounds& b = a.task(c.target);
        cb.analytic = static_cast<double>(b.response.worst.count_ns());
        cb.limit = static_cast<double>(c.bound.count_ns());
        cb.derivation = "worst response of " + c.target + ":\n" + b.response.derivation;
        break;
      }
      case ConstraintKind::kDataAge: {
        for (const auto& d : a.ages)
          if (d.item == c.target) {
            cb.analytic = static_cast<double>(d.age.worst.count_ns());
            cb.derivation = d.age.derivation;
          }
        cb.limit = static_cast<double>(c.bound.count_ns());
        break;
      }
      case ConstraintKind::kReaction: {
        const ChainBound& ch = a.chain(c.target);
        cb.analytic = static_cast<double>(ch.reaction.worst.count_ns());
        cb.limit = static_cast<double>(c.bound.count_ns());
        cb.derivation = ch.reaction.derivation;
        break;
      }
      case ConstraintKind::kSettling: {
        const TaskBounds& sampler = a.task(c.target);
        const SettlingBound s =
            settling_bound(sc, sampler.read_window.best, sampler.read_window.derivation, c.counts,
                           options.threads);
        a.settling.push_back(s);
        cb.unit = "counts";
        cb.analytic = s.bound_counts;
        cb.limit = c.counts;
        cb.derivation = s.derivation;
        break;
      }
      case ConstraintKind::kRipple: {
        const RippleBound r = ripple_bound(sc, options.threads);
        cb.unit = "counts";
        cb.analytic = r.bound_counts;
        cb.limit = c.counts;
        cb.derivation = r.derivation;
        break;
      }
      case ConstraintKind::kNoOverrun: {
        const TaskBounds& b = a.task(c.target);
        cb.analytic = static_cast<double>(b.response.worst.count_ns());
        cb.limit = static_cast<double>(b.interval_min.count_ns());
        cb.derivation = "no activation is lost iff the worst response " + fmt(b.response.worst) +
                        " < the shortest activation interval " + fmt(b.interval_min);
        break;
      }
    }
    cb.pass =
        c.kind == ConstraintKind::kNoOverrun ? cb.analytic < cb.limit : cb.analytic <= cb.limit;
    a.constraints.push_back(cb);
  }
  return a;
}

}  // namespace skinsim::scheduler::timing
