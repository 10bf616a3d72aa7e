// Scenario keys of the injected faults (scenario/fault_params.h, docs/faults.md). Each kind
// reads only the keys it uses; a key of another kind is an error at that key, and targets
// that the hardware does not have are checked against it in check_fault_targets().
#include <array>
#include <string>
#include <string_view>

#include "fault_checks.h"
#include "skinsim/scenario/keys.h"
#include "skinsim/scenario/number_text.h"

namespace skinsim::scenario {

namespace {
constexpr double kMaxTime_s = 1e6;  // as the other simulated times (keys_run.cpp)
// Every key of a fault but `kind`.
constexpr std::array<std::string_view, 13> kKeys{
    "module",   "pair",     "factor",    "bit",       "value", "delay", "ambient_a",
    "ripple_a", "computer", "drift_ppm", "offset_hz", "from",  "until"};

// Whether `kind` reads `key` (the target and parameter keys; kind, from, until: all).
bool uses(FaultKind kind, std::string_view key) {
  if (key == "module") return fault_targets_pair(kind) || fault_targets_module(kind);
  if (key == "pair") return fault_targets_pair(kind);
  if (key == "factor") return kind == FaultKind::kDegradedLed;
  if (key == "bit") return fault_targets_bit(kind) || fault_targets_select_bit(kind);
  if (key == "value") return fault_takes_value(kind);
  if (key == "delay") return kind == FaultKind::kPlannerStepLate;
  if (key == "ambient_a" || key == "ripple_a") return kind == FaultKind::kDetectorBlinded;
  if (key == "computer" || key == "drift_ppm") return kind == FaultKind::kClockDrift;
  if (key == "offset_hz") return kind == FaultKind::kVcoDrift;
  return true;
}

// The keys `kind` takes besides from and until, in words.
std::string keys_of(FaultKind kind) {
  std::string out;
  for (std::string_view key : kKeys)
    if (key != "from" && key != "until" && uses(kind, key)) out += std::string(key) + ", ";
  return out.empty() ? "no target, " : out;
}

// A key given that the kind does not read: read it anyway (so it is not also "unknown")
// and say why it is wrong.
void reject_unused(ParamVisitor& v, FaultKind kind) {
  for (std::string_view key : kKeys) {
    if (uses(kind, key) || !v.given(key)) continue;
    std::string ignored;
    v.text(key, ignored, {}, "");
    v.refuse(key, "not a key of kind " + std::string(name_of(kFaultKindNames, kind)) +
                      " (it takes " + keys_of(kind) + "from, until)");
  }
}
}  // namespace

void visit(ParamVisitor& v, FaultParams& p) {
  v.require("kind");
  std::string given_kind;
  // A --set of faults[i].module patches an element that keeps its kind.
  if (v.reading() && v.patching_element() && !v.given("kind"))
    given_kind = std::string(name_of(kFaultKindNames, p.kind));
  else if (v.reading())
    v.text("kind", given_kind, {}, "");  // the spelling, checked just below
  v.choice("kind", p.kind, kFaultKindNames, "what fails (docs/faults.md)");
  if (v.reading() && !value_of(kFaultKindNames, given_kind)) {
    // No kind, or not one: its own error says it all; the other keys mean nothing yet.
    for (std::string_view key : kKeys)
      if (v.given(key)) v.text(key, given_kind, {}, "");
    return;
  }
  if (v.reading()) reject_unused(v, p.kind);
  if (fault_targets_pair(p.kind) || fault_targets_module(p.kind)) {
    v.require("module");
    v.integer("module", p.module, Range::non_negative(),
              fault_targets_pair(p.kind) ? "the pair's module" : "the module");
  }
  if (fault_targets_pair(p.kind)) {
    v.require("pair");
    v.integer("pair", p.pair, Range::non_negative(), "the pair within its module");
  }
  if (p.kind == FaultKind::kDegradedLed) {
    v.require("factor");
    v.number("factor", p.factor, {0.0, 1.0, true, true}, "", "fraction of the LED's light left");
  }
  if (fault_targets_bit(p.kind)) {
    v.require("bit");
    v.integer("bit", p.bit, Range::non_negative(), "ADC output bit; 0 = least significant");
  }
  if (fault_targets_select_bit(p.kind)) {
    v.require("bit");
    v.integer("bit", p.bit, Range::non_negative(),
              "select bus bit: 0-3 pair, 4-6 module, 7 start (docs/faults.md)");
  }
  if (fault_takes_value(p.kind)) {
    v.require("value");
    v.integer("value", p.value, Range::closed(0, 1), "the value the bit is stuck at");
  }
  if (p.kind == FaultKind::kPlannerStepLate) {
    v.require("delay");
    v.duration("delay", p.delay, {0.0, kMaxTime_s, true, false},
               "each step's command bytes are written this much later");
  }
  if (p.kind == FaultKind::kDetectorBlinded) {
    v.require("ambient_a");
    v.number("ambient_a", p.ambient_a, {0.0, 1e-3, true, false}, "A",
             "the lamp's DC photocurrent in the detector, added to the ambient");
    v.number("ripple_a", p.ripple_a, Range::closed(0, 1e-3), "A",
             "the lamp's ripple, added to the ambient ripple (its frequency)");
  }
  if (p.kind == FaultKind::kClockDrift) {
    v.require("computer");
    v.choice("computer", p.computer, kFaultComputerNames, "whose clock drifts: planner or puma");
    v.require("drift_ppm");
    v.number("drift_ppm", p.drift_ppm, Range::closed(-1e5, 1e5), "ppm",
             "added to the computer's own drift_ppm; + runs fast");
    if (v.reading() && p.drift_ppm == 0.0)
      v.error("drift_ppm", "expected a drift other than 0 (a clock that does not drift)");
  }
  if (p.kind == FaultKind::kVcoDrift) {
    v.require("offset_hz");
    v.number("offset_hz", p.offset_hz, Range::closed(-5000, 5000), "Hz",
             "VCO offset reached at until, linear from 0 at from (whole run: from from on)");
    if (v.reading() && p.offset_hz == 0.0)
      v.error("offset_hz", "expected an offset other than 0 (a VCO that does not drift)");
  }
  v.duration("from", p.from, Range::closed(0, kMaxTime_s), "the fault acts from this time on");
  v.duration("until", p.until, Range::closed(0, kMaxTime_s),
             "and before this time; 0 = to the end of the run");
  if (v.reading() && p.until != SimTime::ns(0) && p.until <= p.from)
    v.error("until", "expected a time after from (" + std::to_string(p.from.count_ns()) +
                         " ns), or 0 for the end of the run, got " +
                         std::to_string(p.until.count_ns()) + " ns");
}

void check_fault_targets(ParamVisitor& v, const Scenario& s) {
  const int modules = s.hardware.layout.modules, pairs = s.hardware.layout.pairs_per_module;
  const int bits = s.hardware.adc.bits;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const FaultParams& f = s.faults[i];
    const std::string at = "faults[" + std::to_string(i) + "].";
    if ((fault_targets_pair(f.kind) || fault_targets_module(f.kind)) && f.module >= modules)
      v.error(at + "module", "expected a module of hardware.layout (0.." +
                                 std::to_string(modules - 1) + "), got " +
                                 std::to_string(f.module));
    if (fault_targets_pair(f.kind) && f.pair >= pairs)
      v.error(at + "pair", "expected a pair of hardware.layout.pairs_per_module (0.." +
                               std::to_string(pairs - 1) + "), got " + std::to_string(f.pair));
    if (fault_targets_bit(f.kind) && f.bit >= bits)
      v.error(at + "bit", "expected a bit of the " + std::to_string(bits) +
                              "-bit ADC (hardware.adc.bits: 0.." + std::to_string(bits - 1) +
                              "), got " + std::to_string(f.bit));
    if (fault_targets_select_bit(f.kind) && f.bit >= 8)
      v.error(at + "bit",
              "expected a bit of the 8-bit select bus (0..7), got " + std::to_string(f.bit));
    if (f.kind == FaultKind::kVcoDrift && f.module >= 0 &&
        static_cast<std::size_t>(f.module) < s.hardware.modules.size()) {
      // The drifts of one module add up; its VCO must keep a positive rate.
      double down = 0.0;
      for (const FaultParams& g : s.faults)
        if (g.kind == FaultKind::kVcoDrift && g.module == f.module && g.offset_hz < 0)
          down += g.offset_hz;
      const double f0 = s.hardware.modules[static_cast<std::size_t>(f.module)].f0_hz;
      if (f.offset_hz < 0 && !(f0 + down > 0))
        v.error(at + "offset_hz",
                "expected the module's VCO to keep a positive rate: "
                "hardware.modules[" +
                    std::to_string(f.module) + "].f0_hz " + format_number(f0) +
                    " Hz with the drifts' " + format_number(down) + " Hz");
    }
  }
}

}  // namespace skinsim::scenario
