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
      arm_geometry(sc.arm.geometry),
      foreign_light(sc.sim.fidelity == hw::Fidelity::kCircuit) {}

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
  if (foreign_light) light_foreign(module, pair, q, reuse_below_m, t);
  const double photocurrent_a = optics.photocurrent_if_moved(module, pair, q, reuse_below_m);
  if (!faults) {
    skin.set_photocurrent(module, photocurrent_a);
    return;
  }
  skin.set_vco_offset(module, faults->vco_offset_hz(module, t));
  const PairLight f = faults->pair_light(module, pair, t);
  skin.set_photocurrent(module, photocurrent_a * f.led, f.detector, f.lamp_a, f.lamp_ripple_a);
}

void Plant::light_foreign(int module, int pair, const models::JointAngles& q, double reuse_below_m,
                          SimTime t) {
  foreign_a_ = optics.foreign_photocurrents_a(module, pair, q, reuse_below_m);
  if (faults)  // a dead or weak LED sends the others less as well
    for (std::size_t a = 0; a < foreign_a_.size(); ++a)
      if (foreign_a_[a] != 0.0)
        foreign_a_[a] *= faults->pair_light(static_cast<int>(a), pair, t).led;
  skin.set_foreign(module, foreign_a_);
}

}  // namespace skinsim::scheduler::cosim
