// A co-simulation run in steps (cosim_session.h): a cosim::Run driven by its caller.
#include "skinsim/scheduler/cosim_session.h"

#include <algorithm>
#include <utility>

#include "run.h"
#include "skinsim/core/error.h"
#include "skinsim/scenario/suggest.h"

namespace skinsim::scheduler {

const std::vector<std::string>& cosim_event_kinds() {
  // The owners of cosim::Owners and FaultInjector, then every event name they schedule.
  static const std::vector<std::string> kinds{"puma",
                                              "servo",
                                              "senscon",
                                              "planner",
                                              "host",
                                              "recorder",
                                              "faults",
                                              "puma.command_tick",
                                              "puma.command_duplicate",
                                              "servo.inner_tick",
                                              "senscon.poll_start",
                                              "senscon.select",
                                              "senscon.shm_commit",
                                              "senscon.adc_start",
                                              "senscon.adc_read",
                                              "planner.step",
                                              "planner.write_bytes",
                                              "planner.overrun",
                                              "host.start",
                                              "host.next_leg",
                                              "host.leg_timeout",
                                              "host.abort",
                                              "host.done",
                                              "host.watchdog",
                                              "recorder.sample",
                                              "fault.open",
                                              "fault.close"};
  return kinds;
}

CosimSession::CosimSession(scenario::Scenario scenario, const CosimOptions& options,
                           traces::OutputDir* out, std::shared_ptr<const CompiledModel> model)
    : scenario_(std::move(scenario)) {
  cosim::refuse_beyond_limits(scenario_, options, out != nullptr);
  run_ = std::make_unique<cosim::Run>(scenario_, options, out, std::move(model));
  run_->start();
}

CosimSession::~CosimSession() = default;

const Kernel& CosimSession::kernel() const { return run_->kernel(); }
SimTime CosimSession::now() const { return run_->kernel().now(); }
bool CosimSession::over() const { return run_->over(); }
const RunStatus& CosimSession::status() const { return run_->status(); }
std::size_t CosimSession::legs_over() const {
  return run_->leg_active() ? run_->leg() : run_->legs_started();
}

void CosimSession::check_open(const char* what) const {
  if (finished_) throw InputError(std::string(what) + ": the run is finished");
}

RunStatus CosimSession::advance_to(SimTime t) {
  check_open("advance_to");
  if (run_->over()) return run_->status();
  return run_->advance(std::max(t, now()));
}

StepResult CosimSession::step(std::string_view kind, SimTime limit) {
  check_open("step");
  StepResult r;
  if (run_->over()) return r;
  Kernel::EventFilter filter;
  if (!kind.empty()) {
    const auto& kinds = cosim_event_kinds();
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
      const std::string near = scenario::closest(kind, kinds);
      throw InputError("step: unknown event kind '" + std::string(kind) +
                       "' (an owner such as 'planner' or an event such as 'planner.step'" +
                       (near.empty() ? std::string() : "; did you mean '" + near + "'?") + ")");
    }
    // Owners have no '.'; interning a name changes no event (only its spelling's id).
    Kernel& k = run_->kernel();
    if (kind.find('.') == std::string_view::npos) {
      for (OwnerId o = 0; o < k.num_owners(); ++o)
        if (k.owner_name(o) == kind) filter.owner = o;
      if (!filter.owner) {  // an owner this run does not have (no faults): never runs
        run_->advance(std::max(limit, now()));
        return r;
      }
    } else {
      filter.name = k.intern(kind);
    }
  }
  const std::uint64_t before = run_->kernel().dispatched_events();
  run_->advance(std::max(limit, now()), &filter);
  const Kernel& k = run_->kernel();
  if (k.stopped_after_event() && k.dispatched_events() > before) {
    r.found = true;
    r.time = k.now();
    r.owner = k.owner_name(k.last_owner());
    r.event = k.event_name(k.last_event());
  }
  return r;
}

CosimProbe CosimSession::probe() const { return run_->probe(); }

void CosimSession::set_world(const models::WorldParams& world) {
  check_open("set world");
  scenario_.world = world;
  run_->world_changed();
}

void CosimSession::set_targets(const std::vector<scenario::TargetParams>& targets) {
  check_open("set host.targets");
  const auto& old = scenario_.host.targets;
  if (targets.size() < old.size())
    throw InputError("host.targets: a run's legs cannot be removed (it has " +
                     std::to_string(old.size()) + ")");
  if (targets.size() > old.size() && run_->host_finished_legs())
    throw InputError("host.targets: the host has ended its last leg; no leg can be added");
  // Legs started: the active one may change (its planner restarts), the others are over.
  bool active_changed = false;
  for (std::size_t i = 0; i < std::min(run_->legs_started(), old.size()); ++i) {
    const scenario::TargetParams &a = old[i], &b = targets[i];
    if (a.theta1_deg == b.theta1_deg && a.theta2_deg == b.theta2_deg &&
        a.kp_deg_per_v == b.kp_deg_per_v)
      continue;
    if (run_->leg_active() && i == run_->leg()) {
      active_changed = true;
      continue;
    }
    throw InputError("host.targets[" + std::to_string(i) + "]: leg " + std::to_string(i) +
                     " is over; its target cannot change");
  }
  scenario_.host.targets = targets;
  if (active_changed) run_->target_changed();
}

void CosimSession::add_fault(const scenario::FaultParams& fault) {
  check_open("add a fault");
  if (fault.from < now())
    throw InputError("faults[" + std::to_string(scenario_.faults.size()) +
                     "].from: a fault added during the run opens at or after now (t=" +
                     std::to_string(now().seconds()) + " s)");
  scenario_.faults.push_back(fault);
  run_->fault_added(scenario_.faults.size() - 1);
}

void CosimSession::set_expect(const scenario::ExpectParams& expect) {
  check_open("set expect");
  scenario_.expect = expect;
}

CosimResult CosimSession::finish(bool run_to_end) {
  check_open("finish");
  if (run_to_end)
    while (!run_->over()) run_->advance(now() + SimTime::s(1));
  finished_ = true;
  return run_->finish();
}

}  // namespace skinsim::scheduler
