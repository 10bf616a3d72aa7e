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
  if (f.kind == FaultKind::kDegradedLed) out += ", factor: " + scenario::format_number(f.factor);
  if (scenario::fault_targets_bit(f.kind)) out += ", bit: " + std::to_string(f.bit);
  if (f.kind == FaultKind::kAdcBitStuck) out += ", value: " + std::to_string(f.value);
  if (f.kind == FaultKind::kPlannerStepLate)
    out += ", delay: " + scenario::format_duration(f.delay);
  return out + ", from: " + scenario::format_duration(f.from) +
         ", until: " + scenario::format_duration(f.until) + "}";
}

std::string fault_name(const scenario::FaultParams& f) {
  std::string out(name_of(scenario::kFaultKindNames, f.kind));
  if (scenario::fault_targets_pair(f.kind))
    out += " module " + std::to_string(f.module) + " pair " + std::to_string(f.pair);
  if (f.kind == FaultKind::kDegradedLed) out += " x " + scenario::format_number(f.factor);
  if (scenario::fault_targets_bit(f.kind)) out += " bit " + std::to_string(f.bit);
  if (f.kind == FaultKind::kAdcBitStuck) out += " = " + std::to_string(f.value);
  if (f.kind == FaultKind::kPlannerStepLate) out += " by " + scenario::format_duration(f.delay);
  if (f.from > SimTime::ns(0)) out += " from " + scenario::format_duration(f.from);
  if (f.until > SimTime::ns(0)) out += " until " + scenario::format_duration(f.until);
  return out;
}

}  // namespace skinsim::sweep::detail
