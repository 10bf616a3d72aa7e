// Parameters of the planar two-link PUMA 562 arm (SYSTEM.md section 2). Defaults are the
// spec's reference values. Angles in the scenario are degrees (the paper's unit); the
// models convert to radians when they are built.
#pragma once

#include <string>

#include "skinsim/core/names.h"

namespace skinsim::models {

// The reflected rotor inertias: Corke & Armstrong-Helouvry 1994, or Armstrong, Khatib &
// Burdick 1986 (a sensitivity case).
enum class RotorSet { kCorke1994, kArmstrong1986 };
inline constexpr NameTable<RotorSet, 2> kRotorSetNames{
    {{"corke1994", RotorSet::kCorke1994}, {"armstrong1986", RotorSet::kArmstrong1986}}};

struct ArmGeometryParams {
  double l1_m = 0.4318;            // shoulder to elbow (DH a2)
  double l2_m = 0.4323;            // elbow to wrist centre (from d4, a3)
  double wrist_offset_deg = 2.69;  // angle of the elbow->wrist line off the forearm axis
  double elbow_tail_m = 0.149;     // forearm behind the elbow ("extended elbow", Fig. 14)
  double upper_width_m = 0.15;     // upper-arm width in the plane
  double fore_width_m = 0.12;      // forearm width in the plane
  double theta1_min_deg = -110.0, theta1_max_deg = 110.0;
  double theta2_min_deg = -135.0, theta2_max_deg = 135.0;
};

// Corke & Armstrong-Helouvry 1994 closed forms (wrist lumped into the forearm).
struct ArmDynamicsParams {
  RotorSet rotor_set = RotorSet::kCorke1994;
  // Mass matrix M(theta2) without reflected rotor inertia, kg m^2.
  double m11_link_kgm2 = 4.4347 - 2.325;
  double m22_link_kgm2 = 0.93865 - 0.577;
  double m12_const_kgm2 = 0.36178;
  // Coefficients of cos / sin of the forearm-axis angle theta2 + wrist_offset (= q3 + 90 deg).
  double m_cos_kgm2 = 0.38612;
  double m_sin_kgm2 = 0.010957;
  // Reflected rotor inertias G^2 Jm per joint for rotor_set = corke1994; armstrong1986
  // uses 4.754 and 0.862.
  double rotor1_kgm2 = 2.325, rotor2_kgm2 = 0.577;
  // Reflected rotor inertias used when rotor_set = armstrong1986 (Armstrong, Khatib &
  // Burdick 1986).
  double rotor1_armstrong_kgm2 = 4.754, rotor2_armstrong_kgm2 = 0.862;
  // Gravity: g1 = g[a cos t1 + b sin t1 + c cos t12 + d sin t12], g2 = g[c cos t12 + d sin t12].
  double gravity_m_s2 = 9.81;
  double g1_cos_kgm = 3.7956, g1_sin_kgm = -0.1044;
  double g12_cos_kgm = 0.89421, g12_sin_kgm = 0.025375;
  double gear1 = 107.815, gear2 = 53.7063;
  double viscous1_nms = 9.50, viscous2_nms = 3.98;  // at the joint, N m s/rad
  double coulomb1_pos_nm = 13.6, coulomb1_neg_nm = 7.65;
  double coulomb2_pos_nm = 7.09, coulomb2_neg_nm = 5.64;
  double coulomb_smoothing_rad_s = 0.005;  // tanh smoothing width near zero velocity
  double torque_constant_nm_a = 0.228;     // motor side
  double motor_torque_limit_nm = 0.9;      // motor side, both joints
};

// The PUMA controller: inner joint loop at 1 kHz tracking a reference advanced every
// command period from the latest velocity byte (zero-order hold, one cycle of delay). The
// command period is the PUMA controller's clock (computers.puma.period): whoever calls
// on_command_tick sets it (the co-simulation, servo_simulate.h's simulate()).
struct ServoParams {
  double inner_rate_hz = 1000.0;
  double velocity_scale_deg_s = 0.25;  // per command count (signed 8-bit)
  double encoder_resolution_deg = 0.001;
  // Inner-loop PD gains at the joint (torque per rad, per rad/s) and velocity feed-forward.
  double kp1_nm_rad = 4000.0, kd1_nms_rad = 400.0;
  double kp2_nm_rad = 1500.0, kd2_nms_rad = 150.0;
  bool gravity_compensation = true;
};

struct ArmParams {
  ArmGeometryParams geometry;
  ArmDynamicsParams dynamics;
  ServoParams servo;
};

}  // namespace skinsim::models
