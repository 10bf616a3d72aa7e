// The arm's energy (see arm_ode.h; the right-hand side is inline there).
#include "skinsim/models/arm_ode.h"

namespace skinsim::models {

double arm_energy(const ArmDynamics& dynamics, std::span<const double> y) {
  const JointAngles q{y[0], y[1]};
  const Eigen::Vector2d w(y[2], y[3]);
  return dynamics.kinetic_energy(q, w) + dynamics.potential_energy(q);
}

}  // namespace skinsim::models
