// Wiring of one co-simulation run and its main loop.
#include "run.h"

#include "skinsim/core/error.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "skinsim/scheduler/compiled_model.h"
#include "skinsim/scheduler/stall_watch.h"

namespace skinsim::scheduler::cosim {

namespace hw = hardware_models;

namespace {
Kernel::Options kernel_options(const CosimOptions& o) {
  Kernel::Options k;
  k.shuffle_seed = o.shuffle_seed;
  return k;
}

// The scenario's model at `fidelity`: the given one, refused when compiled from other
// inputs, or compiled now (its hardware from `hardware` when given) (which throws InputError for
// bad parameters).
std::shared_ptr<const CompiledModel> model_for(const scenario::Scenario& sc, hw::Fidelity fidelity,
                                               std::shared_ptr<const CompiledModel> model,
                                               HardwareCache* hardware) {
  if (!model) return compile(sc, fidelity, hardware);
  if (model->key != compile_key(sc, fidelity))
    throw std::logic_error("co-simulation: the compiled model is of other parameters");
  return model;
}
}  // namespace

Run::Run(const scenario::Scenario& sc, const CosimOptions& options, traces::OutputDir* out,
         std::shared_ptr<const CompiledModel> model)
    : sc_(sc),
      options_(options),
      kernel_(kernel_options(options)),
      cost_model_(sc.hardware.costs),
      owners_(kernel_),
      plant_(sc, model_for(sc, sc.sim.fidelity, std::move(model), options.hardware)),
      senscon_(kernel_, owners_.senscon, sc, options_, cost_model_, plant_, buses_, report_),
      planner_(kernel_, owners_.planner, sc, options_, cost_model_, buses_, report_),
      puma_(kernel_, owners_.puma, owners_.servo, sc, options_, plant_, buses_, planner_, report_),
      host_(kernel_, owners_.host, sc, buses_, planner_, puma_, report_),
      watchdog_(kernel_, owners_.host, sc, plant_, buses_, host_, planner_, report_),
      recorder_(kernel_, owners_.recorder, sc, plant_, buses_, planner_, watchdog_) {
  planner_.on_leg_over = [this](scenario::LegOutcome result, const std::string& reason) {
    host_.end_leg(result, reason);
  };
  if (out)
    traces_ =
        std::make_unique<RunTraces>(*out, sc, plant_.skin, options_.held_reference,
                                    options_.full_traces, kernel_, nullptr, options_.trace_tap);
  if (!sc.faults.empty()) make_fault_injector();
  if (traces_) {
    senscon_.trace_to(traces_.get());
    planner_.trace_to(traces_.get());
    recorder_.trace_to(traces_.get());
    host_.trace_to(traces_.get());
  }
}

void Run::make_fault_injector() {
  // Its own owner, registered last: the others' order is kept.
  faults_ = std::make_unique<FaultInjector>(kernel_, kernel_.register_owner("faults"), sc_.faults,
                                            sc_.hardware.adc.bits);
  // A window's edge relights the pair's module when that pair is addressed (the light
  // itself is the last evaluation's: nothing has moved at this instant).
  faults_->relight = [this](int module) {
    if (module < 0 || buses_.mux_address < 0) return;
    // With foreign light an LED fault also changes what the other modules receive.
    for (int m = 0; m < plant_.skin.modules(); ++m)
      if (m == module || plant_.foreign_light)
        plant_.light(m, buses_.mux_address, plant_.true_angles(),
                     std::numeric_limits<double>::infinity(), kernel_.now());
  };
  faults_->reset = [this](int module) { plant_.skin.restart(module); };
  faults_->retune = [this](int module) {
    plant_.skin.set_vco_offset(module, faults_->vco_offset_hz(module, kernel_.now()));
  };
  faults_->retime = [this](scenario::FaultComputer c) {
    const double ppm = faults_->clock_drift_ppm(c, kernel_.now());
    if (c == scenario::FaultComputer::kPlanner)
      planner_.retime(ppm);
    else
      puma_.retime(ppm);
  };
  for (std::size_t i = 0; i < sc_.faults.size(); ++i)
    if (sc_.faults[i].kind == scenario::FaultKind::kModuleReset &&
        sc_.sim.fidelity != hw::Fidelity::kEnvelope)
      throw InputError("faults[" + std::to_string(i) +
                       "].kind: module_reset needs sim.fidelity envelope (the circuit receiver "
                       "cannot restart at a time other than zero)");
  plant_.faults = faults_.get();
  senscon_.inject(faults_.get());
  planner_.inject(faults_.get());
  puma_.inject(faults_.get());
  if (traces_) traces_->describe_faults(faults_.get());
}

void Run::start() {
  started_ = true;
  buses_.reported = plant_.reported();
  buses_.position_register = buses_.reported;
  report_.fidelity = hw::fidelity_name(sc_.sim.fidelity);

  kernel_.add_model(plant_.arm);
  kernel_.add_model(plant_.skin);
  puma_.start();
  planner_.start();
  watchdog_.start();
  recorder_.start();
  senscon_.start();
  host_.start();
  if (faults_) faults_->start();  // last: the other events keep their sequence numbers
}

RunStatus Run::advance(SimTime until, const Kernel::EventFilter* after) {
  const SimTime max_time = sc_.sim.max_time;
  const SimTime to = std::min(until, max_time);
  status_ = after ? kernel_.run_until_event(to, *after) : kernel_.run(to);
  // At sim.max_time the batch ends too, unless events of that instant are still due.
  const bool mid_instant = after && kernel_.stopped_after_event();
  over_ = status_.reason != RunStatus::kStopTime || (kernel_.now() >= max_time && !mid_instant);
  return status_;
}

CosimResult Run::execute() {
  start();
  const SimTime max_time = sc_.sim.max_time;
  const SimTime chunk = SimTime::s(1);
  for (SimTime until = std::min(chunk, max_time);; until = std::min(until + chunk, max_time)) {
    advance(until);
    if (options_.progress) options_.progress(kernel_.now(), max_time);
    if (over_) break;
  }
  return finish();
}

CosimResult Run::finish() {
  if (!over_) {  // stopped by the caller between steps
    status_ = RunStatus{RunStatus::kStopped, kernel_.now(), "caller", "stopped by the caller"};
    host_.stop(scenario::LegOutcome::kAborted, "stopped by the caller");
    over_ = true;
  }
  report_.status = status_;
  host_.run_ended(status_);
  report_.sim_time = kernel_.now();
  senscon_.finish();
  if (faults_) report_.faults = faults_->records();
  if (traces_) traces_->close(kernel_.now());
  return report_;
}

void Run::world_changed() {
  plant_.set_world(sc_.world);
  watchdog_.world_changed(sc_.world);
  if (probe_world_) probe_world_ = std::make_unique<models::World>(sc_.world, sc_.arm.geometry);
  if (buses_.mux_address < 0) return;
  // The addressed pair of every module sees the new world from now on (evaluated anew).
  const models::JointAngles q = plant_.true_angles();
  for (int m = 0; m < plant_.skin.modules(); ++m)
    plant_.light(m, buses_.mux_address, q, 0.0, kernel_.now());
}

void Run::fault_added(std::size_t index) {
  if (!faults_) {
    make_fault_injector();  // from the scenario's faults: the one just added
    faults_->start();
    return;
  }
  faults_->add(sc_.faults.at(index));
}

}  // namespace skinsim::scheduler::cosim

namespace skinsim::scheduler {

CosimResult run_cosimulation(const scenario::Scenario& scenario, const CosimOptions& options,
                             traces::OutputDir* out, std::shared_ptr<const CompiledModel> model) {
  cosim::refuse_beyond_limits(scenario, options, out != nullptr);
  std::optional<StallWatch> watch;
  if (options.stall_timeout_s > 0 && options.on_stall)
    watch.emplace(options.stall_timeout_s, options.on_stall, options.stall_grace_s,
                  options.on_stall_stuck);
  cosim::Run run(scenario, options, out, std::move(model));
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
