// Builds summary.json and checks expectations.
#include "skinsim/report/run_summary.h"

#include <cmath>

#include "skinsim/scenario/load.h"

#ifndef SKINSIM_VERSION
#define SKINSIM_VERSION "unknown"
#endif

namespace skinsim::report {

Expectation check_expectations(const scenario::Scenario& s, const scheduler::CosimResult& r) {
  Expectation e;
  e.details = scheduler::judge_run(s, r).failures;
  e.met = e.details.empty();
  for (const auto& f : e.details) e.failures.push_back(f.text);
  return e;
}

namespace {
// A number of the summary; null when not finite (JSON has no NaN).
nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json run_summary(const scenario::Scenario& s, const scheduler::CosimResult& r,
                           const Expectation& e, std::optional<std::uint64_t> shuffle_seed) {
  nlohmann::json j;
  j["format_version"] = 1;  // summary.json's layout; raised when a key changes meaning or goes
  j["scenario"] = s.name;
  j["scenario_hash"] = scenario::scenario_hash(s);
  j["software_version"] = SKINSIM_VERSION;
  j["result"] = scenario::to_string(r.result);
  j["fidelity"] = r.fidelity;
  // The speed approximations the traces were computed with (docs/cosim.md).
  j["arm_rk4_substeps"] = s.sim.arm_rk4_substeps;
  j["optics_reuse_below_m"] = s.sim.optics_reuse_below_m;
  j["shuffle_seed"] = shuffle_seed ? nlohmann::json(*shuffle_seed) : nlohmann::json(nullptr);
  // No obstacle: the clearance is infinite, which JSON cannot hold; null says "none".
  j["min_clearance_m"] = std::isfinite(r.min_clearance_m) ? nlohmann::json(r.min_clearance_m)
                                                          : nlohmann::json(nullptr);
  const scheduler::ClosestApproach& c = r.closest;
  j["closest_approach"] = {{"time_s", c.at.seconds()},
                           {"clearance_m", finite_or_null(c.clearance_m)},
                           {"obstacle", c.obstacle},
                           {"link", c.link},
                           {"pair", c.pair},
                           {"pair_in_beam", c.in_beam},
                           {"pair_true_distance_m", c.pair_true_distance_m},
                           {"pair_reported", c.pair_reported},
                           {"pair_sensing", c.pair_sensing},
                           {"pair_distance_m", c.pair_distance_m},
                           {"command_deg_s", c.command_deg_s},
                           {"planner_mode", c.planner_mode}};
  j["contact_count"] = r.contact_count;
  j["path_length_rad"] = r.path_length_rad;
  j["sim_time_s"] = r.sim_time.seconds();
  nlohmann::json legs = nlohmann::json::array();
  for (const auto& l : r.legs) {
    legs.push_back({{"result", scenario::to_string(l.result)},
                    {"reason", l.reason},
                    {"target_theta1_deg", l.target_theta1_deg},
                    {"target_theta2_deg", l.target_theta2_deg},
                    {"kp_deg_per_v", l.kp_deg_per_v},
                    {"start_s", l.start.seconds()},
                    {"end_s", l.end.seconds()},
                    {"path_length_rad", l.path_length_rad},
                    {"hits", l.hits},
                    {"leaves", l.leaves},
                    {"follow_cycles", l.follow_cycles},
                    {"follow_turn_deg_mean", l.follow_turn_deg_mean},
                    {"follow_turn_deg_max", l.follow_turn_deg_max},
                    {"lost_contacts", l.lost_contacts},
                    {"tracking_error", l.tracking_error}});
  }
  j["legs"] = legs;
  j["adc_samples"] = {{"count", r.samples.samples},
                      {"sensing", r.samples.sensing_samples},
                      {"max_error_counts", r.samples.max_error_counts},
                      {"mean_error_counts", r.samples.mean_error_counts}};
  if (r.samples.held_reference) {
    j["adc_samples"]["held_max_error_counts"] = r.samples.held_max_error_counts;
    j["adc_samples"]["input_changed"] = r.samples.input_changed_samples;
  }
  j["computers"] = {{"planner_steps", r.planner_steps},
                    {"planner_overruns", r.planner_overruns},
                    {"polls", r.polls},
                    {"max_poll_time_s", r.max_poll_time.seconds()}};
  nlohmann::json faults = nlohmann::json::array();
  for (const auto& f : r.faults)  // until null: to the end of the run
    faults.push_back(
        {{"kind", f.kind},
         {"target", f.target},
         {"from_s", static_cast<double>(f.from.count_ns()) / 1e9},
         {"until_s", f.until == SimTime::ns(0)
                         ? nlohmann::json(nullptr)
                         : nlohmann::json(static_cast<double>(f.until.count_ns()) / 1e9)},
         {"opened", f.opened},
         {"closed", f.closed},
         {"acted", f.acted}});
  j["faults"] = faults;
  j["expectations_met"] = e.met;
  nlohmann::json failures = nlohmann::json::array();
  for (const auto& f : e.details)
    failures.push_back({{"property", f.property},
                        {"component", f.component},
                        {"time_s", f.time_s},
                        {"value", finite_or_null(f.value)},
                        {"limit", finite_or_null(f.limit)},
                        {"unit", f.unit},
                        {"text", f.text}});
  j["expectation_failures"] = failures;
  j["status"] = {{"reason", scheduler::to_string(r.status.reason)},
                 {"component", r.status.component},
                 {"message", r.status.message}};
  return j;
}

}  // namespace skinsim::report
