// Building the timing model from the scenario, and the reference model (timing_model.h).
#include "skinsim/scheduler/timing_model.h"

#include <set>
#include <string>

#include "skinsim/controller/poll_schedule.h"
#include "skinsim/core/error.h"
#include "skinsim/scheduler/timing_safety.h"

namespace skinsim::scheduler::timing {
namespace {

// The sum of a list of op expressions (one CostTerm).
CostTerm sum_items(const std::vector<std::string>& items, const hardware_models::CostModel& costs,
                   const scenario::Scenario& sc, const std::string& key) {
  CostTerm total;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const CostTerm t =
        evaluate_expression(items[i], costs, sc, key + "[" + std::to_string(i) + "]");
    total.cost += t.cost;
    total.text += (i ? " + " : "") + (items.size() > 1 ? "(" + t.text + ")" : t.text);
    total.derivation += (i ? "\n" : "") + t.derivation;
  }
  if (items.empty()) total.derivation = "(none) = [0 us, 0 us]";
  return total;
}

// Drift of a resource's clock (the computers' clocks; the ADC and memory have none).
double resource_drift_ppm(const scenario::Scenario& sc, Resource r) {
  switch (r) {
    case Resource::kSenscon:
      return sc.computers.senscon.drift_ppm;
    case Resource::kPlanner:
      return sc.computers.planner.drift_ppm;
    case Resource::kPuma:
      return sc.computers.puma.drift_ppm;
    case Resource::kAdc:
    case Resource::kShm:
      return 0.0;
  }
  return 0.0;
}

// Consecutive entries with the same pair address: the poll's address groups.
std::vector<int> address_groups(const std::vector<controller::PollEntry>& poll) {
  std::vector<int> groups;
  for (const auto& e : poll) {
    if (e.address_change || groups.empty()) groups.push_back(0);
    ++groups.back();
  }
  return groups;
}

}  // namespace

const char* constraint_kind_name(ConstraintKind k) {
  return name_of(scenario::kConstraintKindNames, k).data();
}

const Task* TimingModel::find_task(const std::string& name) const {
  for (const auto& t : tasks)
    if (t.name == name) return &t;
  return nullptr;
}

const Task& TimingModel::task(const std::string& name) const {
  if (const Task* t = find_task(name)) return *t;
  throw InputError("timing model: no task '" + name + "'");
}

const Chain& TimingModel::chain(const std::string& name) const {
  for (const auto& c : chains)
    if (c.name == name) return c;
  throw InputError("timing model: no chain '" + name + "'");
}

scenario::TimingModelParams default_timing_params(const scenario::Scenario& sc,
                                                  SimTime reaction_bound) {
  scenario::TimingModelParams p;
  const auto poll = controller::make_poll_schedule(sc.controller.senscon);
  const std::vector<int> groups = address_groups(poll);
  const std::string cycle = "(port_write + adc_conversion + port_read + table_lookup)";
  const std::string commit = "(tangent + shm_write)";
  // One iteration of the loop: per address group g, the select byte, the dwell (the
  // previous group's tangents are computed and committed inside it), then n_g samples.
  scenario::TaskParams poll_task;
  poll_task.name = "senscon.poll";
  poll_task.resource = Resource::kSenscon;
  poll_task.activation = Activation::kLoop;
  std::vector<std::pair<std::string, int>> runs;  // identical consecutive group terms
  std::set<int> sizes;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int prev = groups[(g + groups.size() - 1) % groups.size()];
    sizes.insert(groups[g]);
    const std::string term = "port_write + max(dwell, " + std::to_string(prev) + "*" + commit +
                             ") + " + std::to_string(groups[g]) + "*" + cycle;
    if (!runs.empty() && runs.back().first == term)
      ++runs.back().second;
    else
      runs.push_back({term, 1});
  }
  for (const auto& [term, k] : runs)
    poll_task.operations.push_back(k == 1 ? term : std::to_string(k) + "*(" + term + ")");
  // A record of the last (or first) sample of an address, from its ADC sample to its commit
  // during the next address's dwell; and the window from the latch to the last sample.
  std::string lat = "max(", win = "max(";
  bool first = true;
  for (int n : sizes) {
    const std::string last = "adc_conversion + port_read + table_lookup + port_write + " +
                             std::to_string(n) + "*" + commit;
    const std::string head = "adc_conversion + port_read + table_lookup + " +
                             std::to_string(n - 1) + "*" + cycle + " + port_write + " + commit;
    lat += (first ? "" : ", ") + last + ", " + head;
    win += std::string(first ? "" : ", ") + "max(dwell, " + std::to_string(n) + "*" + commit +
           ") + port_write + " + std::to_string(n - 1) + "*" + cycle;
    first = false;
  }
  poll_task.latency = {lat + ")"};
  poll_task.read_window = {win + ")"};
  poll_task.reads = {"beam"};
  poll_task.writes = {"shm"};
  poll_task.start_event = "senscon.select";
  p.tasks.push_back(poll_task);

  scenario::TaskParams adc;
  adc.name = "adc.sample";
  adc.resource = Resource::kAdc;
  adc.activation = Activation::kEvent;
  adc.trigger = "senscon.adc_start";
  adc.operations = {"adc_conversion"};
  adc.read_window = {"dwell + port_write"};  // latch to the earliest sample (no commits yet)
  adc.reads = {"analog_out"};
  adc.writes = {"adc_code"};
  adc.start_event = "senscon.adc_start";
  p.tasks.push_back(adc);

  scenario::TaskParams planner;
  planner.name = "planner.step";
  planner.resource = Resource::kPlanner;
  planner.period = sc.computers.planner.period;
  planner.offset = sc.computers.planner.phase;
  planner.operations = {"planner_step"};
  planner.reads = {"position", "shm"};
  planner.writes = {"command"};
  planner.end_event = "planner.write_bytes";
  p.tasks.push_back(planner);

  scenario::TaskParams puma;
  puma.name = "puma.command_tick";
  puma.resource = Resource::kPuma;
  puma.period = sc.computers.puma.period;
  puma.offset = sc.computers.puma.phase;
  puma.reads = {"command"};
  puma.writes = {"reference", "position"};
  puma.delay_cycles = 1;  // bytes latched at tick k drive cycle k+1
  p.tasks.push_back(puma);

  scenario::TaskParams servo;
  servo.name = "servo.inner_tick";
  servo.resource = Resource::kPuma;
  servo.period = SimTime::from_seconds(1.0 / sc.arm.servo.inner_rate_hz);
  servo.offset = sc.computers.puma.phase;
  servo.reads = {"reference"};
  servo.writes = {"torque"};
  p.tasks.push_back(servo);

  p.chains.push_back({"obstacle_to_motion",
                      {"obstacle_enters_beam", "senscon.poll", "planner.step", "puma.command_tick",
                       "servo.inner_tick"}});
  auto constraint = [&](std::string name, ConstraintKind kind, std::string target, SimTime bound,
                        double counts = 1.0) {
    scenario::ConstraintParams c;
    c.name = std::move(name);
    c.kind = kind;
    c.target = std::move(target);
    c.bound = bound;
    c.counts = counts;
    p.constraints.push_back(c);
  };
  // Limits are requirements of the system, not the period of the task they bound
  // (docs/timing.md, "Limits"): every PUMA command cycle latches a command newer than the
  // last one, so a step must write within (PUMA period - planner period) of its read
  // (negative: a planner slower than the PUMA, no step can);
  const SimTime fresh = sc.computers.puma.period - sc.computers.planner.period;
  constraint("planner_step_deadline", ConstraintKind::kDeadline, "planner.step", fresh);
  // every servo cycle is planned on a complete poll (SYSTEM.md section 10);
  constraint("poll_within_servo_cycle", ConstraintKind::kDeadline, "senscon.poll",
             sc.computers.puma.period);
  // a record older than the planner's max_record_age_s is dropped: the planner goes blind.
  constraint("sensor_data_age", ConstraintKind::kDataAge, "shm",
             SimTime::from_seconds(sc.controller.planner.max_record_age_s));
  constraint("reaction_obstacle_to_motion", ConstraintKind::kReaction, "obstacle_to_motion",
             reaction_bound);
  constraint("adc_after_settling", ConstraintKind::kSettling, "adc.sample", SimTime::ns(0), 2.0);
  // what the lamp ripple alone puts on a settled sample, within the same 2 counts (the
  // design's intent, 1-2 counts near 3 V: SYSTEM.md section 5).
  constraint("analog_out_ripple", ConstraintKind::kRipple, "adc.sample", SimTime::ns(0), 2.0);
  constraint("planner_no_overrun", ConstraintKind::kNoOverrun, "planner.step", SimTime::ns(0));
  return p;
}

TimingModel build_timing_model(const scenario::Scenario& sc, const scenario::TimingModelParams& p) {
  const hardware_models::CostModel costs(sc.hardware.costs);
  TimingModel m;
  std::set<std::string> names;
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const auto& tp = p.tasks[i];
    const std::string key = "timing.tasks[" + std::to_string(i) + "]";
    Task t;
    t.name = tp.name;
    if (!names.insert(t.name).second)
      throw InputError(key + ".name: duplicate task '" + t.name + "'");
    t.resource = tp.resource;
    t.activation = tp.activation;
    if (t.activation == Activation::kPeriodic && tp.period <= SimTime::ns(0))
      throw InputError(key + ".period: a periodic task needs a period > 0");
    t.period = tp.period;
    t.offset = tp.offset;
    t.drift_ppm = resource_drift_ppm(sc, t.resource);
    t.trigger = tp.trigger;
    t.execution = sum_items(tp.operations, costs, sc, key + ".operations");
    t.latency =
        tp.latency.empty() ? t.execution : sum_items(tp.latency, costs, sc, key + ".latency");
    t.read_window = sum_items(tp.read_window, costs, sc, key + ".read_window");
    t.delay_cycles = tp.delay_cycles;
    t.reads = tp.reads;
    t.writes = tp.writes;
    t.start_event = tp.start_event.empty() ? tp.name : tp.start_event;
    t.end_event = tp.end_event;
    m.tasks.push_back(std::move(t));
  }
  for (std::size_t i = 0; i < p.chains.size(); ++i) {
    const auto& cp = p.chains[i];
    const std::string key = "timing.chains[" + std::to_string(i) + "].steps";
    Chain c;
    c.name = cp.name;
    for (std::size_t k = 0; k < cp.steps.size(); ++k) {
      if (m.find_task(cp.steps[k])) {
        c.tasks.push_back(cp.steps[k]);
      } else if (k == 0) {
        c.cause = cp.steps[k];
      } else {
        throw InputError(key + "[" + std::to_string(k) + "]: unknown task '" + cp.steps[k] +
                         "' (only the first step may be an external event)");
      }
    }
    if (c.tasks.empty()) throw InputError(key + ": a chain needs at least one task");
    m.chains.push_back(std::move(c));
  }
  std::set<std::string> items;
  for (const auto& t : m.tasks) items.insert(t.writes.begin(), t.writes.end());
  for (std::size_t i = 0; i < p.constraints.size(); ++i) {
    const auto& cp = p.constraints[i];
    const std::string key = "timing.constraints[" + std::to_string(i) + "].target";
    Constraint c;
    c.name = cp.name;
    c.target = cp.target;
    c.bound = cp.bound;
    c.counts = cp.counts;
    c.kind = cp.kind;
    const bool wants_task =
        c.kind == ConstraintKind::kDeadline || c.kind == ConstraintKind::kNoOverrun ||
        c.kind == ConstraintKind::kSettling || c.kind == ConstraintKind::kRipple;
    if (wants_task && !m.find_task(c.target))
      throw InputError(key + ": expected a task of timing.tasks, got '" + c.target + "'");
    if (c.kind == ConstraintKind::kDataAge && !items.count(c.target))
      throw InputError(key + ": expected a data item some task writes, got '" + c.target + "'");
    if (c.kind == ConstraintKind::kReaction) {
      bool found = false;
      for (const auto& ch : m.chains) found = found || ch.name == c.target;
      if (!found)
        throw InputError(key + ": expected a chain of timing.chains, got '" + c.target + "'");
    }
    m.constraints.push_back(c);
  }
  return m;
}

TimingModel scenario_timing_model(const scenario::Scenario& sc) {
  const auto& t = sc.timing;
  if (!t.tasks.empty() || !t.chains.empty() || !t.constraints.empty())
    return build_timing_model(sc, t);
  TimingModel m = build_timing_model(sc, default_timing_params(sc, reaction_budget(sc)));
  m.is_default = true;
  return m;
}

}  // namespace skinsim::scheduler::timing
