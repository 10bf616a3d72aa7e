// The formal timing model (SYSTEM.md section 10) as checked data: resources, tasks with
// their activation and best/worst execution times from the cost table, cause-effect
// chains and constraints. Built from the scenario's `timing` section, or from
// default_timing_params() (the reference system) when that section is empty.
//
// Operation expressions (TaskParams operations / latency / read_window items):
//   expr := term ('+' term)*        term := INT '*' atom | atom ('*' INT)?
//   atom := NAME | '(' expr ')' | 'max' '(' expr (',' expr)* ')'
// NAME is an op of hardware.costs, `dwell` (controller.senscon.dwell_s) or `adc_conversion`
// (hardware.adc.conversion_s). Best and worst case are evaluated separately; max takes the
// maximum of each. Example: "16*(port_write + max(dwell, 5*(tangent + shm_write)))".
#pragma once

#include <string>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/hardware_models/cpu_cost.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::scheduler::timing {

using hardware_models::OpCost;

using scenario::Activation;  // the scenario's choices, read once at load
using scenario::ConstraintKind;
using scenario::Resource;

// An evaluated expression: the interval and its derivation ("port_write [2, 3] us + ...").
struct CostTerm {
  OpCost cost;
  std::string text;        // the expression as given
  std::string derivation;  // each operation with its [best, worst] cost
};

struct Task {
  std::string name;
  Resource resource = Resource::kSenscon;
  Activation activation = Activation::kPeriodic;
  SimTime period, offset;  // periodic: nominal period and first activation
  double drift_ppm = 0;    // of the resource's clock (computers.<resource>.drift_ppm)
  std::string trigger;     // event-activated: the triggering event
  CostTerm execution;      // one activation (a loop: one iteration)
  CostTerm latency;        // read of one data item to its write (= execution when not given)
  CostTerm read_window;    // an input must be present this long before a read ([0,0] if none)
  int delay_cycles = 0;    // activations until an output takes effect
  std::vector<std::string> reads, writes;
  std::string start_event, end_event;  // trace events ("" end: none)
};

struct Chain {
  std::string name;
  std::string cause;               // first step when it names no task (external event), else ""
  std::vector<std::string> tasks;  // the task steps, cause to effect
};

const char* constraint_kind_name(ConstraintKind k);  // its scenario spelling

struct Constraint {
  std::string name;
  ConstraintKind kind = ConstraintKind::kDeadline;
  std::string target;  // task (deadline, no_overrun, settling: the sampling task), item, chain
  SimTime bound;       // deadline / data_age / reaction
  double counts = 1;   // settling: ADC counts
};

struct TimingModel {
  std::vector<Task> tasks;
  std::vector<Chain> chains;
  std::vector<Constraint> constraints;
  bool is_default = false;  // built by default_timing_params()

  const Task& task(const std::string& name) const;  // InputError when absent
  const Task* find_task(const std::string& name) const;
  const Chain& chain(const std::string& name) const;
};

// Evaluates one op expression (grammar above); InputError naming `key` on a syntax error
// or an unknown op.
CostTerm evaluate_expression(const std::string& expr, const hardware_models::CostModel& costs,
                             const scenario::Scenario& sc, const std::string& key);

// The reference timing model of the scenario's system as data: the Senscon poll loop (from
// the poll schedule, the dwell and the conversion time), the Planner step, the PUMA command
// tick (one cycle of delay) and inner loop, the ADC; the chain from an obstacle entering a
// beam to the joints moving; the constraints of SYSTEM.md section 10. `reaction_bound` is
// the chain's limit (the safety budget divided by the fastest approach speed).
scenario::TimingModelParams default_timing_params(const scenario::Scenario& sc,
                                                  SimTime reaction_bound);

// Checks and evaluates a timing section against the scenario (unknown resource, task, op or
// chain -> InputError naming the key, e.g. "timing.tasks[2].operations[0]").
TimingModel build_timing_model(const scenario::Scenario& sc, const scenario::TimingModelParams& p);

// The scenario's model: its timing section, or the default one (with the reaction bound of
// timing_safety.h's reaction_budget) when that is empty.
TimingModel scenario_timing_model(const scenario::Scenario& sc);

// "1.418 ms" style text of a time (us below 10 ms: "1418 us").
std::string format_time(SimTime t);

}  // namespace skinsim::scheduler::timing
