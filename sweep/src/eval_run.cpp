// Study kind "run": one co-simulation per case (no output files), its result as metrics.
#include "evaluators.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/stall_stop.h"

namespace skinsim::sweep {

CaseMetrics evaluate_run_case(const CaseInput& input, scheduler::HardwareCache* hardware) {
  scheduler::CosimOptions options;
  if (input.shuffle) options.shuffle_seed = input.seed;
  if (input.stall_timeout_s > 0)
    scheduler::stop_on_stall(options, input.stall_timeout_s,
                             "skinsim study: case " + std::to_string(input.index));
  options.hardware = hardware;
  const scheduler::CosimResult r = scheduler::run_cosimulation(input.scenario, options, nullptr);
  int reached = 0;
  for (const auto& leg : r.legs) reached += leg.result == scenario::LegOutcome::kReached;
  CaseMetrics m;
  m.values = {
      {"min_clearance_m", r.min_clearance_m},
      {"path_length_rad", r.path_length_rad},
      {"sim_time_s", r.sim_time.seconds()},
      {"contact_count", static_cast<double>(r.contact_count)},
      {"legs_reached", static_cast<double>(reached)},
      {"planner_steps", static_cast<double>(r.planner_steps)},
      {"planner_overruns", static_cast<double>(r.planner_overruns)},
      {"polls", static_cast<double>(r.polls)},
      {"max_poll_time_s", r.max_poll_time.seconds()},
      {"adc_samples", static_cast<double>(r.samples.samples)},
      {"max_error_counts", r.samples.max_error_counts},
      {"mean_error_counts", r.samples.mean_error_counts},
  };
  std::string status = scheduler::to_string(r.status.reason);
  if (!r.status.ok()) status += ": " + r.status.component + ": " + r.status.message;
  m.labels = {{"result", scenario::to_string(r.result)}, {"status", status}};
  return m;
}

}  // namespace skinsim::sweep
