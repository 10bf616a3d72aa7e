// The injected faults of a run: windows, what each kind does, and the counts.
#include "faults.h"

namespace skinsim::scheduler::cosim {

using scenario::FaultKind;
using scenario::FaultParams;

std::string fault_target(const FaultParams& f) {
  if (scenario::fault_targets_pair(f.kind))
    return "module " + std::to_string(f.module) + " pair " + std::to_string(f.pair);
  if (scenario::fault_targets_module(f.kind)) return "module " + std::to_string(f.module);
  if (scenario::fault_targets_bit(f.kind)) return "bit " + std::to_string(f.bit);
  if (scenario::fault_targets_select_bit(f.kind)) return "select bit " + std::to_string(f.bit);
  if (f.kind == FaultKind::kClockDrift)
    return std::string(name_of(scenario::kFaultComputerNames, f.computer));
  if (f.kind == FaultKind::kPlannerStepSkipped || f.kind == FaultKind::kPlannerStepLate)
    return "planner";
  return "puma";
}

FaultInjector::FaultInjector(Kernel& kernel, OwnerId owner, const scenario::FaultList& faults,
                             int adc_bits)
    : kernel_(kernel),
      owner_(owner),
      faults_(faults),
      adc_mask_((1 << adc_bits) - 1),
      acted_(faults.size(), 0),
      opened_(faults.size(), false),
      closed_(faults.size(), false) {
  for (const FaultParams& f : faults_) note_kinds(f);
}

void FaultInjector::note_kinds(const FaultParams& f) {
  any_pair_ = any_pair_ || scenario::fault_targets_pair(f.kind);
  any_adc_ = any_adc_ || scenario::fault_targets_bit(f.kind);
  any_select_ = any_select_ || scenario::fault_targets_select_bit(f.kind);
  any_module_ = any_module_ || scenario::fault_targets_module(f.kind);
  any_clock_ = any_clock_ || f.kind == FaultKind::kClockDrift;
}

void FaultInjector::start() {
  for (std::size_t i = 0; i < faults_.size(); ++i) schedule_window(i);
}

void FaultInjector::add(const FaultParams& fault) {
  faults_.push_back(fault);
  acted_.push_back(0);
  opened_.push_back(false);
  closed_.push_back(false);
  note_kinds(fault);
  schedule_window(faults_.size() - 1);
}

void FaultInjector::schedule_window(std::size_t i) {
  const FaultParams& f = faults_[i];
  const std::string kind(name_of(scenario::kFaultKindNames, f.kind));
  std::string target = fault_target(f);
  for (char& c : target)
    if (c == ' ') c = '_';  // one token in the event trace
  const std::vector<std::pair<std::string, std::string>> what{
      {"fault", std::to_string(i)}, {"kind", kind}, {"target", target}};
  const int module = scenario::fault_targets_pair(f.kind) ? f.module : -1;
  // What a window's edge changes at once besides the pair's light.
  const auto edge = [this, i, module] {
    const FaultParams& g = faults_[i];
    if (relight) relight(module);
    if (g.kind == FaultKind::kModuleReset && reset) reset(g.module);
    if (g.kind == FaultKind::kClockDrift && retime) retime(g.computer);
    if (g.kind == FaultKind::kVcoDrift && retune) retune(g.module);
  };
  const EventHandle open =
      kernel_.schedule(f.from, kPriority, owner_, "fault.open", [this, i, edge] {
        opened_[i] = true;
        edge();
      });
  payloads_[open.sequence] = what;
  if (f.until == SimTime::ns(0)) return;
  const EventHandle close =
      kernel_.schedule(f.until, kPriority, owner_, "fault.close", [this, i, edge] {
        closed_[i] = true;
        edge();
      });
  payloads_[close.sequence] = what;
}

PairLight FaultInjector::pair_light(int module, int pair, SimTime t) const {
  PairLight light;
  if (!any_pair_) return light;
  for (const FaultParams& f : faults_) {
    if (!scenario::fault_targets_pair(f.kind) || f.module != module || f.pair != pair ||
        !f.active(t))
      continue;
    if (f.kind == FaultKind::kDeadLed) light.led = 0.0;
    if (f.kind == FaultKind::kDegradedLed) light.led *= f.factor;
    if (f.kind == FaultKind::kDeadDetector) light.detector = 0.0;
    if (f.kind == FaultKind::kDetectorBlinded) {
      light.lamp_a += f.ambient_a;
      light.lamp_ripple_a += f.ripple_a;
    }
  }
  return light;
}

void FaultInjector::note_sample(int module, int pair, SimTime t) {
  if (!any_pair_ && !any_module_) return;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultParams& f = faults_[i];
    const bool target = scenario::fault_targets_pair(f.kind)
                            ? f.module == module && f.pair == pair
                            : scenario::fault_targets_module(f.kind) && f.module == module;
    if (target && f.active(t)) ++acted_[i];
  }
}

std::uint8_t FaultInjector::select_byte(std::uint8_t byte, SimTime t) {
  if (!any_select_) return byte;
  int out = byte;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultParams& f = faults_[i];
    if (!scenario::fault_targets_select_bit(f.kind) || !f.active(t)) continue;
    const int mask = 1 << f.bit;
    const int faulty = f.value ? (out | mask) : (out & ~mask);
    if (faulty != out) ++acted_[i];  // a stuck bit acts only when it differs
    out = faulty;
  }
  return static_cast<std::uint8_t>(out);
}

bool FaultInjector::module_in_reset(int module, SimTime t) const {
  if (!any_module_) return false;
  for (const FaultParams& f : faults_)
    if (f.kind == FaultKind::kModuleReset && f.module == module && f.active(t)) return true;
  return false;
}

double FaultInjector::vco_offset_hz(int module, SimTime t) const {
  if (!any_module_) return 0.0;
  double offset = 0.0;
  for (const FaultParams& f : faults_) {
    if (f.kind != FaultKind::kVcoDrift || f.module != module || !f.active(t)) continue;
    if (f.until == SimTime::ns(0)) {  // to the end: the whole offset from `from` on
      offset += f.offset_hz;
      continue;
    }
    const double span = static_cast<double>((f.until - f.from).count_ns());
    offset += f.offset_hz * static_cast<double>((t - f.from).count_ns()) / span;
  }
  return offset;
}

double FaultInjector::clock_drift_ppm(scenario::FaultComputer computer, SimTime t) const {
  if (!any_clock_) return 0.0;
  double ppm = 0.0;
  for (const FaultParams& f : faults_)
    if (f.kind == FaultKind::kClockDrift && f.computer == computer && f.active(t))
      ppm += f.drift_ppm;
  return ppm;
}

void FaultInjector::note_activation(scenario::FaultComputer computer, SimTime t) {
  if (!any_clock_) return;
  for (std::size_t i = 0; i < faults_.size(); ++i)
    if (faults_[i].kind == FaultKind::kClockDrift && faults_[i].computer == computer &&
        faults_[i].active(t))
      ++acted_[i];
}

int FaultInjector::adc_byte(int code, SimTime t) {
  if (!any_adc_) return code;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultParams& f = faults_[i];
    if (!scenario::fault_targets_bit(f.kind) || !f.active(t)) continue;
    const int mask = 1 << f.bit;
    int faulty = code;
    if (f.kind == FaultKind::kAdcBitFlip) faulty = code ^ mask;
    if (f.kind == FaultKind::kAdcBitStuck) faulty = f.value ? (code | mask) : (code & ~mask);
    if (faulty != code) ++acted_[i];  // a stuck bit acts only when it differs
    code = faulty & adc_mask_;
  }
  return code;
}

namespace {
// Whether a fault of `kind` is active at t, counting it when it is.
bool acts(const scenario::FaultList& faults, std::vector<std::int64_t>& acted, FaultKind kind,
          SimTime t) {
  bool any = false;
  for (std::size_t i = 0; i < faults.size(); ++i)
    if (faults[i].kind == kind && faults[i].active(t)) {
      ++acted[i];
      any = true;
    }
  return any;
}
}  // namespace

bool FaultInjector::planner_step_skipped(SimTime t) {
  return acts(faults_, acted_, FaultKind::kPlannerStepSkipped, t);
}

SimTime FaultInjector::planner_step_delay(SimTime t) {
  SimTime delay = SimTime::ns(0);
  for (std::size_t i = 0; i < faults_.size(); ++i)
    if (faults_[i].kind == FaultKind::kPlannerStepLate && faults_[i].active(t)) {
      ++acted_[i];
      delay = delay + faults_[i].delay;
    }
  return delay;
}

bool FaultInjector::servo_command_dropped(SimTime t) {
  return acts(faults_, acted_, FaultKind::kServoCommandDropped, t);
}

bool FaultInjector::servo_command_duplicated(SimTime t) {
  return acts(faults_, acted_, FaultKind::kServoCommandDuplicated, t);
}

const std::vector<std::pair<std::string, std::string>>* FaultInjector::payload(
    std::uint64_t sequence) const {
  const auto it = payloads_.find(sequence);
  return it == payloads_.end() ? nullptr : &it->second;
}

std::vector<FaultRecord> FaultInjector::records() const {
  std::vector<FaultRecord> out;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultParams& f = faults_[i];
    out.push_back({std::string(name_of(scenario::kFaultKindNames, f.kind)), fault_target(f), f.from,
                   f.until, acted_[i], opened_[i], closed_[i]});
  }
  return out;
}

}  // namespace skinsim::scheduler::cosim
