// evaluator_for(): study kind -> evaluator, and the metrics each kind is known to report.
#include <memory>

#include "evaluators.h"
#include "skinsim/core/error.h"
#include "skinsim/scheduler/compiled_model.h"

namespace skinsim::sweep {

CaseEvaluator evaluator_for(const std::string& kind) {
  // Kinds run and worlds: the evaluator owns the compiled hardware of the cases it is given
  // (one study run), so the calibration's circuit runs happen once per distinct hardware.
  if (kind == "run") {
    auto hardware = std::make_shared<scheduler::HardwareCache>();
    return [hardware](const CaseInput& in) { return evaluate_run_case(in, hardware.get()); };
  }
  if (kind == "worlds") {
    auto hardware = std::make_shared<scheduler::HardwareCache>();
    return [hardware](const CaseInput& in) { return evaluate_worlds_case(in, hardware.get()); };
  }
  if (kind == "interference") {  // likewise the bench's calibration
    auto calibrations = std::make_shared<OnceMap<hardware_models::OpticsCalibration>>();
    return [calibrations](const CaseInput& in) {
      return evaluate_interference_case(in, calibrations.get());
    };
  }
  if (kind == "faults") {
    auto context = std::make_shared<FaultsContext>();
    return [context](const CaseInput& in) { return evaluate_faults_case(in, *context); };
  }
  if (kind == "selftest") return &evaluate_selftest_case;
  if (kind == "timing") return &evaluate_timing_case;
  throw InputError("unknown study kind '" + kind + "'");
}

std::vector<std::string> evaluator_kinds() {
  return {"faults", "interference", "run", "selftest", "timing", "worlds"};
}

const std::vector<std::string>* known_metrics(const std::string& kind) {
  static const std::vector<std::string> run = {
      "min_clearance_m",  "path_length_rad",   "sim_time_s", "contact_count",   "legs_reached",
      "planner_steps",    "planner_overruns",  "polls",      "max_poll_time_s", "adc_samples",
      "max_error_counts", "mean_error_counts", "result",     "status"};
  static const std::vector<std::string> selftest = {"sum", "product", "wave", "noise", "sign"};
  static const std::vector<std::string> worlds = {"correct",
                                                  "wrong_verdict",
                                                  "timeout",
                                                  "contact",
                                                  "min_clearance_m",
                                                  "time_to_verdict_s",
                                                  "path_length_rad",
                                                  "bound_rad",
                                                  "path_bound_ratio",
                                                  "closing_distance_m",
                                                  "closing_bound_rad",
                                                  "path_closing_bound_ratio",
                                                  "distance_rad",
                                                  "mline_blocked",
                                                  "obstacles",
                                                  "sharp_corner",
                                                  "hits",
                                                  "leaves",
                                                  "contact_count",
                                                  "sim_time_s",
                                                  "planner_overruns",
                                                  "follow_turn_deg_mean",
                                                  "follow_cycles",
                                                  "lost_contacts",
                                                  "tracking_error",
                                                  "world_id",
                                                  "expected",
                                                  "got",
                                                  "outcome",
                                                  "reason",
                                                  "status"};
  if (kind == "run") return &run;
  if (kind == "worlds") return &worlds;
  if (kind == "selftest") return &selftest;
  if (kind == "interference") return &interference_metric_names();
  return nullptr;
}

}  // namespace skinsim::sweep
