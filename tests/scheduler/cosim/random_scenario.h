// Random scenarios for the whole-pipeline property test: every value is drawn from the
// scenario schema's own declared ranges (scenario::schema_keys, the table the loader
// enforces), plus random obstacles of every shape and random targets. A scenario is a YAML
// text (obstacles, targets) and --set overrides (the drawn keys), so a failing one can be
// saved as a file and replayed with `skinsim run FILE --set ...`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/scenario/duration.h"
#include "skinsim/scenario/schema.h"

namespace skinsim::testing {

struct RandomScenario {
  std::uint64_t seed = 0;
  std::string yaml;               // obstacles, targets, sim.max_time
  std::vector<std::string> sets;  // drawn keys, "path=value"
  int obstacles = 0;
  // The scenario as one replayable text: the YAML and the --set lines as comments.
  std::string describe() const {
    std::string s = "# random scenario, seed " + std::to_string(seed) + "\n";
    for (const auto& x : sets) s += "#   --set '" + x + "'\n";
    return s + yaml;
  }
};

struct RandomScenarioOptions {
  double max_time_s = 0.2;
  int max_drawn_keys = 4;  // keys drawn per scenario: 1..max
  // Speed caps of the property test (a scenario must run in well under a second); they
  // narrow, never widen, a declared range.
  double max_rays_per_beam = 64;
};

namespace detail_random {

inline std::string number_text(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A value inside `r` (its exclusive ends respected): an end, near `def`, or spread over the
// range (log-uniform when it is positive and wide).
inline double draw_in(Rng& rng, const scenario::Range& r, double def) {
  const double span = std::abs(def) + 1.0;
  double lo = r.min ? *r.min : (def > 0 ? def * 1e-3 : def - 1e3 * span);
  double hi = r.max ? *r.max : (def > 0 ? def * 1e3 : def + 1e3 * span);
  if (r.min && r.min_exclusive)
    lo = *r.min == 0.0 ? std::min(hi * 1e-9, 1e-12) : std::nextafter(lo, hi);
  if (r.max && r.max_exclusive) hi = std::nextafter(hi, lo);
  if (!(lo <= hi)) return def;
  const double u = rng.uniform();
  double x;
  if (u < 0.1) {
    x = lo;
  } else if (u < 0.2) {
    x = hi;
  } else if (u < 0.55 && def != 0.0) {
    x = def * std::pow(10.0, rng.uniform(-1.0, 1.0));
  } else if (lo > 0.0 && hi / lo > 100.0) {
    x = std::exp(rng.uniform(std::log(lo), std::log(hi)));
  } else if (lo >= 0.0 && hi > 0.0 && lo == 0.0 && rng.uniform() < 0.5) {
    x = hi * std::pow(10.0, rng.uniform(-9.0, 0.0));
  } else {
    x = rng.uniform(lo, hi);
  }
  return std::clamp(x, lo, hi);
}

// Keys the test sets itself or that only slow it down without reaching new code.
inline bool drawn(const scenario::SchemaKey& k) {
  static const std::set<std::string> fixed = {"sim.max_time", "sim.fidelity",
                                              "sim.arm_rk4_substeps", "sim.event_trace"};
  if (fixed.count(k.path)) return false;
  if (k.path.rfind("timing.", 0) == 0) return false;  // empty lists: no keys to draw anyway
  return k.type != "numbers" && k.type != "texts";
}

inline std::string draw_value(Rng& rng, const scenario::SchemaKey& k,
                              const RandomScenarioOptions& o) {
  scenario::Range r = k.range;
  if (k.path == "hardware.optics.rays_per_beam")
    r.max = std::min(r.max.value_or(o.max_rays_per_beam), o.max_rays_per_beam);
  if (k.type == "boolean") return rng.below(2) ? "true" : "false";
  if (k.type == "text" && k.choices.empty())  // names: mostly kept (cost ops are looked up)
    return rng.below(4) == 0 ? "random" : "\"" + k.text + "\"";
  if (k.type == "text") return k.choices[rng.below(k.choices.size())];
  if (k.type == "integer") {
    const double lo = std::ceil(r.min.value_or(0.0) + (r.min_exclusive ? 0.5 : 0.0));
    const double hi = std::floor(r.max.value_or(lo + 1e6) - (r.max_exclusive ? 0.5 : 0.0));
    if (!(lo <= hi)) return number_text(k.number);
    const double u = rng.uniform();
    const double x = u < 0.15 ? lo : u < 0.3 ? hi : std::floor(rng.uniform(lo, hi + 1.0));
    return std::to_string(static_cast<std::int64_t>(std::clamp(x, lo, hi)));
  }
  if (k.type == "duration") {
    const double s = draw_in(rng, r, k.number);
    auto ns = static_cast<std::int64_t>(std::llround(s * 1e9));
    if (r.min && ns < std::llround(*r.min * 1e9)) ns = std::llround(*r.min * 1e9);
    if (r.min && r.min_exclusive && ns <= std::llround(*r.min * 1e9)) ++ns;
    return scenario::format_duration(SimTime::ns(ns));
  }
  return number_text(draw_in(rng, r, k.number));
}

// One obstacle in flow style: mostly near the arm, some far, a few at the world's edge.
inline std::string draw_obstacle(Rng& rng, int index) {
  const double u = rng.uniform();
  const double reach = u < 0.7 ? 1.5 : u < 0.9 ? 10.0 : 100.0;
  auto size = [&] {
    return rng.uniform() < 0.95 ? std::exp(rng.uniform(std::log(0.005), std::log(1.0)))
                                : rng.uniform(1.0, 100.0);
  };
  // Mostly clear of the start pose (the arm along +x from the shoulder), else the loader
  // refuses most scenarios for a start in contact.
  double x = 0, y = 0;
  for (int attempt = 0; attempt < 10; ++attempt) {
    x = rng.uniform(-reach, reach);
    y = rng.uniform(-reach, reach);
    if (std::abs(y) > 0.6 || x < -0.8 || x > 1.6) break;
  }
  std::string o = "{name: o" + std::to_string(index) + ", x_m: " + number_text(x) +
                  ", y_m: " + number_text(y) +
                  ", angle_deg: " + number_text(rng.uniform(-360.0, 360.0)) +
                  ", depth_m: " + number_text(rng.uniform() < 0.9 ? 0.5 : size()) +
                  ", albedo: " + number_text(rng.uniform()) +
                  ", specular: " + (rng.below(4) == 0 ? "true" : "false");
  switch (rng.below(3)) {
    case 0:
      o += ", shape: box, size_x_m: " + number_text(size()) + ", size_y_m: " + number_text(size());
      break;
    case 1:
      o += ", shape: cylinder, radius_m: " + number_text(0.5 * size());
      break;
    default: {
      // Star-shaped (simple) outlines, and now and then arbitrary points (maybe crossing).
      const int n = 3 + static_cast<int>(rng.below(10));
      const bool arbitrary = rng.below(8) == 0;
      std::vector<double> angles;
      for (int i = 0; i < n; ++i) angles.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
      if (!arbitrary) std::sort(angles.begin(), angles.end());
      o += ", shape: polygon, points_m: [";
      for (int i = 0; i < n; ++i) {
        const double rad = 0.5 * size();
        o += (i ? ", " : "") + number_text(rad * std::cos(angles[i])) + ", " +
             number_text(rad * std::sin(angles[i]));
      }
      o += "]";
    }
  }
  return o + "}";
}

}  // namespace detail_random

// The scenario of `seed`, drawn from the schema of `defaults` (schema_keys(Scenario{})).
inline RandomScenario random_scenario(std::uint64_t seed,
                                      const std::vector<scenario::SchemaKey>& schema,
                                      const RandomScenarioOptions& o = {}) {
  using namespace detail_random;
  Rng rng(seed, "random-scenario");
  RandomScenario s;
  s.seed = seed;
  s.obstacles = static_cast<int>(rng.below(5));
  std::string y = "name: random-" + std::to_string(seed) + "\nworld:\n  obstacles:";
  if (s.obstacles == 0) y += " []";
  y += "\n";
  for (int i = 0; i < s.obstacles; ++i) y += "    - " + draw_obstacle(rng, i) + "\n";
  y += "host:\n  allow_target_in_obstacle: true\n  targets:\n";
  const int targets = 1 + static_cast<int>(rng.below(2));
  for (int i = 0; i < targets; ++i)
    y += "    - {theta1_deg: " + number_text(rng.uniform(-110.0, 110.0)) +
         ", theta2_deg: " + number_text(rng.uniform(-135.0, 135.0)) + "}\n";
  y += "sim:\n  max_time: " + scenario::format_duration(SimTime::from_seconds(o.max_time_s)) + "\n";
  s.yaml = y;
  std::vector<const scenario::SchemaKey*> eligible;
  for (const auto& k : schema)
    if (drawn(k)) eligible.push_back(&k);
  const int n = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(o.max_drawn_keys)));
  for (int i = 0; i < n && !eligible.empty(); ++i) {
    const scenario::SchemaKey& k = *eligible[rng.below(eligible.size())];
    s.sets.push_back(k.path + "=" + draw_value(rng, k, o));
  }
  return s;
}

}  // namespace skinsim::testing
