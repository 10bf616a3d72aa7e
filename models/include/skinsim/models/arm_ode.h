// The arm's dynamics as an ODE system for skinsim::numerics::Cvode.
// State y = (theta1, theta2, omega1, omega2) in rad and rad/s; the joint torque is an
// input held constant between changes (piecewise constant): after set_torque() the
// integrator must be reset() at that time because the right-hand side jumps.
#pragma once

#include <Eigen/Dense>
#include <span>

#include "skinsim/models/arm_dynamics.h"
#include "skinsim/numerics/cvode.h"

namespace skinsim::models {

class ArmOde final : public numerics::OdeSystem {
 public:
  // Keeps a reference: `dynamics` must outlive this object.
  explicit ArmOde(const ArmDynamics& dynamics) : dyn_(dynamics) {}

  std::size_t size() const override { return 4; }
  // dy/dt = (omega, M^-1 (tau - C omega - g - tau_f)).
  void rhs(double /*t*/, std::span<const double> y, std::span<double> ydot) override {
    derivative(y, ydot);
  }
  // The same, called directly (inline) by the fixed-step integrator.
  void derivative(std::span<const double> y, std::span<double> ydot) const {
    const JointAngles q{y[0], y[1]};
    const Eigen::Vector2d w(y[2], y[3]);
    const Eigen::Vector2d a = dyn_.acceleration(q, w, tau_);
    ydot[0] = y[2];
    ydot[1] = y[3];
    ydot[2] = a(0);
    ydot[3] = a(1);
  }

  // Sets the held joint torque (N m), used as given (saturate before if needed).
  void set_torque(const Eigen::Vector2d& tau_nm) { tau_ = tau_nm; }
  const Eigen::Vector2d& torque() const { return tau_; }
  const ArmDynamics& dynamics() const { return dyn_; }

 private:
  const ArmDynamics& dyn_;
  Eigen::Vector2d tau_ = Eigen::Vector2d::Zero();
};

// Total mechanical energy T + V of the state y = (theta, omega), J.
double arm_energy(const ArmDynamics& dynamics, std::span<const double> y);

}  // namespace skinsim::models
