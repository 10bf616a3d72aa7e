// Senscon's poll as a sequential program on the kernel (senscon_process.cpp has its steps).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "buses.h"
#include "cosim_parts.h"
#include "faults.h"
#include "plant.h"
#include "run_traces.h"
#include "skinsim/controller/poll_schedule.h"
#include "skinsim/controller/senscon.h"
#include "skinsim/hardware_models/sensor_interface.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/cosim_session.h"
#include "skinsim/scheduler/event_kernel.h"

namespace skinsim::scheduler::cosim {

class SensconProcess {
 public:
  SensconProcess(Kernel& kernel, OwnerId owner, const scenario::Scenario& sc,
                 const CosimOptions& options, const hardware_models::CostModel& costs, Plant& plant,
                 Buses& buses, CosimResult& report);
  SensconProcess(const SensconProcess&) = delete;
  SensconProcess& operator=(const SensconProcess&) = delete;

  // Null: no trace files.
  void trace_to(RunTraces* traces) { traces_ = traces; }
  // Null: no injected faults.
  void inject(FaultInjector* faults) { faults_ = faults; }
  // Schedules the first poll entry at the computer's phase.
  void start();
  // The run is over: the means of the sample statistics.
  void finish();
  // For probes: the last byte written to the select port, each pair's last sample
  // (index module * pairs_per_module + pair), the duration of the last full poll.
  int select_byte() const { return interface_state_.last_byte; }
  const std::vector<PairProbe>& pair_samples() const { return pair_samples_; }
  SimTime last_poll_time() const { return last_poll_time_; }

 private:
  void begin_entry(SimTime t);
  void select_latched();
  void commit_next();
  void start_sample(SimTime t);
  void adc_start();
  void adc_read();
  // The sample's statistics (CosimResult::samples) and trace row.
  void note_sample(const hardware_models::AdcSample& s, bool sensing,
                   const std::optional<HeldSample>& held);
  void check_optics(int module, double settled_v);
  std::uint8_t bus_byte(std::uint8_t byte, SimTime t);
  void relight_all(int pair);

  Kernel& kernel_;
  OwnerId owner_;
  const scenario::Scenario& sc_;
  Plant& plant_;
  Buses& buses_;
  CosimResult& report_;
  RunTraces* traces_ = nullptr;
  FaultInjector* faults_ = nullptr;
  bool held_reference_;  // CosimOptions::held_reference
  bool optics_check_;    // CosimOptions::optics_check

  CostSampler cost_;
  hardware_models::SensorInterface interface_;
  hardware_models::SensorInterfaceState interface_state_;
  controller::Senscon program_;
  std::vector<controller::PollEntry> poll_;
  std::size_t poll_index_ = 0;
  struct Pending {  // a sample read, its tangent not yet computed
    controller::PollEntry entry;
    int code = 0;
  };
  std::vector<Pending> pending_, committing_;
  std::size_t commit_index_ = 0;
  SimTime dwell_end_, poll_start_, last_poll_time_;
  std::vector<PairProbe> pair_samples_;
  double sample_error_sum_ = 0;
};

}  // namespace skinsim::scheduler::cosim
