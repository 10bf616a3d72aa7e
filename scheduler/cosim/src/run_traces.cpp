// The trace files of a run (run_traces.h): their columns and rows.
#include "run_traces.h"

#include "skinsim/controller/dpp.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/gtkwave.h"

namespace skinsim::scheduler::cosim {

namespace {
using traces::ColumnType;

// Feeds every dispatched event to the event-trace writer.
class EventTraceObserver : public KernelObserver {
 public:
  EventTraceObserver(traces::EventTraceWriter& sink, const FaultInjector* faults)
      : sink_(sink), faults_(faults) {}
  void describe_faults(const FaultInjector* faults) { faults_ = faults; }
  void on_dispatch(const DispatchRecord& r) override {
    const auto* payload = faults_ ? faults_->payload(r.sequence) : nullptr;
    if (!payload) {  // the kernel's ids name the same texts: the writer checks a pair once
      sink_.on_event(r.time.count_ns(), r.priority, r.owner, r.owner_name, r.name, r.event_name,
                     r.sequence, r.scheduled_at.count_ns());
      return;
    }
    record_.payload = *payload;  // a fault window's event says which fault it is
    record_.time_ns = r.time.count_ns();
    record_.priority = r.priority;
    record_.owner.assign(r.owner_name);
    record_.name.assign(r.event_name);
    record_.sequence = r.sequence;
    record_.scheduled_at_ns = r.scheduled_at.count_ns();
    sink_.on_event(record_);
  }

 private:
  traces::EventTraceWriter& sink_;
  const FaultInjector* faults_;
  traces::EventRecord record_;
};

// The VCD writer's listener, handing on to a TraceTap (which knows no traces type).
class VcdToTap : public traces::VcdListener {
 public:
  explicit VcdToTap(TraceTap& tap) : tap_(tap) {}
  void vcd_variable(const std::string& name, int width, bool real) override {
    tap_.vcd_variable(name, width, real);
  }
  void vcd_value(std::size_t variable, std::int64_t time_ns, std::uint64_t value) override {
    tap_.vcd_value(variable, time_ns, value);
  }

 private:
  TraceTap& tap_;
};
}  // namespace

RunTraces::RunTraces(traces::OutputDir& out, const scenario::Scenario& sc, const SkinModel& skin,
                     bool held_reference, bool full, Kernel& kernel, const FaultInjector* faults,
                     TraceTap* tap)
    : out_(out),
      full_(full),
      vcd_name_(full ? "digital.vcd" : "digital.vcd.gz"),
      writer_(full ? nullptr : std::make_unique<traces::BackgroundWriter>()),
      kernel_(kernel),
      skin_(skin),
      held_reference_(held_reference),
      tap_(tap) {
  // The high-rate traces: compressed on the writer thread unless full.
  // Every trace hashed as it is written (the run's trace_sha256 reads none back).
  const traces::FileOptions bulk{.gzip = !full, .writer = writer_.get(), .hash = true};
  const std::string gz = full ? "" : ".gz";
  signals_ = std::make_unique<traces::SignalTraceWriter>(
      out.path("signals.csv"),
      std::vector<traces::ColumnSpec>{{"time_ns", ColumnType::kInt},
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
                                      {"mode", ColumnType::kText}},
      traces::FileOptions{.hash = true});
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
  samples_ = std::make_unique<traces::SignalTraceWriter>(out.path("adc_samples.csv" + gz),
                                                         sample_columns, bulk);
  planner_ = std::make_unique<traces::SignalTraceWriter>(
      out.path("planner.csv"),
      std::vector<traces::ColumnSpec>{{"time_ns", ColumnType::kInt},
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
                                      {"hit2_rad", ColumnType::kReal}},
      traces::FileOptions{.hash = true});
  if (sc.sim.event_trace)
    events_ = std::make_unique<traces::EventTraceWriter>(
        out.path("trace.events" + gz), traces::EventTraceOptions{.compact = !full, .file = bulk});
  vcd_ = std::make_unique<traces::VcdWriter>(out.path(vcd_name_), "skinsim", bulk);
  if (tap_) {
    vcd_tap_ = std::make_unique<VcdToTap>(*tap_);
    vcd_->set_listener(vcd_tap_.get());
  }
  mux_addr_ = vcd_->add_signal("senscon", "mux_addr", 4);
  module_select_ = vcd_->add_signal("senscon", "module_select", 3);
  adc_busy_ = vcd_->add_signal("senscon", "adc_busy", 1);
  select_byte_ = vcd_->add_signal("senscon", "select_byte", 8);
  for (int m = 0; m < skin_.modules(); ++m)
    digital_.push_back(vcd_->add_signal("modules", "digital_out" + std::to_string(m), 1));
  for (int m = 0; m < skin_.modules(); ++m) {  // the sampled values, at each conversion
    const std::string scope = "module" + std::to_string(m);
    analog_.push_back(vcd_->add_real(scope, "analog_out_V"));
    code_.push_back(vcd_->add_real(scope, "adc_code"));
  }
  mode_ = vcd_->add_signal("planner", "mode", 3);      // vcd_mode_code: 0 idle, 1.. the DppMode
  cmd1_ = vcd_->add_signal("servo", "cmd1_count", 8);  // two's complement bytes
  cmd2_ = vcd_->add_signal("servo", "cmd2_count", 8);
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
  if (tap_)
    tap_->adc_sample(smp.time.count_ns(), smp.module, smp.pair, smp.code, smp.voltage_v, sensing);
  if (smp.module >= 0 && smp.module < skin_.modules()) {
    const auto m = static_cast<std::size_t>(smp.module);
    vcd_real(smp.time, analog_[m], smp.voltage_v);
    vcd_real(smp.time, code_[m], static_cast<double>(smp.code));
  }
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

void RunTraces::select_byte(SimTime t, std::uint8_t byte) { vcd_change(t, select_byte_, byte); }

void RunTraces::bus_state(SimTime t, bool leg_active, controller::DppMode mode,
                          const std::array<std::int8_t, 2>& command) {
  vcd_change(t, mode_, leg_active ? 1 + static_cast<std::uint64_t>(mode) : 0);
  vcd_change(t, cmd1_, static_cast<std::uint8_t>(command[0]));
  vcd_change(t, cmd2_, static_cast<std::uint8_t>(command[1]));
}

void RunTraces::conversion(SimTime t, int module, SimTime ready) {
  vcd_change(t, module_select_, static_cast<std::uint64_t>(module));
  vcd_change(t, adc_busy_, 1);
  busy_falls_at_ = ready;  // written before the next later change
  for (int m = 0; m < skin_.modules(); ++m)
    vcd_change(t, digital_[static_cast<std::size_t>(m)], skin_.receiver(m).digital_out() ? 1 : 0);
}

void RunTraces::busy_fall_before(SimTime t) {
  if (busy_falls_at_ && *busy_falls_at_ <= t) {
    vcd_->change(*busy_falls_at_, adc_busy_, 0);
    busy_falls_at_.reset();
  }
}

void RunTraces::vcd_change(SimTime t, traces::VcdSignal s, std::uint64_t value) {
  busy_fall_before(t);
  vcd_->change(t, s, value);
}

void RunTraces::vcd_real(SimTime t, traces::VcdSignal s, double value) {
  busy_fall_before(t);
  vcd_->change_real(t, s, value);
}

void RunTraces::close(SimTime end) {
  kernel_.set_observer(nullptr);
  if (busy_falls_at_ && *busy_falls_at_ <= end) vcd_->change(*busy_falls_at_, adc_busy_, 0);
  signals_->finish();
  samples_->finish();
  planner_->finish();
  if (events_) events_->finish();
  vcd_->finish(end);
  write_gtkwave_files(end);
}

// digital.gtkw (groups per module, bus, planner, servo), its mode filter, digital.fst.
void RunTraces::write_gtkwave_files(SimTime end) {
  using traces::GtkwTrace;
  namespace g = traces::gtkw;
  std::vector<traces::GtkwGroup> groups;
  for (int m = 0; m < skin_.modules(); ++m) {
    const std::string mod = "skinsim.module" + std::to_string(m) + ".";
    groups.push_back({"module " + std::to_string(m),
                      {GtkwTrace{mod + "analog_out_V", g::kAnalogStep},
                       GtkwTrace{mod + "adc_code", g::kAnalogStep},
                       GtkwTrace{"skinsim.modules.digital_out" + std::to_string(m), g::kBin}}});
  }
  groups.push_back({"bus",
                    {GtkwTrace{"skinsim.senscon.select_byte[7:0]", g::kHex},
                     GtkwTrace{"skinsim.senscon.mux_addr[3:0]", g::kDec},
                     GtkwTrace{"skinsim.senscon.module_select[2:0]", g::kDec},
                     GtkwTrace{"skinsim.senscon.adc_busy", g::kBin}}});
  groups.push_back(
      {"planner",
       {GtkwTrace{"skinsim.planner.mode[2:0]", g::kDec | g::kTranslated, "digital_mode.filter"}}});
  groups.push_back({"servo",
                    {GtkwTrace{"skinsim.servo.cmd1_count[7:0]", g::kDec | g::kSigned},
                     GtkwTrace{"skinsim.servo.cmd2_count[7:0]", g::kDec | g::kSigned}}});
  traces::write_file_atomic(out_.path("digital.gtkw"),
                            traces::gtkw_text(vcd_name_, groups, end.count_ns()));
  std::vector<std::pair<std::int64_t, std::string>> modes{{0, "idle"}};
  for (const auto m : {controller::DppMode::kMoveToTarget, controller::DppMode::kFollow,
                       controller::DppMode::kReached, controller::DppMode::kUnreachable})
    modes.emplace_back(1 + static_cast<std::int64_t>(m), controller::dpp_mode_name(m));
  traces::write_file_atomic(out_.path("digital_mode.filter"), traces::gtkw_filter_text(modes));
  // vcd2fst reads plain VCD only, and costs a quarter of a run's CPU: full traces only.
  if (full_) traces::write_fst(out_.path("digital.vcd"), out_.path("digital.fst"));
}

}  // namespace skinsim::scheduler::cosim
