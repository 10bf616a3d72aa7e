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
};
inline constexpr NameTable<FaultKind, 9> kFaultKindNames{
    {{"dead_led", FaultKind::kDeadLed},
     {"dead_detector", FaultKind::kDeadDetector},
     {"degraded_led", FaultKind::kDegradedLed},
     {"adc_bit_stuck", FaultKind::kAdcBitStuck},
     {"adc_bit_flip", FaultKind::kAdcBitFlip},
     {"planner_step_skipped", FaultKind::kPlannerStepSkipped},
     {"planner_step_late", FaultKind::kPlannerStepLate},
     {"servo_command_dropped", FaultKind::kServoCommandDropped},
     {"servo_command_duplicated", FaultKind::kServoCommandDuplicated}}};

// Which target keys a kind takes.
constexpr bool fault_targets_pair(FaultKind k) {
  return k == FaultKind::kDeadLed || k == FaultKind::kDeadDetector || k == FaultKind::kDegradedLed;
}
constexpr bool fault_targets_bit(FaultKind k) {
  return k == FaultKind::kAdcBitStuck || k == FaultKind::kAdcBitFlip;
}

struct FaultParams {
  FaultKind kind = FaultKind::kDeadLed;
  int module = 0, pair = 0;        // pair kinds: the pair `pair` of module `module`
  double factor = 0.5;             // degraded_led: fraction of the light left, in (0, 1)
  int bit = 0;                     // ADC kinds: 0 = least significant
  int value = 0;                   // adc_bit_stuck: 0 or 1
  SimTime delay = SimTime::ms(1);  // planner_step_late
  // Active during [from, until); until 0 = to the end of the run.
  SimTime from = SimTime::ns(0), until = SimTime::ns(0);

  bool active(SimTime t) const { return from <= t && (until == SimTime::ns(0) || t < until); }
};

using FaultList = std::vector<FaultParams>;

}  // namespace skinsim::scenario
