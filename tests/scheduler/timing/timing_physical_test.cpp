// The safety budget and the limits from what is configured (issue 16 part 1, docs/timing.md
// "Limits"): detection and following distances against the optics bench, the approach speed
// against the servo's velocity scale, the stopping distance against a second integrator,
// the seeded misses, and the verdict against a co-simulation oracle on random perturbations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/timing_analysis.h"
#include "skinsim/scheduler/timing_model.h"
#include "skinsim/scheduler/timing_safety.h"

namespace skinsim::scheduler::timing {
namespace {

namespace hw = hardware_models;
const std::string kRoot = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/";

scenario::Scenario load(const std::string& file, const std::vector<std::string>& sets = {}) {
  return scenario::load_scenario_or_throw(kRoot + file, sets);
}

// The constraints of the default model that fail (settling left out where it is not meant).
std::vector<std::string> failing(const scenario::Scenario& sc) {
  const TimingAnalysis a = analyze_timing(sc, scenario_timing_model(sc));
  std::vector<std::string> out;
  for (const auto& c : a.constraints)
    if (!c.pass) out.push_back(c.constraint.name);
  return out;
}

// Settled analog out of the calibration square of `albedo` at `d_m`, through the bench.
hw::ResponseRow bench(const scenario::Scenario& sc, double albedo, double d_m) {
  const hw::OpticsCalibration cal =
      hw::calibrate_optics(sc.hardware, 0, sc.sim.fidelity, sc.sim.seed);
  const hw::Optics optics(sc.hardware.optics, sc.hardware.layout, sc.sim.seed);
  const hw::ReceiverModel rx =
      hw::compile_receiver(cal.receiver, sc.hardware.modules.front(), sc.sim.fidelity);
  hw::BenchTarget t;
  t.distance_m = d_m;
  t.size_m = units::in_to_m(sc.hardware.optics.calibration_size_in);
  t.albedo = albedo;
  return hw::response_curve(sc.hardware, cal, rx, {t}, optics).front();
}

TEST(SensingDistances, ReferenceAtTheCalibratedDistances) {
  const SensingDistances s = sensing_distances(load("reference.yaml"));
  EXPECT_FALSE(s.albedo_from_obstacles);
  // The threshold is the code at 5 in and IC4's gain puts 3 V at 2.5 in (optics calibration):
  // the curve must give them back within one 1/8 in step of the range table.
  EXPECT_NEAR(s.bright.detection_m, units::in_to_m(5.0), units::in_to_m(0.125));
  EXPECT_NEAR(s.bright.following_m, units::in_to_m(2.5), units::in_to_m(0.125));
  EXPECT_EQ(s.dark.detection_m, s.bright.detection_m);
}

TEST(SensingDistances, AlbedoEndsMatchTheOpticsBench) {
  // Two obstacles of albedo 0.3 and 0.8: each end checked by the bench's own response at
  // 2 mm either side of the distance found (codes and volts on the right side of the line).
  const scenario::Scenario sc = load(
      "paper/multi-contact.yaml", {"world.obstacles[0].albedo=0.3", "world.obstacles[1].albedo=0.8",
                                   "world.obstacles[2].albedo=0.8"});
  const SensingDistances s = sensing_distances(sc);
  ASSERT_TRUE(s.albedo_from_obstacles);
  EXPECT_EQ(s.dark.albedo, 0.3);
  EXPECT_EQ(s.bright.albedo, 0.8);
  EXPECT_LT(s.dark.detection_m, s.bright.detection_m);
  EXPECT_LT(s.dark.following_m, s.bright.following_m);
  for (const SensingEnd& e : {s.dark, s.bright}) {
    const double d = 0.002;
    EXPECT_LE(bench(sc, e.albedo, e.detection_m - d).code, s.threshold_code) << e.albedo;
    EXPECT_GT(bench(sc, e.albedo, e.detection_m + d).code, s.threshold_code) << e.albedo;
    EXPECT_LT(bench(sc, e.albedo, e.following_m - d).vout_v, s.reference_adc_v) << e.albedo;
    EXPECT_GT(bench(sc, e.albedo, e.following_m + d).vout_v, s.reference_adc_v) << e.albedo;
  }
}

TEST(SensingDistances, RaisedThresholdAndReferenceMoveTheDistances) {
  const SensingDistances ref = sensing_distances(load("paper/rectangle.yaml"));
  // Objects first seen at about 2 in: the code the bench gives there.
  const int code_2in = bench(load("paper/rectangle.yaml"), 0.8, units::in_to_m(2.0)).code;
  const SensingDistances raised =
      sensing_distances(load("paper/rectangle.yaml", {"controller.senscon.detect_code_threshold=" +
                                                      std::to_string(code_2in)}));
  EXPECT_NEAR(raised.bright.detection_m, units::in_to_m(2.0), units::in_to_m(0.125));
  const SensingDistances nearer =
      sensing_distances(load("paper/rectangle.yaml", {"controller.planner.reference_v=2"}));
  EXPECT_LT(nearer.bright.following_m, ref.bright.following_m - 0.01);
  EXPECT_EQ(nearer.bright.detection_m, ref.bright.detection_m);
}

TEST(ApproachSpeed, UsesTheServosActualVelocityScale) {
  const ApproachSpeed ref = fastest_approach_speed(load("paper/rectangle.yaml"));
  const ApproachSpeed twice =
      fastest_approach_speed(load("paper/rectangle.yaml", {"arm.servo.velocity_scale_deg_s=0.5"}));
  EXPECT_NEAR(twice.speed_m_s / ref.speed_m_s, 2.0, 1e-12);
  // Planner and servo both at 0.5 deg/s per count: the same speed but for the rounding term
  // (40 + 0.5 sqrt2 counts x 0.5 against 80 + 0.5 sqrt2 counts x 0.25).
  const ApproachSpeed both = fastest_approach_speed(
      load("paper/rectangle.yaml",
           {"arm.servo.velocity_scale_deg_s=0.5", "controller.planner.velocity_scale_deg_s=0.5"}));
  EXPECT_NEAR(both.joint_speed_rad_s / ref.joint_speed_rad_s,
              (40 + 0.5 * std::sqrt(2.0)) * 0.5 / ((80 + 0.5 * std::sqrt(2.0)) * 0.25), 1e-12);
}

TEST(ServoStop, AgreesWithTheCvodeIntegratorAndGrowsWithSpeed) {
  // The run's fixed-step RK4 against CVODE (a second integration of the same model).
  const scenario::Scenario rk4 = load("paper/rectangle.yaml");
  const scenario::Scenario cv = load("paper/rectangle.yaml", {"sim.arm_rk4_substeps=0"});
  const models::JointAngles q0{units::deg_to_rad(-30), units::deg_to_rad(-30)};
  const StopCase a = simulate_stop(rk4, q0, 1, 1), b = simulate_stop(cv, q0, 1, 1);
  EXPECT_GT(a.lag_rad, 0);
  EXPECT_NEAR(a.lag_rad, b.lag_rad, 0.02 * b.lag_rad);
  EXPECT_NEAR(a.travel_rad, b.travel_rad, 0.02 * b.travel_rad);
  // The arm goes on after the reference stops, and no further than the lag beyond it:
  // the PD loop brings it onto the frozen reference without overshoot (overdamped gains).
  EXPECT_GT(a.travel_rad, 0.5 * a.lag_rad);
  EXPECT_LT(a.travel_rad, 1.05 * a.lag_rad);
  // At steady speed on joint 1 alone the PD torque Kp e balances the friction (gravity is
  // compensated, Kd acts on v - omega = 0): e = (Coulomb + viscous x omega) / Kp, at the
  // servo's velocity scale and at twice it.
  for (const char* scale : {"0.25", "0.5"}) {
    const scenario::Scenario sc =
        load("paper/rectangle.yaml", {std::string("arm.servo.velocity_scale_deg_s=") + scale});
    const auto& d = sc.arm.dynamics;
    const double omega = units::deg_to_rad(80 * sc.arm.servo.velocity_scale_deg_s);
    const double expected = (d.coulomb1_pos_nm + d.viscous1_nms * omega) / sc.arm.servo.kp1_nm_rad;
    const StopCase c = simulate_stop(sc, {units::deg_to_rad(-30), 0.0}, 1, 0);
    EXPECT_NEAR(c.lag_rad, expected, 0.03 * expected) << scale;
  }
}

TEST(Limits, DesignScenariosRaiseNoAlarm) {
  for (const char* f :
       {"reference.yaml", "paper/rectangle.yaml", "paper/rectangle-kp25.yaml", "paper/c-shape.yaml",
        "paper/unreachable.yaml", "paper/multi-contact.yaml", "faults/motion.yaml"})
    EXPECT_TRUE(failing(load(f)).empty()) << f << ": " << failing(load(f)).front();
  // The fault campaign's base (studies/faults-campaign.yaml).
  EXPECT_TRUE(failing(load("paper/rectangle.yaml", {"sim.max_time=60 s", "host.leg_timeout=40 s"}))
                  .empty());
}

TEST(Limits, SeededMissesAreFindings) {
  const int code_2in = bench(load("paper/rectangle.yaml"), 0.8, units::in_to_m(2.0)).code;
  struct Miss {
    std::string set, constraint;
  };
  const std::vector<Miss> misses = {
      {"computers.puma.period=60 ms", "reaction_obstacle_to_motion"},
      {"computers.planner.period=40 ms", "planner_step_deadline"},
      {"controller.senscon.detect_code_threshold=" + std::to_string(code_2in),
       "reaction_obstacle_to_motion"},
      {"controller.planner.reference_v=2", "reaction_obstacle_to_motion"},
      {"arm.servo.velocity_scale_deg_s=0.5", "reaction_obstacle_to_motion"},
      {"controller.planner.max_record_age_s=0.02", "sensor_data_age"},
  };
  for (const auto& m : misses) {
    const std::vector<std::string> f = failing(load("paper/rectangle.yaml", {m.set}));
    EXPECT_NE(std::find(f.begin(), f.end(), m.constraint), f.end()) << m.set;
  }
  // The planner at 40 ms also breaks the reaction budget.
  const auto p40 = failing(load("paper/rectangle.yaml", {"computers.planner.period=40 ms"}));
  EXPECT_NE(std::find(p40.begin(), p40.end(), "reaction_obstacle_to_motion"), p40.end());
}

TEST(Limits, SmallerFollowingDistanceShrinksTheBudget) {
  double last = 1e9;
  for (const char* v : {"3", "2.6", "2.2"}) {
    const scenario::Scenario sc =
        load("paper/rectangle.yaml", {std::string("controller.planner.reference_v=") + v});
    const SafetyBudget b = safety_budget(sc);
    EXPECT_LT(b.margin_m, last) << v;
    last = b.margin_m;
  }
}

// Random perturbations of the parameters the seeded misses change, each judged by the
// analysis and by an oracle that knows nothing of it: the co-simulation of the rectangle
// experiment's first leg (approach, hit, following), its true minimum clearance against the
// clearance the run must keep. The analysis is a worst-case bound, so it must never pass a
// case the oracle fails (soundness); where it fails a case the oracle passes it is
// conservative, counted and printed.
TEST(Limits, VerdictAgreesWithACosimulationOracle) {
  Rng rng(20261225, "timing-physical-oracle");
  const int n = 10;
  int agree = 0, conservative = 0, unsound = 0;
  for (int i = 0; i < n; ++i) {
    char buf[6][96];
    std::snprintf(buf[0], sizeof buf[0], "computers.puma.period=%.1f ms", rng.uniform(30, 75));
    std::snprintf(buf[1], sizeof buf[1], "computers.planner.period=%.2f ms", rng.uniform(1.6, 45));
    std::snprintf(buf[2], sizeof buf[2], "arm.servo.velocity_scale_deg_s=%.3f",
                  rng.uniform(0.15, 0.55));
    std::snprintf(buf[3], sizeof buf[3], "controller.planner.reference_v=%.2f",
                  rng.uniform(2.2, 3.6));
    std::snprintf(buf[4], sizeof buf[4], "controller.senscon.detect_code_threshold=%d",
                  rng.uniform(0, 1) < 0.5 ? 0 : static_cast<int>(rng.uniform(170, 235)));
    std::snprintf(buf[5], sizeof buf[5], "sim.max_time=8 s");
    const std::vector<std::string> sets(std::begin(buf), std::end(buf));
    const scenario::Scenario sc = load("paper/rectangle.yaml", sets);
    const TimingAnalysis a = analyze_timing(sc, scenario_timing_model(sc));
    bool analysis_pass = true;
    for (const auto& c : a.constraints)
      if (c.constraint.kind != ConstraintKind::kSettling) analysis_pass = analysis_pass && c.pass;
    const CosimResult r = run_cosimulation(sc, {}, nullptr);
    const bool oracle_pass = r.contact_count == 0 && r.min_clearance_m >= a.budget.clearance_m;
    std::printf(
        "case %d: %s | %s | %s | %s | %s: analysis %s, run min clearance %.1f mm "
        "(needs %.1f): %s\n",
        i, buf[0], buf[1], buf[2], buf[3], buf[4], analysis_pass ? "pass" : "fail",
        r.min_clearance_m * 1e3, a.budget.clearance_m * 1e3, oracle_pass ? "pass" : "fail");
    agree += analysis_pass == oracle_pass;
    conservative += !analysis_pass && oracle_pass;
    unsound += analysis_pass && !oracle_pass;
  }
  std::printf("agreement %d of %d; conservative %d; unsound %d\n", agree, n, conservative, unsound);
  EXPECT_EQ(unsound, 0);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
