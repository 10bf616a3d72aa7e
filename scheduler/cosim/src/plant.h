// The physical side of a run: the arm with its servo, the skin's optics and receivers, and
// the true geometry the host watches. The processes act on it; it schedules nothing.
#pragma once

#include "cosim_parts.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/scenario.h"

namespace skinsim::scheduler::cosim {

struct Plant {
  Plant(const scenario::Scenario& sc, hardware_models::Fidelity fidelity, int arm_rk4_substeps);
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  models::JointAngles true_angles() const { return arm.state().angles(); }
  // The position the PUMA reports for the arm's state now.
  Eigen::Vector2d reported() const;

  hardware_models::OpticsCalibration calibration;
  ArmPlant arm;
  SkinModel skin;
  SkinOptics optics;
  models::World truth;  // the host's true geometry (watchdog, clearance)
};

}  // namespace skinsim::scheduler::cosim
