// Run-level parameters: the three computers' clocks, the host's targets, the formal
// timing model (SYSTEM.md section 10), the expected outcome, and simulation settings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skinsim/core/names.h"
#include "skinsim/core/sim_time.h"
#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/scenario/leg_outcome.h"

namespace skinsim::scenario {

// Execution time of each 68020 operation in a run: best, worst, the midpoint, or uniform
// in [best, worst] (one seeded stream per computer).
enum class CostMode { kBest, kWorst, kNominal, kRandom };
inline constexpr NameTable<CostMode, 4> kCostModeNames{{{"best", CostMode::kBest},
                                                        {"worst", CostMode::kWorst},
                                                        {"nominal", CostMode::kNominal},
                                                        {"random", CostMode::kRandom}}};

// One computer's clock: its activation period, its phase against simulated time zero,
// and its drift (parts per million; a positive drift runs the computer's clock fast).
struct ClockParams {
  SimTime period = SimTime::ms(36);
  SimTime phase = SimTime::ns(0);
  double drift_ppm = 0.0;
};

struct ComputersParams {
  ClockParams senscon{SimTime::ms(0), SimTime::ns(0), 0.0};  // free-running poll loop
  ClockParams planner{SimTime::us(1600), SimTime::ns(0), 0.0};
  ClockParams puma{SimTime::ms(36), SimTime::ns(0), 0.0};
};

struct TargetParams {
  double theta1_deg = 0.0, theta2_deg = 0.0;
  double kp_deg_per_v = 0.0;  // 0 = keep the planner's Kp for this leg
};

struct HostParams {
  double start_theta1_deg = 0.0, start_theta2_deg = 0.0;
  std::vector<TargetParams> targets;
  SimTime leg_timeout = SimTime::s(120);
  SimTime abort_at = SimTime::ns(0);  // 0 = never
  // A target pose that touches an obstacle is a scenario error unless this is set (the
  // paper's unreachable experiments put the target inside the C-space obstacle on purpose).
  bool allow_target_in_obstacle = false;
};

// Section 10. A task runs on a resource; it is activated periodically, in a free-running
// loop, or by an event; each activation executes a sequence of cost-table operations.
enum class Resource { kSenscon, kPlanner, kPuma, kAdc, kShm };
inline constexpr NameTable<Resource, 5> kResourceNames{{{"senscon", Resource::kSenscon},
                                                        {"planner", Resource::kPlanner},
                                                        {"puma", Resource::kPuma},
                                                        {"adc", Resource::kAdc},
                                                        {"shm", Resource::kShm}}};
enum class Activation { kPeriodic, kLoop, kEvent };
inline constexpr NameTable<Activation, 3> kActivationNames{{{"periodic", Activation::kPeriodic},
                                                            {"loop", Activation::kLoop},
                                                            {"event", Activation::kEvent}}};

struct TaskParams {
  std::string name;
  Resource resource = Resource::kSenscon;  // required in a file
  Activation activation = Activation::kPeriodic;
  SimTime period = SimTime::ns(0);
  SimTime offset = SimTime::ns(0);
  std::string trigger;                  // for kEvent: the event name
  std::vector<std::string> operations;  // cost-table op names, "op*count" allowed
  std::vector<std::string> reads, writes;
  // Timing analysis details (scheduler/timing_model.h; each item an op expression such as
  // "16*(port_write + max(dwell, 5*tangent))"): the read-to-write latency of one data item
  // (empty = the whole execution), the time an input must be present before a read to be
  // seen (e.g. the receiver's dwell), activations until an output takes effect (PUMA: 1),
  // and the trace events of an activation's start and end ("" = the task name / none).
  std::vector<std::string> latency, read_window;
  int delay_cycles = 0;
  std::string start_event, end_event;
};

struct ChainParams {
  std::string name;
  std::vector<std::string> steps;  // task or event names, cause to effect
};

enum class ConstraintKind { kDeadline, kDataAge, kReaction, kSettling, kNoOverrun, kRipple };
inline constexpr NameTable<ConstraintKind, 6> kConstraintKindNames{
    {{"deadline", ConstraintKind::kDeadline},
     {"data_age", ConstraintKind::kDataAge},
     {"reaction", ConstraintKind::kReaction},
     {"settling", ConstraintKind::kSettling},
     {"no_overrun", ConstraintKind::kNoOverrun},
     {"ripple", ConstraintKind::kRipple}}};

struct ConstraintParams {
  std::string name;
  ConstraintKind kind = ConstraintKind::kDeadline;  // required in a file
  std::string target;                               // task, data item or chain it applies to
  SimTime bound = SimTime::ns(0);
  double counts = 1.0;  // for "settling": ADC counts
};

struct TimingModelParams {
  std::vector<TaskParams> tasks;
  std::vector<ChainParams> chains;
  std::vector<ConstraintParams> constraints;
};

// The run verdict (docs/verification.md, "Run verdict"); the defaults keep every paper
// scenario, scenarios/worlds/*.yaml and the reference passing with margin.
struct ExpectParams {
  std::vector<LegOutcome> leg_results;  // per leg
  double min_clearance_m = 0.0;         // the run must stay strictly above this
  // The minimum clearance must be at least this fraction of the following distance
  // (hardware.optics.nominal_distance_in); 0 = not checked.
  double min_clearance_fraction = 0.25;
  // Each leg's follow_turn_deg_mean (smoothness of contour following) at most this, for a
  // leg that followed at least 50 command cycles (a mean of fewer is one corner's turn).
  double max_follow_turn_deg_mean = 6.0;
  // Losses of contact while following, per leg, at most this; -1 = not checked.
  int max_lost_contacts = 15;
  // Servo tracking, per leg: over 10 consecutive PUMA command cycles, the arm's motion may
  // differ from what the planner's bytes commanded by at most this fraction of the
  // commanded path; 0 = not checked.
  double max_tracking_error = 0.5;
  bool timing_pass = true;
};

struct SimParams {
  std::uint64_t seed = 1;
  SimTime max_time = SimTime::s(600);
  hardware_models::Fidelity fidelity = hardware_models::Fidelity::kEnvelope;
  SimTime trace_signal_period = SimTime::ms(36);
  CostMode cost_mode = CostMode::kRandom;
  SimTime watchdog_period = SimTime::ms(1);  // true-geometry clearance check (host watchdog)
  SimTime leg_settle = SimTime::ms(72);      // pause after a leg ends before the next starts
  bool event_trace = true;                   // write the full event trace (trace.events)
  // Approximations for speed (docs/cosim.md gives each one's measured error). The arm's
  // integrator: fixed-step RK4 with this many steps per servo interval (the torque is
  // constant over it); 0 = CVODE Adams at rel 1e-8 (the reference).
  int arm_rk4_substeps = 2;
  // At a servo tick, a module's coupling is re-evaluated only when its addressed pair has
  // moved at least this far since its last evaluation (LED or detector displacement + 5 in
  // x the LED's turn); 0 = at every tick (the reference). Pair-address changes always
  // re-evaluate.
  double optics_reuse_below_m = 1.5e-4;
};

}  // namespace skinsim::scenario
