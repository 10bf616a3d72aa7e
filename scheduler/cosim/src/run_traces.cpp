// The trace files of a run (run_traces.h): their columns and rows.
#include "run_traces.h"

#include "skinsim/controller/dpp.h"

namespace skinsim::scheduler::cosim {

namespace {
using traces::ColumnType;

// Feeds every dispatched event to the event-trace writer.
class EventTraceObserver : public KernelObserver {
 public:
  EventTraceObserver(traces::EventSink& sink, const FaultInjector* faults)
      : sink_(sink), faults_(faults) {}
  void describe_faults(const FaultInjector* faults) { faults_ = faults; }
  void on_dispatch(const DispatchRecord& r) override {
    if (faults_) {  // a fault window's event says which fault it is
      const auto* payload = faults_->payload(r.sequence);
      if (payload)
        record_.payload = *payload;
      else
        record_.payload.clear();
    }
    record_.time_ns = r.time.count_ns();
    record_.priority = r.priority;
    record_.owner.assign(r.owner_name);
    record_.name.assign(r.event_name);
    record_.sequence = r.sequence;
    record_.scheduled_at_ns = r.scheduled_at.count_ns();
    sink_.on_event(record_);
  }

 private:
  traces::EventSink& sink_;
  const FaultInjector* faults_;
  traces::EventRecord record_;
};
}  // namespace

RunTraces::RunTraces(traces::OutputDir& out, const scenario::Scenario& sc, const SkinModel& skin,
                     bool held_reference, Kernel& kernel, const FaultInjector* faults)
    : kernel_(kernel), skin_(skin), held_reference_(held_reference) {
  signals_ = std::make_unique<traces::SignalTraceWriter>(
      out.path("signals.csv"), std::vector<traces::ColumnSpec>{{"time_ns", ColumnType::kInt},
                                                               {"leg", ColumnType::kInt},
                                                               {"theta1_rad", ColumnType::kReal},
                                                               {"theta2_rad", ColumnType::kReal},
                                                               {"omega1_rad_s", ColumnType::kReal},
                                                               {"omega2_rad_s", ColumnType::kReal},
                                                               {"reported1_rad", ColumnType::kReal},
                                                               {"reported2_rad", ColumnType::kReal},
                                                               {"cmd1_count", ColumnType::kInt},
                                                               {"cmd2_count", ColumnType::kInt},
                                                               {"torque1_Nm", ColumnType::kReal},
                                                               {"torque2_Nm", ColumnType::kReal},
                                                               {"clearance_m", ColumnType::kReal},
                                                               {"mode", ColumnType::kText}});
  std::vector<traces::ColumnSpec> sample_columns{{"time_ns", ColumnType::kInt},
                                                 {"module", ColumnType::kInt},
                                                 {"pair", ColumnType::kInt},
                                                 {"code_count", ColumnType::kInt},
                                                 {"settled_code_count", ColumnType::kInt},
                                                 {"sampled_V", ColumnType::kReal},
                                                 {"settled_V", ColumnType::kReal},
                                                 {"error_count", ColumnType::kReal},
                                                 {"sensing", ColumnType::kInt}};
  if (held_reference_) {  // only then: the files of ordinary runs keep their columns
    sample_columns.push_back({"held_V", ColumnType::kReal});
    sample_columns.push_back({"held_error_count", ColumnType::kReal});
    sample_columns.push_back({"input_changed", ColumnType::kInt});
  }
  samples_ =
      std::make_unique<traces::SignalTraceWriter>(out.path("adc_samples.csv"), sample_columns);
  planner_ = std::make_unique<traces::SignalTraceWriter>(
      out.path("planner.csv"), std::vector<traces::ColumnSpec>{{"time_ns", ColumnType::kInt},
                                                               {"leg", ColumnType::kInt},
                                                               {"mode", ColumnType::kText},
                                                               {"reported1_rad", ColumnType::kReal},
                                                               {"reported2_rad", ColumnType::kReal},
                                                               {"contacts", ColumnType::kInt},
                                                               {"chosen_pair", ColumnType::kInt},
                                                               {"tangent1", ColumnType::kReal},
                                                               {"tangent2", ColumnType::kReal},
                                                               {"rot_deg", ColumnType::kReal},
                                                               {"cmd1_count", ColumnType::kInt},
                                                               {"cmd2_count", ColumnType::kInt},
                                                               {"hit", ColumnType::kInt},
                                                               {"leave", ColumnType::kInt},
                                                               {"hit1_rad", ColumnType::kReal},
                                                               {"hit2_rad", ColumnType::kReal}});
  if (sc.sim.event_trace)
    events_ = std::make_unique<traces::EventTraceWriter>(out.path("trace.events"));
  vcd_ = std::make_unique<traces::VcdWriter>(out.path("digital.vcd"));
  mux_addr_ = vcd_->add_signal("senscon", "mux_addr", 4);
  module_select_ = vcd_->add_signal("senscon", "module_select", 3);
  adc_busy_ = vcd_->add_signal("senscon", "adc_busy", 1);
  for (int m = 0; m < skin_.modules(); ++m)
    digital_.push_back(vcd_->add_signal("modules", "digital_out" + std::to_string(m), 1));
  if (events_) {
    observer_ = std::make_unique<EventTraceObserver>(*events_, faults);
    kernel_.set_observer(observer_.get());
  }
}

void RunTraces::describe_faults(const FaultInjector* faults) {
  if (observer_) static_cast<EventTraceObserver&>(*observer_).describe_faults(faults);
}

void RunTraces::sample(const hardware_models::AdcSample& smp, bool sensing,
                       const std::optional<HeldSample>& held) {
  auto& s = *samples_;
  s.add_time(smp.time)
      .add_int(smp.module)
      .add_int(smp.pair)
      .add_int(smp.code)
      .add_int(smp.settled_code);
  s.add_real(smp.voltage_v)
      .add_real(smp.settled_v)
      .add_real(smp.error_counts)
      .add_int(sensing ? 1 : 0);
  if (held_reference_) {
    const HeldSample h = held.value_or(HeldSample{});
    s.add_real(h.voltage_v).add_real(h.error_counts).add_int(h.input_changed ? 1 : 0);
  }
  s.end_row();
}

void RunTraces::planner_step(SimTime t, std::size_t leg, const controller::PlannerStep& step,
                             const Eigen::Vector2d& theta, const Eigen::Vector2d& hit) {
  const auto& d = step.dpp;
  const bool has_choice = d.step.has_contact && d.step.chosen >= 0;
  // Only steps that change what the planner does are written (the state repeats otherwise).
  const std::string key = std::string(controller::dpp_mode_name(d.mode)) + "/" +
                          std::to_string(step.contacts) + "/" + std::to_string(step.bytes.joint1) +
                          "/" + std::to_string(step.bytes.joint2) + "/" + std::to_string(d.hit) +
                          std::to_string(d.leave);
  if (key == last_planner_row_ && !d.hit && !d.leave) return;
  last_planner_row_ = key;
  auto& s = *planner_;
  s.add_time(t).add_int(static_cast<std::int64_t>(leg)).add_text(controller::dpp_mode_name(d.mode));
  s.add_real(theta.x())
      .add_real(theta.y())
      .add_int(step.contacts)
      .add_int(has_choice ? d.step.chosen : -1);
  s.add_real(d.step.tangent.x()).add_real(d.step.tangent.y()).add_real(d.step.rot_deg);
  s.add_int(step.bytes.joint1)
      .add_int(step.bytes.joint2)
      .add_int(d.hit ? 1 : 0)
      .add_int(d.leave ? 1 : 0);
  s.add_real(hit.x()).add_real(hit.y());
  s.end_row();
}

void RunTraces::mux_address(SimTime t, int address) {
  vcd_change(t, mux_addr_, static_cast<std::uint64_t>(address));
}

void RunTraces::conversion(SimTime t, int module, SimTime ready) {
  vcd_change(t, module_select_, static_cast<std::uint64_t>(module));
  vcd_change(t, adc_busy_, 1);
  busy_falls_at_ = ready;  // written before the next later change
  for (int m = 0; m < skin_.modules(); ++m)
    vcd_change(t, digital_[static_cast<std::size_t>(m)], skin_.receiver(m).digital_out() ? 1 : 0);
}

void RunTraces::vcd_change(SimTime t, traces::VcdSignal s, std::uint64_t value) {
  if (busy_falls_at_ && *busy_falls_at_ <= t) {
    vcd_->change(*busy_falls_at_, adc_busy_, 0);
    busy_falls_at_.reset();
  }
  vcd_->change(t, s, value);
}

void RunTraces::close(SimTime end) {
  kernel_.set_observer(nullptr);
  if (busy_falls_at_ && *busy_falls_at_ <= end) vcd_->change(*busy_falls_at_, adc_busy_, 0);
  signals_->finish();
  samples_->finish();
  planner_->finish();
  if (events_) events_->finish();
  vcd_->finish(end);
}

}  // namespace skinsim::scheduler::cosim
