// The state of one co-simulation run: the kernel, the plant, the three computers, the host
// and the recorder. Each process's events are in its own file (cosim_senscon.cpp,
// cosim_planner.cpp, cosim_host.cpp, cosim_recorder.cpp); cosim_run.cpp wires them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim_parts.h"
#include "skinsim/controller/dpp.h"
#include "skinsim/controller/planner.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/scheduler/event_kernel.h"
#include "skinsim/scheduler/periodic_task.h"
#include "skinsim/traces/event_trace.h"
#include "skinsim/traces/signal_trace.h"
#include "skinsim/traces/vcd.h"

namespace skinsim::scheduler::cosim {

// What the run writes, when it has an output folder.
struct Recorders {
  std::unique_ptr<traces::SignalTraceWriter> signals, samples, planner;
  std::unique_ptr<traces::EventTraceWriter> events;
  std::unique_ptr<traces::VcdWriter> vcd;
  traces::VcdSignal mux_addr, module_select, adc_busy;
  std::vector<traces::VcdSignal> digital;
  std::optional<SimTime> busy_falls_at;      // end of the conversion in progress
  std::unique_ptr<KernelObserver> observer;  // feeds `events`
};

class Run {
 public:
  // `model`: the scenario's compiled model (null: compiled here).
  Run(const scenario::Scenario& sc, const CosimOptions& options, traces::OutputDir* out,
      std::shared_ptr<const CompiledModel> model);
  CosimResult execute();
  const Kernel& kernel() const { return kernel_; }

 private:
  // --- Senscon (cosim_senscon.cpp) ---
  void senscon_begin_entry(SimTime t);
  void senscon_select_latched();
  void senscon_commit_next();
  void senscon_start_sample(SimTime t);
  void senscon_adc_start();
  void senscon_adc_read();
  void check_optics(int module, double settled_v);
  // --- Planner and PUMA (cosim_planner.cpp) ---
  void planner_activation(std::int64_t k);
  void planner_write_bytes(controller::VelocityBytes bytes, controller::DppMode mode,
                           std::uint64_t leg);
  void puma_command_tick();
  void servo_inner_tick();
  void note_follow_smoothness();
  void record_path_point();
  // --- Host (cosim_host.cpp) ---
  void host_start_leg(std::size_t leg);
  void host_end_leg(const std::string& result, const std::string& reason);
  void host_watchdog();
  void host_finish(const std::string& result, const std::string& why);
  // --- Recorder (cosim_recorder.cpp) ---
  void open_recorders(traces::OutputDir& out);
  void record_signals();
  // The held-input reference at a sample (CosimOptions::held_reference).
  struct HeldSample {
    double voltage_v = 0, error_counts = 0;
    bool input_changed = false;
  };
  void record_sample(const hardware_models::AdcSample& s, bool sensing,
                     const std::optional<HeldSample>& held);
  void record_planner(const controller::PlannerStep& step, const Eigen::Vector2d& theta);
  void record_digital(SimTime t);
  // A VCD change at t, after the pending end of a conversion if that comes first.
  void vcd_change(SimTime t, traces::VcdSignal s, std::uint64_t value);
  void close_recorders(SimTime end);

  models::JointAngles true_angles() const { return plant_->state().angles(); }

  const scenario::Scenario& sc_;
  CosimOptions options_;
  hardware_models::Fidelity fidelity_;
  Kernel kernel_;
  std::shared_ptr<const CompiledModel> model_;             // immutable, maybe shared
  const hardware_models::OpticsCalibration& calibration_;  // model_'s
  OwnerId puma_owner_, senscon_owner_, planner_owner_, host_owner_, recorder_owner_;

  // Plant.
  std::unique_ptr<ArmPlant> plant_;
  std::unique_ptr<SkinModel> skin_;
  std::unique_ptr<SkinOptics> optics_;
  std::unique_ptr<models::World> truth_;  // the host's true geometry (watchdog, clearance)

  // Computers and what they share.
  hardware_models::CostModel cost_model_;
  std::unique_ptr<CostSampler> senscon_cost_, planner_cost_;
  hardware_models::SensorInterface interface_;
  hardware_models::SensorInterfaceState interface_state_;
  controller::SharedMemory shm_;
  Eigen::Vector2d position_register_ = Eigen::Vector2d::Zero();  // Planner -> Senscon
  Eigen::Vector2d reported_ = Eigen::Vector2d::Zero();           // PUMA -> Planner
  models::CommandBytes command_register_{0, 0};                  // Planner -> PUMA

  // Senscon program state.
  std::unique_ptr<controller::Senscon> senscon_;
  std::vector<controller::PollEntry> poll_;
  std::size_t poll_index_ = 0;
  struct Pending {  // a sample read, its tangent not yet computed
    controller::PollEntry entry;
    int code = 0;
  };
  std::vector<Pending> pending_, committing_;
  std::size_t commit_index_ = 0;
  SimTime dwell_end_, poll_start_;
  int current_address_ = -1;
  bool held_reference_ = false;  // CosimOptions::held_reference

  // Planner state.
  std::unique_ptr<controller::Dpp> dpp_;
  controller::DppState dpp_state_;
  bool planner_busy_ = false;
  bool leg_active_ = false;
  std::unique_ptr<PeriodicTask> planner_task_, puma_task_, servo_task_, watchdog_task_,
      recorder_task_;
  std::string last_planner_row_;
  Eigen::Vector2d last_follow_cmd_ = Eigen::Vector2d::Zero();

  // Host state.
  std::size_t leg_ = 0;
  std::uint64_t leg_generation_ = 0;  // bumped at every leg start and end
  EventHandle leg_timeout_;
  models::JointAngles last_q_;
  std::pair<SimTime, double> last_clearance_{SimTime::ns(-1), 0.0};  // watchdog's last check
  bool finished_ = false;
  // The watchdog's last computed clearance, for its exact skip (cosim_host.cpp).
  bool clear_ref_valid_ = false;
  models::JointAngles clear_ref_q_;
  double clear_ref_m_ = 0.0;
  // Bounds on how far a point of the arm is from its joint: upper arm from the shoulder,
  // forearm from the elbow; and the shoulder-elbow distance.
  double upper_reach_m_ = 0.0, fore_reach_m_ = 0.0, elbow_radius_m_ = 0.0;

  CosimResult result_;
  std::optional<Recorders> rec_;
  double sample_error_sum_ = 0;
};

}  // namespace skinsim::scheduler::cosim
