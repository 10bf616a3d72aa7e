// Scenario keys of the module-interference bench (hardware_models/interference.h,
// SYSTEM.md section 11): section `interference`.
#include <string>

#include "skinsim/scenario/keys.h"
#include "text_util.h"

namespace skinsim::hardware_models {
using scenario::ParamVisitor;
using scenario::Range;

// What a module's own pair sees during the bench.
void visit(ParamVisitor& v, InterferenceSignalParams& p) {
  v.choice("source", p.source, kSignalSourceNames,
           "own signal: none, a square target on axis, the pose's own coupling, or a photocurrent");
  v.number("target_distance_in", p.target_distance_in, {0.0, 1000.0, true, false}, "in",
           "for target: distance on the pair's axis");
  v.number("target_size_in", p.target_size_in, {0.0, 1000.0, true, false}, "in",
           "for target: square side");
  v.number("target_albedo", p.target_albedo, Range::unit_interval(), "", "for target: reflectance");
  v.number("photocurrent_a", p.photocurrent_a, Range::closed(0, 1), "A",
           "for photocurrent: the own pulse photocurrent");
}

void visit(ParamVisitor& v, InterferenceParams& p) {
  v.integer("victim_module", p.victim_module, Range::closed(0, 6), "module whose reading is hit");
  v.integer("victim_pair", p.victim_pair, Range::closed(-1, 15),
            "victim pair; -1 = auto (the pair the aggressor couples into most)");
  v.integer("aggressor_module", p.aggressor_module, Range::closed(0, 6),
            "module whose LED light reaches the victim");
  v.integer("aggressor_pair", p.aggressor_pair, Range::closed(-1, 15),
            "lit aggressor pair; -1 = auto (the pair that couples into the victim most)");
  v.number("theta1_deg", p.theta1_deg, Range::closed(-360, 360), "deg", "bench pose: shoulder");
  v.number("theta2_deg", p.theta2_deg, Range::closed(-180, 180), "deg",
           "bench pose: elbow; angle between the links = 180 - |theta2|; limits not enforced");
  v.choice("rates", p.rates, kRateSourceNames,
           "modules: both f0s from hardware.modules; df: the aggressor's = victim f0 + df_hz "
           "(chosen by giving df_hz)");
  v.number("df_hz", p.df_hz, Range::closed(-1e6, 1e6), "Hz",
           "with rates df: aggressor f0 minus victim f0 (overrides hardware.modules)");
  // df_hz given without `rates` is the override it names.
  if (v.reading() && v.given("df_hz") && !v.given("rates")) p.rates = RateSource::kDf;
  if (v.reading() && p.rates == RateSource::kModules && p.df_hz != 0.0)
    v.error("df_hz",
            "expected 0 with rates: modules (the module table gives both f0s; rates: df "
            "takes df_hz), got " +
                scenario::format_number(p.df_hz));
  v.number("aggressor_phase_cycles", p.aggressor_phase_cycles, Range::closed(-1e3, 1e3), "cycles",
           "aggressor's initial VCO phase minus the victim's");
  v.choice("coupling", p.coupling, kCouplingSourceNames,
           "foreign light from the optics at the pose, or foreign_photocurrent_a");
  v.number("coupling_scale", p.coupling_scale, Range::closed(0, 1e6), "",
           "multiplies the optical coupling (occlusion, what-if)");
  v.number("foreign_photocurrent_a", p.foreign_photocurrent_a, Range::closed(0, 1), "A",
           "for coupling photocurrent: the foreign pulse photocurrent");
  v.section("victim_signal", [&] { visit(v, p.victim_signal); });
  v.section("aggressor_signal", [&] { visit(v, p.aggressor_signal); });
  v.duration("settle", p.settle, Range::closed(0, 1e3), "first sample instant");
  v.duration("duration", p.duration, {0.0, 1e3, true, false}, "end of the bench run (last sample)");
  v.duration("sample_period", p.sample_period, {0.0, 1e3, true, false}, "time between samples");
  if (!v.reading()) return;
  if (p.victim_module == p.aggressor_module)
    v.error("aggressor_module",
            "expected a module other than victim_module (" + std::to_string(p.victim_module) + ")");
  if (!(p.duration > p.settle))
    v.error("duration", "expected more than settle (" + std::to_string(p.settle.count_ns()) +
                            " ns), got " + std::to_string(p.duration.count_ns()) + " ns");
  else if ((p.duration - p.settle).count_ns() / p.sample_period.count_ns() > 1000000)
    v.error("sample_period", "expected at most 1e6 samples between settle and duration");
}

}  // namespace skinsim::hardware_models
