// Check 5: the planner's model of the arm (controller.planner: assumed lengths, widths,
// joint limits, torus, beam half angle, velocity per command count) against the arm and
// skin it drives (arm.geometry, arm.servo, hardware.layout). The controller holds its own
// copy, as its engineers would (controller_params.h); any difference is a modelling
// decision the check surfaces, so the values are compared to 1e-9 relative.
#include <cmath>
#include <cstdio>
#include <string>

#include "skinsim/checks/consistency.h"

namespace skinsim::checks {
namespace {

bool differs(double a, double b) { return std::fabs(a - b) > 1e-9 * std::fmax(std::fabs(b), 1.0); }

Finding mismatch(const std::string& key, const std::string& arm_key, double planned, double actual,
                 const std::string& unit, const std::string& what) {
  Finding f;
  f.id = "planner.geometry-mismatch";
  f.component = "controller.planner." + key;
  f.values = {{"planner", planned, unit}, {"arm", actual, unit}};
  char b[240];
  std::snprintf(b, sizeof b, "the planner assumes %s %.6g %s but the arm's (%s) is %.6g %s",
                what.c_str(), planned, unit.c_str(), arm_key.c_str(), actual, unit.c_str());
  f.message = b;
  return f;
}

}  // namespace

std::vector<Finding> check_planner_model(const scenario::Scenario& s) {
  const auto& p = s.controller.planner;
  const auto& g = s.arm.geometry;
  std::vector<Finding> out;
  struct Pair {
    const char *key, *arm_key;
    double planned, actual;
    const char *unit, *what;
  };
  const Pair lengths[] = {
      {"l1_m", "arm.geometry.l1_m", p.l1_m, g.l1_m, "m", "a shoulder-to-elbow length of"},
      {"l2_m", "arm.geometry.l2_m", p.l2_m, g.l2_m, "m", "an elbow-to-wrist length of"},
      {"elbow_tail_m", "arm.geometry.elbow_tail_m", p.elbow_tail_m, g.elbow_tail_m, "m",
       "an elbow tail of"},
      {"upper_width_m", "arm.geometry.upper_width_m", p.upper_width_m, g.upper_width_m, "m",
       "an upper-arm width of"},
      {"fore_width_m", "arm.geometry.fore_width_m", p.fore_width_m, g.fore_width_m, "m",
       "a forearm width of"},
      {"beam_half_angle_deg", "hardware.layout.beam_half_angle_deg", p.beam_half_angle_deg,
       s.hardware.layout.beam_half_angle_deg, "deg", "a beam half angle of"}};
  for (const Pair& c : lengths)
    if (differs(c.planned, c.actual))
      out.push_back(mismatch(c.key, c.arm_key, c.planned, c.actual, c.unit, c.what));
  // A torus planner ignores its limits; it matches only an arm whose joints turn all round.
  const bool arm_unlimited =
      g.theta1_max_deg - g.theta1_min_deg >= 360.0 && g.theta2_max_deg - g.theta2_min_deg >= 360.0;
  if (p.torus != arm_unlimited) {
    Finding f;
    f.id = "planner.geometry-mismatch";
    f.component = "controller.planner.torus";
    f.values = {{"planner_torus", p.torus ? 1.0 : 0.0, ""},
                {"arm_theta1_range", g.theta1_max_deg - g.theta1_min_deg, "deg"},
                {"arm_theta2_range", g.theta2_max_deg - g.theta2_min_deg, "deg"}};
    f.message = p.torus ? "the planner assumes unlimited joints (a torus) but the arm's joints are "
                          "limited: it may plan through a limit the arm stops at"
                        : "the planner assumes joint limits but the arm's joints turn all round";
    out.push_back(std::move(f));
  }
  if (!p.torus) {
    const Pair limits[] = {{"theta1_min_deg", "arm.geometry.theta1_min_deg", p.theta1_min_deg,
                            g.theta1_min_deg, "deg", "a shoulder lower limit of"},
                           {"theta1_max_deg", "arm.geometry.theta1_max_deg", p.theta1_max_deg,
                            g.theta1_max_deg, "deg", "a shoulder upper limit of"},
                           {"theta2_min_deg", "arm.geometry.theta2_min_deg", p.theta2_min_deg,
                            g.theta2_min_deg, "deg", "an elbow lower limit of"},
                           {"theta2_max_deg", "arm.geometry.theta2_max_deg", p.theta2_max_deg,
                            g.theta2_max_deg, "deg", "an elbow upper limit of"}};
    for (const Pair& c : limits)
      if (differs(c.planned, c.actual))
        out.push_back(mismatch(c.key, c.arm_key, c.planned, c.actual, c.unit, c.what));
  }
  const double planned = p.velocity_scale_deg_s, actual = s.arm.servo.velocity_scale_deg_s;
  if (differs(planned, actual)) {
    Finding f;
    f.id = "planner.velocity-scale-mismatch";
    f.component = "controller.planner.velocity_scale_deg_s";
    f.values = {{"planner", planned, "deg/s"},
                {"servo", actual, "deg/s"},
                {"speed_ratio", actual / planned, ""}};
    char b[240];
    std::snprintf(b, sizeof b,
                  "the planner sizes its command bytes for %.6g deg/s per count but the servo "
                  "(arm.servo.velocity_scale_deg_s) moves %.6g deg/s per count: the arm moves "
                  "%.3g times as fast as planned",
                  planned, actual, actual / planned);
    f.message = b;
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace skinsim::checks
