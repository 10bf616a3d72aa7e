// A co-simulation run taken a step at a time (the engine of skinsim::Simulation): the same
// run as run_cosimulation, whose loop runs the kernel to sim.max_time in 1 s chunks, here
// run to any time or to the next event of a kind, looked at between steps and changed.
//
// Stepping does not change the run: the kernel's run boundaries only note the time in the
// continuous models (they integrate when read), so advance_to() in any steps and step()
// give the events, traces and report of one batch run (tests/scheduler/cosim/
// cosim_session_test.cpp). A probe reads copies (a receiver cloned and advanced to now,
// the clearance in a world of its own), so looking never changes the run either; the one
// exception is the arm with the CVODE integrator (sim.arm_rk4_substeps 0), whose probe
// gives the state the run last integrated to (CosimProbe::arm_time), not one at now.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/run_status.h"

namespace skinsim::traces {
class OutputDir;
}

namespace skinsim::scheduler {

class Kernel;
namespace cosim {
class Run;
}

// One module's receiver now (a copy advanced to the probe's time).
struct ModuleProbe {
  double analog_out_v = 0, settled_analog_out_v = 0;
  bool digital_out = false;
};

// One pair's last ADC sample (none yet: samples == 0, code -1).
struct PairProbe {
  std::int64_t samples = 0;
  SimTime time;  // of the last sample
  int code = -1, settled_code = -1;
  double sampled_v = 0;
  bool sensing = false;
};

// What a probe on the bench sees at one instant (the columns of signals.csv and more).
struct CosimProbe {
  SimTime time;
  int leg = -1;  // the host's active leg, -1 between legs
  // The true arm (at arm_time: = time except with CVODE, see above).
  SimTime arm_time;
  double theta1_rad = 0, theta2_rad = 0, omega1_rad_s = 0, omega2_rad_s = 0;
  double torque1_nm = 0, torque2_nm = 0;
  double reported1_rad = 0, reported2_rad = 0;  // the PUMA's last report
  int cmd1_count = 0, cmd2_count = 0;           // the command register
  std::string mode;                             // the planner's mode ("idle" outside a leg)
  double clearance_m = 0;                       // true clearance now (infinite: no obstacle)
  int select_byte = 0;                          // last byte written to the select port
  int mux_address = -1;                         // pair address on the mux lines
  std::vector<ModuleProbe> modules;
  std::vector<PairProbe> pairs;  // index module * pairs_per_module + pair
  // Timing, live (the monitors of docs/timing.md measure these on the finished traces).
  std::int64_t planner_steps = 0, planner_overruns = 0, polls = 0, samples = 0;
  bool planner_busy = false;
  SimTime last_poll_time, max_poll_time;                // durations of full polls
  SimTime last_planner_response, max_planner_response;  // planner.step -> write_bytes
  double max_error_counts = 0;                          // |sampled - settled|, worst so far
};

// The event step() ran (found false: the run ended or reached its limit first).
struct StepResult {
  bool found = false;
  SimTime time;
  std::string owner, event;
};

// The co-simulation's event owners and names, for step(kind) (an owner or an event name).
const std::vector<std::string>& cosim_event_kinds();

class CosimSession {
 public:
  // As run_cosimulation: InputError for bad values or a run beyond the guards; nothing runs
  // yet (time 0, the processes' first events scheduled).
  CosimSession(scenario::Scenario scenario, const CosimOptions& options, traces::OutputDir* out,
               std::shared_ptr<const CompiledModel> model = nullptr);
  ~CosimSession();
  CosimSession(const CosimSession&) = delete;
  CosimSession& operator=(const CosimSession&) = delete;

  const scenario::Scenario& scenario() const { return scenario_; }
  const Kernel& kernel() const;
  SimTime now() const;
  // The run is over: the host ended it, it reached sim.max_time, or it failed.
  bool over() const;
  bool finished() const { return finished_; }
  const RunStatus& status() const;
  // How many of the host's legs are over (started and not active).
  std::size_t legs_over() const;

  // Runs every event due at or before min(t, sim.max_time). InputError after finish().
  RunStatus advance_to(SimTime t);
  // Runs events until one of `kind` (cosim_event_kinds(): an owner or an event name; empty:
  // any) has run, none later than `limit` (clamped to sim.max_time).
  StepResult step(std::string_view kind, SimTime limit = SimTime::max());
  CosimProbe probe() const;

  // Changes between steps (checked here against the run's state; the values themselves are
  // the scenario checker's job, skinsim::Simulation::set). InputError when refused.
  // The world from now on: the true geometry, the optics, the watchdog; the addressed
  // pairs relit at once.
  void set_world(const models::WorldParams& world);
  // The host's targets: a leg not started yet takes its new target when it starts; the
  // active leg's planner restarts from the reported position toward its new target (its
  // hits and leaves are counted anew). Legs that are over, and the number of legs once the
  // last one has ended, cannot change.
  void set_targets(const std::vector<scenario::TargetParams>& targets);
  // Adds a fault whose window opens at or after now.
  void add_fault(const scenario::FaultParams& fault);
  // Changes what the summary expects.
  void set_expect(const scenario::ExpectParams& expect);

  // Ends the run: run_to_end runs it to its end first (the batch's ending); otherwise it
  // stops now, the active leg "aborted" (reason "stopped by the caller"). The traces are
  // closed. Once only (InputError after).
  CosimResult finish(bool run_to_end = true);

 private:
  scenario::Scenario scenario_;  // the run's, edited by the set_* calls
  std::unique_ptr<cosim::Run> run_;
  bool finished_ = false;
  void check_open(const char* what) const;
};

}  // namespace skinsim::scheduler
