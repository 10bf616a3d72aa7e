// Kind "faults" (private to sweep/src; docs/verification.md, "Fault campaigns"): one
// scenario through every check the project has, and a faulty run classified against the
// fault-free one.
#pragma once

#include <string>
#include <vector>

#include "skinsim/scheduler/compiled_model.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/timing_verify.h"
#include "skinsim/scheduler/verdict.h"

namespace skinsim::sweep::detail {

// One failed check: what it checks (a timing constraint's name, "safety", or the run
// verdict's property), the component it names, when, and its sentence.
struct CheckFailure {
  std::string check, component, text;
  double time_s = 0;
};

// A scenario through the checks: the timing analysis of its model, one co-simulation as
// given (traces written, measured by the timing monitors, the path recorded) and the run
// verdict of that run.
struct CheckedRun {
  std::string refused;  // the analysis or the model refused the scenario (InputError text)
  std::vector<CheckFailure> analysis, monitors, verdict;
  scheduler::timing::Verification timing;
  scheduler::CosimResult run;
  std::string trace_sha256;  // of the run's traces
  bool ran = false;          // the co-simulation ran to its end (no error status)
};

CheckedRun check_scenario(const scenario::Scenario& sc, scheduler::HardwareCache* hardware,
                          const std::string& work_name, std::size_t index, double stall_timeout_s);

// How a case came out against the fault-free run (`base`).
struct Classification {
  // analysis | monitor | verdict | consequence-free | missed (a fault or mutation);
  // no-alarm | false-alarm (the fault-free case itself).
  std::string klass;
  std::string caught_by;  // every layer that caught it, "analysis+verdict"; "" when none
  std::string check, component;
  double time_s = 0;
  std::string text;  // the cause (caught), the evidence (consequence-free), what changed (missed)
  double margin_used = 0;         // the largest fraction of a fault-free margin the case used
  double path_deviation_deg = 0;  // largest distance from the fault-free path at one time
};

// A margin used beyond this fraction, or a leg's duration or path changed by more than
// this fraction of the fault-free value, is a consequence.
inline constexpr double kConsequenceFraction = 0.25;

// `sc`: the case's scenario (its expect: limits are the base's; a mutation of them is the
// case's own).
// `fault`: the change is a faults: entry (its record is the run's last fault).
Classification classify(const CheckedRun& c, const CheckedRun& base, const scenario::Scenario& sc,
                        bool fault_free, bool fault);

}  // namespace skinsim::sweep::detail
