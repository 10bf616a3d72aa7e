// The run's trace files (SYSTEM.md section 12), when it has an output folder: signals every
// trace_signal_period (rows written by the recorder), every ADC sample, every planner step
// that changed something, the event trace and the VCD of the digital lines.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cosim_parts.h"
#include "faults.h"
#include "skinsim/controller/planner.h"
#include "skinsim/scheduler/event_kernel.h"
#include "skinsim/scheduler/trace_tap.h"
#include "skinsim/traces/background_writer.h"
#include "skinsim/traces/event_trace.h"
#include "skinsim/traces/output_dir.h"
#include "skinsim/traces/signal_trace.h"
#include "skinsim/traces/vcd.h"

namespace skinsim::scheduler::cosim {

// The held-input reference at a sample (CosimOptions::held_reference).
struct HeldSample {
  double voltage_v = 0, error_counts = 0;
  bool input_changed = false;
};

class RunTraces {
 public:
  // Opens the files in `out` and feeds the kernel's dispatches to trace.events (when
  // sim.event_trace); `held_reference` adds its columns to adc_samples.csv. `full`: the
  // full traces (CosimOptions::full_traces), else the compact ones on a writer thread.
  // `faults` (may be null) adds each fault window event's description to its record.
  // `tap` (may be null) is told the ADC samples and VCD values as they are written.
  RunTraces(traces::OutputDir& out, const scenario::Scenario& sc, const SkinModel& skin,
            bool held_reference, bool full, Kernel& kernel, const FaultInjector* faults = nullptr,
            TraceTap* tap = nullptr);
  // From now on the fault window events carry `faults`' descriptions.
  void describe_faults(const FaultInjector* faults);
  RunTraces(const RunTraces&) = delete;
  RunTraces& operator=(const RunTraces&) = delete;

  traces::SignalTraceWriter& signals() { return *signals_; }
  void sample(const hardware_models::AdcSample& s, bool sensing,
              const std::optional<HeldSample>& held);
  // A planner step of leg `leg` at its reported position `theta`, `hit` the DPP's hit point;
  // written only when it changes what the planner does.
  void planner_step(SimTime t, std::size_t leg, const controller::PlannerStep& step,
                    const Eigen::Vector2d& theta, const Eigen::Vector2d& hit);
  // The select byte latched pair `address`.
  void mux_address(SimTime t, int address);
  // Senscon wrote `byte` to the sensor interface (the last write of an instant shows).
  void select_byte(SimTime t, std::uint8_t byte);
  // The planner's mode ("idle" outside a leg) and the command register, on the VCD; a
  // repeated value writes nothing, so every writer of the two may call it.
  void bus_state(SimTime t, bool leg_active, controller::DppMode mode,
                 const std::array<std::int8_t, 2>& command);
  // A conversion of `module` starts at t and ends at `ready`; the modules' digital outputs.
  void conversion(SimTime t, int module, SimTime ready);
  void close(SimTime end);

 private:
  // A VCD change at t, after the pending end of a conversion if that comes first.
  void vcd_change(SimTime t, traces::VcdSignal s, std::uint64_t value);
  void vcd_real(SimTime t, traces::VcdSignal s, double value);
  void busy_fall_before(SimTime t);

  void write_gtkwave_files(SimTime end);

  traces::OutputDir& out_;
  bool full_;
  std::string vcd_name_;  // digital.vcd or digital.vcd.gz
  // Declared before the writers: it outlives them (their destructors wait for its jobs).
  std::unique_ptr<traces::BackgroundWriter> writer_;
  Kernel& kernel_;
  const SkinModel& skin_;
  bool held_reference_;
  std::unique_ptr<traces::SignalTraceWriter> signals_, samples_, planner_;
  std::unique_ptr<traces::EventTraceWriter> events_;
  std::unique_ptr<traces::VcdWriter> vcd_;
  traces::VcdSignal mux_addr_, module_select_, adc_busy_, select_byte_, mode_, cmd1_, cmd2_;
  std::vector<traces::VcdSignal> digital_, analog_, code_;  // per module
  std::optional<SimTime> busy_falls_at_;                    // end of the conversion in progress
  std::unique_ptr<KernelObserver> observer_;                // feeds events_ (an EventTraceObserver)
  TraceTap* tap_;
  std::unique_ptr<traces::VcdListener> vcd_tap_;  // passes the VCD's values on to tap_
  std::string last_planner_row_;
};

}  // namespace skinsim::scheduler::cosim
