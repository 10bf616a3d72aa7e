// Every scenario key changes a run or a command's output, or is refused (issue 16 part 2):
// the probe of one key. For each key of the schema (scenario::schema_keys of a few base
// scenarios, so list elements are covered too) it loads the base with the key perturbed
// within its declared range (and, for a key that only matters in some setting, the context
// that makes it matter: bundle = rings for bundle_rings), observes what reads the key and
// compares with the unperturbed base (same context):
//   - a run: the trace hash of a 1 s co-simulation (traces::trace_sha256);
//   - timing.*: the timing analysis (bounds and derivations), then one short verification;
//   - interference.*: the interference bench's metrics;
//   - expect.*: the run's verdict (run_summary.h), for timing_pass `skinsim timing`'s exit;
//   - a key a run does not read: the receiver bench's calibration (`skinsim receiver`),
//     the consistency checks (`skinsim check`).
// A key is kChanged when some perturbation changed one of those, kRefused when every
// perturbation was refused at load, kDocumentationOnly when the schema marks it.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "skinsim/checks/consistency.h"
#include "skinsim/core/error.h"
#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/report/run_summary.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scenario/schema.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/timing_analysis.h"
#include "skinsim/scheduler/timing_model.h"
#include "skinsim/scheduler/timing_safety.h"
#include "skinsim/scheduler/timing_verify.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::apps::test {

namespace fs = std::filesystem;

// What the probe of one key found.
enum class KeyEffect {
  kChanged,            // a perturbation changed what reads it
  kRefused,            // every perturbation within its range was refused at load
  kDocumentationOnly,  // marked in the schema: nothing reads it
  kUnchanged,          // a perturbation loaded and changed nothing: a dead key
};

inline const char* key_effect_name(KeyEffect e) {
  switch (e) {
    case KeyEffect::kChanged:
      return "changed";
    case KeyEffect::kRefused:
      return "refused";
    case KeyEffect::kDocumentationOnly:
      return "documentation only";
    case KeyEffect::kUnchanged:
      return "UNCHANGED";
  }
  return "?";
}

struct KeyProbe {
  std::string key;
  KeyEffect effect = KeyEffect::kUnchanged;
  std::string base;      // the base scenario it was probed on
  std::string value;     // the perturbation that changed it (or the last one tried)
  std::string observer;  // what changed: "run", "timing analysis", "bench", ...
  std::string detail;    // refusals, values tried
};

// ---- Base scenarios -------------------------------------------------------------------

// A box above the forearm and a target that rotates the arm into it (faults/motion.yaml):
// the arm meets the box at 0.39 s and follows it; module 2's pairs 7-10 see it.
inline const char* kMotionYaml = R"(name: "key-effects"
world:
  obstacles:
    - {name: "box", shape: "box", x_m: 0.6, y_m: 0.25, size_x_m: 0.2, size_y_m: 0.1}
host:
  targets:
    - {theta1_deg: 40, theta2_deg: 0}
sim:
  max_time: 1 s
interference:
  settle: 2 ms
  duration: 6 ms
)";

// The base scenarios by name (YAML text).
inline const std::map<std::string, std::string>& key_effect_bases() {
  static const std::map<std::string, std::string> bases = [] {
    std::map<std::string, std::string> b;
    b["motion"] = kMotionYaml;
    // A first leg that ends at once, so the pause before the next one shows.
    b["two-legs"] = R"(name: "key-effects-two-legs"
world:
  obstacles:
    - {name: "box", shape: "box", x_m: 0.6, y_m: 0.25, size_x_m: 0.2, size_y_m: 0.1}
host:
  targets:
    - {theta1_deg: 1, theta2_deg: 0}
    - {theta1_deg: 40, theta2_deg: 0}
sim:
  max_time: 1 s
)";
    // Along both joint limits (sensed within 4 deg), no obstacle.
    b["limit"] = R"(name: "key-effects-limit"
host:
  start_theta1_deg: 100
  start_theta2_deg: 126
  targets:
    - {theta1_deg: 107, theta2_deg: 132}
sim:
  max_time: 1 s
)";
    // The paper's rectangle, first leg: hit at 1.7 s, leave at 9.1 s, reached at 11 s.
    const std::string box =
        "world:\n  obstacles:\n    - {name: \"box\", shape: \"box\", x_m: 0.50, y_m: 0.58, "
        "size_x_m: 0.14, size_y_m: 0.14, depth_m: 0.5, albedo: 0.8}\n";
    b["rectangle"] = "name: \"key-effects-rectangle\"\n" + box +
                     "host:\n  targets:\n    - {theta1_deg: 70, theta2_deg: 70}\n"
                     "sim:\n  max_time: 11.5 s\n";
    // The paper's unreachable target: back at H at 24.1 s.
    b["unreachable"] = "name: \"key-effects-unreachable\"\n" + box +
                       "host:\n  targets:\n    - {theta1_deg: 31, theta2_deg: 18}\n"
                       "  allow_target_in_obstacle: true\nsim:\n  max_time: 25 s\n";
    // A corridor along the theta1 = 110 deg limit (scenarios/worlds/limit-corridor.yaml):
    // following from 3.3 s to 17.1 s, the limit sensed on the way.
    b["corridor"] = R"(name: "key-effects-corridor"
world:
  obstacles:
    - {name: "o0", shape: "cylinder", x_m: 0.0127, y_m: -0.4495, radius_m: 0.0654, depth_m: 0.5, albedo: 0.8}
    - {name: "o1", shape: "polygon", x_m: 0.4635, y_m: -0.0271, angle_deg: 181.62,
       points_m: [0.1427, 0.0709, -0.1222, 0.0912, -0.0653, -0.1217, 0.0836, -0.1147], depth_m: 0.5, albedo: 0.8}
    - {name: "o2", shape: "box", x_m: 0.1413, y_m: 0.4604, angle_deg: 0, size_x_m: 0.0414, size_y_m: 0.3342, depth_m: 0.5, albedo: 0.8}
host:
  start_theta1_deg: 102
  start_theta2_deg: -21
  targets:
    - {theta1_deg: 104, theta2_deg: 131}
sim:
  max_time: 17.5 s
)";
    // One fault of every kind, on the pairs that see the box; but vco_drift, whose offset
    // changes nothing in a run (no light between modules: docs/faults.md).
    b["faults"] = std::string(kMotionYaml) + R"(faults:
  - {kind: dead_led, module: 2, pair: 8, from: 0.3 s, until: 0.8 s}
  - {kind: dead_detector, module: 2, pair: 9, from: 0.3 s, until: 0.8 s}
  - {kind: degraded_led, module: 2, pair: 10, factor: 0.5, from: 0.3 s, until: 0.8 s}
  - {kind: adc_bit_stuck, bit: 0, value: 1, from: 0.3 s, until: 0.8 s}
  - {kind: adc_bit_flip, bit: 1, from: 0.5 s, until: 0.6 s}
  - {kind: planner_step_skipped, from: 0.5 s, until: 0.52 s}
  - {kind: planner_step_late, delay: 1 ms, from: 0.6 s, until: 0.62 s}
  - {kind: servo_command_dropped, from: 0.7 s, until: 0.75 s}
  - {kind: servo_command_duplicated, from: 0.8 s, until: 0.85 s}
  - {kind: detector_blinded, module: 2, pair: 11, ambient_a: 1e-5, ripple_a: 1e-6, from: 0.3 s, until: 0.8 s}
  - {kind: select_bit_stuck, bit: 1, value: 1, from: 0.9 s, until: 0.92 s}
  - {kind: clock_drift, computer: planner, drift_ppm: 5000, from: 0.3 s, until: 0.9 s}
  - {kind: module_reset, module: 2, from: 0.95 s, until: 0.97 s}
)";
    // The default timing section spelled out, so its keys exist.
    scenario::Scenario sc =
        scenario::load_scenario_from_string(kMotionYaml, "motion.yaml").scenario;
    sc.timing =
        scheduler::timing::default_timing_params(sc, scheduler::timing::reaction_budget(sc));
    b["timing"] = scenario::to_yaml(sc);
    return b;
  }();
  return bases;
}

// ---- Which base and context a key is probed in --------------------------------------------

// The base of a key and the sets that make it matter (applied to the base and to the
// perturbed scenario alike), and perturbations to try before the generic ones.
struct KeySetting {
  std::string base = "motion";
  std::vector<std::string> context;
  std::vector<std::string> values;
};

// True when `path` matches `pattern`, where "[*]" in the pattern matches any index.
inline bool key_matches(const std::string& pattern, const std::string& path) {
  std::size_t i = 0, j = 0;
  while (i < pattern.size() && j < path.size()) {
    if (pattern.compare(i, 3, "[*]") == 0 && path[j] == '[') {
      const std::size_t close = path.find(']', j);
      if (close == std::string::npos) return false;
      i += 3;
      j = close + 1;
      continue;
    }
    if (pattern[i] != path[j]) return false;
    ++i;
    ++j;
  }
  return i == pattern.size() && j == path.size();
}

// Every pair once as a custom poll order: pair-major or module-major.
inline std::string order(bool pair_major) {
  std::string o = "[";
  for (int a = 0; a < (pair_major ? 16 : 5); ++a)
    for (int b = 0; b < (pair_major ? 5 : 16); ++b)
      o += (o.size() > 1 ? "," : "") + std::to_string(pair_major ? b : a) + "," +
           std::to_string(pair_major ? a : b);
  return o + "]";
}

inline KeySetting key_setting(const std::string& path) {
  // The engineers' own range table (white paper: codes rise with the distance).
  static const std::vector<std::string> table = {
      "controller.senscon.calibration_code=[100,140,153,200,250]",
      "controller.senscon.calibration_distance_m=[0.01,0.03,0.0635,0.127,0.2]"};
  // Exact settings, first match wins.
  static const std::vector<std::pair<std::string, KeySetting>> settings = {
      // Conditional keys, in the setting that reads them.
      {"arm.dynamics.rotor1_armstrong_kgm2",
       {"motion", {"arm.dynamics.rotor_set=armstrong1986"}, {}}},
      {"arm.dynamics.rotor2_armstrong_kgm2",
       {"motion", {"arm.dynamics.rotor_set=armstrong1986"}, {}}},
      {"arm.dynamics.rotor1_kgm2", {"motion", {}, {}}},
      {"hardware.optics.bundle_rings", {"motion", {"hardware.optics.bundle=rings"}, {}}},
      {"hardware.optics.responsivity_a", {"motion", {}, {"1e-9", "3e-9"}}},
      {"hardware.receiver.out_gain", {"motion", {}, {"100", "130"}}},
      // Only circuit runs read the integrator (the tables and the calibration are CVODE's).
      {"hardware.receiver.circuit_solver", {"motion", {"sim.fidelity=circuit"}, {"cvode"}}},
      {"hardware.receiver.nominal_photocurrent_a", {"motion", {}, {"1e-7", "3e-7"}}},
      {"hardware.layout.standoff_m", {"motion", {}, {"0.003"}}},
      {"controller.senscon.custom_order",
       {"motion",
        {"controller.senscon.poll_order=custom", "controller.senscon.custom_order=" + order(true)},
        {order(false)}}},
      {"controller.senscon.calibration_code", {"motion", table, {"[100,140,160,200,250]"}}},
      {"controller.senscon.calibration_distance_m",
       {"motion", table, {"[0.01,0.03,0.07,0.127,0.2]"}}},
      {"controller.senscon.detect_code_threshold", {"motion", {}, {"200", "230"}}},
      // The detection threshold the engineers' own table puts at this distance (a measured
      // table puts it at the optics' detection distance).
      {"controller.senscon.detect_distance_m", {"motion", table, {"0.09", "0.07"}}},
      // Obstacles: the keys of the other shapes, in those shapes.
      {"world.obstacles[*].depth_m", {"motion", {}, {"0.02"}}},
      {"world.obstacles[*].radius_m",
       {"motion", {"world.obstacles[0].shape=cylinder"}, {"0.07", "0.04"}}},
      {"world.obstacles[*].points_m",
       {"motion",
        {"world.obstacles[0].shape=polygon",
         "world.obstacles[0].points_m=[-0.1,-0.05,0.1,-0.05,0.1,0.05,-0.1,0.05]"},
        {"[-0.1,-0.05,0.1,-0.05,0.1,0.06,-0.1,0.05]"}}},
      {"hardware.optics.specular_tolerance_deg",
       {"motion", {"world.obstacles[0].specular=true"}, {"10", "30"}}},
      // The planner's rules that act in following, leaving and reaching: the paper's legs.
      {"controller.planner.target_tolerance_deg", {"rectangle", {}, {}}},
      {"controller.planner.mline_tolerance_deg", {"rectangle", {}, {}}},
      {"controller.planner.max_rotation_deg", {"rectangle", {}, {"5", "2"}}},
      {"controller.planner.stop_radius_deg", {"rectangle", {}, {}}},
      {"controller.planner.lost_contact_turn_rate", {"rectangle", {}, {}}},
      {"controller.planner.max_record_age_s", {"rectangle", {}, {"0.02", "0.01"}}},
      {"controller.planner.target_capture_deg", {"rectangle", {}, {}}},
      {"controller.planner.veto_lookahead_v", {"rectangle", {}, {}}},
      {"controller.planner.follow_continuity_deg", {"rectangle", {}, {"10", "0"}}},
      {"controller.planner.crossing_tolerance", {"rectangle", {}, {}}},
      {"controller.planner.self_view_range_m", {"rectangle", {}, {"0.05", "0.02"}}},
      {"controller.planner.hit_return_tolerance_deg", {"unreachable", {}, {}}},
      {"controller.planner.hit_return_window_deg", {"unreachable", {}, {}}},
      {"host.targets[*].theta1_deg", {"two-legs", {}, {"2"}}},
      // Joint limits and what follows them: near both limits.
      {"arm.geometry.theta1_max_deg",
       {"limit", {"controller.planner.theta1_max_deg=114"}, {"108"}}},
      {"arm.geometry.theta2_max_deg",
       {"limit", {"controller.planner.theta2_max_deg=139"}, {"133"}}},
      {"arm.geometry.theta1_min_deg", {"limit", {}, {"99"}}},
      {"arm.geometry.theta2_min_deg", {"limit", {}, {"125"}}},
      {"controller.planner.theta1_min_deg", {"limit", {}, {"95", "99"}}},
      {"controller.planner.theta2_min_deg", {"limit", {}, {"120", "125"}}},
      {"controller.planner.theta1_max_deg", {"limit", {}, {"112", "120"}}},
      {"controller.planner.theta2_max_deg", {"limit", {}, {"137", "145"}}},
      {"controller.planner.torus", {"limit", {}, {}}},
      {"controller.planner.limit_sense_deg", {"corridor", {}, {}}},
      {"controller.planner.limit_follow_deg", {"corridor", {}, {}}},
      // The host and the run's length.
      {"host.leg_timeout", {"motion", {}, {"0.5"}}},
      {"host.abort_at", {"motion", {}, {"0.5"}}},
      // It only decides whether a target in an obstacle loads: false refuses the paper's.
      {"host.allow_target_in_obstacle", {"unreachable", {}, {}}},
      {"sim.leg_settle", {"two-legs", {}, {"0.2"}}},
      {"computers.senscon.period", {"motion", {}, {"0.025"}}},
      {"expect.leg_results", {"motion", {}, {"[reached]"}}},
      {"expect.min_clearance_m", {"motion", {}, {"0.06"}}},
      // The interference bench: its own signals and the light, in the setting that reads them.
      // A square smaller than the spot (a larger one gives the same light whatever its size).
      {"interference.victim_signal.target_size_in",
       {"motion", {"interference.victim_signal.source=target"}, {"0.5"}}},
      {"interference.aggressor_signal.target_size_in",
       {"motion", {"interference.aggressor_signal.source=target"}, {"0.5"}}},
      {"interference.victim_signal.target_*",
       {"motion", {"interference.victim_signal.source=target"}, {}}},
      {"interference.aggressor_signal.target_*",
       {"motion", {"interference.aggressor_signal.source=target"}, {}}},
      {"interference.victim_signal.photocurrent_a",
       {"motion", {"interference.victim_signal.source=photocurrent"}, {"1e-7"}}},
      {"interference.aggressor_signal.photocurrent_a",
       {"motion", {"interference.aggressor_signal.source=photocurrent"}, {"1e-7"}}},
      {"interference.foreign_photocurrent_a",
       {"motion", {"interference.coupling=photocurrent"}, {"1e-7"}}},
      {"interference.victim_pair", {"motion", {}, {"3", "2"}}},
      {"interference.aggressor_pair", {"motion", {}, {"13", "12"}}},
      {"interference.df_hz", {"motion", {}, {"200"}}},
      {"interference.aggressor_phase_cycles", {"motion", {}, {"0.25"}}},
      {"interference.theta1_deg", {"motion", {}, {"10"}}},
  };
  for (const auto& [pattern, setting] : settings) {
    const std::size_t star = pattern.find('*');
    const bool prefix = star != std::string::npos && star + 1 == pattern.size() &&
                        pattern.find("[*]") == std::string::npos;
    if (prefix ? path.rfind(pattern.substr(0, star), 0) == 0 : key_matches(pattern, path))
      return setting;
  }
  KeySetting s;
  if (path.rfind("faults", 0) == 0) s.base = "faults";
  if (path.rfind("timing.", 0) == 0) s.base = "timing";
  // Zero-valued keys whose generic perturbations would not move them far enough.
  if (key_matches("computers.*.phase", path) || path.find(".phase") != std::string::npos)
    s.values = {"0.0007", "0.003"};
  if (path.find("drift_ppm") != std::string::npos) s.values = {"2000", "-2000"};
  if (key_matches("hardware.modules[*].phase0", path)) s.values = {"0.25", "0.5"};
  return s;
}

// ---- Perturbations -----------------------------------------------------------------------

inline bool within(const scenario::Range& r, double x) {
  if (!std::isfinite(x)) return false;
  if (r.min && (r.min_exclusive ? x <= *r.min : x < *r.min)) return false;
  if (r.max && (r.max_exclusive ? x >= *r.max : x > *r.max)) return false;
  return true;
}

inline std::string number_text(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.15g", x);
  return b;
}

// Generic perturbations of a key within its range, nearest first.
inline std::vector<std::string> perturbations(const scenario::SchemaKey& k) {
  std::vector<std::string> out;
  const double v = k.number;
  if (k.type == "boolean") return {v != 0 ? "false" : "true"};
  if (k.type == "text") {
    for (const auto& c : k.choices)
      if (c != k.text) out.push_back(c);
    if (k.choices.empty()) out.push_back(k.text + "-x");
    return out;
  }
  if (k.type == "texts") return {"[]", "[planner_step]"};
  if (k.type == "numbers") return {"[]", "[0.5]"};
  if (k.type == "integer") {
    for (double x : {v + 1, v - 1, v + 4, v * 2})
      if (within(k.range, x)) out.push_back(number_text(x));
    return out;
  }
  // number, duration (seconds; printed in ns for durations so they stay exact)
  std::vector<double> xs;
  if (v != 0)
    xs = {v * 1.25, v * 0.8, v * 2, v * 0.5, v * 4, v * 0.25, -v};
  else
    xs = {0.1, 0.01, 1, 1e-3, 1e-6};
  for (double x : xs) {
    if (!within(k.range, x)) continue;
    if (k.type == "duration") {
      const long long ns = std::llround(x * 1e9);
      if (ns <= 0 && x > 0) continue;
      out.push_back(std::to_string(ns) + " ns");
    } else {
      out.push_back(number_text(x));
    }
  }
  return out;
}

// ---- Observers ---------------------------------------------------------------------------

inline std::string run_observation(const scenario::Scenario& s, const fs::path& work) {
  static std::mutex m;
  static int counter = 0;
  int n;
  {
    std::lock_guard<std::mutex> lock(m);
    n = counter++;
  }
  const fs::path dir = work / ("run-" + std::to_string(n));
  traces::OutputDir out(dir, traces::run_output_rule(true));
  const scheduler::CosimResult r = scheduler::run_cosimulation(s, {}, &out);
  const std::string h = traces::trace_sha256(out.staging());
  out.discard();
  return h + " " + std::string(scenario::to_string(r.result)) + " " + r.status.message;
}

inline std::string timing_observation(const scenario::Scenario& s) {
  namespace t = scheduler::timing;
  const t::TimingModel m = t::scenario_timing_model(s);
  const t::TimingAnalysis a = t::analyze_timing(s, m, {100, 1});
  std::ostringstream o;
  o.precision(17);
  for (const auto& c : a.constraints)
    o << c.constraint.name << " " << c.analytic << " " << c.limit << " " << c.pass << "\n"
      << c.derivation << "\n";
  for (const auto& tb : a.tasks)
    o << tb.task << " " << tb.response.best.count_ns() << " " << tb.response.worst.count_ns() << " "
      << tb.latency.worst.count_ns() << " " << tb.read_window.worst.count_ns() << "\n";
  return o.str();
}

inline std::string verify_observation(const scenario::Scenario& s, const fs::path& work) {
  namespace t = scheduler::timing;
  t::VerifyOptions o;
  o.runs = 1;
  o.sim_time = SimTime::ms(600);
  o.threads = 1;
  o.work_dir = work;
  const t::Verification v = t::verify_timing(s, o);
  std::ostringstream out;
  out.precision(17);
  for (const auto& c : v.verdicts)
    out << c.analysis.constraint.name << " " << c.observed << " " << c.occurrences << " " << c.pass
        << "\n";
  return out.str();
}

inline std::string bench_observation(const scenario::Scenario& s) {
  namespace hw = hardware_models;
  const hw::InterferenceResult r =
      hw::run_interference(s.interference, s.hardware, s.arm, s.world, s.sim.seed);
  const hw::InterferenceMetrics m = hw::interference_metrics(r, s.hardware.adc);
  std::ostringstream o;
  o.precision(17);
  o << r.geometry.victim_pair << " " << r.geometry.aggressor_pair << " " << r.foreign_photocurrent_a
    << " " << r.own_photocurrent_a << " " << r.victim_f0_hz << " " << r.aggressor_f0_hz << " "
    << m.samples << " " << m.error_counts_max << " " << m.error_counts_mean << " "
    << m.baseline_code_mean << " " << m.vco_pull_hz << " " << m.false_digital << " "
    << m.missed_digital;
  return o.str();
}

inline std::string expect_observation(const scenario::Scenario& s, const fs::path& work) {
  traces::OutputDir out(work / "expect", traces::run_output_rule(true));
  const scheduler::CosimResult r = scheduler::run_cosimulation(s, {}, &out);
  out.discard();
  const report::Expectation e = report::check_expectations(s, r);
  std::string text = e.met ? "met" : "not met";
  for (const auto& f : e.failures) text += "; " + f;
  return text;
}

// `skinsim timing`'s exit code on the scenario (expect.timing_pass decides it).
inline std::string timing_exit_observation(const scenario::Scenario& s, const fs::path& work) {
  const fs::path file = work / "timing-exit.yaml", dir = work / "timing-exit";
  std::ofstream(file) << scenario::to_yaml(s);
  const std::string cmd = std::string(SKINSIM_EXE) + " timing " + file.string() + " -o " +
                          dir.string() +
                          " --runs 1 --sim-time '300 ms' --no-plot --force -q > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  fs::remove_all(dir);
  return "exit " + std::to_string(WEXITSTATUS(status));
}

inline std::string receiver_bench_observation(const scenario::Scenario& s) {
  const hardware_models::ReceiverCalibration c =
      hardware_models::calibrate_receiver(s.hardware.receiver, s.hardware.modules.front());
  std::ostringstream o;
  o.precision(17);
  o << c.lock_threshold_a << " " << c.nominal_photocurrent_a << " " << c.params.out_gain;
  return o.str();
}

inline std::string check_observation(const scenario::Scenario& s) {
  std::string text;
  for (const auto& f : checks::check_consistency(s)) text += checks::format(f) + "\n";
  return text;
}

// The observers of a key, most direct first: a perturbation counts when any of them sees it.
struct Observer {
  const char* name;
  std::string (*observe)(const scenario::Scenario&, const fs::path&);
};

inline std::vector<Observer> observers_of(const std::string& path) {
  const Observer run{"run trace hash", &run_observation};
  const Observer timing{"timing analysis", [](const scenario::Scenario& s, const fs::path&) {
                          return timing_observation(s);
                        }};
  const Observer verify{"timing verification", &verify_observation};
  const Observer bench{"interference bench", [](const scenario::Scenario& s, const fs::path&) {
                         return bench_observation(s);
                       }};
  const Observer receiver{
      "receiver bench calibration",
      [](const scenario::Scenario& s, const fs::path&) { return receiver_bench_observation(s); }};
  const Observer check{"consistency checks", [](const scenario::Scenario& s, const fs::path&) {
                         return check_observation(s);
                       }};
  if (path.rfind("interference.", 0) == 0) return {bench};
  if (path.rfind("timing.", 0) == 0) return {timing, verify};
  if (path == "expect.timing_pass") return {{"skinsim timing exit", &timing_exit_observation}};
  if (path.rfind("expect.", 0) == 0) return {{"run verdict", &expect_observation}};
  return {run, timing, receiver, check};
}

// ---- The cases and the probe -------------------------------------------------------------

struct KeyCase {
  std::string base;
  scenario::SchemaKey key;
};

inline scenario::LoadResult load_base(const std::string& base,
                                      const std::vector<std::string>& sets) {
  return scenario::load_scenario_from_string(key_effect_bases().at(base), base + ".yaml", sets);
}

// Every key of every base once: the motion base's keys, then the list elements the other
// bases add (timing section, faults). A key's own setting may move it to another base.
inline std::vector<KeyCase> key_cases() {
  std::vector<KeyCase> out;
  std::set<std::string> seen;
  for (const char* base : {"motion", "timing", "faults"}) {
    const scenario::LoadResult r = load_base(base, {});
    if (!r.ok())
      throw std::runtime_error(base + std::string(": ") + scenario::format(r.diagnostics));
    for (const scenario::SchemaKey& k : scenario::schema_keys(r.scenario)) {
      if (!seen.insert(k.path).second) continue;
      const std::string b = key_setting(k.path).base;
      if (b == base) {
        out.push_back({b, k});
        continue;
      }
      // The key as the other base has it (its value there).
      const scenario::LoadResult rb = load_base(b, {});
      for (const scenario::SchemaKey& kb : scenario::schema_keys(rb.scenario))
        if (kb.path == k.path) out.push_back({b, kb});
    }
  }
  return out;
}

inline KeyProbe probe_key(const KeyCase& c, const fs::path& work) {
  KeyProbe p;
  p.key = c.key.path;
  p.base = c.base;
  if (c.key.documentation_only) {
    p.effect = KeyEffect::kDocumentationOnly;
    return p;
  }
  const KeySetting setting = key_setting(c.key.path);
  // The key's value in the setting (the context may change it, e.g. a rotor set).
  scenario::SchemaKey key = c.key;
  const scenario::LoadResult base = load_base(c.base, setting.context);
  if (!base.ok()) {
    p.detail = "the setting does not load: " + scenario::format(base.diagnostics);
    return p;
  }
  for (const auto& k : scenario::schema_keys(base.scenario))
    if (k.path == key.path) key = k;
  std::vector<std::string> values = setting.values;
  for (const std::string& v : perturbations(key)) values.push_back(v);
  const std::vector<Observer> observers = observers_of(key.path);
  std::vector<std::optional<std::string>> baseline(observers.size());
  int loaded = 0;
  for (const std::string& value : values) {
    if (loaded >= 3) break;  // three perturbations that load and change nothing: dead
    std::vector<std::string> sets = setting.context;
    sets.push_back(key.path + "=" + value);
    const scenario::LoadResult r = load_base(c.base, sets);
    if (!r.ok()) {
      p.detail += value + " refused (" + r.diagnostics.front().message + "); ";
      continue;
    }
    ++loaded;
    p.value = value;
    bool refused = false;
    for (std::size_t i = 0; i < observers.size() && !refused; ++i) {
      if (!baseline[i]) baseline[i] = observers[i].observe(base.scenario, work);
      std::string seen;
      try {
        seen = observers[i].observe(r.scenario, work);
      } catch (const InputError& e) {
        // Refused when it runs (a model's own check): as good as refused at load.
        p.detail += value + " refused by the " + observers[i].name + " (" + e.what() + "); ";
        refused = true;
        break;
      }
      if (seen != *baseline[i]) {
        p.effect = KeyEffect::kChanged;
        p.observer = observers[i].name;
        return p;
      }
    }
    if (refused) {
      --loaded;
      continue;
    }
    p.detail += value + " changed nothing; ";
  }
  if (loaded == 0) p.effect = KeyEffect::kRefused;
  return p;
}

}  // namespace skinsim::apps::test
