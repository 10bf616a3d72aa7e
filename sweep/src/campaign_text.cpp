// A fault's flow YAML and name (campaign_text.h).
#include "campaign_text.h"

#include "skinsim/core/names.h"
#include "skinsim/scenario/duration.h"
#include "skinsim/scenario/number_text.h"

namespace skinsim::sweep::detail {

using scenario::FaultKind;

std::string fault_yaml(const scenario::FaultParams& f) {
  std::string out = "{kind: " + std::string(name_of(scenario::kFaultKindNames, f.kind));
  if (scenario::fault_targets_pair(f.kind))
    out += ", module: " + std::to_string(f.module) + ", pair: " + std::to_string(f.pair);
  if (scenario::fault_targets_module(f.kind)) out += ", module: " + std::to_string(f.module);
  if (f.kind == FaultKind::kDegradedLed) out += ", factor: " + scenario::format_number(f.factor);
  if (scenario::fault_targets_bit(f.kind) || scenario::fault_targets_select_bit(f.kind))
    out += ", bit: " + std::to_string(f.bit);
  if (scenario::fault_takes_value(f.kind)) out += ", value: " + std::to_string(f.value);
  if (f.kind == FaultKind::kDetectorBlinded)
    out += ", ambient_a: " + scenario::format_number(f.ambient_a) +
           ", ripple_a: " + scenario::format_number(f.ripple_a);
  if (f.kind == FaultKind::kClockDrift)
    out += ", computer: " + std::string(name_of(scenario::kFaultComputerNames, f.computer)) +
           ", drift_ppm: " + scenario::format_number(f.drift_ppm);
  if (f.kind == FaultKind::kVcoDrift) out += ", offset_hz: " + scenario::format_number(f.offset_hz);
  if (f.kind == FaultKind::kPlannerStepLate)
    out += ", delay: " + scenario::format_duration(f.delay);
  return out + ", from: " + scenario::format_duration(f.from) +
         ", until: " + scenario::format_duration(f.until) + "}";
}

std::string fault_name(const scenario::FaultParams& f) {
  std::string out(name_of(scenario::kFaultKindNames, f.kind));
  if (scenario::fault_targets_pair(f.kind))
    out += " module " + std::to_string(f.module) + " pair " + std::to_string(f.pair);
  if (scenario::fault_targets_module(f.kind)) out += " module " + std::to_string(f.module);
  if (f.kind == FaultKind::kDegradedLed) out += " x " + scenario::format_number(f.factor);
  if (scenario::fault_targets_bit(f.kind) || scenario::fault_targets_select_bit(f.kind))
    out += " bit " + std::to_string(f.bit);
  if (scenario::fault_takes_value(f.kind)) out += " = " + std::to_string(f.value);
  if (f.kind == FaultKind::kDetectorBlinded) {
    out += " by " + scenario::format_number(f.ambient_a * 1e6) + " uA";
    if (f.ripple_a > 0) out += " ripple " + scenario::format_number(f.ripple_a * 1e6) + " uA";
  }
  if (f.kind == FaultKind::kClockDrift)
    out += " " + std::string(name_of(scenario::kFaultComputerNames, f.computer)) + " " +
           scenario::format_number(f.drift_ppm) + " ppm";
  if (f.kind == FaultKind::kVcoDrift) out += " by " + scenario::format_number(f.offset_hz) + " Hz";
  if (f.kind == FaultKind::kPlannerStepLate) out += " by " + scenario::format_duration(f.delay);
  if (f.from > SimTime::ns(0)) out += " from " + scenario::format_duration(f.from);
  if (f.until > SimTime::ns(0)) out += " until " + scenario::format_duration(f.until);
  return out;
}

}  // namespace skinsim::sweep::detail
