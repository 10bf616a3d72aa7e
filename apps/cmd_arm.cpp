// `skinsim arm SCENARIO --theta1-deg A --theta2-deg B`: kinematics and dynamics of the
// scenario's arm at one pose, as JSON (positions m, mass matrix kg m^2, torques N m), so
// the model can be checked against the published PUMA 560 numbers (the PUMA joint angles
// of the pose are printed too).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.h"
#include "scenario_options.h"
#include "skinsim/core/units.h"
#include "skinsim/models/arm_dynamics.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/traces/json_io.h"

namespace skinsim::apps {
namespace {

struct ArmOptions {
  ScenarioOptions scenario;
  double theta1_deg = 0.0, theta2_deg = 0.0;
};

// A 2-vector as a JSON array.
nlohmann::json vec(const Eigen::Vector2d& v) { return nlohmann::json::array({v(0), v(1)}); }

// A 2x2 matrix as a JSON array of rows.
nlohmann::json mat(const Eigen::Matrix2d& m) {
  return nlohmann::json::array({{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}});
}

// Builds the JSON report of the arm at the requested pose.
nlohmann::json arm_report(const models::ArmParams& p, double theta1_deg, double theta2_deg) {
  const models::ArmKinematics kin(p.geometry);
  const models::ArmDynamics dyn(p.dynamics, p.geometry);
  const models::JointAngles q = models::from_degrees(theta1_deg, theta2_deg);
  const auto puma = models::to_puma_q(q, p.geometry);
  nlohmann::json j;
  j["theta_deg"] = {theta1_deg, theta2_deg};
  j["puma_q_deg"] = {{"q2", units::rad_to_deg(puma[0])}, {"q3", units::rad_to_deg(puma[1])}};
  j["elbow_m"] = vec(kin.elbow(q));
  j["wrist_m"] = vec(kin.wrist(q));
  j["elbow_tail_m"] = vec(kin.elbow_tail(q));
  j["wrist_jacobian_m_per_rad"] = mat(kin.wrist_jacobian(q));
  j["within_limits"] = kin.within_limits(q);
  j["rotor_set"] = name_of(models::kRotorSetNames, p.dynamics.rotor_set);
  j["mass_matrix_kgm2"] = mat(dyn.mass_matrix(q));
  j["gravity_torque_nm"] = vec(dyn.gravity(q));
  j["torque_limit_nm"] = vec(dyn.torque_limit());
  return j;
}

// Registers the options and the callback of `skinsim arm`.
void setup_arm(CLI::App& sub, CommandContext& ctx) {
  auto opts = std::make_shared<ArmOptions>();
  add_scenario_options(sub, opts->scenario);
  sub.add_option("--theta1-deg", opts->theta1_deg, "Upper-arm angle above horizontal, deg")
      ->required();
  sub.add_option("--theta2-deg", opts->theta2_deg,
                 "Forearm (elbow->wrist line) angle relative to the upper arm, deg")
      ->required();
  sub.callback([&ctx, opts] {
    const scenario::Scenario s = load_from_options(opts->scenario);
    std::cout << traces::json_text(arm_report(s.arm, opts->theta1_deg, opts->theta2_deg));
    ctx.exit_code = kOk;
  });
}

const bool registered = register_command(
    {"arm", "Kinematics and dynamics of the arm at one pose, as JSON", &setup_arm});

}  // namespace
}  // namespace skinsim::apps
