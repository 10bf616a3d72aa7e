// Private parts of the co-simulation master (see cosim.h for the event structure).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/controller/controller_params.h"
#include "skinsim/controller/poll_schedule.h"
#include "skinsim/controller/range_conversion.h"
#include "skinsim/controller/senscon.h"
#include "skinsim/controller/sensor_site.h"
#include "skinsim/controller/shared_memory.h"
#include "skinsim/core/rng.h"
#include "skinsim/core/sim_time.h"
#include "skinsim/hardware_models/cpu_cost.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/receiver_lockstep.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/hardware_models/sensor_interface.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/puma_servo.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/continuous_model.h"
#include "skinsim/scheduler/range_calibration.h"

namespace skinsim::scheduler {
struct CompiledModel;
}

namespace skinsim::scheduler::cosim {

// Priorities at one instant. The three computers share one level on purpose: their
// relative order at a coincidence is not fixed by the hardware (--shuffle permutes it).
enum Priority : int {
  kPrioComputers = 10,
  kPrioServoInner = 11,  // after a PUMA command tick at the same instant (one processor)
  kPrioHost = 20,
  kPrioRecorder = 30,
};

// Execution times of 68020 operations as drawn in a run (cost_mode of SimParams).
class CostSampler {
 public:
  CostSampler(const hardware_models::CostModel& model, scenario::CostMode mode, Rng rng);
  // The time the next execution of `op` takes.
  SimTime operator()(std::string_view op);

 private:
  // The cost of `op` from the (immutable) model, remembered by the address of the op's
  // characters (callers pass literals) and confirmed by comparing them; two ops whose
  // addresses share a slot are both kept (linear probing), so that the hits do not depend
  // on where the linker put the literals.
  const hardware_models::OpCost& cost(std::string_view op);

  const hardware_models::CostModel& model_;
  scenario::CostMode mode_;
  Rng rng_;
  struct Known {
    std::uintptr_t data = 0;  // an address only compared, never followed
    std::string name;
    hardware_models::OpCost cost;
  };
  std::array<Known, 16> known_{};
};

// The arm with its PUMA servo as a continuous model. Lazy: the kernel's advance_to only
// notes the time; the dynamics are integrated when the state is read (the ticks, the
// optics, the watchdog, the recorder). With the fixed-step integrator this is exact (reads
// never change the trajectory, see puma_servo.h).
class ArmPlant : public ContinuousModel {
 public:
  // rk4_substeps > 0: fixed-step RK4 with that many steps per inner period; 0: CVODE.
  ArmPlant(const models::ArmParams& params, const models::JointAngles& q0, int rk4_substeps);
  std::string name() const override { return "arm"; }
  SimTime time() const override { return t_; }
  void advance_to(SimTime t) override { t_ = t; }  // only notes the time (see above)

  const models::PumaServo& servo() const { return servo_; }
  // The state at time(), integrated up to it first.
  models::PumaServoState& state() { return synced(); }
  const models::PumaServoState& state() const { return synced(); }
  // The state as last integrated (at its own time_s()), not brought up to time().
  const models::PumaServoState& last_state() const { return state_; }
  bool fixed_step() const { return servo_.fixed_substeps() > 0; }

 private:
  models::PumaServoState& synced() const;

  models::PumaServo servo_;
  mutable models::PumaServoState state_;
  SimTime t_;
};

// The skin's optics in the true world: pulse photocurrent of one pair at a pose. The bundle,
// calibration and culling scene are the compiled model's (which must outlive it); the
// world at the arm's pose and the optics scratch are its own.
class SkinOptics {
 public:
  SkinOptics(const scenario::Scenario& sc, const CompiledModel& model);
  // Responsivity x own coupling of pair (module, pair) at the true pose q (always
  // evaluated; remembered as the module's last evaluation).
  double photocurrent_a(int module, int pair, const models::JointAngles& q);
  // The same, but the module's last evaluation is reused when it was for the same pair and
  // the pair has moved less than `reuse_below_m` since (moved = the larger displacement of
  // its LED and detector + the lever arm (the detection distance) x the LED's turn, rad).
  double photocurrent_if_moved(int module, int pair, const models::JointAngles& q,
                               double reuse_below_m);
  // The exact photocurrent (always evaluated, not remembered): for the check mode.
  double exact_photocurrent_a(int module, int pair, const models::JointAngles& q);
  // The light of every other module's LED (its pair `pair`, addressed with the victim's)
  // into module `victim`'s detector of pair `pair`: responsivity x coupling (line of sight
  // and one bounce), per module; 0 for the victim itself and wherever the LED's cone and the
  // detector's cannot meet (not evaluated). An entry is evaluated again only when its LED
  // or detector has moved `reuse_below_m` since (as photocurrent_if_moved).
  const std::vector<double>& foreign_photocurrents_a(int victim, int pair,
                                                     const models::JointAngles& q,
                                                     double reuse_below_m);
  std::int64_t foreign_evaluations() const { return foreign_evaluations_; }
  std::int64_t evaluations() const { return evaluations_; }
  std::int64_t reuses() const { return reuses_; }
  const hardware_models::SkinLayout& layout() const { return layout_; }
  const hardware_models::OpticsParams& params() const { return optics_params_; }
  // The world from now on (its own culling scene; the modules' last evaluations dropped).
  void set_world(const models::WorldParams& world, const models::ArmGeometryParams& arm);

 private:
  hardware_models::OpticsParams optics_params_;
  hardware_models::SkinLayout layout_;
  const hardware_models::Optics& optics_;
  const hardware_models::OpticsScene* scene_;  // the model's, or own_scene_ after set_world
  std::unique_ptr<hardware_models::OpticsScene> own_scene_;
  hardware_models::OpticsWorkspace workspace_;
  models::ArmKinematics kin_;
  models::World world_;
  double responsivity_a_;
  double lever_m_;  // turn -> displacement at the detection distance
  struct Last {     // a module's last evaluation
    int pair = -1;
    hardware_models::PairPose pose;
    double photocurrent_a = 0.0;
  };
  // Evaluates the pair at `pose` (the arm at q).
  double evaluate(const hardware_models::PairPose& pose, const models::JointAngles& q);
  // The layout's link frames at q, kept for the last q (the modules are evaluated in turn at
  // one pose); the same numbers as computing them again.
  const hardware_models::SkinLayout::LinkFrames& frames_at(const models::JointAngles& q);
  hardware_models::PairPose pose_at(const models::JointAngles& q, int index) {
    return layout_.pose(frames_at(q), index);
  }

  std::vector<Last> last_;
  std::int64_t evaluations_ = 0, reuses_ = 0;
  struct LastForeign {  // an (aggressor LED, victim detector) pair's last evaluation
    int pair = -1;
    hardware_models::OrientedPoint led, detector;
    double photocurrent_a = 0.0;
  };
  std::vector<std::vector<LastForeign>> last_foreign_;  // [victim][aggressor]
  std::vector<std::vector<double>> foreign_a_;          // [victim][aggressor], the answers
  std::int64_t foreign_evaluations_ = 0;
  // Whether the LED's beam and the detector's acceptance cone share a point in range.
  bool cones_may_meet(const hardware_models::OrientedPoint& led,
                      const hardware_models::OrientedPoint& detector) const;
  bool frames_valid_ = false;
  models::JointAngles frames_q_;
  hardware_models::SkinLayout::LinkFrames frames_;
};

// The five receivers as one continuous model; inputs change only at events. Lazy: the
// kernel's advance_to only notes the time; a receiver is advanced when it is read or its
// input changes (between those instants its input is constant, so one step over the whole
// span is the same linear solution as many short ones, up to rounding; the comparator is
// then evaluated at those instants only, see docs/cosim.md).
class SkinModel : public ContinuousModel {
 public:
  // One receiver per model (module), with the ambient light of `optics`.
  SkinModel(const std::vector<hardware_models::ReceiverModel>& receivers,
            const hardware_models::OpticsParams& optics);
  std::string name() const override { return "skin"; }
  SimTime time() const override { return t_; }
  void advance_to(SimTime t) override { t_ = t; }  // only notes the time (see above)

  // New pulse photocurrent for `module` from now on (ambient from the optics params), all
  // of the detector's current times `detector_gain` (0: a dead detector, docs/faults.md).
  // A lamp blinding the detector adds `lamp_a` to the ambient and `lamp_ripple_a` to its ripple.
  void set_photocurrent(int module, double photocurrent_a, double detector_gain = 1.0,
                        double lamp_a = 0.0, double lamp_ripple_a = 0.0);
  // The light of the other modules' LEDs in module m's detector from now on: entry a is the
  // photocurrent while module a's LED is on (before m's detector faults; 0 = none). Circuit
  // receivers only (the envelope has no pulse train: ignored); while any entry of any module
  // is non-zero, the receivers advance together (hardware_models/receiver_lockstep.h).
  void set_foreign(int module, const std::vector<double>& photocurrent_a);
  // Module m's VCO rate from now on: its f0 plus `offset_hz` (a vco_drift fault).
  void set_vco_offset(int module, double offset_hz);
  // Whether the circuit receivers are lit by each other now (some foreign entry non-zero).
  bool foreign_lit() const { return lit_; }
  // Module m's receiver restarts now from its power-on state (settled without its LED's
  // light), then follows its present input (a module_reset fault; envelope receivers only).
  void restart(int module);
  // Module m's receiver at time() (advanced to it first).
  const hardware_models::Receiver& receiver(int module) const;
  // A copy of module m's receiver advanced to time(); the receiver itself is not touched.
  std::unique_ptr<hardware_models::Receiver> copy_at_time(int module) const;
  int modules() const { return static_cast<int>(rx_.size()); }

  // Held-input reference (docs/timing.md): a copy of module m's receiver taken now, whose
  // input stays as it is now while the real receiver's follows the optics.
  void hold_reference(int module);
  // The copy taken by the last hold_reference(m), advanced to time(); null before the first.
  const hardware_models::Receiver* held_reference(int module) const;
  // Whether module m's input changed since its last hold_reference.
  bool input_changed_since_hold(int module) const;

 private:
  std::vector<std::unique_ptr<hardware_models::Receiver>> rx_;
  std::vector<std::unique_ptr<hardware_models::Receiver>> held_;
  std::vector<double> photocurrent_a_, held_photocurrent_a_;
  std::vector<double> detector_gain_;           // 1 unless a detector fault acts
  std::vector<double> lamp_a_, lamp_ripple_a_;  // 0 unless a blinding lamp acts
  std::vector<std::unique_ptr<hardware_models::Receiver>> power_on_;  // at time 0, no light
  hardware_models::OpticsParams optics_;
  SimTime t_;

  // Foreign light (circuit receivers only, see set_foreign).
  std::vector<hardware_models::CircuitReceiver*> circuit_;  // rx_ as circuits, or empty
  std::vector<std::vector<double>> foreign_a_;              // [victim][aggressor]
  std::vector<hardware_models::ReceiverInput> base_;        // each input without it
  std::vector<double> vco_offset_hz_;
  bool lit_ = false;
  // The lockstep group over `receivers` (rx_ or copies of it), detector gains applied.
  hardware_models::LitGroup group(const std::vector<hardware_models::CircuitReceiver*>& rx) const;
  // Module m brought to time() under its present input: alone, or, while lit, the whole
  // group together.
  void advance(int module) const;
  // Module m's input from now: base_[m], with the foreign light while lit.
  void apply_input(int module);
};

// The controller's map of the skin, built from the hardware layout (what the engineers
// would measure off their drawings).
controller::SensorMap sensor_map_from_layout(const hardware_models::SkinLayout& layout);

}  // namespace skinsim::scheduler::cosim
