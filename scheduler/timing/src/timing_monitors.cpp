// Monitors on the event trace (timing_monitors.h).
#include "skinsim/scheduler/timing_monitors.h"

#include <algorithm>
#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::scheduler::timing {
namespace {

using traces::EventRecord;

// "owner.name"; the co-simulation's names already carry the owner ("senscon.select").
std::string full_name(const EventRecord& e) {
  if (e.name.size() > e.owner.size() && e.name.compare(0, e.owner.size(), e.owner) == 0 &&
      e.name[e.owner.size()] == '.')
    return e.name;
  return e.owner + "." + e.name;
}

// Indices of the events of each name we follow, in dispatch order.
struct Index {
  std::vector<std::size_t> step, write, overrun, select, adc_start, commit, tick, servo;
};

Index build_index(const std::vector<EventRecord>& ev) {
  Index ix;
  for (std::size_t i = 0; i < ev.size(); ++i) {
    const std::string n = full_name(ev[i]);
    if (n == "planner.step")
      ix.step.push_back(i);
    else if (n == "planner.write_bytes")
      ix.write.push_back(i);
    else if (n == "planner.overrun")
      ix.overrun.push_back(i);
    else if (n == "senscon.select")
      ix.select.push_back(i);
    else if (n == "senscon.adc_start")
      ix.adc_start.push_back(i);
    else if (n == "senscon.shm_commit")
      ix.commit.push_back(i);
    else if (n == "puma.command_tick")
      ix.tick.push_back(i);
    else if (n == "servo.inner_tick")
      ix.servo.push_back(i);
  }
  return ix;
}

// The first entry of `list` with event index > i (or >= when inclusive), or npos.
constexpr std::size_t npos = static_cast<std::size_t>(-1);
std::size_t next_after(const std::vector<std::size_t>& list, std::size_t i) {
  auto it = std::upper_bound(list.begin(), list.end(), i);
  return it == list.end() ? npos : *it;
}

// Records an occurrence; keeps the evidence of the worst one.
void observe(Measurement& m, double value, SimTime at, const std::vector<EventRecord>& ev,
             const std::vector<std::size_t>& evidence, const std::vector<std::string>& extra = {}) {
  ++m.count;
  m.best = std::min(m.best, value);
  if (m.count == 1 || value > m.worst) {
    m.worst = value;
    m.worst_at = at;
    m.evidence = extra;
    m.window_start = at;
    m.window_end = at;
    for (std::size_t i : evidence) {
      if (i == npos) continue;
      m.evidence.push_back("event #" + std::to_string(i) + ": " + traces::format_event(ev[i]));
      m.window_start = std::min(m.window_start, SimTime::ns(ev[i].time_ns));
      m.window_end = std::max(m.window_end, SimTime::ns(ev[i].time_ns));
    }
  }
}

std::string sample_text(const AdcSampleRow& s) {
  return "ADC sample t=" + std::to_string(s.time.count_ns()) + " ns module " +
         std::to_string(s.module) + " pair " + std::to_string(s.pair) + " code " +
         std::to_string(s.code) + " settled " + std::to_string(s.settled_code) +
         (s.sensing ? " sensing" : " not sensing") +
         (s.held_error_counts ? " held error " + std::to_string(*s.held_error_counts) +
                                    (s.input_changed ? " (input changed in the dwell)" : "")
                              : "");
}

}  // namespace

std::vector<AdcSampleRow> read_adc_samples(const std::filesystem::path& file) {
  const traces::SignalTrace t = traces::read_signal_trace(file);
  auto col = [&](const char* name) {
    const int c = t.find(name);
    if (c < 0) throw InputError(file.string() + ": no column '" + name + "'");
    return &t.columns[static_cast<std::size_t>(c)];
  };
  const auto *time = col("time_ns"), *mod = col("module"), *pair = col("pair"),
             *code = col("code_count"), *settled = col("settled_code_count"),
             *err = col("error_count"), *sens = col("sensing");
  std::vector<AdcSampleRow> rows(t.rows());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].time = SimTime::ns(static_cast<std::int64_t>(time->number(i)));
    rows[i].module = static_cast<int>(mod->number(i));
    rows[i].pair = static_cast<int>(pair->number(i));
    rows[i].code = static_cast<int>(code->number(i));
    rows[i].settled_code = static_cast<int>(settled->number(i));
    rows[i].error_counts = err->number(i);
    rows[i].sensing = sens->number(i) != 0;
  }
  const int held = t.find("held_error_count"), changed = t.find("input_changed");
  if ((held < 0) != (changed < 0))
    throw InputError(file.string() + ": held_error_count and input_changed come together");
  if (held >= 0)
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows[i].held_error_counts = t.columns[static_cast<std::size_t>(held)].number(i);
      rows[i].input_changed = t.columns[static_cast<std::size_t>(changed)].number(i) != 0;
    }
  return rows;
}

MonitorResult monitor_trace(const std::vector<EventRecord>& ev,
                            const std::vector<AdcSampleRow>& samples, const MonitorConfig& cfg) {
  MonitorResult r;
  const Index ix = build_index(ev);
  if (!ev.empty()) r.trace_end = SimTime::ns(ev.back().time_ns);
  if (ix.adc_start.size() != samples.size() &&
      !(ix.adc_start.size() >= samples.size() && ix.adc_start.size() - samples.size() <= 1))
    throw InputError("timing monitors: " + std::to_string(samples.size()) + " ADC samples but " +
                     std::to_string(ix.adc_start.size()) + " senscon.adc_start events");
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (ev[ix.adc_start[k]].time_ns != samples[k].time.count_ns())
      throw InputError("timing monitors: ADC sample " + std::to_string(k) + " at " +
                       std::to_string(samples[k].time.count_ns()) +
                       " ns but its senscon.adc_start at " +
                       std::to_string(ev[ix.adc_start[k]].time_ns) + " ns");

  // Planner: accepted steps and their responses (busy from an accepted step to its write).
  std::vector<std::size_t> accepted;        // event indices of accepted planner.step
  std::vector<std::size_t> accepted_write;  // its planner.write_bytes (npos if none)
  {
    std::size_t w = 0;
    bool busy = false;
    std::size_t busy_step = npos;
    std::size_t s = 0;
    while (s < ix.step.size() || w < ix.write.size()) {
      const bool take_write =
          w < ix.write.size() && (s >= ix.step.size() || ix.write[w] < ix.step[s]);
      if (take_write) {
        if (busy) {
          accepted_write.back() = ix.write[w];
          const auto& a = ev[busy_step];
          const auto& b = ev[ix.write[w]];
          observe(r.planner_response, static_cast<double>(b.time_ns - a.time_ns),
                  SimTime::ns(b.time_ns), ev, {busy_step, ix.write[w]});
        }
        busy = false;
        ++w;
      } else {
        if (!busy) {
          busy = true;
          busy_step = ix.step[s];
          accepted.push_back(ix.step[s]);
          accepted_write.push_back(npos);
        }
        ++s;
      }
    }
  }
  r.overruns.count = static_cast<std::int64_t>(ix.overrun.size());
  r.overruns.worst = static_cast<double>(ix.overrun.size());
  r.overruns.best = r.overruns.worst;
  if (!ix.overrun.empty()) {
    const auto& o = ev[ix.overrun.front()];
    r.overruns.worst_at = SimTime::ns(o.time_ns);
    r.overruns.window_start = r.overruns.window_end = r.overruns.worst_at;
    r.overruns.evidence.push_back("first overrun: " + traces::format_event(o));
  }

  // Polls: latches of the first address of consecutive polls.
  const auto g = static_cast<std::size_t>(std::max(1, cfg.groups_per_poll));
  for (std::size_t k = 0; k + g < ix.select.size(); k += g) {
    const auto& a = ev[ix.select[k]];
    const auto& b = ev[ix.select[k + g]];
    observe(r.poll_duration, static_cast<double>(b.time_ns - a.time_ns), SimTime::ns(b.time_ns), ev,
            {ix.select[k], ix.select[k + g]});
  }

  // Settling error of every sample.
  if (!samples.empty() && samples.front().held_error_counts) {
    r.settling_on_held_reference = true;
    r.settling_error.quantity = "|held - settled| at ADC samples (address step alone)";
  }
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::size_t latch = k < ix.adc_start.size() ? ix.adc_start[k] : npos;
    std::size_t sel = npos;
    if (latch != npos) {
      auto it = std::lower_bound(ix.select.begin(), ix.select.end(), latch);
      if (it != ix.select.begin()) sel = *(it - 1);
    }
    const AdcSampleRow& smp = samples[k];
    const double step_error = std::abs(smp.held_error_counts.value_or(smp.error_counts));
    observe(r.settling_error, step_error, smp.time, ev, {sel, latch}, {sample_text(smp)});
    observe(r.tracking_error, std::abs(smp.error_counts), smp.time, ev, {sel, latch},
            {sample_text(smp)});
  }

  // Data age at accepted steps: commits in sample order.
  const int ppm = std::max(1, cfg.pairs_per_module);
  int max_id = 0;
  for (const auto& s : samples) max_id = std::max(max_id, s.module * ppm + s.pair);
  // A sample of the grounded input (a select of no module: a select bus fault) has its own id.
  const auto id_of = [&](const AdcSampleRow& s) {
    return static_cast<std::size_t>(s.module < 0 ? max_id + 1 : s.module * ppm + s.pair);
  };
  std::vector<SimTime> newest(static_cast<std::size_t>(max_id + 2), SimTime::ns(-1));
  std::vector<std::size_t> newest_commit(newest.size(), npos);
  std::size_t have = 0;
  std::size_t distinct = 0;
  {
    std::vector<bool> seen(newest.size(), false);
    for (const auto& s : samples) {
      const auto id = id_of(s);
      if (!seen[id]) ++distinct, seen[id] = true;
    }
  }
  std::size_t c = 0;
  const std::size_t commits = std::min(ix.commit.size(), samples.size());
  for (std::size_t a : accepted) {
    while (c < commits && ix.commit[c] < a) {
      const auto id = id_of(samples[c]);
      if (newest[id] < SimTime::ns(0)) ++have;
      newest[id] = samples[c].time;
      newest_commit[id] = ix.commit[c];
      ++c;
    }
    if (have < distinct || distinct == 0) continue;
    std::size_t oldest_id = 0, newest_id = 0;
    for (std::size_t i = 0; i < newest.size(); ++i) {
      if (newest[i] < SimTime::ns(0)) continue;
      if (newest[oldest_id] < SimTime::ns(0) || newest[i] < newest[oldest_id]) oldest_id = i;
      if (newest[newest_id] < SimTime::ns(0) || newest[i] > newest[newest_id]) newest_id = i;
    }
    const SimTime t = SimTime::ns(ev[a].time_ns);
    const std::string old_txt = "oldest record: pair id " + std::to_string(oldest_id) +
                                " sampled at " + std::to_string(newest[oldest_id].count_ns()) +
                                " ns";
    observe(r.data_age_oldest, static_cast<double>((t - newest[oldest_id]).count_ns()), t, ev,
            {newest_commit[oldest_id], a}, {old_txt});
    observe(r.data_age_newest, static_cast<double>((t - newest[newest_id]).count_ns()), t, ev,
            {newest_commit[newest_id], a});
  }

  // Reaction per sensing onset.
  int threshold = -1;  // largest code that senses
  for (const auto& s : samples)
    if (s.sensing) threshold = std::max(threshold, s.code);
  if (threshold >= 0) {
    std::vector<std::ptrdiff_t> last(newest.size(), -1);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto& s = samples[k];
      const auto id = id_of(s);
      const std::ptrdiff_t prev = last[id];
      last[id] = static_cast<std::ptrdiff_t>(k);
      if (!s.sensing || prev < 0 || samples[static_cast<std::size_t>(prev)].sensing) continue;
      const std::ptrdiff_t clear = prev;  // the obstacle may have entered right after it
      if (k >= ix.commit.size()) break;
      const std::size_t commit = ix.commit[k];
      auto it = std::upper_bound(accepted.begin(), accepted.end(), commit);
      if (it == accepted.end()) break;
      const std::size_t step = *it;
      const std::size_t write = accepted_write[static_cast<std::size_t>(it - accepted.begin())];
      if (write == npos) break;
      const std::size_t latch = next_after(ix.tick, write);
      if (latch == npos) break;
      const std::size_t cycle = next_after(ix.tick, latch);
      if (cycle == npos) break;
      const std::size_t servo = next_after(ix.servo, cycle);
      if (servo == npos) break;
      const auto& entry = samples[static_cast<std::size_t>(clear)];
      const SimTime end = SimTime::ns(ev[servo].time_ns);
      observe(r.reaction, static_cast<double>((end - entry.time).count_ns()), end, ev,
              {ix.adc_start[static_cast<std::size_t>(clear)], ix.adc_start[k], commit, step, write,
               latch, cycle, servo},
              {"beam entry bound: " + sample_text(entry), "onset: " + sample_text(s)});
    }
  }
  return r;
}

}  // namespace skinsim::scheduler::timing
