// Worst- and best-case timing bounds from the model alone (SYSTEM.md section 10), each with
// its derivation as text. End-to-end latency of multi-rate cause-effect chains with register
// semantics (a reader gets the newest complete value), in the manner of Davare et al. (2007)
// and Becker et al. (2016): for each hop writer -> reader,
//   worst = (wait for the reader's next read: its longest activation interval, plus its read
//            window for an analog/external input) + (the reader's read-to-write latency,
//            plus delay_cycles x its longest interval),
// summed over the chain. Data age of an item at a read: (longest interval between two writes
// of it) + (the writer's read-to-write latency). Periods are widened by the clock drift
// (scenario drift +- AnalysisOptions::drift_ppm_bound) and by 1 ns for the clock's rounding;
// an activation that finds its task busy is lost (the interval grows by whole periods).
#pragma once

#include <string>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/scheduler/timing_model.h"
#include "skinsim/scheduler/timing_safety.h"
#include "skinsim/scheduler/timing_settling.h"

namespace skinsim::scheduler::timing {

struct Bound {
  SimTime best, worst;
  std::string derivation;  // term by term, with numbers
};

struct TaskBounds {
  std::string task;
  bool interval_known = false;         // false for event-activated tasks
  SimTime interval_min, interval_max;  // between consecutive accepted activations (reads)
  int lost_activations = 0;            // per busy period, when the response exceeds the period
  Bound response;                      // one activation, start to end (deadline)
  Bound latency;                       // read of an item to its write (+ delay cycles)
  Bound read_window;
};

struct HopBound {
  std::string from, to;  // writer (or the external cause) and reader
  Bound wait, latency;
  SimTime best, worst;
};

struct ChainBound {
  std::string chain;
  std::vector<HopBound> hops;
  Bound reaction;  // sum of the hops
};

struct DataAgeBound {
  std::string item, writer;
  Bound age;
};

struct ConstraintBound {
  Constraint constraint;
  std::string unit;     // "ns" or "counts"
  double analytic = 0;  // worst-case value from the model
  double limit = 0;     // what the constraint allows
  bool pass = false;    // analytic <= limit (no_overrun: response < shortest period)
  std::string derivation;
};

struct AnalysisOptions {
  double drift_ppm_bound = 0;  // extra |drift| beyond the scenario's, e.g. a sweep's amplitude
  int threads = 1;             // for the settling bound's receiver runs (one module each)
};

struct TimingAnalysis {
  std::vector<TaskBounds> tasks;
  std::vector<ChainBound> chains;
  std::vector<DataAgeBound> ages;
  std::vector<SettlingBound> settling;  // one per settling constraint, same order
  std::vector<ConstraintBound> constraints;
  ApproachSpeed speed;
  SafetyBudget budget;

  const TaskBounds& task(const std::string& name) const;
  const ChainBound& chain(const std::string& name) const;
};

TimingAnalysis analyze_timing(const scenario::Scenario& sc, const TimingModel& model,
                              const AnalysisOptions& options = {});

// The hop writer -> reader (or cause -> reader when writer is null), as analyze_timing
// computes it; exposed for tests.
HopBound hop_bound(const Task* writer, const TaskBounds* writer_bounds, const Task& reader,
                   const TaskBounds& reader_bounds);

// Interval bounds of a periodic activation of nominal `period` at drift_ppm +- bound_ppm.
std::pair<SimTime, SimTime> periodic_interval(SimTime period, double drift_ppm, double bound_ppm);

// Unit step response of the envelope chain (tau3 first order, then IC4 of `order` with
// corner `corner_hz`), exact on a 0.1 us grid; returns max over t >= t0 of |1 - s(t)|.
double step_residual_after(double tau3_s, double corner_hz, int order, double t0_s);

}  // namespace skinsim::scheduler::timing
