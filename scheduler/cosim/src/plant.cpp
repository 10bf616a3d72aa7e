// The plant of a run, built from the scenario (the calibration first: the receivers and the
// optics take its gains).
#include "plant.h"

namespace skinsim::scheduler::cosim {

namespace hw = hardware_models;

Plant::Plant(const scenario::Scenario& sc, hw::Fidelity fidelity, int arm_rk4_substeps)
    : calibration(hw::calibrate_optics(sc.hardware, 0, fidelity, sc.sim.seed)),
      arm(sc.arm, models::from_degrees(sc.host.start_theta1_deg, sc.host.start_theta2_deg),
          arm_rk4_substeps),
      skin(calibration.receiver, sc.hardware.modules, fidelity, sc.hardware.optics),
      optics(sc, calibration.responsivity_a, sc.sim.seed),
      truth(sc.world, sc.arm.geometry) {}

Eigen::Vector2d Plant::reported() const {
  const models::JointAngles r = arm.servo().reported_position(arm.state());
  return {r.theta1_rad, r.theta2_rad};
}

}  // namespace skinsim::scheduler::cosim
