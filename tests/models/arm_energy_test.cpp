// The frictionless unforced arm (gravity on) integrated with CVODE conserves T + V to the
// integrator's tolerance; with friction on, energy only decreases.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/models/arm_ode.h"
#include "skinsim/numerics/cvode.h"

namespace skinsim::models {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

ArmDynamicsParams frictionless(const std::string& rotor_set) {
  ArmDynamicsParams p;
  p.rotor_set = *value_of(kRotorSetNames, rotor_set);
  p.viscous1_nms = p.viscous2_nms = 0;
  p.coulomb1_pos_nm = p.coulomb1_neg_nm = p.coulomb2_pos_nm = p.coulomb2_neg_nm = 0;
  return p;
}

// Largest |E(t) - E(0)| over a 5 s swing sampled every 10 ms.
double max_energy_drift(const ArmDynamics& d, double rel_tol, double* range) {
  ArmOde ode(d);
  const double y0[4] = {30 * kDeg, 45 * kDeg, 0.5, -1.0};
  numerics::CvodeOptions o;
  o.rel_tol = rel_tol;
  o.abs_tol = rel_tol * 1e-2;
  numerics::Cvode cv(ode, 0.0, y0, o);
  const double e0 = arm_energy(d, y0);
  double drift = 0, vmin = 1e300, vmax = -1e300;
  for (int k = 1; k <= 500; ++k) {
    cv.advance_to(0.01 * k);
    drift = std::max(drift, std::abs(arm_energy(d, cv.state()) - e0));
    const double v = d.potential_energy({cv.state()[0], cv.state()[1]});
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
  *range = vmax - vmin;
  return drift;
}

TEST(ArmEnergy, FrictionlessUnforcedArmConservesEnergy) {
  for (const char* set : {"corke1994", "armstrong1986"}) {
    const ArmDynamics d(frictionless(set), ArmGeometryParams{});
    double range = 0;
    const double drift_tight = max_energy_drift(d, 1e-10, &range);
    // The arm really swings (tens of joules exchanged between T and V) ...
    EXPECT_GT(range, 10.0) << set;
    // ... and the total is kept to the integrator's tolerance.
    EXPECT_LT(drift_tight / range, 1e-7) << set;
    // A looser tolerance drifts more: the error is the integrator's, not the model's.
    double range2 = 0;
    const double drift_loose = max_energy_drift(d, 1e-5, &range2);
    EXPECT_GT(drift_loose, drift_tight) << set;
  }
}

TEST(ArmEnergy, FrictionDissipates) {
  ArmDynamicsParams p;  // default friction
  const ArmDynamics d(p, ArmGeometryParams{});
  ArmOde ode(d);
  const double y0[4] = {30 * kDeg, 45 * kDeg, 0.5, -1.0};
  numerics::Cvode cv(ode, 0.0, y0);
  double e_prev = arm_energy(d, y0);
  for (int k = 1; k <= 200; ++k) {
    cv.advance_to(0.005 * k);
    const double e = arm_energy(d, cv.state());
    EXPECT_LE(e, e_prev + 1e-6);
    e_prev = e;
  }
  EXPECT_LT(e_prev, arm_energy(d, y0) - 1.0);
}

TEST(ArmEnergy, InitialFallFromRestIsMinusMInverseG) {
  const ArmDynamics d(ArmDynamicsParams{}, ArmGeometryParams{});
  ArmOde ode(d);
  const double y[4] = {0.1, 0.7, 0, 0};
  double ydot[4];
  ode.rhs(0, y, ydot);
  const Eigen::Matrix2d m = d.mass_matrix({0.1, 0.7});
  const Eigen::Vector2d g = d.gravity({0.1, 0.7});
  // 2x2 Cramer's rule.
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  EXPECT_NEAR(ydot[2], -(m(1, 1) * g(0) - m(0, 1) * g(1)) / det, 1e-12);
  EXPECT_NEAR(ydot[3], -(m(0, 0) * g(1) - m(1, 0) * g(0)) / det, 1e-12);
  EXPECT_EQ(ydot[0], 0.0);
  EXPECT_EQ(ydot[1], 0.0);
}

}  // namespace
}  // namespace skinsim::models
