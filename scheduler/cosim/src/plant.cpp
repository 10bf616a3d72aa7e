// The plant of a run, built from the scenario and its compiled model (the receivers and the
// optics take the model's gains, tables, bundle and scene).
#include "plant.h"

#include <utility>

namespace skinsim::scheduler::cosim {

namespace hw = hardware_models;

Plant::Plant(const scenario::Scenario& sc, std::shared_ptr<const CompiledModel> compiled)
    : model(std::move(compiled)),
      calibration(model->hardware->calibration),
      arm(sc.arm, models::from_degrees(sc.host.start_theta1_deg, sc.host.start_theta2_deg),
          sc.sim.arm_rk4_substeps),
      skin(model->hardware->receivers, sc.hardware.optics),
      optics(sc, *model),
      truth(sc.world, sc.arm.geometry),
      arm_geometry(sc.arm.geometry) {}

void Plant::set_world(const models::WorldParams& world) {
  truth = models::World(world, arm_geometry);
  optics.set_world(world, arm_geometry);
}

Eigen::Vector2d Plant::reported() const {
  const models::JointAngles r = arm.servo().reported_position(arm.state());
  return {r.theta1_rad, r.theta2_rad};
}

void Plant::light(int module, int pair, const models::JointAngles& q, double reuse_below_m,
                  SimTime t) {
  const double photocurrent_a = optics.photocurrent_if_moved(module, pair, q, reuse_below_m);
  if (!faults) {
    skin.set_photocurrent(module, photocurrent_a);
    return;
  }
  const PairLight f = faults->pair_light(module, pair, t);
  skin.set_photocurrent(module, photocurrent_a * f.led, f.detector, f.lamp_a, f.lamp_ripple_a);
}

}  // namespace skinsim::scheduler::cosim
