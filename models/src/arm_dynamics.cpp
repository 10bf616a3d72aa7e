// Closed-form PUMA 560 planar dynamics (Corke & Armstrong-Helouvry 1994), see arm_dynamics.h.
#include "skinsim/models/arm_dynamics.h"

#include <cmath>

#include "skinsim/core/invariant.h"
#include "skinsim/core/units.h"

namespace skinsim::models {

namespace {
// Smoothed asymmetric Coulomb friction: +f_pos for w >> eps, -f_neg for w << -eps, C-infinity
// in between: (f_pos + f_neg)/2 tanh(w/eps) + (f_pos - f_neg)/2 tanh^2(w/eps).
double coulomb(double w, double f_pos, double f_neg, double eps) {
  const double s = std::tanh(w / eps);
  return 0.5 * (f_pos + f_neg) * s + 0.5 * (f_pos - f_neg) * s * s;
}
// M(q) from cos and sin of the forearm axis angle.
Eigen::Matrix2d mass_from(const ArmDynamicsParams& p, double rotor1, double rotor2, double cos_c2,
                          double sin_c2) {
  const double b = p.m_cos_kgm2 * cos_c2 + p.m_sin_kgm2 * sin_c2;
  Eigen::Matrix2d m;
  m(0, 0) = p.m11_link_kgm2 + rotor1 + 2.0 * b;
  m(0, 1) = m(1, 0) = p.m12_const_kgm2 + b;
  m(1, 1) = p.m22_link_kgm2 + rotor2;
  return m;
}
// C(q, w) w from cos and sin of the forearm axis angle.
Eigen::Vector2d coriolis_from(const ArmDynamicsParams& p, double cos_c2, double sin_c2,
                              const Eigen::Vector2d& w) {
  const double h = p.m_cos_kgm2 * sin_c2 - p.m_sin_kgm2 * cos_c2;
  return {-h * (2.0 * w(0) * w(1) + w(1) * w(1)), h * w(0) * w(0)};
}
// g(q) (see gravity()) from the cosines and sines of theta1 and theta1 + c2; inlined into
// acceleration, which evaluates it at every rhs.
[[gnu::always_inline]] inline Eigen::Vector2d gravity_from(const ArmDynamicsParams& p,
                                                           double cos_t1, double sin_t1,
                                                           double cos_t12, double sin_t12) {
  const double g2 = p.gravity_m_s2 * (p.g12_cos_kgm * cos_t12 + p.g12_sin_kgm * sin_t12);
  const double g1 = p.gravity_m_s2 * (p.g1_cos_kgm * cos_t1 + p.g1_sin_kgm * sin_t1) + g2;
  return {g1, g2};
}
// The joint friction (see friction()); inlined into acceleration.
[[gnu::always_inline]] inline Eigen::Vector2d friction_at(const ArmDynamicsParams& p,
                                                          const Eigen::Vector2d& w) {
  const double eps = p.coulomb_smoothing_rad_s;
  return {p.viscous1_nms * w(0) + coulomb(w(0), p.coulomb1_pos_nm, p.coulomb1_neg_nm, eps),
          p.viscous2_nms * w(1) + coulomb(w(1), p.coulomb2_pos_nm, p.coulomb2_neg_nm, eps)};
}
}  // namespace

ArmDynamics::ArmDynamics(const ArmDynamicsParams& p, const ArmGeometryParams& geometry)
    : p_(p), offset_(units::deg_to_rad(geometry.wrist_offset_deg)) {
  const bool corke = p.rotor_set == RotorSet::kCorke1994;
  rotor1_ = corke ? p.rotor1_kgm2 : p.rotor1_armstrong_kgm2;
  rotor2_ = corke ? p.rotor2_kgm2 : p.rotor2_armstrong_kgm2;
  // What the schema guarantees (keys_models.cpp).
  SKINSIM_INVARIANT(p.coulomb_smoothing_rad_s > 0, "arm.dynamics.coulomb_smoothing_rad_s > 0");
  SKINSIM_INVARIANT(p.gear1 > 0 && p.gear2 > 0 && p.motor_torque_limit_nm > 0,
                    "arm.dynamics gear ratios and motor torque limit > 0");
  torque_limit_ = {p.motor_torque_limit_nm * p.gear1, p.motor_torque_limit_nm * p.gear2};
}

Eigen::Matrix2d ArmDynamics::mass_matrix(const JointAngles& q) const {
  const double c2 = forearm_axis_angle_rad(q);
  return mass_from(p_, rotor1_, rotor2_, std::cos(c2), std::sin(c2));
}

Eigen::Vector2d ArmDynamics::coriolis(const JointAngles& q, const Eigen::Vector2d& w) const {
  const double c2 = forearm_axis_angle_rad(q);
  return coriolis_from(p_, std::cos(c2), std::sin(c2), w);
}

Eigen::Vector2d ArmDynamics::gravity(const JointAngles& q) const {
  const double t1 = q.theta1_rad, t12 = q.theta1_rad + forearm_axis_angle_rad(q);
  return gravity_from(p_, std::cos(t1), std::sin(t1), std::cos(t12), std::sin(t12));
}

double ArmDynamics::potential_energy(const JointAngles& q) const {
  const double t1 = q.theta1_rad, t12 = q.theta1_rad + forearm_axis_angle_rad(q);
  return p_.gravity_m_s2 * (p_.g1_cos_kgm * std::sin(t1) - p_.g1_sin_kgm * std::cos(t1) +
                            p_.g12_cos_kgm * std::sin(t12) - p_.g12_sin_kgm * std::cos(t12));
}

double ArmDynamics::kinetic_energy(const JointAngles& q, const Eigen::Vector2d& w) const {
  return 0.5 * w.dot(mass_matrix(q) * w);
}

Eigen::Vector2d ArmDynamics::friction(const Eigen::Vector2d& w) const { return friction_at(p_, w); }

Eigen::Vector2d ArmDynamics::saturate(const Eigen::Vector2d& tau) const {
  return tau.cwiseMax(-torque_limit_).cwiseMin(torque_limit_);
}

// M(q)^-1 (tau - C w - g - f), with the cos/sin that M and C share computed once.
Eigen::Vector2d ArmDynamics::acceleration(const JointAngles& q, const Eigen::Vector2d& w,
                                          const Eigen::Vector2d& tau) const {
  const double c2 = forearm_axis_angle_rad(q);
  const double cos_c2 = std::cos(c2), sin_c2 = std::sin(c2);
  const double cos_t1 = std::cos(q.theta1_rad), sin_t1 = std::sin(q.theta1_rad);
  // cos and sin of theta1 + c2 by the sum formulas: two sincos per call instead of three
  // (within a few ulp of gravity(q)'s direct ones).
  const double cos_t12 = cos_t1 * cos_c2 - sin_t1 * sin_c2;
  const double sin_t12 = sin_t1 * cos_c2 + cos_t1 * sin_c2;
  const Eigen::Vector2d rhs = tau - coriolis_from(p_, cos_c2, sin_c2, w) -
                              gravity_from(p_, cos_t1, sin_t1, cos_t12, sin_t12) -
                              friction_at(p_, w);
  return mass_from(p_, rotor1_, rotor2_, cos_c2, sin_c2).inverse() *
         rhs;  // closed-form 2x2 inverse; M is SPD
}

}  // namespace skinsim::models
