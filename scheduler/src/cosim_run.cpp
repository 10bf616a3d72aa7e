// Wiring of one co-simulation run and its main loop.
#include "cosim_run.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/scheduler/periodic_clock.h"
#include "skinsim/scheduler/stall_watch.h"

namespace skinsim::scheduler::cosim {

namespace hw = hardware_models;

namespace {
Kernel::Options kernel_options(const CosimOptions& o) {
  Kernel::Options k;
  k.shuffle_seed = o.shuffle_seed;
  return k;
}
}  // namespace

Run::Run(const scenario::Scenario& sc, const CosimOptions& options, traces::OutputDir* out)
    : sc_(sc),
      options_(options),
      fidelity_(options.fidelity ? hw::parse_fidelity(*options.fidelity) : sc.sim.fidelity),
      kernel_(kernel_options(options)),
      cost_model_(sc.hardware.costs),
      interface_(sc.hardware.adc, sc.hardware.layout.modules, sc.hardware.layout.pairs_per_module) {
  if (sc.hardware.modules.size() != static_cast<std::size_t>(sc.hardware.layout.modules))
    throw InputError("hardware.modules: expected one entry per module (" +
                     std::to_string(sc.hardware.layout.modules) + ")");
  puma_owner_ = kernel_.register_owner("puma");
  const OwnerId servo_owner = kernel_.register_owner("servo");
  senscon_owner_ = kernel_.register_owner("senscon");
  planner_owner_ = kernel_.register_owner("planner");
  host_owner_ = kernel_.register_owner("host");
  recorder_owner_ = kernel_.register_owner("recorder");

  const std::uint64_t seed = sc.sim.seed;
  calibration_ = hw::calibrate_optics(sc.hardware, 0, fidelity_, seed);
  const models::JointAngles q0 =
      models::from_degrees(sc.host.start_theta1_deg, sc.host.start_theta2_deg);
  plant_ = std::make_unique<ArmPlant>(sc.arm, q0, options.arm_rk4_substeps);
  skin_ = std::make_unique<SkinModel>(calibration_.receiver, sc.hardware.modules, fidelity_,
                                      sc.hardware.optics);
  held_reference_ = options.held_reference;
  result_.samples.held_reference = held_reference_;
  optics_ = std::make_unique<SkinOptics>(sc, calibration_.responsivity_a, seed);
  truth_ = std::make_unique<models::World>(sc.world, sc.arm.geometry);
  {  // the link boxes: upper arm [0, l1] x +-w1/2, forearm [-tail, l2] x +-w2/2
    const auto& g = sc.arm.geometry;
    upper_reach_m_ = g.l1_m + 0.5 * g.upper_width_m;
    fore_reach_m_ = std::max(g.l2_m, g.elbow_tail_m) + 0.5 * g.fore_width_m;
    elbow_radius_m_ = g.l1_m;
  }
  senscon_cost_ =
      std::make_unique<CostSampler>(cost_model_, sc.sim.cost_mode, Rng(seed, "senscon-costs"));
  planner_cost_ =
      std::make_unique<CostSampler>(cost_model_, sc.sim.cost_mode, Rng(seed, "planner-costs"));
  senscon_ = std::make_unique<controller::Senscon>(
      sc.controller.senscon, sc.controller.planner, sensor_map_from_layout(optics_->layout()),
      range_calibration_from(calibration_, sc.controller.senscon,
                             units::in_to_m(sc.hardware.optics.detection_distance_in)));
  poll_ = controller::make_poll_schedule(sc.controller.senscon);
  if (poll_.empty()) throw InputError("controller.senscon: the poll schedule is empty");

  const auto& c = sc.computers;
  const SimTime inner_period = SimTime::from_seconds(1.0 / sc.arm.servo.inner_rate_hz);
  puma_task_ = std::make_unique<PeriodicTask>(
      PeriodicClock::from_drift_ppm(c.puma.phase, c.puma.period, c.puma.drift_ppm), kPrioComputers,
      puma_owner_, "puma.command_tick", [this](Kernel&, std::int64_t) { puma_command_tick(); });
  servo_task_ = std::make_unique<PeriodicTask>(
      PeriodicClock::from_drift_ppm(c.puma.phase, inner_period, c.puma.drift_ppm), kPrioServoInner,
      servo_owner, "servo.inner_tick", [this](Kernel&, std::int64_t) { servo_inner_tick(); });
  planner_task_ = std::make_unique<PeriodicTask>(
      PeriodicClock::from_drift_ppm(c.planner.phase, c.planner.period, c.planner.drift_ppm),
      kPrioComputers, planner_owner_, "planner.step",
      [this](Kernel&, std::int64_t k) { planner_activation(k); });
  watchdog_task_ = std::make_unique<PeriodicTask>(
      PeriodicClock(SimTime::ns(0), sc.sim.watchdog_period), kPrioHost, host_owner_,
      "host.watchdog", [this](Kernel&, std::int64_t) { host_watchdog(); });
  recorder_task_ = std::make_unique<PeriodicTask>(
      PeriodicClock(SimTime::ns(0), sc.sim.trace_signal_period), kPrioRecorder, recorder_owner_,
      "recorder.sample", [this](Kernel&, std::int64_t) { record_signals(); });
  if (out) open_recorders(*out);
}

CosimResult Run::execute() {
  const models::PumaServo& servo = plant_->servo();
  const models::JointAngles r0 = servo.reported_position(plant_->state());
  reported_ = {r0.theta1_rad, r0.theta2_rad};
  position_register_ = reported_;
  last_q_ = true_angles();
  result_.min_clearance_m = truth_->clearance_m(last_q_);
  result_.fidelity = hw::fidelity_name(fidelity_);

  kernel_.add_model(*plant_);
  kernel_.add_model(*skin_);
  servo_task_->start(kernel_);
  puma_task_->start(kernel_);
  planner_task_->start(kernel_);
  watchdog_task_->start(kernel_);
  recorder_task_->start(kernel_);
  kernel_.schedule(sc_.computers.senscon.phase, kPrioComputers, senscon_owner_,
                   "senscon.poll_start", [this] { senscon_begin_entry(kernel_.now()); });
  if (sc_.host.targets.empty()) {
    kernel_.schedule(SimTime::ns(0), kPrioHost, host_owner_, "host.done",
                     [this] { host_finish("", "no targets"); });
  } else {
    kernel_.schedule(SimTime::ns(0), kPrioHost, host_owner_, "host.start",
                     [this] { host_start_leg(0); });
  }
  if (sc_.host.abort_at > SimTime::ns(0)) {
    kernel_.schedule(sc_.host.abort_at, kPrioHost, host_owner_, "host.abort", [this] {
      if (leg_active_)
        host_end_leg("aborted", "aborted by the host");
      else
        host_finish("aborted", "aborted by the host");
    });
  }

  const SimTime max_time = sc_.sim.max_time;
  const SimTime chunk = SimTime::s(1);
  RunStatus status;
  for (SimTime until = std::min(chunk, max_time);; until = std::min(until + chunk, max_time)) {
    status = kernel_.run(until);
    if (options_.progress) options_.progress(kernel_.now(), max_time);
    if (status.reason != RunStatus::kStopTime || until >= max_time) break;
  }
  result_.status = status;
  if (status.reason == RunStatus::kError) {
    result_.result = "aborted";
    if (!result_.legs.empty() && result_.legs.back().result.empty()) {
      result_.legs.back().result = "aborted";
      result_.legs.back().reason = status.component + ": " + status.message;
      result_.legs.back().end = kernel_.now();
    }
  } else if (!finished_) {  // max_time reached with a leg still running
    if (leg_active_)
      host_end_leg("timeout", "sim.max_time reached");
    else
      host_finish("timeout", "sim.max_time reached");
  }
  result_.sim_time = kernel_.now();
  if (result_.samples.samples > 0) {
    const double n = static_cast<double>(result_.samples.samples);
    result_.samples.mean_error_counts = sample_error_sum_ / n;
    result_.samples.optics_mean_error_counts /= n;
  }
  result_.samples.optics_evaluations = optics_->evaluations();
  result_.samples.optics_reuses = optics_->reuses();
  close_recorders(kernel_.now());
  return result_;
}

}  // namespace skinsim::scheduler::cosim

namespace skinsim::scheduler {

CosimResult run_cosimulation(const scenario::Scenario& scenario, const CosimOptions& options,
                             traces::OutputDir* out) {
  if (options.max_output_bytes > 0 || options.max_events > 0) {
    const RunEstimate e = estimate_run(scenario, options, out != nullptr);
    auto text = [](double x) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", x);
      return std::string(buf);
    };
    if (options.max_output_bytes > 0 && e.output_bytes > options.max_output_bytes)
      throw InputError("the run would write about " + text(e.output_bytes / 1e9) +
                       " GB of traces (" + e.detail + "), more than the limit of " +
                       text(options.max_output_bytes / 1e9) +
                       " GB: shorten sim.max_time or host.leg_timeout, lengthen "
                       "sim.trace_signal_period, set sim.event_trace: false, or raise "
                       "--max-output-gb");
    if (options.max_events > 0 && e.events > options.max_events)
      throw InputError("the run would dispatch about " + text(e.events) + " events (" + e.detail +
                       "), more than the limit of " + text(options.max_events) +
                       ": shorten sim.max_time or host.leg_timeout, lengthen the periods, or "
                       "raise --max-events");
  }
  std::optional<StallWatch> watch;
  if (options.stall_timeout_s > 0 && options.on_stall)
    watch.emplace(options.stall_timeout_s, options.on_stall);
  cosim::Run run(scenario, options, out);
  // Detaches before `run` (and its kernel) goes, also when execute() throws.
  struct Detach {
    std::optional<StallWatch>& w;
    ~Detach() {
      if (w) w->detach();
    }
  } detach{watch};
  if (watch) watch->attach(run.kernel());
  return run.execute();
}

}  // namespace skinsim::scheduler
