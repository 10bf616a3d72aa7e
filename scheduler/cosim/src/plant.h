// The physical side of a run: the arm with its servo, the skin's optics and receivers, and
// the true geometry the host watches. The processes act on it; it schedules nothing.
#pragma once

#include <memory>
#include <vector>

#include "cosim_parts.h"
#include "faults.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/compiled_model.h"

namespace skinsim::scheduler::cosim {

struct Plant {
  // `model`: the scenario's compiled model (not null), kept alive by the plant.
  Plant(const scenario::Scenario& sc, std::shared_ptr<const CompiledModel> model);
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  models::JointAngles true_angles() const { return arm.state().angles(); }
  // The position the PUMA reports for the arm's state now.
  Eigen::Vector2d reported() const;
  // Module m's receiver input from now (t) on: the light of its pair `pair` at q (the
  // module's last evaluation reused below `reuse_below_m`, SkinOptics), through the pair's
  // LED and detector faults at t; its VCO's drift at t; at circuit fidelity also the light
  // of the other modules' LEDs of that pair (through their LED faults at t).
  void light(int module, int pair, const models::JointAngles& q, double reuse_below_m, SimTime t);
  // The true world from now on (geometry and optics; the arm's geometry stays).
  void set_world(const models::WorldParams& world);

  std::shared_ptr<const CompiledModel> model;             // immutable, maybe shared
  const hardware_models::OpticsCalibration& calibration;  // model's
  ArmPlant arm;
  SkinModel skin;
  SkinOptics optics;
  models::World truth;  // the host's true geometry (watchdog, clearance)
  models::ArmGeometryParams arm_geometry;
  const FaultInjector* faults = nullptr;  // the run's injected faults, if any
  bool foreign_light;                     // sim.fidelity circuit: modules light each other

 private:
  void light_foreign(int module, int pair, const models::JointAngles& q, double reuse_below_m,
                     SimTime t);
  std::vector<double> foreign_a_;  // scratch
};

}  // namespace skinsim::scheduler::cosim
