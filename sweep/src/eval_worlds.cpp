// Study kind "worlds": the case's world is generated (the same library function as
// `skinsim worlds generate`, from the case's scenario, so identical worlds), put into the
// case's scenario and run through the full co-simulation with the path recorded; the leg's
// verdict is judged against the oracle's label, and the path against Bug2's bound.
#include <cmath>

#include "evaluators.h"
#include "skinsim/checks/consistency.h"
#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/stall_stop.h"
#include "skinsim/worlds/generate.h"
#include "worlds_case.h"

namespace skinsim::sweep {
namespace {

constexpr double kBoundStep_m = 2.5e-3;  // following distances tried for the closing bound

// The distance at which a passage closes for the follower: a wall met head on vetoes a
// move while its analog out is within veto_lookahead_v of the reference, so the farthest
// distance of the compiled range table (on axis, the calibration target) whose code is at
// or below (reference_v + veto_lookahead_v) / LSB. The following distance itself when the
// table never gets there.
double closing_distance_m(const scenario::Scenario& sc, scheduler::HardwareCache& hardware,
                          double following_m) {
  const auto hw = hardware.get(sc, sc.sim.fidelity);
  const controller::PlannerParams& p = sc.controller.planner;
  const double code =
      (p.reference_v + p.veto_lookahead_v) / sc.controller.senscon.adc_volts_per_code;
  double d = following_m;
  for (const auto& row : hw->calibration.range_table)
    if (row.distance_m > d && row.code <= code) d = row.distance_m;
  return d;
}

}  // namespace

CaseMetrics evaluate_worlds_case(const CaseInput& input, scheduler::HardwareCache* hardware) {
  if (!input.world) throw InputError("study kind worlds: the case names no world");
  worlds::WorldGenParams p = input.world->params;
  p.threads = 1;  // cases already run on every core
  const worlds::GeneratedWorld w =
      worlds::generate_world(p, input.scenario, input.world->seed, input.world->index);
  scenario::Scenario sc = input.scenario;
  worlds::apply_world(w, sc);
  scheduler::CosimOptions options;
  if (input.shuffle) options.shuffle_seed = input.seed;
  if (input.stall_timeout_s > 0)
    scheduler::stop_on_stall(options, input.stall_timeout_s,
                             "skinsim study: case " + std::to_string(input.index));
  options.record_path = true;
  options.hardware = hardware;
  const scheduler::CosimResult r = scheduler::run_cosimulation(sc, options, nullptr);

  const scenario::LegOutcome expected = worlds::leg_outcome_of(w.label);
  const std::string outcome = detail::world_outcome(expected, r);
  const scheduler::LegResult* leg = r.legs.empty() ? nullptr : &r.legs.back();
  scheduler::HardwareCache own;
  const double closing_m =
      closing_distance_m(sc, hardware ? *hardware : own, w.following_distance_m);
  const models::JointAngles s_rad{units::deg_to_rad(w.start_theta1_deg),
                                  units::deg_to_rad(w.start_theta2_deg)};
  const models::JointAngles t_rad{units::deg_to_rad(w.target_theta1_deg),
                                  units::deg_to_rad(w.target_theta2_deg)};
  const double closing_bound = worlds::bug2_bound_over_rad(
      w.map, s_rad, t_rad, w.following_distance_m, closing_m, kBoundStep_m, w.limit_margin_deg);
  const scenario::LegOutcome got = detail::world_got(r);
  // What `skinsim check` says of the world before any run: a corner sharper than the skin's
  // rows protect (a contact there is the skin's limit, named beforehand).
  const bool sharp_corner = !checks::check_corners(sc).empty();
  const bool verdict = scenario::is_verdict(got);
  // The planner's path (up to T's tolerance disc), against Bug2's bound for the planner.
  const double path = leg ? leg->path_to_target_rad : 0.0;
  const double nan = std::nan("");
  CaseMetrics m;
  m.values = {
      {"correct", outcome == "correct" ? 1.0 : 0.0},
      {"wrong_verdict", outcome == "wrong" ? 1.0 : 0.0},
      {"timeout", outcome == "timeout" ? 1.0 : 0.0},
      {"contact", outcome == "contact" ? 1.0 : 0.0},
      {"min_clearance_m", r.min_clearance_m},
      {"time_to_verdict_s", verdict ? (leg->end - leg->start).seconds() : nan},
      {"path_length_rad", path},
      {"bound_rad", w.bound.bound_rad},
      {"path_bound_ratio", path / w.bound.bound_rad},
      {"closing_distance_m", closing_m},
      {"closing_bound_rad", closing_bound},
      {"path_closing_bound_ratio", path / closing_bound},
      {"distance_rad", w.bound.distance_rad},
      {"mline_blocked", w.bound.mline_blocked ? 1.0 : 0.0},
      {"obstacles", static_cast<double>(w.world.obstacles.size())},
      {"sharp_corner", sharp_corner ? 1.0 : 0.0},
      {"hits", leg ? static_cast<double>(leg->hits) : 0.0},
      {"leaves", leg ? static_cast<double>(leg->leaves) : 0.0},
      {"contact_count", static_cast<double>(r.contact_count)},
      {"sim_time_s", r.sim_time.seconds()},
      {"planner_overruns", static_cast<double>(r.planner_overruns)},
      // The run verdict's smoothness and losses of contact (docs/verification.md).
      {"follow_turn_deg_mean", leg ? leg->follow_turn_deg_mean : 0.0},
      {"follow_cycles", leg ? static_cast<double>(leg->follow_cycles) : 0.0},
      {"lost_contacts", leg ? static_cast<double>(leg->lost_contacts) : 0.0},
      {"tracking_error", leg ? leg->tracking_error : 0.0},
  };
  std::string status = scheduler::to_string(r.status.reason);
  if (!r.status.ok()) status += ": " + r.status.component + ": " + r.status.message;
  m.labels = {{"world_id", w.id},
              {"expected", scenario::to_string(expected)},
              {"got", scenario::to_string(got)},
              {"outcome", outcome},
              {"reason", leg ? leg->reason : ""},
              {"status", status}};
  if (outcome != "correct") m.series = detail::path_series(r);
  return m;
}

}  // namespace skinsim::sweep
