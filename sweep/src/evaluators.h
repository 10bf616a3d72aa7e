// The evaluators behind evaluator_for(), one per study kind (internal to sweep/).
#pragma once

#include <memory>

#include "campaign_check.h"
#include "skinsim/core/once_map.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/scheduler/compiled_model.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/sweep/case_evaluator.h"

namespace skinsim::sweep {

// kind "run": the co-simulation of the case's scenario; metrics from its result. The
// compiled hardware comes from `hardware` (the study's, shared by its cases) when given.
CaseMetrics evaluate_run_case(const CaseInput& input, scheduler::HardwareCache* hardware = nullptr);
// kind "interference": the module-interference bench of the case's scenario; its
// calibration from `calibrations` (the study's, keyed by hardware, seed and victim module)
// when given.
CaseMetrics evaluate_interference_case(
    const CaseInput& input, OnceMap<hardware_models::OpticsCalibration>* calibrations = nullptr);
// The value and label names evaluate_interference_case reports, in its order.
const std::vector<std::string>& interference_metric_names();
// kind "timing": the timing verification of the case (one run, phases as given).
CaseMetrics evaluate_timing_case(const CaseInput& input);
// kind "worlds": a generated world (the case's WorldCase) through the co-simulation,
// judged against its oracle label (eval_worlds.cpp).
CaseMetrics evaluate_worlds_case(const CaseInput& input,
                                 scheduler::HardwareCache* hardware = nullptr);
// kind "faults": what the cases of one study run share: the compiled hardware and the
// fault-free run of each base scenario (by its hash).
struct FaultsContext {
  scheduler::HardwareCache hardware;
  OnceMap<detail::CheckedRun> baselines;
};
// kind "faults": the case (a fault or a mutation of CaseInput::baseline, or the baseline
// itself) through the timing analysis, the timing monitors and the run verdict, classified
// against the baseline's run (eval_faults.cpp, docs/verification.md).
CaseMetrics evaluate_faults_case(const CaseInput& input, FaultsContext& context);
// kind "selftest": a cheap analytic function of the case (eval_selftest.cpp), for testing
// the runner.
CaseMetrics evaluate_selftest_case(const CaseInput& input);

// The metric names (values, then labels) a kind reports, when known before running; nullptr
// when only the results tell (plots naming a metric are then checked after the run).
const std::vector<std::string>* known_metrics(const std::string& kind);

}  // namespace skinsim::sweep
