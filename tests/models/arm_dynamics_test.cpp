// Arm dynamics against the published closed forms (written out here from SYSTEM.md in the
// PUMA angle q3), finite differences of the energy functions and basic physics.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/models/arm_dynamics.h"

namespace skinsim::models {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Corke & Armstrong-Helouvry 1994 mass matrix in PUMA joint angle q3 (forearm axis
// angle c = q3 + 90 deg), with the reflected rotor inertias r1, r2 in place of 2.325/0.577.
Eigen::Matrix2d published_m(double q3, double r1, double r2) {
  const double c = q3 + 90 * kDeg;
  const double b = 0.38612 * std::cos(c) + 0.010957 * std::sin(c);
  Eigen::Matrix2d m;
  m << 4.4347 - 2.325 + r1 + 2 * b, 0.36178 + b, 0.36178 + b, 0.93865 - 0.577 + r2;
  return m;
}

ArmDynamics make(const std::string& rotor_set) {
  ArmDynamicsParams p;
  p.rotor_set = *value_of(kRotorSetNames, rotor_set);
  return ArmDynamics(p, ArmGeometryParams{});
}

TEST(ArmDynamics, MassMatrixMatchesPublishedFormInPumaAngles) {
  const ArmGeometryParams g;
  for (const auto& [set, r1, r2] :
       {std::tuple{"corke1994", 2.325, 0.577}, std::tuple{"armstrong1986", 4.754, 0.862}}) {
    const ArmDynamics d = make(set);
    EXPECT_EQ(d.rotor1_kgm2(), r1);
    EXPECT_EQ(d.rotor2_kgm2(), r2);
    for (double q3 = -270; q3 <= 90; q3 += 5) {
      const Eigen::Matrix2d m = d.mass_matrix(from_puma_q(0.3, q3 * kDeg, g));
      EXPECT_LT((m - published_m(q3 * kDeg, r1, r2)).norm(), 1e-12) << set << " q3=" << q3;
    }
  }
  // The published value at the PUMA zero pose (q3 = 0): M11 = 4.4347 + 2 * 0.010957.
  const Eigen::Matrix2d m0 = make("corke1994").mass_matrix(from_puma_q(0, 0, g));
  EXPECT_NEAR(m0(0, 0), 4.4347 + 2 * 0.010957, 1e-12);
  EXPECT_NEAR(m0(1, 1), 0.93865, 1e-12);
}

TEST(ArmDynamics, MassMatrixSymmetricPositiveDefiniteOnDenseGrid) {
  for (const char* set : {"corke1994", "armstrong1986"}) {
    const ArmDynamics d = make(set);
    double min_eig = 1e300;
    for (int i = 0; i <= 36000; ++i) {
      const double t2 = (-180.0 + 0.01 * i) * kDeg;
      const Eigen::Matrix2d m = d.mass_matrix({0.0, t2});
      EXPECT_EQ(m(0, 1), m(1, 0));
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
      min_eig = std::min(min_eig, es.eigenvalues().minCoeff());
      // M must not depend on theta1.
      EXPECT_EQ(m, d.mass_matrix({1.234, t2}));
    }
    EXPECT_GT(min_eig, 0.1) << set;
  }
}

TEST(ArmDynamics, GravityIsGradientOfPotential) {
  const ArmDynamics d = make("corke1994");
  const double h = 1e-6;
  for (double a = -180; a <= 180; a += 10) {
    for (double b = -180; b <= 180; b += 10) {
      const JointAngles q{a * kDeg, b * kDeg};
      const double dv1 = (d.potential_energy({q.theta1_rad + h, q.theta2_rad}) -
                          d.potential_energy({q.theta1_rad - h, q.theta2_rad})) /
                         (2 * h);
      const double dv2 = (d.potential_energy({q.theta1_rad, q.theta2_rad + h}) -
                          d.potential_energy({q.theta1_rad, q.theta2_rad - h})) /
                         (2 * h);
      EXPECT_NEAR(d.gravity(q)(0), dv1, 1e-6);
      EXPECT_NEAR(d.gravity(q)(1), dv2, 1e-6);
    }
  }
  // Horizontal straight arm: gravity pulls down, the motors must push up (positive torques).
  const Eigen::Vector2d g0 = d.gravity({0, -2.69 * kDeg});
  EXPECT_NEAR(g0(0), 9.81 * (3.7956 + 0.89421), 1e-9);
  EXPECT_NEAR(g0(1), 9.81 * 0.89421, 1e-9);
  // Potential rises when the arm is lifted.
  EXPECT_GT(d.potential_energy({0.5, 0}), d.potential_energy({0, 0}));
}

// Coriolis torques from the Christoffel symbols of M (finite differences of M).
Eigen::Vector2d christoffel_coriolis(const ArmDynamics& d, const JointAngles& q,
                                     const Eigen::Vector2d& w) {
  const double h = 1e-6;
  const Eigen::Matrix2d dm2 = (d.mass_matrix({q.theta1_rad, q.theta2_rad + h}) -
                               d.mass_matrix({q.theta1_rad, q.theta2_rad - h})) /
                              (2 * h);
  const Eigen::Matrix2d dm1 = (d.mass_matrix({q.theta1_rad + h, q.theta2_rad}) -
                               d.mass_matrix({q.theta1_rad - h, q.theta2_rad})) /
                              (2 * h);
  const Eigen::Matrix2d mdot = dm1 * w(0) + dm2 * w(1);
  const Eigen::Vector2d grad(0.5 * w.dot(dm1 * w), 0.5 * w.dot(dm2 * w));
  return mdot * w - grad;
}

TEST(ArmDynamics, CoriolisMatchesChristoffelSymbols) {
  for (const char* set : {"corke1994", "armstrong1986"}) {
    const ArmDynamics d = make(set);
    for (double b = -180; b <= 180; b += 15) {
      for (const Eigen::Vector2d& w :
           {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, -2.0), Eigen::Vector2d(0.7, 1.3)}) {
        const JointAngles q{0.2, b * kDeg};
        EXPECT_LT((d.coriolis(q, w) - christoffel_coriolis(d, q, w)).norm(), 1e-8);
      }
    }
  }
}

TEST(ArmDynamics, FrictionViscousPlusAsymmetricCoulomb) {
  const ArmDynamics d = make("corke1994");
  const Eigen::Vector2d fp = d.friction({1.0, 1.0}), fn = d.friction({-1.0, -1.0});
  EXPECT_NEAR(fp(0), 9.50 + 13.6, 1e-9);
  EXPECT_NEAR(fp(1), 3.98 + 7.09, 1e-9);
  EXPECT_NEAR(fn(0), -9.50 - 7.65, 1e-9);
  EXPECT_NEAR(fn(1), -3.98 - 5.64, 1e-9);
  EXPECT_EQ(d.friction({0, 0}).norm(), 0.0);
  // Smooth and monotone through zero velocity.
  double prev = -1e300;
  for (int i = -2000; i <= 2000; ++i) {
    const double f = d.friction({i * 1e-5, 0})(0);
    EXPECT_GT(f, prev);
    prev = f;
  }
}

TEST(ArmDynamics, TorqueLimitsAreMotorLimitThroughGears) {
  const ArmDynamics d = make("corke1994");
  EXPECT_NEAR(d.torque_limit()(0), 0.9 * 107.815, 1e-12);
  EXPECT_NEAR(d.torque_limit()(1), 0.9 * 53.7063, 1e-12);
  const Eigen::Vector2d s = d.saturate({1000, -1000});
  EXPECT_EQ(s(0), d.torque_limit()(0));
  EXPECT_EQ(s(1), -d.torque_limit()(1));
  EXPECT_EQ(d.saturate({10, -20}), Eigen::Vector2d(10, -20));
}

TEST(ArmDynamics, ForwardDynamicsSatisfiesEquationOfMotion) {
  const ArmDynamics d = make("armstrong1986");
  for (double b = -150; b <= 150; b += 30) {
    const JointAngles q{0.4, b * kDeg};
    const Eigen::Vector2d w(0.3, -0.8), tau(20, -5);
    const Eigen::Vector2d a = d.acceleration(q, w, tau);
    const Eigen::Vector2d res =
        d.mass_matrix(q) * a + d.coriolis(q, w) + d.gravity(q) + d.friction(w) - tau;
    EXPECT_LT(res.norm(), 1e-12);
  }
}

TEST(ArmDynamics, ParametersTheSchemaRefusesBreakInvariants) {
  ArmDynamicsParams p;
  p.gear1 = 0.0;
  EXPECT_THROW(ArmDynamics(p, ArmGeometryParams{}), InternalError);
}

}  // namespace
}  // namespace skinsim::models
