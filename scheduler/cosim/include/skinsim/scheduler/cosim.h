// The co-simulation master (SYSTEM.md sections 1, 8, 9, 12): the arm and its PUMA servo,
// the five sensor modules, Senscon, the Planner and the host, wired on one event kernel.
//
// Components and their events (priorities in parentheses; lower runs first at one instant):
//   PUMA controller  command tick every 36 ms on its own clock (10): latch the command
//                    bytes, report the quantised position; inner joint loop at 1 kHz (11).
//   Senscon          a sequential program (10): per pair address, write the select byte,
//                    compute the previous address's tangents and commit them to shared
//                    memory during the dwell, then per module write the start byte (the
//                    ADC samples that module's analog out), wait the conversion, read the
//                    byte, convert it to a distance. Every operation takes its cost-table time.
//   Planner          every 1.6 ms on its own clock (10): read the position register and the
//                    shared memory, run DPP and the step planner, write the command bytes
//                    when its execution time has elapsed. An activation while busy overruns.
//   Host             targets in sequence, leg timeouts, abort, and the contact watchdog on
//                    the true geometry (20).
//   Recorder         signal samples every trace_signal_period (30).
// All actions of the three computers share one priority, so --shuffle permutes exactly the
// simultaneous actions whose order the asynchronous hardware does not fix.
// Continuous models (the arm dynamics, the five receivers) are advanced lazily to the
// kernel's time when read or when their input changes; their inputs (torque, photocurrents)
// change only at events: the optical coupling of each module's addressed pair is
// re-evaluated at every pair-address change and at a 1 kHz joint-loop tick once the pair
// has moved sim.optics_reuse_below_m since its last evaluation (the arm moves at most about
// 0.5 mm in 1 ms). Speed approximations and their measured errors: docs/cosim.md.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/run_status.h"
#include "skinsim/scheduler/trace_tap.h"

namespace skinsim::traces {
class OutputDir;
}

namespace skinsim::scheduler {

struct CompiledModel;
class HardwareCache;

// How a run is permuted, watched and checked: the shuffle seed (summary.json records it),
// progress, check modes, records and guards. Every other choice that changes results is a
// scenario key (sim.*: fidelity, arm_rk4_substeps, optics_reuse_below_m), in scenario_hash.
struct CosimOptions {
  std::optional<std::uint64_t> shuffle_seed;  // --shuffle SEED
  // Called now and then with (simulated time, planned maximum), for progress on stderr.
  std::function<void(SimTime, SimTime)> progress;
  // Check mode: at every ADC sample, also evaluate the exact coupling of the sampled pair at
  // the true pose and record how far (ADC counts) the settled value of the receiver's input
  // is from the settled value of the exact input (SampleStats::optics_*). Slow.
  bool optics_check = false;
  // Held-input reference (docs/timing.md): at every address latch each receiver is copied
  // and the copy keeps the input it had at the latch, so each ADC sample also records how
  // far the receiver is from settling after the address step alone, apart from the
  // optics' change during the dwell (adc_samples.csv: held_V, held_error_count,
  // input_changed). An envelope copy continues bit for bit; a circuit copy restarts its
  // integrator (within its tolerance). Off by default; `skinsim timing` turns it on.
  bool held_reference = false;
  // The full traces (docs/traces.md): trace.events, adc_samples.csv and digital.vcd plain,
  // the event trace in its v1 lines, and digital.fst beside the VCD. Off: the compact
  // outputs, trace.events.gz (v2 lines), adc_samples.csv.gz and digital.vcd.gz, written
  // on a writer thread, no FST. signals.csv and planner.csv are the same either way.
  bool full_traces = false;
  // Path record (studies of generated worlds, docs/studies.md): CosimResult::path gets the
  // true joint angles at every PUMA command tick of a leg and at each leg's end, and
  // CosimResult::path_events the planner's hit and leave points. Adds no event and changes
  // no trace; off by default.
  bool record_path = false;
  // --- Guards (docs/cli.md) ---
  // Refuse to start (InputError) when estimate_run() exceeds these; 0 = no limit.
  double max_output_bytes = 0;  // with an output folder
  double max_events = 0;
  // With stall_timeout_s > 0: when the simulated time has not moved for that many seconds
  // of wall time, on_stall is called once, from a watch thread, with a message naming the
  // time and the event or model (StallWatch). With on_stall_stuck as well, the watch then
  // stops the run as a signal would (Interrupted(kStallStop) from the kernel's poll point,
  // exit 3) and calls on_stall_stuck if the run has not ended stall_grace_s later.
  double stall_timeout_s = 0;
  std::function<void(const std::string&)> on_stall;
  std::function<void()> on_stall_stuck;
  double stall_grace_s = 10;
  // Compiled hardware shared by runs (a study's cases; compiled_model.h), used when no
  // model is given: the run compiles inside its own stall watch. Changes no result.
  HardwareCache* hardware = nullptr;
  // Told every ADC sample and VCD value as the traces are written (with an output folder;
  // trace_tap.h); not owned, outlives the run. Changes no result and no file.
  TraceTap* trace_tap = nullptr;
};

// What a run will cost at most, from its scenario alone: simulated seconds (sim.max_time,
// or less when the host's legs, timeouts and settles end it sooner), kernel events, and
// bytes of traces. An upper estimate from the periods (each periodic event, each pair
// address's samples, every planner step a row); `detail` says how it was reached.
struct RunEstimate {
  double sim_seconds = 0, events = 0, output_bytes = 0;
  std::string detail;
};
RunEstimate estimate_run(const scenario::Scenario& scenario, const CosimOptions& options,
                         bool with_output);
// Throws InputError (what to change) when estimate_run() exceeds options.max_output_bytes
// (with an output folder) or options.max_events; run_cosimulation checks it first.
void refuse_beyond_limits(const scenario::Scenario& scenario, const CosimOptions& options,
                          bool with_output);

struct LegResult {
  scenario::LegOutcome result = scenario::LegOutcome::kNone;  // kNone while it runs
  double target_theta1_deg = 0, target_theta2_deg = 0;
  double kp_deg_per_v = 0;
  SimTime start, end;
  double path_length_rad = 0;  // C-space path of the true joint angles during the leg
  // The same path up to the first watchdog check with the true angles within the planner's
  // target tolerance of the target (the planner's path; what follows is the arm stopping
  // after the planner has seen T). The whole leg's path when T was never entered.
  double path_to_target_rad = 0;
  bool target_entered = false;
  int hits = 0, leaves = 0;
  std::string reason;  // the planner's reason (reached / unreachable)
  // Smoothness of contour following: over consecutive PUMA command cycles spent following,
  // the mean absolute turn (deg) of the commanded C-space velocity direction per cycle.
  int follow_cycles = 0;
  double follow_turn_deg_mean = 0;
  double follow_turn_deg_max = 0;  // the largest turn of one cycle, and when it was made
  SimTime follow_turn_max_at;
  // Losses of contact while following (controller::DppState::contact_losses: a step that
  // followed no contact right after one that did), and the Planner's times of the first
  // kLostContactTimesKept of them.
  int lost_contacts = 0;
  std::vector<SimTime> lost_contact_at;
  // Servo tracking: over kTrackingCycles consecutive PUMA command cycles, the sum of
  // |moved - commanded| (the reported positions' change against the planner's bytes at its
  // velocity scale) over the commanded path; the largest over the leg, the first cycle's
  // start, and that window's commanded and moved path (deg).
  double tracking_error = 0;
  SimTime tracking_from;
  double tracking_commanded_deg = 0, tracking_moved_deg = 0;
};
inline constexpr std::size_t kLostContactTimesKept = 32;
inline constexpr std::size_t kTrackingCycles = 10;  // 0.36 s at the reference's 36 ms
inline constexpr double kTrackingMinDeg = 1.0;      // windows commanding less are not judged

// The run's smallest true clearance (the watchdog's minimum, or its contact) and what the
// skin and the Planner had at that instant, for the run verdict's cause (verdict.h).
struct ClosestApproach {
  SimTime at;
  double clearance_m = 0;                 // +infinity without obstacles
  std::string obstacle;                   // its name ("" when none)
  std::string link;                       // "upper arm" | "forearm"
  double theta1_rad = 0, theta2_rad = 0;  // the true pose
  // The pair whose beam held the obstacle's point nearest the link (the nearest such pair),
  // or, when none did, the pair whose site was nearest it (in_beam false); -1 without one.
  int pair = -1, pair_module = -1, pair_in_module = -1;
  bool in_beam = false;
  double pair_true_distance_m = 0;  // from that pair's site to the point
  // The pair's newest record in shared memory (none yet: pair_reported false).
  bool pair_reported = false, pair_sensing = false;
  double pair_distance_m = 0;  // its range conversion, when sensing
  double pair_record_age_s = 0;
  // The command bytes in force, as joint speed (deg/s, Euclidean) at the servo's velocity
  // scale and at the one the planner assumes, and the DPP mode.
  double command_deg_s = 0, command_planner_deg_s = 0;
  std::string planner_mode;
};

// The ADC sample statistics of a run (how far samples were from their settled values).
struct SampleStats {
  std::int64_t samples = 0;
  double max_error_counts = 0;  // |sampled - settled| in ADC counts, worst
  double mean_error_counts = 0;
  std::int64_t sensing_samples = 0;  // samples at or below the detection threshold
  // Optics work: couplings evaluated, and reused at servo ticks (sim.optics_reuse_below_m).
  std::int64_t optics_evaluations = 0, optics_reuses = 0;
  // With CosimOptions::optics_check: |settled(input) - settled(exact input)|, ADC counts.
  double optics_max_error_counts = 0, optics_mean_error_counts = 0;
  std::int64_t optics_samples_over_2_counts = 0;  // samples with that error > 2 counts
  // With CosimOptions::held_reference: |held - settled(held input)| in ADC counts, worst,
  // and the samples whose input changed during their dwell (after the address latch).
  bool held_reference = false;  // whether the run kept held-input references
  double held_max_error_counts = 0;
  std::int64_t input_changed_samples = 0;
};

// One point of the path record (CosimOptions::record_path).
struct PathPoint {
  SimTime t;
  double theta1_rad = 0, theta2_rad = 0;  // the true joint angles
  std::string mode;                       // controller::dpp_mode_name of the DPP mode
};

// A hit or leave point of the planner, at its reported position (CosimOptions::record_path).
struct PathEvent {
  SimTime t;
  double theta1_rad = 0, theta2_rad = 0;
  bool hit = true;  // false: a leave point
};

// An injected fault of the run (scenario.faults, docs/faults.md) and how often it acted: the
// samples of its pair in its window (pair kinds), the ADC bytes it changed, the Planner steps
// it skipped or delayed, the PUMA commands it dropped or duplicated.
struct FaultRecord {
  std::string kind, target;  // "dead_led", "module 2 pair 5"
  SimTime from, until;       // until 0 = to the end of the run
  std::int64_t acted = 0;
  bool opened = false, closed = false;  // whether the run reached its window's ends
};

// A computer's clock as the bus shows it: each interval between consecutive activations
// against its nominal period at the scenario's drift (the nearest whole number of periods).
struct ClockWatch {
  double max_deviation_ppm = 0;  // largest |interval / nominal - 1| x 1e6
  SimTime worst_at;              // the activation ending that interval
  double worst_interval_s = 0, nominal_s = 0;
  std::int64_t intervals = 0;
  SimTime last = SimTime::ns(-1);  // the last activation (internal)
  // Notes an activation at t of a clock whose nominal period is `nominal_s`.
  void note(SimTime t, double nominal_s);
};

struct CosimResult {
  // Overall: the run-ending outcome (collision, timeout, aborted) if any, else unreachable
  // if a leg was, else reached.
  scenario::LegOutcome result = scenario::LegOutcome::kNone;
  std::vector<LegResult> legs;
  double min_clearance_m = 0;  // over the whole run, from the true geometry
  int contact_count = 0;       // watchdog checks that found the arm touching an obstacle
  double path_length_rad = 0;
  SimTime sim_time;
  RunStatus status;
  SampleStats samples;
  std::int64_t planner_steps = 0, planner_overruns = 0, polls = 0;
  // Reads of the ADC byte with no conversion finished since the start byte (a start bit
  // that never rose): Senscon got the last conversion's byte again.
  std::int64_t stale_adc_reads = 0;
  SimTime first_stale_adc_read;
  ClockWatch planner_clock, puma_clock;  // the Planner's activations, the PUMA's command ticks
  // Bus checks a logic analyser makes (the run verdict's): an ADC byte more than 1 code from
  // the conversion of the voltage it sampled; a sample whose latched (module, pair) is not
  // the poll table's entry; a PUMA command tick that latched two commands, or another command
  // than the register's.
  struct BusCheck {
    std::int64_t count = 0;
    SimTime first;
    std::string what;  // the first one in words
    void note(SimTime t, const std::string& text) {
      if (count++ == 0) first = t, what = text;
    }
  };
  BusCheck adc_mismatch, select_mismatch, double_latch, command_mismatch;
  SimTime max_poll_time;  // longest full poll observed
  std::string fidelity;
  std::vector<PathPoint> path;         // with CosimOptions::record_path
  std::vector<PathEvent> path_events;  // with CosimOptions::record_path
  std::vector<FaultRecord> faults;     // one per scenario.faults entry, in its order
  ClosestApproach closest;             // where min_clearance_m was found
};

// Runs the scenario. With `out`, the traces go into it (signals.csv, adc_samples.csv,
// planner.csv, trace.events, digital.vcd); the caller writes the summary and commits.
// `model` is the scenario's compiled model (compile(), compiled_model.h) at the run's
// fidelity, shared read-only; without it the run compiles its own. A model compiled from
// other inputs is a std::logic_error.
// Bad scenario values throw skinsim::InputError before the run starts; a failure during the
// run ends it with status.reason == kError and result LegOutcome::kAborted.
CosimResult run_cosimulation(const scenario::Scenario& scenario, const CosimOptions& options,
                             traces::OutputDir* out,
                             std::shared_ptr<const CompiledModel> model = nullptr);

}  // namespace skinsim::scheduler
