// Study kind "interference": the module-interference bench (hardware_models/interference.h)
// of the case's scenario section `interference`, its comparison with the baseline as metrics.
#include <memory>
#include <string>
#include <vector>

#include "evaluators.h"
#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/interference_calibration.h"
#include "skinsim/scheduler/compiled_model.h"

namespace skinsim::sweep {

CaseMetrics evaluate_interference_case(const CaseInput& input,
                                       OnceMap<hardware_models::OpticsCalibration>* calibrations) {
  // Always the circuit model, whatever sim.fidelity says (study.fidelity envelope is
  // refused at load, study_load.cpp).
  const scenario::Scenario& s = input.scenario;
  // The optics seed is the scenario's run seed, not the case seed, so every case of a
  // study sees the same ray bundle (the bench itself draws no random numbers).
  // The calibration depends on the hardware, the seed and the victim module only: with the
  // study's map, once per distinct triple.
  auto calibrate = [&] {
    return hardware_models::calibrate_interference(s.interference, s.hardware, s.sim.seed);
  };
  const auto calibration =
      calibrations
          ? calibrations->get(scheduler::hardware_key(s, hardware_models::Fidelity::kCircuit) +
                                  "victim_module: " + std::to_string(s.interference.victim_module),
                              calibrate)
          : std::make_shared<const hardware_models::OpticsCalibration>(calibrate());
  const hardware_models::InterferenceResult r = hardware_models::run_interference(
      s.interference, s.hardware, s.arm, s.world, s.sim.seed, *calibration);
  const hardware_models::InterferenceMetrics m =
      hardware_models::interference_metrics(r, s.hardware.adc);
  const double coupling = r.geometry.coupling_direct_per_m2 + r.geometry.coupling_reflected_per_m2;
  CaseMetrics out;
  out.values = {
      {"error_counts_max", m.error_counts_max},
      {"error_counts_mean_abs", m.error_counts_mean_abs},
      {"error_counts_mean", m.error_counts_mean},
      {"code_error_max", static_cast<double>(m.code_error_max)},
      {"baseline_code_mean", m.baseline_code_mean},
      {"false_detections", static_cast<double>(m.false_digital)},
      {"missed_detections", static_cast<double>(m.missed_digital)},
      {"false_analog", static_cast<double>(m.false_analog)},
      {"missed_analog", static_cast<double>(m.missed_analog)},
      {"samples", static_cast<double>(m.samples)},
      {"vco_pull_hz", m.vco_pull_hz},
      {"vco_dev_max_hz", m.vco_dev_max_hz},
      {"victim_vco_hz", r.baseline.mean_vco_hz},
      {"victim_f0_hz", r.victim_f0_hz},
      {"aggressor_f0_hz", r.aggressor_f0_hz},
      {"aggressor_mean_hz", r.aggressor_mean_hz},
      {"victim_pair", static_cast<double>(r.geometry.victim_pair)},
      {"aggressor_pair", static_cast<double>(r.geometry.aggressor_pair)},
      {"coupling_per_m2", coupling * s.interference.coupling_scale},
      {"coupling_direct_per_m2", r.geometry.coupling_direct_per_m2},
      {"coupling_reflected_per_m2", r.geometry.coupling_reflected_per_m2},
      {"foreign_photocurrent_a", r.foreign_photocurrent_a},
      {"own_photocurrent_a", r.own_photocurrent_a},
      {"foreign_over_lock_threshold", r.foreign_photocurrent_a / r.lock_threshold_a},
  };
  std::string path = "none";
  if (s.interference.coupling == hardware_models::CouplingSource::kPhotocurrent)
    path = "given";
  else if (r.geometry.coupling_direct_per_m2 > 0.0)
    path = r.geometry.coupling_reflected_per_m2 > 0.0 ? "direct+reflected" : "direct";
  else if (r.geometry.coupling_reflected_per_m2 > 0.0)
    path = "reflected";
  out.labels = {
      {"fidelity", "circuit"},  // envelope cannot represent beats (docs/interference.md)
      {"light_path", path},
      {"within_joint_limits", r.geometry.within_joint_limits ? "yes" : "no"},
  };
  return out;
}

const std::vector<std::string>& interference_metric_names() {
  static const std::vector<std::string> names = {
      "error_counts_max",
      "error_counts_mean_abs",
      "error_counts_mean",
      "code_error_max",
      "baseline_code_mean",
      "false_detections",
      "missed_detections",
      "false_analog",
      "missed_analog",
      "samples",
      "vco_pull_hz",
      "vco_dev_max_hz",
      "victim_vco_hz",
      "victim_f0_hz",
      "aggressor_f0_hz",
      "aggressor_mean_hz",
      "victim_pair",
      "aggressor_pair",
      "coupling_per_m2",
      "coupling_direct_per_m2",
      "coupling_reflected_per_m2",
      "foreign_photocurrent_a",
      "own_photocurrent_a",
      "foreign_over_lock_threshold",
      "fidelity",
      "light_path",
      "within_joint_limits",
  };
  return names;
}

}  // namespace skinsim::sweep
