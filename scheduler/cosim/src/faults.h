// The injected faults of a run (scenario/fault_params.h, docs/faults.md) on the hardware
// side: the processes ask it, at the instant they act, what the faulty hardware does, and it
// counts each time a fault acted. It opens and closes each fault's window with a kernel
// event (owner "faults"), so the event trace records both, and relights the receivers of a
// faulty pair at those instants. Without faults it is never built (no owner, no event).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/scenario/fault_params.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler::cosim {

// What the faults leave of a pair's light: the LED's and the detector's factors.
struct PairLight {
  double led = 1.0;            // multiplies the pulse photocurrent
  double detector = 1.0;       // multiplies everything the detector gives (ambient included)
  double lamp_a = 0.0;         // a blinding lamp's DC photocurrent, added to the ambient
  double lamp_ripple_a = 0.0;  // and its ripple, added to the ambient ripple
};

class FaultInjector {
 public:
  // Window events run before the computers' actions at the same instant.
  static constexpr int kPriority = 5;

  FaultInjector(Kernel& kernel, OwnerId owner, const scenario::FaultList& faults, int adc_bits);

  // Called at each window's opening and closing with the module of a pair fault (-1 for other
  // kinds), to relight that module's receiver.
  std::function<void(int module)> relight;
  // Called at each window's edge of a module_reset fault: restart that module's receiver.
  std::function<void(int module)> reset;
  // Called at each window's edge of a vco_drift fault: set that module's VCO rate (between
  // the edges the ramp follows at the receivers' relights).
  std::function<void(int module)> retune;
  // Called at each window's edge of a clock_drift fault: retime that computer's clock.
  std::function<void(scenario::FaultComputer)> retime;
  // Schedules the windows' events (opening at `from`, closing at `until` when set).
  void start();
  // Adds a fault during the run and schedules its window (`from` not before now).
  void add(const scenario::FaultParams& fault);

  // The light of (module, pair) at t.
  PairLight pair_light(int module, int pair, SimTime t) const;
  // An ADC sample of (module, pair) at t: counts the pair faults that acted on it.
  void note_sample(int module, int pair, SimTime t);
  // The byte the ADC gives at t for the converted `code` (bit faults applied, counted).
  int adc_byte(int code, SimTime t);
  // The byte the interface latches at t for the byte Senscon writes (select bits, counted).
  std::uint8_t select_byte(std::uint8_t byte, SimTime t);
  // Whether module m's receiver is held in reset at t.
  bool module_in_reset(int module, SimTime t) const;
  // Module m's VCO offset at t (vco_drift: linear over the window).
  double vco_offset_hz(int module, SimTime t) const;
  // The extra drift of `computer`'s clock at t, in ppm.
  double clock_drift_ppm(scenario::FaultComputer computer, SimTime t) const;
  // An activation of `computer` at t (counts its clock faults).
  void note_activation(scenario::FaultComputer computer, SimTime t);
  // Whether the Planner's activation at t is skipped (counted).
  bool planner_step_skipped(SimTime t);
  // The extra delay of the Planner step started at t (counted).
  SimTime planner_step_delay(SimTime t);
  // Whether the PUMA's command latch at t is dropped (counted).
  bool servo_command_dropped(SimTime t);
  // Whether the PUMA latches the command at t a second time (counted).
  bool servo_command_duplicated(SimTime t);

  // The trace payload of a window event (its schedule sequence), empty for other events.
  const std::vector<std::pair<std::string, std::string>>* payload(std::uint64_t sequence) const;
  // Each fault with its window and how often it acted (CosimResult::faults).
  std::vector<FaultRecord> records() const;

 private:
  Kernel& kernel_;
  OwnerId owner_;
  scenario::FaultList faults_;
  int adc_mask_;
  std::vector<std::int64_t> acted_;
  std::vector<bool> opened_, closed_;
  std::map<std::uint64_t, std::vector<std::pair<std::string, std::string>>> payloads_;
  void schedule_window(std::size_t i);
  bool any_pair_ = false, any_adc_ = false, any_select_ = false, any_module_ = false,
       any_clock_ = false;
  void note_kinds(const scenario::FaultParams& f);
};

// The target of a fault in words ("module 2 pair 5", "module 2", "bit 3", "select bit 3",
// "planner", "puma").
std::string fault_target(const scenario::FaultParams& f);

}  // namespace skinsim::scheduler::cosim
