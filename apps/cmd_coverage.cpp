// `skinsim coverage SCENARIO [--distance-in D] [--json]`: dead zones of the skin layout at
// the nominal following distance (or D inches): for each face, covered fraction, largest
// gap and every gap between adjacent beams' footprints; a gap wider than one sensor
// spacing is flagged and makes the exit code 1. Then the sharpest obstacle corner each
// link's rows protect (hardware_models/corner_coverage.h), for information.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.h"
#include "number_checks.h"
#include "scenario_options.h"
#include "skinsim/checks/consistency.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/corner_coverage.h"
#include "skinsim/hardware_models/skin_layout_coverage.h"
#include "skinsim/traces/json_io.h"

namespace skinsim::apps {
namespace {

namespace hw = hardware_models;

struct CoverageOptions {
  ScenarioOptions scenario;
  double distance_in = 0.0;  // 0: the nominal following distance
  bool json = false;
  bool corners = true;
};

// The sharpest corner each link's rows protect at the run verdict's required clearance.
std::vector<hw::LinkCornerLimit> corner_limits(const scenario::Scenario& s,
                                               const hw::SkinLayout& layout, double& required_m) {
  required_m = checks::required_clearance_m(s);
  const hw::Optics optics(s.hardware.optics, s.hardware.layout, s.sim.seed);
  return hw::link_corner_limits(optics, s.hardware, layout, required_m);
}

// The report as JSON (lengths in m).
nlohmann::json to_json(const hw::CoverageReport& r) {
  nlohmann::json j;
  j["distance_m"] = r.distance_m;
  j["distance_in"] = units::m_to_in(r.distance_m);
  j["beam_half_angle_deg"] = r.beam_half_angle_deg;
  j["step_m"] = r.step_m;
  j["ok"] = r.ok;
  for (const auto& f : r.faces) {
    nlohmann::json fj = {{"face", f.name},
                         {"module", f.module},
                         {"curve_length_m", f.curve_length_m},
                         {"spacing_m", f.spacing_m},
                         {"covered_fraction", f.covered_fraction},
                         {"max_gap_m", f.max_gap_m},
                         {"ok", f.ok},
                         {"dead_zones", nlohmann::json::array()}};
    for (const auto& z : f.dead_zones)
      fj["dead_zones"].push_back({{"start_m", z.start_m},
                                  {"end_m", z.end_m},
                                  {"width_m", z.width_m},
                                  {"flagged", z.flagged}});
    j["faces"].push_back(fj);
  }
  return j;
}

// Prints the report and returns the exit code.
int run_coverage(const CoverageOptions& o) {
  const scenario::Scenario s = load_from_options(o.scenario);
  const hw::SkinLayout layout(s.hardware.layout, s.arm.geometry);
  const double d_in = o.distance_in > 0 ? o.distance_in : s.hardware.optics.nominal_distance_in;
  const hw::CoverageReport r = hw::compute_coverage(layout, units::in_to_m(d_in));
  double required_m = 0;
  const std::vector<hw::LinkCornerLimit> corners =
      o.corners ? corner_limits(s, layout, required_m) : std::vector<hw::LinkCornerLimit>{};
  if (o.json) {
    nlohmann::json j = to_json(r);
    if (o.corners) {
      j["corners"]["required_clearance_m"] = required_m;
      for (const auto& c : corners)
        j["corners"]["links"].push_back({{"link", c.name},
                                         {"spacing_m", c.spacing_m},
                                         {"sharpest_protected_deg", c.sharpest_deg}});
    }
    std::cout << traces::json_text(j);
  } else {
    std::cout << "coverage at " << d_in << " in (" << r.distance_m << " m), beam half-angle "
              << r.beam_half_angle_deg << " deg\n";
    for (const auto& f : r.faces) {
      std::cout << "  " << f.name << " (module " << f.module << "): covered "
                << 100.0 * f.covered_fraction << " %, " << f.dead_zones.size()
                << " dead zones, widest " << 1000.0 * f.max_gap_m << " mm (limit "
                << 1000.0 * f.spacing_m << " mm) " << (f.ok ? "ok" : "FLAGGED") << "\n";
    }
    std::cout << (r.ok ? "no dead zone wider than one sensor spacing\n"
                       : "dead zones wider than one sensor spacing\n");
    if (o.corners) {
      std::cout << "obstacle corners pointed at a row (any offset along it, tilted up to 40 deg) "
                   "that are first read at the following distance at least "
                << 1000.0 * required_m << " mm from the skin:\n";
      for (const auto& c : corners)
        std::cout << "  " << c.name << " rows (spacing " << 1000.0 * c.spacing_m
                  << " mm): corners of " << c.sharpest_deg << " deg and more\n";
    }
  }
  return r.ok ? kOk : kFailed;
}

// Registers the options and the callback of `skinsim coverage`.
void setup_coverage(CLI::App& sub, CommandContext& ctx) {
  auto opts = std::make_shared<CoverageOptions>();
  add_scenario_options(sub, opts->scenario);
  sub.add_option(
         "--distance-in", opts->distance_in,
         "Distance from the skin, in, at most 1000 (default: the nominal following distance)")
      ->check(positive_number())
      ->check(CLI::Range(0.0, 1000.0));  // the work grows with the distance; 8 in is the range
  sub.add_flag("--json", opts->json, "JSON instead of text");
  sub.add_flag("!--no-corners", opts->corners,
               "Leave out the sharpest protected corner per link (the corner bench, ~3 s)");
  sub.callback([&ctx, opts] { ctx.exit_code = run_coverage(*opts); });
}

const bool registered =
    register_command({"coverage", "Dead zones of the skin layout at the nominal following distance",
                      &setup_coverage});

}  // namespace
}  // namespace skinsim::apps
