// Injected hardware faults (issue 16, docs/faults.md): each entry of the scenario's
// `faults:` list names a kind, its target and a time window. They act where the hardware
// would fail (the optics, the ADC byte, the Planner's and PUMA's activations), never in the
// controller's algorithm, which sees only what the faulty hardware gives it.
#pragma once

#include <cstdint>
#include <vector>

#include "skinsim/core/names.h"
#include "skinsim/core/sim_time.h"

namespace skinsim::scenario {

enum class FaultKind {
  kDeadLed,                 // the pair's LED emits nothing: no own-pair light
  kDeadDetector,            // the pair's phototransistor gives no current (no ambient either)
  kDegradedLed,             // the pair's LED emits `factor` of its light
  kAdcBitStuck,             // ADC output bit `bit` reads `value`
  kAdcBitFlip,              // ADC output bit `bit` reads inverted
  kPlannerStepSkipped,      // the Planner's activations do nothing
  kPlannerStepLate,         // each Planner step writes its bytes `delay` later
  kServoCommandDropped,     // the PUMA latches no command (zero) at its command ticks
  kServoCommandDuplicated,  // the PUMA latches each command twice (it drives two cycles)
  kDetectorBlinded,         // a lamp adds `ambient_a` (and `ripple_a`) into the pair's detector
  kSelectBitStuck,          // bit `bit` of every byte on the select bus reads `value`
  kClockDrift,              // `computer`'s clock runs `drift_ppm` faster on top of its own
  kVcoDrift,                // the module's VCO free-running rate drifts by up to `offset_hz`
  kModuleReset,             // the module's receiver is held in reset: power-on state, no signal
};
inline constexpr NameTable<FaultKind, 14> kFaultKindNames{
    {{"dead_led", FaultKind::kDeadLed},
     {"dead_detector", FaultKind::kDeadDetector},
     {"degraded_led", FaultKind::kDegradedLed},
     {"adc_bit_stuck", FaultKind::kAdcBitStuck},
     {"adc_bit_flip", FaultKind::kAdcBitFlip},
     {"planner_step_skipped", FaultKind::kPlannerStepSkipped},
     {"planner_step_late", FaultKind::kPlannerStepLate},
     {"servo_command_dropped", FaultKind::kServoCommandDropped},
     {"servo_command_duplicated", FaultKind::kServoCommandDuplicated},
     {"detector_blinded", FaultKind::kDetectorBlinded},
     {"select_bit_stuck", FaultKind::kSelectBitStuck},
     {"clock_drift", FaultKind::kClockDrift},
     {"vco_drift", FaultKind::kVcoDrift},
     {"module_reset", FaultKind::kModuleReset}}};

// The computer a clock_drift fault acts on.
enum class FaultComputer { kPlanner, kPuma };
inline constexpr NameTable<FaultComputer, 2> kFaultComputerNames{
    {{"planner", FaultComputer::kPlanner}, {"puma", FaultComputer::kPuma}}};

// Which target keys a kind takes.
constexpr bool fault_targets_pair(FaultKind k) {
  return k == FaultKind::kDeadLed || k == FaultKind::kDeadDetector ||
         k == FaultKind::kDegradedLed || k == FaultKind::kDetectorBlinded;
}
// A whole module (module only).
constexpr bool fault_targets_module(FaultKind k) {
  return k == FaultKind::kVcoDrift || k == FaultKind::kModuleReset;
}
// A bit of the ADC's output byte.
constexpr bool fault_targets_bit(FaultKind k) {
  return k == FaultKind::kAdcBitStuck || k == FaultKind::kAdcBitFlip;
}
// A bit of the select byte (bus bits 0-7).
constexpr bool fault_targets_select_bit(FaultKind k) { return k == FaultKind::kSelectBitStuck; }
// Kinds that take `value` (0 or 1).
constexpr bool fault_takes_value(FaultKind k) {
  return k == FaultKind::kAdcBitStuck || k == FaultKind::kSelectBitStuck;
}

struct FaultParams {
  FaultKind kind = FaultKind::kDeadLed;
  int module = 0, pair = 0;        // pair kinds: the pair `pair` of module `module`
  double factor = 0.5;             // degraded_led: fraction of the light left, in (0, 1)
  int bit = 0;                     // ADC kinds: 0 = least significant
  int value = 0;                   // adc_bit_stuck: 0 or 1
  SimTime delay = SimTime::ms(1);  // planner_step_late
  double ambient_a = 1e-5;         // detector_blinded: the lamp's DC photocurrent, > 0
  double ripple_a = 0.0;           // detector_blinded: its ripple at the ambient ripple rate
  FaultComputer computer = FaultComputer::kPlanner;  // clock_drift
  double drift_ppm = 1000.0;                         // clock_drift: added drift, != 0
  double offset_hz = 500.0;  // vco_drift: the offset reached at `until` (from 0 at `from`)
  // Active during [from, until); until 0 = to the end of the run.
  SimTime from = SimTime::ns(0), until = SimTime::ns(0);

  bool active(SimTime t) const { return from <= t && (until == SimTime::ns(0) || t < until); }
};

using FaultList = std::vector<FaultParams>;

}  // namespace skinsim::scenario
