// The run's traces (SYSTEM.md section 12): signals every trace_signal_period, every ADC
// sample, every planner step that changed something, the event trace and the VCD of the
// digital lines.
#include <cmath>

#include "cosim_run.h"
#include "skinsim/controller/dpp.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::scheduler::cosim {

namespace {
using traces::ColumnType;

// Feeds every dispatched event to the event-trace writer.
class EventTraceObserver : public KernelObserver {
 public:
  explicit EventTraceObserver(traces::EventSink& sink) : sink_(sink) {}
  void on_dispatch(const DispatchRecord& r) override {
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
  traces::EventRecord record_;
};
}  // namespace

void Run::open_recorders(traces::OutputDir& out) {
  Recorders r;
  r.signals = std::make_unique<traces::SignalTraceWriter>(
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
  r.samples =
      std::make_unique<traces::SignalTraceWriter>(out.path("adc_samples.csv"), sample_columns);
  r.planner = std::make_unique<traces::SignalTraceWriter>(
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
  if (sc_.sim.event_trace)
    r.events = std::make_unique<traces::EventTraceWriter>(out.path("trace.events"));
  r.vcd = std::make_unique<traces::VcdWriter>(out.path("digital.vcd"));
  r.mux_addr = r.vcd->add_signal("senscon", "mux_addr", 4);
  r.module_select = r.vcd->add_signal("senscon", "module_select", 3);
  r.adc_busy = r.vcd->add_signal("senscon", "adc_busy", 1);
  for (int m = 0; m < skin_->modules(); ++m)
    r.digital.push_back(r.vcd->add_signal("modules", "digital_out" + std::to_string(m), 1));
  rec_.emplace(std::move(r));
  if (rec_->events) {
    rec_->observer = std::make_unique<EventTraceObserver>(*rec_->events);
    kernel_.set_observer(rec_->observer.get());
  }
}

void Run::record_signals() {
  if (!rec_) return;
  const models::JointAngles q = true_angles();
  const Eigen::Vector2d w = plant_->state().velocity_rad_s();
  auto& s = *rec_->signals;
  s.add_time(kernel_.now()).add_int(leg_active_ ? static_cast<std::int64_t>(leg_) : -1);
  s.add_real(q.theta1_rad).add_real(q.theta2_rad).add_real(w.x()).add_real(w.y());
  s.add_real(reported_.x()).add_real(reported_.y());
  s.add_int(command_register_[0]).add_int(command_register_[1]);
  s.add_real(plant_->state().torque_nm.x()).add_real(plant_->state().torque_nm.y());
  // The watchdog (earlier priority) has usually just measured this instant's pose.
  s.add_real(last_clearance_.first == kernel_.now() ? last_clearance_.second
                                                    : truth_->clearance_m(q));
  s.add_text(leg_active_ ? controller::dpp_mode_name(dpp_state_.mode) : "idle");
  s.end_row();
}

void Run::record_sample(const hardware_models::AdcSample& smp, bool sensing,
                        const std::optional<HeldSample>& held) {
  auto& st = result_.samples;
  ++st.samples;
  if (sensing) ++st.sensing_samples;
  const double err = std::abs(smp.error_counts);
  st.max_error_counts = std::max(st.max_error_counts, err);
  sample_error_sum_ += err;
  if (held) {
    st.held_max_error_counts = std::max(st.held_max_error_counts, std::abs(held->error_counts));
    if (held->input_changed) ++st.input_changed_samples;
  }
  if (!rec_) return;
  auto& s = *rec_->samples;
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

void Run::record_planner(const controller::PlannerStep& step, const Eigen::Vector2d& theta) {
  if (!rec_) return;
  const auto& d = step.dpp;
  const bool has_choice = d.step.has_contact && d.step.chosen >= 0;
  // Only steps that change what the planner does are written (the state repeats otherwise).
  const std::string key = std::string(controller::dpp_mode_name(d.mode)) + "/" +
                          std::to_string(step.contacts) + "/" + std::to_string(step.bytes.joint1) +
                          "/" + std::to_string(step.bytes.joint2) + "/" + std::to_string(d.hit) +
                          std::to_string(d.leave);
  if (key == last_planner_row_ && !d.hit && !d.leave) return;
  last_planner_row_ = key;
  auto& s = *rec_->planner;
  s.add_time(kernel_.now())
      .add_int(static_cast<std::int64_t>(leg_))
      .add_text(controller::dpp_mode_name(d.mode));
  s.add_real(theta.x())
      .add_real(theta.y())
      .add_int(step.contacts)
      .add_int(has_choice ? d.step.chosen : -1);
  s.add_real(d.step.tangent.x()).add_real(d.step.tangent.y()).add_real(d.step.rot_deg);
  s.add_int(step.bytes.joint1)
      .add_int(step.bytes.joint2)
      .add_int(d.hit ? 1 : 0)
      .add_int(d.leave ? 1 : 0);
  s.add_real(dpp_state_.hit.x()).add_real(dpp_state_.hit.y());
  s.end_row();
}

void Run::record_digital(SimTime t) {
  for (int m = 0; m < skin_->modules(); ++m)
    vcd_change(t, rec_->digital[static_cast<std::size_t>(m)],
               skin_->receiver(m).digital_out() ? 1 : 0);
}

void Run::vcd_change(SimTime t, traces::VcdSignal s, std::uint64_t value) {
  if (rec_->busy_falls_at && *rec_->busy_falls_at <= t) {
    rec_->vcd->change(*rec_->busy_falls_at, rec_->adc_busy, 0);
    rec_->busy_falls_at.reset();
  }
  rec_->vcd->change(t, s, value);
}

void Run::close_recorders(SimTime end) {
  if (!rec_) return;
  kernel_.set_observer(nullptr);
  if (rec_->busy_falls_at && *rec_->busy_falls_at <= end)
    rec_->vcd->change(*rec_->busy_falls_at, rec_->adc_busy, 0);
  rec_->signals->finish();
  rec_->samples->finish();
  rec_->planner->finish();
  if (rec_->events) rec_->events->finish();
  rec_->vcd->finish(end);
}

}  // namespace skinsim::scheduler::cosim
