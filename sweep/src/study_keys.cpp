// The keys of a study file (docs/studies.md), one visit() per section, in the scenario
// keys' style: the same visitor reads them, with the same FILE:LINE:COL diagnostics.
#include <limits>

#include "evaluators.h"
#include "skinsim/scenario/keys.h"
#include "study_file.h"

namespace skinsim::sweep::detail {

using scenario::ParamVisitor;
using scenario::Range;

void visit(ParamVisitor& v, HeaderFile& h) {
  v.require("name");
  v.text("name", h.name, {}, "names the outputs");
  v.require("kind");
  v.text("kind", h.kind, evaluator_kinds(), "what each case evaluates");
  v.require("base_scenario");
  v.text("base_scenario", h.base_scenario, {}, "scenario file, relative to the study file");
  v.choice("fidelity", h.fidelity, hardware_models::kFidelityNames,
           "receiver fidelity of every case (its sim.fidelity); absent = each case's own");
  v.boolean("shuffle", h.shuffle, "kinds run, worlds: permute simultaneous events per case");
  v.integer("seed", h.seed, Range::non_negative(), "random samples and case seeds");
  v.integer("samples", h.samples, Range::at_least(1), "random samples per grid point");
}

void visit(ParamVisitor& v, WorldsFile& w) {
  v.require("seed");
  v.integer("seed", w.seed, Range::non_negative(), "seed of the generated worlds");
  v.require("count");
  v.integer("count", w.params.count, Range::closed(1, double(worlds::kMaxCount)), "worlds");
  v.integer("first", w.params.first, Range::closed(0, double(worlds::kMaxCount) * 100),
            "index of the first world");
  v.text("obstacles", w.obstacles, {}, "obstacles per world, MIN..MAX or N");
  v.number("step_deg", w.params.grid_step_deg,
           Range::closed(worlds::kMinStepDeg, worlds::kMaxStepDeg), "deg", "the oracle's grid");
  v.integer("attempts", w.params.attempts, Range::closed(1, worlds::kMaxAttempts),
            "obstacle sets tried per world");
}

// One swept key: exactly one of values, range (with steps) and random (checked later).
void visit(ParamVisitor& v, ParameterFile& p) {
  v.require("key");
  v.text("key", p.key, {}, "scenario key path, as --set takes it");
  p.has_values = v.given("values");
  p.has_range = v.given("range");
  p.has_steps = v.given("steps");
  p.has_random = v.given("random");
  v.yaml_values("values", p.values, "the values, as a scenario file spells them");
  v.numbers("range", p.range, {}, 2, "", "[lo, hi], both ends included");
  v.integer("steps", p.steps, Range::at_least(2), "values of the range");
  v.section("random", [&] {
    v.require("min");
    v.number("min", p.min, {}, "", "uniform samples in [min, max)");
    v.require("max");
    v.number("max", p.max, {}, "", "");
  });
}

void visit(ParamVisitor& v, PlotFile& p) {
  v.require("type");
  v.text("type", p.type, {"line", "map"}, "line: y against x; map: z over x and y");
  v.require("x");
  v.text("x", p.x, {}, "a swept parameter");
  v.require("y");
  v.text("y", p.y, {}, "line: a metric; map: a swept parameter");
  if (p.type == "map") v.require("z");
  v.text("z", p.z, {}, "map: a metric");
  v.text("series", p.series, {}, "line: a swept parameter, one line per value");
}

void visit(ParamVisitor& v, RandomFaultsSpec& r) {
  v.require("seed");
  v.integer("seed", r.seed, Range::non_negative(), "seed of the random faults");
  v.require("count");
  v.integer("count", r.count, Range::closed(1, 10000), "random faults (cases)");
  v.duration("from_max", r.from_max, {0.0, 1e6, true, false}, "a window opens before this");
  v.duration("length_max", r.length_max, Range::closed(0.011, 1e6),
             "a window lasts 10 ms up to this (log-uniform)");
}

void visit(ParamVisitor& v, StudyFile& f) {
  v.require("study");
  v.section("study", [&] { visit(v, f.study); });
  f.has_worlds = v.given("worlds");
  v.section("worlds", [&] { visit(v, f.worlds); });
  f.has_parameters = v.given("parameters");
  v.list("parameters", f.parameters, [&](ParameterFile& p) { visit(v, p); });
  v.list("plots", f.plots, [&](PlotFile& p) { visit(v, p); });
  // Kind faults: each entry read by the scenario's own fault keys (keys_faults.cpp).
  f.has_faults = v.given("faults");
  v.list("faults", f.faults, [&](scenario::FaultParams& p) { scenario::visit(v, p); });
  f.has_random_faults = v.given("random_faults");
  v.section("random_faults", [&] { visit(v, f.random_faults); });
  f.has_mutations = v.given("mutations");
  v.texts("mutations", f.mutations, {}, "kind faults: one case per \"key=value\" (as --set)");
}

}  // namespace skinsim::sweep::detail
