// Study kind "worlds": the case's world is generated (the same library function as
// `skinsim worlds generate`, from the case's scenario, so identical worlds), put into the
// case's scenario and run through the full co-simulation with the path recorded; the leg's
// verdict is judged against the oracle's label, and the path against Bug2's bound.
#include <cmath>

#include "evaluators.h"
#include "skinsim/core/error.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/stall_stop.h"
#include "skinsim/worlds/generate.h"
#include "worlds_case.h"

namespace skinsim::sweep {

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

  const std::string expected = worlds::label_name(w.label);
  const std::string outcome = detail::world_outcome(expected, r);
  const scheduler::LegResult* leg = r.legs.empty() ? nullptr : &r.legs.back();
  const std::string got = leg ? leg->result : r.result;
  const bool verdict = got == "reached" || got == "unreachable";
  const double path = leg ? leg->path_length_rad : 0.0;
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
      {"distance_rad", w.bound.distance_rad},
      {"mline_blocked", w.bound.mline_blocked ? 1.0 : 0.0},
      {"obstacles", static_cast<double>(w.world.obstacles.size())},
      {"hits", leg ? static_cast<double>(leg->hits) : 0.0},
      {"leaves", leg ? static_cast<double>(leg->leaves) : 0.0},
      {"contact_count", static_cast<double>(r.contact_count)},
      {"sim_time_s", r.sim_time.seconds()},
      {"planner_overruns", static_cast<double>(r.planner_overruns)},
  };
  std::string status = scheduler::to_string(r.status.reason);
  if (!r.status.ok()) status += ": " + r.status.component + ": " + r.status.message;
  m.labels = {{"world_id", w.id},
              {"expected", expected},
              {"got", got},
              {"outcome", outcome},
              {"reason", leg ? leg->reason : ""},
              {"status", status}};
  if (outcome != "correct") m.series = detail::path_series(r);
  return m;
}

}  // namespace skinsim::sweep
