// Scenario keys of the run: computers' clocks, host, timing model, expected outcome,
// simulation settings (scenario/run_params.h), and the whole Scenario with the checks
// that span sections.
#include <set>
#include <string>

#include "fault_checks.h"
#include "layout_checks.h"
#include "skinsim/scenario/keys.h"
#include "text_util.h"

namespace skinsim::scenario {

namespace {
// Simulated times are bounded by 10^6 s (11.6 days): far beyond any run, far inside the
// int64 nanoseconds of SimTime.
constexpr double kMaxTime_s = 1e6;
// A signal-trace row or a true-geometry clearance every 10 us at the most: 1 ns periods
// make a second of simulation take minutes and gigabytes (docs/scenarios.md).
constexpr double kMinTracePeriod_s = 10e-6;
constexpr double kMinWatchdogPeriod_s = 10e-6;
}  // namespace

void visit(ParamVisitor& v, ClockParams& p, bool allow_zero_period, double min_period_s) {
  v.duration(
      "period", p.period,
      allow_zero_period ? Range::closed(0, kMaxTime_s) : Range::closed(min_period_s, kMaxTime_s),
      allow_zero_period ? "activation period; 0 = free-running loop (the only one modelled)"
                        : "activation period");
  // Senscon (the free-running computer) polls back to back, timed by its operation costs
  // (hardware.costs, in real time): the co-simulation has no periodic poll and no Senscon
  // clock to drift, so a period or a drift given would change nothing (issue 16 part 2).
  if (v.reading() && allow_zero_period && p.period > SimTime::ns(0))
    v.error("period",
            "expected 0: Senscon polls as a free-running loop timed by its operation costs (a "
            "periodic poll is not modelled), got " +
                std::to_string(p.period.count_ns()) + " ns");
  v.duration("phase", p.phase, Range::closed(0, kMaxTime_s), "first activation after time zero");
  v.number("drift_ppm", p.drift_ppm, Range::closed(-1e5, 1e5), "ppm",
           allow_zero_period ? "clock drift; 0 only (the loop is timed by hardware.costs)"
                             : "clock drift; + runs fast");
  if (v.reading() && allow_zero_period && p.drift_ppm != 0.0)
    v.error("drift_ppm",
            "expected 0: Senscon's loop is timed by its operation costs (hardware.costs, in real "
            "time), not by a clock that could drift, got " +
                detail::format_number(p.drift_ppm));
}

// The shortest activation periods: one kernel event (and, for the planner, one DPP step)
// each; shorter ones only overrun and fill the traces (docs/scenarios.md).
void visit(ParamVisitor& v, ComputersParams& p) {
  v.section("senscon", [&] { visit(v, p.senscon, true, 10e-6); });
  v.section("planner", [&] { visit(v, p.planner, false, 100e-6); });
  v.section("puma", [&] { visit(v, p.puma, false, 1e-3); });
}

// One leg's target; both angles must be given.
void visit(ParamVisitor& v, TargetParams& p) {
  v.require("theta1_deg");
  v.number("theta1_deg", p.theta1_deg, Range::closed(-360, 360), "deg", "target shoulder angle");
  v.require("theta2_deg");
  v.number("theta2_deg", p.theta2_deg, Range::closed(-360, 360), "deg", "target elbow angle");
  v.number("kp_deg_per_v", p.kp_deg_per_v, Range::closed(0, 1e4), "deg/V",
           "planner Kp for this leg; 0 = keep controller.planner.kp_deg_per_v");
}

void visit(ParamVisitor& v, HostParams& p) {
  v.number("start_theta1_deg", p.start_theta1_deg, Range::closed(-360, 360), "deg", "start S");
  v.number("start_theta2_deg", p.start_theta2_deg, Range::closed(-360, 360), "deg", "start S");
  v.list("targets", p.targets, [&](TargetParams& t) { visit(v, t); });
  v.duration("leg_timeout", p.leg_timeout, {0.0, kMaxTime_s, true, false},
             "give up a leg after this");
  v.duration("abort_at", p.abort_at, Range::closed(0, kMaxTime_s), "host abort time; 0 = never");
  v.boolean("allow_target_in_obstacle", p.allow_target_in_obstacle,
            "a target pose may touch an obstacle (else a scenario error)");
}

// A task of the timing model (SYSTEM.md section 10).
void visit(ParamVisitor& v, TaskParams& p) {
  v.require("name");
  v.text("name", p.name, {}, "task name");
  v.require("resource");
  v.choice("resource", p.resource, kResourceNames, "where it runs");
  v.choice("activation", p.activation, kActivationNames, "how it is activated");
  v.duration("period", p.period, Range::closed(0, kMaxTime_s), "for periodic");
  v.duration("offset", p.offset, Range::closed(0, kMaxTime_s), "for periodic: first activation");
  // The analysis takes an event task as activated by its cause, the monitors by the trace
  // events they know (timing_monitors.h): neither reads the name (docs/verification.md).
  v.documentation_only();
  v.text("trigger", p.trigger, {}, "for event: the event name");
  v.texts("operations", p.operations, {}, "cost-table operations per activation, op*count allowed");
  // The analysis takes each hop from the chain's order and the data age from `writes`;
  // `reads` documents the data flow (docs/verification.md).
  v.documentation_only();
  v.texts("reads", p.reads, {}, "data items read (newest complete value)");
  v.texts("writes", p.writes, {}, "data items written");
  v.texts("latency", p.latency, {}, "read-to-write latency of one item (op expressions)");
  v.texts("read_window", p.read_window, {}, "an input must be present this long before a read");
  v.integer("delay_cycles", p.delay_cycles, Range::closed(0, 1000),
            "activations until an output takes effect");
  v.text("start_event", p.start_event, {}, "trace event of an activation's start; \"\" = name");
  v.text("end_event", p.end_event, {}, "trace event of an activation's end; \"\" = none");
  if (!v.reading()) return;
  if (p.activation == Activation::kPeriodic && p.period < SimTime::us(1))
    v.error("period", "expected a period >= 1 us for a periodic task, got " +
                          std::to_string(p.period.count_ns()) + " ns");
  if (p.activation == Activation::kEvent && p.trigger.empty())
    v.error("trigger", "expected the triggering event's name for an event-activated task");
}

void visit(ParamVisitor& v, ChainParams& p) {
  v.require("name");
  v.text("name", p.name, {}, "chain name");
  v.texts("steps", p.steps, {}, "task or event names, cause to effect");
  if (v.reading() && p.steps.size() < 2)
    v.error("steps",
            "expected at least 2 steps (cause and effect), got " + std::to_string(p.steps.size()));
}

void visit(ParamVisitor& v, ConstraintParams& p) {
  v.require("name");
  v.text("name", p.name, {}, "constraint name");
  v.require("kind");
  v.choice("kind", p.kind, kConstraintKindNames, "what is bounded");
  v.require("target");
  v.text("target", p.target, {}, "task, data item or chain it applies to");
  v.duration("bound", p.bound, Range::closed(0, kMaxTime_s), "upper bound");
  v.number("counts", p.counts, {0.0, 1e7, true, false}, "counts", "for settling: ADC counts");
}

void visit(ParamVisitor& v, TimingModelParams& p) {
  v.list("tasks", p.tasks, [&](TaskParams& t) { visit(v, t); });
  v.list("chains", p.chains, [&](ChainParams& c) { visit(v, c); });
  v.list("constraints", p.constraints, [&](ConstraintParams& c) { visit(v, c); });
  if (!v.reading()) return;
  std::set<std::string> tasks, chains;
  for (std::size_t i = 0; i < p.tasks.size(); ++i)
    if (!tasks.insert(p.tasks[i].name).second)
      v.error("tasks[" + std::to_string(i) + "].name", "duplicate task '" + p.tasks[i].name + "'");
  for (std::size_t i = 0; i < p.chains.size(); ++i)
    if (!chains.insert(p.chains[i].name).second)
      v.error("chains[" + std::to_string(i) + "].name",
              "duplicate chain '" + p.chains[i].name + "'");
  for (std::size_t i = 0; i < p.constraints.size(); ++i) {
    const ConstraintParams& c = p.constraints[i];
    const std::string key = "constraints[" + std::to_string(i) + "].target";
    if ((c.kind == ConstraintKind::kDeadline || c.kind == ConstraintKind::kNoOverrun) &&
        !tasks.count(c.target))
      v.error(key, "expected the name of a task in timing.tasks, got '" + c.target + "'");
    if (c.kind == ConstraintKind::kReaction && !chains.count(c.target))
      v.error(key, "expected the name of a chain in timing.chains, got '" + c.target + "'");
  }
}

void visit(ParamVisitor& v, ExpectParams& p) {
  v.choices("leg_results", p.leg_results, kLegOutcomeNames,
            "expected result per leg; empty = not checked");
  v.number("min_clearance_m", p.min_clearance_m, Range::closed(0, 100), "m",
           "the run must stay strictly above this clearance");
  v.number("min_clearance_fraction", p.min_clearance_fraction, Range::closed(0, 10), "",
           "minimum clearance >= this x the following distance; 0 = not checked");
  // A command cycle's turn is at most 180 deg, so 180 never fails.
  v.number("max_follow_turn_deg_mean", p.max_follow_turn_deg_mean, Range::closed(0, 180), "deg",
           "each leg's mean turn of the commanded direction per cycle while following (legs "
           "of at least 50 cycles of following)");
  v.integer("max_lost_contacts", p.max_lost_contacts, Range::closed(-1, 1e9),
            "losses of contact while following, per leg; -1 = not checked");
  v.number("max_tracking_error", p.max_tracking_error, Range::closed(0, 100), "",
           "the arm's motion against the planner's commands over 10 command cycles, as a "
           "fraction of the commanded path, per leg; 0 = not checked");
  v.boolean("timing_pass", p.timing_pass, "timing verification must pass");
}

void visit(ParamVisitor& v, SimParams& p) {
  v.integer("seed", p.seed, Range::non_negative(), "seed of every random stream");
  v.duration("max_time", p.max_time, {0.0, kMaxTime_s, true, false},
             "stop the run at this simulated time");
  v.choice("fidelity", p.fidelity, hardware_models::kFidelityNames,
           "receiver model fidelity of the run");
  v.duration("trace_signal_period", p.trace_signal_period,
             Range::closed(kMinTracePeriod_s, kMaxTime_s), "sampling period of the signal traces");
  v.choice("cost_mode", p.cost_mode, kCostModeNames,
           "execution time of each 68020 operation: best, worst, midpoint, or uniform random");
  v.duration("watchdog_period", p.watchdog_period, Range::closed(kMinWatchdogPeriod_s, kMaxTime_s),
             "period of the host's true-geometry contact watchdog");
  v.duration("leg_settle", p.leg_settle, Range::closed(0, kMaxTime_s),
             "pause after a leg ends before the next target is sent");
  v.boolean("event_trace", p.event_trace, "write the full event trace");
  // The servo's own bound (PumaServo::with_fixed_step): 1000 steps of 1 us at 1 kHz.
  v.integer("arm_rk4_substeps", p.arm_rk4_substeps, Range::closed(0, 1000),
            "arm integrator: RK4 steps per servo interval; 0 = CVODE Adams (the reference)");
  // Beyond 1 cm a reused coupling is a different pose's (the skin's beams are cm wide).
  v.number("optics_reuse_below_m", p.optics_reuse_below_m, Range::closed(0, 0.01), "m",
           "re-evaluate a module's coupling at a servo tick once its pair moved this far; "
           "0 = at every tick (the reference)");
}

namespace {
// The operation name of "op" or "op*count", or "" when the count is malformed.
std::string operation_name(const std::string& item) {
  const auto star = item.find('*');
  if (star == std::string::npos) return item;
  const std::string count = item.substr(star + 1);
  if (count.empty() || count.size() > 9 ||
      count.find_first_not_of("0123456789") != std::string::npos)
    return "";
  return item.substr(0, star);
}
}  // namespace

void visit(ParamVisitor& v, Scenario& s) {
  v.documentation_only();
  v.text("name", s.name, {}, "scenario name");
  v.documentation_only();
  v.text("description", s.description, {}, "free text");
  v.section("arm", [&] { visit(v, s.arm); });
  v.section("world", [&] { visit(v, s.world); });
  v.section("hardware", [&] { visit(v, s.hardware); });
  v.section("controller", [&] { visit(v, s.controller); });
  v.section("computers", [&] { visit(v, s.computers); });
  v.section("host", [&] { visit(v, s.host); });
  v.section("timing", [&] { visit(v, s.timing); });
  v.section("expect", [&] { visit(v, s.expect); });
  v.section("sim", [&] { visit(v, s.sim); });
  v.section("interference", [&] { visit(v, s.interference); });
  v.list("faults", s.faults, [&](FaultParams& f) { visit(v, f); });
  if (!v.reading()) return;
  check_fault_targets(v, s);
  check_sensor_sites(v, s);
  check_program_costs(v, s);
  std::set<std::string> ops;
  for (const auto& c : s.hardware.costs) ops.insert(c.op);
  ops.insert("dwell");           // controller.senscon.dwell_s (timing model expressions)
  ops.insert("adc_conversion");  // hardware.adc.conversion_s
  for (std::size_t i = 0; i < s.timing.tasks.size(); ++i) {
    for (const std::string& item : s.timing.tasks[i].operations) {
      // Op expressions with +, ( or max are checked by the timing model (scheduler).
      if (item.find_first_of("+(") != std::string::npos) continue;
      const std::string op = operation_name(item);
      if (op.empty() || !ops.count(op)) {
        v.error("timing.tasks[" + std::to_string(i) + "].operations",
                "expected operations of hardware.costs, as 'op' or 'op*count', got '" + item + "'");
        break;
      }
    }
  }
  for (const auto& [key, module] :
       {std::pair{"interference.victim_module", s.interference.victim_module},
        std::pair{"interference.aggressor_module", s.interference.aggressor_module}})
    if (module >= s.hardware.layout.modules)
      v.error(key, "expected a module of hardware.layout (0.." +
                       std::to_string(s.hardware.layout.modules - 1) + "), got " +
                       std::to_string(module));
  // The aggressor's VCO runs at the victim's f0 + df_hz.
  const auto victim = static_cast<std::size_t>(s.interference.victim_module);
  if (victim < s.hardware.modules.size() &&
      !(s.hardware.modules[victim].f0_hz + s.interference.df_hz > 0))
    v.error("interference.df_hz", "expected more than -hardware.modules[" + std::to_string(victim) +
                                      "].f0_hz (-" +
                                      detail::format_number(s.hardware.modules[victim].f0_hz) +
                                      " Hz), got " + detail::format_number(s.interference.df_hz));
  if (!s.expect.leg_results.empty() && s.expect.leg_results.size() != s.host.targets.size())
    v.error("expect.leg_results", "expected one result per host target (" +
                                      std::to_string(s.host.targets.size()) + "), got " +
                                      std::to_string(s.expect.leg_results.size()));
}

}  // namespace skinsim::scenario
