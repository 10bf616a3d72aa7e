// Scenario keys of the arm and the world (models/arm_params.h, models/world_params.h).
#include <cmath>
#include <string>

#include "interval_check.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/keys.h"
#include "text_util.h"

namespace skinsim::models {
using scenario::ParamVisitor;
using scenario::Range;
using scenario::detail::check_less;

namespace {
// The bounds of the arm's and the world's keys (docs/scenarios.md, "Physical bounds"): the
// largest values the models handle with margin, far beyond any real arm.
constexpr double kMaxLink_m = 10.0;
const Range kLength{0.0, kMaxLink_m, true, false};
const Range kInertia = Range::closed(1e-4, 1e4);        // kg m^2, link inertia
const Range kSignedInertia = Range::closed(-1e4, 1e4);  // kg m^2, coupling terms
const Range kRotor = Range::closed(0, 1e4);             // kg m^2, reflected rotor inertia
const Range kMassMoment = Range::closed(-1e4, 1e4);     // kg m, gravity terms
const Range kGear{0.0, 1e4, true, false};
const Range kViscous = Range::closed(0, 1e4);    // N m s/rad
const Range kCoulomb = Range::closed(0, 1e4);    // N m
const Range kStiffness = Range::closed(0, 1e6);  // N m/rad
const Range kDamping = Range::closed(0, 1e5);    // N m s/rad
const Range kCoordinate = Range::closed(-kWorldHalfSize_m, kWorldHalfSize_m);
const Range kSize{0.0, kWorldHalfSize_m, true, false};

// M(q) must be positive definite at every elbow angle, else the dynamics divide by ~0. With
// b = m_cos cos + m_sin sin in [-r, r], M11 = A + 2b and det = (A + 2b) D - (C + b)^2 are
// smallest at b = +-r (det is concave in b), so the two ends decide.
void check_mass_matrix(ParamVisitor& v, const ArmDynamicsParams& p) {
  if (!v.reading()) return;
  const bool corke = p.rotor_set == RotorSet::kCorke1994;
  const double a = p.m11_link_kgm2 + (corke ? p.rotor1_kgm2 : p.rotor1_armstrong_kgm2);
  const double d = p.m22_link_kgm2 + (corke ? p.rotor2_kgm2 : p.rotor2_armstrong_kgm2);
  const double c = p.m12_const_kgm2, r = std::hypot(p.m_cos_kgm2, p.m_sin_kgm2);
  for (const double b : {-r, r}) {
    const double m11 = a + 2.0 * b, det = m11 * d - (c + b) * (c + b);
    if (!(m11 > 1e-6 * a) || !(det > 1e-6 * a * d)) {
      v.error("m12_const_kgm2",
              "expected a positive definite mass matrix at every elbow angle; with M11 = " +
                  scenario::detail::format_number(m11) +
                  " and det M = " + scenario::detail::format_number(det) +
                  " kg^2 m^4 at m_cos cos + m_sin sin = " + scenario::detail::format_number(b) +
                  " it is not (reduce m12_const_kgm2, m_cos_kgm2 or m_sin_kgm2)");
      return;
    }
  }
}

// A polygon the world model cannot build (degenerate, self-intersecting) is an error here.
void check_polygon(ParamVisitor& v, const ObstacleParams& p) {
  if (const std::string why = polygon_problem(polygon_outline(p)); !why.empty())
    v.error("points_m", "expected a simple outline with non-zero area, got: " + why);
}

}  // namespace

// Link lengths, widths and joint limits (SYSTEM.md section 2).
void visit(ParamVisitor& v, ArmGeometryParams& p) {
  v.number("l1_m", p.l1_m, kLength, "m", "shoulder to elbow (DH a2)");
  v.number("l2_m", p.l2_m, kLength, "m", "elbow to wrist centre");
  v.number("wrist_offset_deg", p.wrist_offset_deg, Range::closed(-90, 90), "deg",
           "elbow->wrist line off the forearm axis");
  v.number("elbow_tail_m", p.elbow_tail_m, Range::closed(0, kMaxLink_m), "m",
           "forearm behind the elbow (extended elbow)");
  v.number("upper_width_m", p.upper_width_m, kLength, "m", "upper-arm width");
  v.number("fore_width_m", p.fore_width_m, kLength, "m", "forearm width");
  v.number("theta1_min_deg", p.theta1_min_deg, Range::closed(-360, 360), "deg",
           "shoulder lower limit");
  v.number("theta1_max_deg", p.theta1_max_deg, Range::closed(-360, 360), "deg",
           "shoulder upper limit");
  v.number("theta2_min_deg", p.theta2_min_deg, Range::closed(-360, 360), "deg",
           "elbow lower limit");
  v.number("theta2_max_deg", p.theta2_max_deg, Range::closed(-360, 360), "deg",
           "elbow upper limit");
  check_less(v, "theta1_min_deg", p.theta1_min_deg, "theta1_max_deg", p.theta1_max_deg);
  check_less(v, "theta2_min_deg", p.theta2_min_deg, "theta2_max_deg", p.theta2_max_deg);
}

// Rigid-body, friction and motor constants (Corke & Armstrong-Helouvry 1994).
void visit(ParamVisitor& v, ArmDynamicsParams& p) {
  v.choice("rotor_set", p.rotor_set, kRotorSetNames, "reflected rotor inertia set");
  v.number("m11_link_kgm2", p.m11_link_kgm2, kInertia, "kg m^2", "M11 without rotor");
  v.number("m22_link_kgm2", p.m22_link_kgm2, kInertia, "kg m^2", "M22 without rotor");
  v.number("m12_const_kgm2", p.m12_const_kgm2, kSignedInertia, "kg m^2", "constant part of M12");
  v.number("m_cos_kgm2", p.m_cos_kgm2, kSignedInertia, "kg m^2", "coefficient of cos(theta2)");
  v.number("m_sin_kgm2", p.m_sin_kgm2, kSignedInertia, "kg m^2", "coefficient of sin(theta2)");
  v.number("rotor1_kgm2", p.rotor1_kgm2, kRotor, "kg m^2", "G^2 Jm, joint 1");
  v.number("rotor2_kgm2", p.rotor2_kgm2, kRotor, "kg m^2", "G^2 Jm, joint 2");
  v.number("rotor1_armstrong_kgm2", p.rotor1_armstrong_kgm2, kRotor, "kg m^2",
           "G^2 Jm, joint 1, rotor_set armstrong1986");
  v.number("rotor2_armstrong_kgm2", p.rotor2_armstrong_kgm2, kRotor, "kg m^2",
           "G^2 Jm, joint 2, rotor_set armstrong1986");
  // Up to 10 g (a centrifuge, not an arm on a planet): the motors cannot hold more anyway.
  v.number("gravity_m_s2", p.gravity_m_s2, Range::closed(0, 100), "m/s^2", "gravity");
  v.number("g1_cos_kgm", p.g1_cos_kgm, kMassMoment, "kg m", "gravity term a");
  v.number("g1_sin_kgm", p.g1_sin_kgm, kMassMoment, "kg m", "gravity term b");
  v.number("g12_cos_kgm", p.g12_cos_kgm, kMassMoment, "kg m", "gravity term c");
  v.number("g12_sin_kgm", p.g12_sin_kgm, kMassMoment, "kg m", "gravity term d");
  v.number("gear1", p.gear1, kGear, "", "gear ratio, joint 1");
  v.number("gear2", p.gear2, kGear, "", "gear ratio, joint 2");
  v.number("viscous1_nms", p.viscous1_nms, kViscous, "N m s/rad", "viscous friction, joint 1");
  v.number("viscous2_nms", p.viscous2_nms, kViscous, "N m s/rad", "viscous friction, joint 2");
  v.number("coulomb1_pos_nm", p.coulomb1_pos_nm, kCoulomb, "N m", "Coulomb friction, joint 1, +");
  v.number("coulomb1_neg_nm", p.coulomb1_neg_nm, kCoulomb, "N m", "Coulomb friction, joint 1, -");
  v.number("coulomb2_pos_nm", p.coulomb2_pos_nm, kCoulomb, "N m", "Coulomb friction, joint 2, +");
  v.number("coulomb2_neg_nm", p.coulomb2_neg_nm, kCoulomb, "N m", "Coulomb friction, joint 2, -");
  v.number("coulomb_smoothing_rad_s", p.coulomb_smoothing_rad_s, Range::closed(1e-6, 10), "rad/s",
           "tanh smoothing width near zero velocity");
  // The model limits the motor torque itself (motor_torque_limit_nm) and has no motor
  // current: the spec's constant (SYSTEM.md section 2) is kept as the datum that turns the
  // limit into the amplifier's 3.9 A, read by nothing.
  v.documentation_only();
  v.number("torque_constant_nm_a", p.torque_constant_nm_a, {0.0, 100.0, true, false}, "N m/A",
           "motor side");
  v.number("motor_torque_limit_nm", p.motor_torque_limit_nm, {0.0, 1e3, true, false}, "N m",
           "motor side, both joints");
  check_mass_matrix(v, p);
}

// The PUMA controller's inner loop and command interpretation.
void visit(ParamVisitor& v, ServoParams& p) {
  // 10 Hz .. 100 kHz: one inner tick is one kernel event, 10 us apart at the most.
  v.number("inner_rate_hz", p.inner_rate_hz, Range::closed(10, 1e5), "Hz", "inner joint loop rate");
  // 127 counts x 10 deg/s: 3.5 turns a second, far beyond the PUMA's 1-2 rad/s.
  v.number("velocity_scale_deg_s", p.velocity_scale_deg_s, {0.0, 10.0, true, false}, "deg/s",
           "per command count (signed 8-bit)");
  v.number("encoder_resolution_deg", p.encoder_resolution_deg, Range::closed(1e-6, 10), "deg",
           "joint encoder resolution");
  v.number("kp1_nm_rad", p.kp1_nm_rad, kStiffness, "N m/rad", "PD gain, joint 1");
  v.number("kd1_nms_rad", p.kd1_nms_rad, kDamping, "N m s/rad", "PD gain, joint 1");
  v.number("kp2_nm_rad", p.kp2_nm_rad, kStiffness, "N m/rad", "PD gain, joint 2");
  v.number("kd2_nms_rad", p.kd2_nms_rad, kDamping, "N m s/rad", "PD gain, joint 2");
  v.boolean("gravity_compensation", p.gravity_compensation, "feed gravity torque forward");
}

void visit(ParamVisitor& v, ArmParams& p) {
  v.section("geometry", [&] { visit(v, p.geometry); });
  v.section("dynamics", [&] { visit(v, p.dynamics); });
  v.section("servo", [&] { visit(v, p.servo); });
}

// One obstacle: a prism through the arm's plane.
void visit(ParamVisitor& v, ObstacleParams& p) {
  v.documentation_only();
  v.text("name", p.name, {}, "label in reports");
  v.require("shape");
  v.choice("shape", p.shape, models::kObstacleShapeNames, "outline in the arm's plane");
  v.number("x_m", p.x_m, kCoordinate, "m", "centre x (polygon: offset of its points)");
  v.number("y_m", p.y_m, kCoordinate, "m", "centre y (polygon: offset of its points)");
  v.number("angle_deg", p.angle_deg, Range::closed(-360, 360), "deg", "rotation about z");
  v.number("size_x_m", p.size_x_m, kSize, "m", "box: extent along x");
  v.number("size_y_m", p.size_y_m, kSize, "m", "box: extent along y");
  v.number("radius_m", p.radius_m, kSize, "m", "cylinder radius");
  v.numbers("points_m", p.points_m, kCoordinate, std::nullopt, "m", "polygon: flattened x,y pairs");
  v.number("depth_m", p.depth_m, kSize, "m", "extent along z");
  v.number("albedo", p.albedo, Range::unit_interval(), "", "Lambertian reflectance");
  v.boolean("specular", p.specular, "mirror-like surface");
  if (v.reading() && p.shape == models::ObstacleShape::kPolygon &&
      (p.points_m.size() < 6 || p.points_m.size() % 2 != 0))
    v.error("points_m",
            "expected an even number of coordinates for at least 3 points "
            "(x1, y1, x2, y2, ...) when shape is polygon, got " +
                std::to_string(p.points_m.size()) + " numbers");
  else if (v.reading() && p.shape == models::ObstacleShape::kPolygon)
    check_polygon(v, p);
}

void visit(ParamVisitor& v, WorldParams& p) {
  v.list("obstacles", p.obstacles, [&](ObstacleParams& o) { visit(v, o); });
  v.number("arm_albedo", p.arm_albedo, Range::unit_interval(), "",
           "the links' surface reflectance");
  v.boolean("arm_specular", p.arm_specular, "the links' surface is mirror-like");
}

}  // namespace skinsim::models
