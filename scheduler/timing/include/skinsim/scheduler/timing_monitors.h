// Monitors on a co-simulation's event trace (+ its ADC samples) that measure what the
// analysis bounds (SYSTEM.md section 10). Event names are the co-simulation's (cosim.h).
//
// Definitions (docs/timing.md):
//   planner response  planner.write_bytes - the accepted planner.step it ends (a step that
//                     finds the planner busy is an overrun, not a response)
//   poll duration     between the latches (senscon.select) of the poll's first address in
//                     consecutive polls (groups_per_poll selects apart)
//   data age          at every accepted planner.step once every pair has a record: step time
//                     minus the ADC sample time of the oldest (and the newest) record
//                     committed to shared memory before it (records are committed in sample
//                     order: the k-th senscon.shm_commit holds the k-th sample)
//   reaction          per sensing onset of a pair (a sample whose code senses after one that
//                     did not): from the previous sample of that pair (the latest instant the
//                     obstacle may have entered and been missed: a realisable, hence lower,
//                     estimate of the instance's reaction) to the first servo.inner_tick that
//                     runs the command computed from the onset sample:
//                     sample -> its shm_commit -> next accepted planner.step -> its
//                     write_bytes -> next puma.command_tick (latch) -> the one after (the
//                     cycle it drives) -> the servo.inner_tick at or after it
//   settling error    |sampled - settled| of every ADC sample, in counts
//   overruns          number of planner.overrun events
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/traces/event_trace.h"

namespace skinsim::scheduler::timing {

struct AdcSampleRow {
  SimTime time;
  int module = 0, pair = 0, code = 0, settled_code = 0;
  double error_counts = 0;
  bool sensing = false;
  // From a run with the held-input reference (CosimOptions::held_reference): the held
  // copy's |sampled - settled| (address step alone) and whether the input changed during
  // the dwell. Absent in files written without it.
  std::optional<double> held_error_counts;
  bool input_changed = false;
};

// Reads adc_samples.csv as the co-simulation writes it; InputError on a missing column.
std::vector<AdcSampleRow> read_adc_samples(const std::filesystem::path& file);

struct Measurement {
  std::string quantity;
  std::string unit = "ns";  // "ns", "counts" or "events"
  std::int64_t count = 0;   // occurrences measured
  double worst = 0, best = std::numeric_limits<double>::infinity();
  SimTime worst_at;                   // when the worst occurrence ended
  std::vector<std::string> evidence;  // the events (trace lines) that led to the worst
  SimTime window_start, window_end;   // the span of those events (Gantt chart)
};

struct MonitorConfig {
  int groups_per_poll = 16;   // address changes in one poll
  int pairs_per_module = 16;  // to number the pairs
};

struct MonitorResult {
  Measurement planner_response{"planner.step response"};
  Measurement poll_duration{"senscon poll duration"};
  Measurement data_age_oldest{"data age at planner.step (oldest record)"};
  Measurement data_age_newest{"data age at planner.step (newest record)"};
  Measurement reaction{"reaction: beam entry -> servo tick"};
  // After the address step: the held-input reference's error when the file has it, else
  // the sampled error (then it includes the optics' change during the dwell).
  Measurement settling_error{"|sampled - settled| at ADC samples", "counts"};
  // The sampled error itself, optics' change during the dwell included (informational).
  Measurement tracking_error{"|sampled - settled| at ADC samples, motion included", "counts"};
  bool settling_on_held_reference = false;  // settling_error came from held references
  Measurement overruns{"planner overruns", "events"};
  SimTime trace_end;
};

// Runs every monitor over one run. InputError when the samples do not match the events
// (the k-th senscon.adc_start must be at the k-th sample's time).
MonitorResult monitor_trace(const std::vector<traces::EventRecord>& events,
                            const std::vector<AdcSampleRow>& samples, const MonitorConfig& config);

}  // namespace skinsim::scheduler::timing
